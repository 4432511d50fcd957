#include "multibody/mbs_simulator.h"

#include <cmath>
#include <string>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::multibody {
namespace {

/* What the CVODE callback needs; exceptions must not cross the C library. */
struct CallbackData {
  Simulator* simulator{nullptr};
  std::string error{};
};

int CvodeRhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  try {
    data->simulator->EvalRhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (const RecoverableError& e) {
    data->error = e.what();
    return 1;  // CVODE retries the step with a smaller step size
  } catch (const std::exception& e) {
    data->error = e.what();
    return -1;
  }
  return 0;
}

/* RAII owner of the CVODE objects. */
struct Cvode {
  SUNContext ctx{nullptr};
  N_Vector y{nullptr};
  N_Vector abstol{nullptr};
  void* mem{nullptr};
  SUNNonlinearSolver nls{nullptr};
  SUNMatrix A{nullptr};
  SUNLinearSolver ls{nullptr};
  ~Cvode() {
    if (mem != nullptr) CVodeFree(&mem);
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (ls != nullptr) SUNLinSolFree(ls);
    if (A != nullptr) SUNMatDestroy(A);
    if (abstol != nullptr) N_VDestroy(abstol);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
};

void Check(int flag, const char* what) {
  if (flag < 0) throw NumericalError(fmt::format("CVODE {} failed (flag {})", what, flag));
}

/* CVODE's vector y = [q (n_q), v (n_v), E_d, W_a, aux]: where each part starts. */
struct YLayout {
  int q{0};
  int v{0};
  int energy{0};  // E_d, then W_a
  int aux{0};
  explicit YLayout(const Model& model)
      : v(model.num_positions()),
        energy(model.num_positions() + model.num_velocities()),
        aux(model.num_positions() + model.num_velocities() + 2) {}
};

/* The body and component of the first non-finite entry of y, or "" if all are finite. */
std::string FindNonFinite(const Model& model, const double* y, int num_aux) {
  const YLayout at(model);
  for (int i = 0; i < num_aux; ++i)
    if (!std::isfinite(y[at.aux + i])) return fmt::format("auxiliary state {}", i);
  static const char* kQ[kPositionsPerBody] = {"x", "y", "z", "e0", "e1", "e2", "e3"};
  static const char* kV[kVelocitiesPerBody] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  const Eigen::Map<const VecX> q(y + at.q, model.num_positions());
  const Eigen::Map<const VecX> v(y + at.v, model.num_velocities());
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyIndex b{i};
    for (int c = 0; c < kPositionsPerBody; ++c)
      if (!std::isfinite(q[PositionStart(b) + c])) return fmt::format("body '{}' {}", model.bodies[i].name, kQ[c]);
    for (int c = 0; c < kVelocitiesPerBody; ++c)
      if (!std::isfinite(v[VelocityStart(b) + c])) return fmt::format("body '{}' {}", model.bodies[i].name, kV[c]);
  }
  return "";
}

}  // namespace

Simulator::Simulator(const Model& model, const SimulationConfig& config) : model_(model), config_(config) {
  FERRO_THROW_UNLESS(config.t_end > 0.0 && config.output_step > 0.0, "t_end and output_step must be > 0");
  // Checked in floating point: the sample count of a huge ratio does not fit a long.
  FERRO_THROW_UNLESS(config.t_end / config.output_step <= kMaxOutputSamples,
                     fmt::format("expected t_end / output_step <= {:.0e}, got {:.6g}", kMaxOutputSamples,
                                 config.t_end / config.output_step));
  FERRO_THROW_UNLESS(config.relative_tolerance > 0.0 && config.absolute_tolerance > 0.0, "tolerances must be > 0");
  loads_.f_W.assign(model.num_bodies(), Vec3::Zero());
  loads_.t_W.assign(model.num_bodies(), Vec3::Zero());
  total_loads_ = loads_;
  loads_before_ = loads_;
  state_ = model.MakeState();
  ws_ = model.MakeWorkspace();
}

Simulator::~Simulator() = default;

void Simulator::SetExternalForce(BodyIndex body, const Vec3& f_W, const Vec3& t_W) {
  FERRO_THROW_UNLESS(!body.is_ground() && body.value < model_.num_bodies(), "SetExternalForce: not a body index");
  loads_.f_W[body.value] = f_W;
  loads_.t_W[body.value] = t_W;
}

void Simulator::SetAuxiliaryStates(int size, double absolute_tolerance, AuxiliaryRhsFn fn) {
  FERRO_THROW_UNLESS(size >= 0 && (size == 0 || fn), "SetAuxiliaryStates: a size >= 0 and a function");
  FERRO_THROW_UNLESS(size == 0 || absolute_tolerance > 0.0, "SetAuxiliaryStates: absolute tolerance must be > 0");
  num_aux_ = size;
  aux_atol_ = absolute_tolerance;
  aux_rhs_ = std::move(fn);
  state_.aux = VecX::Zero(size);
}

void Simulator::EvalRhs(double t, const double* y, double* ydot) {
  ++rhs_evaluations_;
  const YLayout at(model_);
  state_.t = t;
  state_.q = Eigen::Map<const VecX>(y + at.q, model_.num_positions());
  state_.v = Eigen::Map<const VecX>(y + at.v, model_.num_velocities());
  if (num_aux_ > 0) state_.aux = Eigen::Map<const VecX>(y + at.aux, num_aux_);
  const ExternalLoads& loads = CalcTotalLoads(state_);
  CalcAccelerations(model_, state_, &loads, &ws_);
  CalcPositionDerivative(model_, state_, Eigen::Map<VecX>(ydot + at.q, model_.num_positions()));
  Eigen::Map<VecX>(ydot + at.v, model_.num_velocities()) = ws_.vdot;
  double dissipated = 0.0, actuator = 0.0;
  for (const auto& f : ws_.forces) {
    dissipated += f.dissipated_power;
    actuator += f.actuator_power;
  }
  /* Power of the constraint forces −Dᵀλ: the work of the driving constraints (ideal joints do
     none, up to the Baumgarte correction). */
  double constraint_power = 0.0;
  for (size_t k = 0; k < model_.joints.size(); ++k) {
    const Joint& jt = model_.joints[k];
    const int nk = NumEquations(jt.type);
    Vec6 Dv = Vec6::Zero();
    if (!jt.body_i.is_ground()) Dv += ws_.D[k].block<6, 6>(0, 0) * Spatial(state_.v, jt.body_i);
    if (!jt.body_j.is_ground()) Dv += ws_.D[k].block<6, 6>(0, 6) * Spatial(state_.v, jt.body_j);
    for (int e = 0; e < nk; ++e) constraint_power -= ws_.lambda[jt.row + e] * Dv[e];
  }
  ydot[at.energy] = dissipated;
  ydot[at.energy + 1] = actuator + constraint_power + CalcExternalPower(model_, state_, loads, ws_);
  if (num_aux_ > 0) aux_rhs_(state_, ydot + at.aux);
}

const ExternalLoads& Simulator::CalcTotalLoads(const State& state) {
  if (!applied_) return loads_;
  for (size_t b = 0; b < loads_.f_W.size(); ++b) {  // same sizes: no allocation
    total_loads_.f_W[b] = loads_.f_W[b];
    total_loads_.t_W[b] = loads_.t_W[b];
  }
  applied_(state, &total_loads_);
  return total_loads_;
}

void Simulator::Run(const State& initial, const OutputCallback& on_output) { Integrate(initial, nullptr, on_output); }

void Simulator::Continue(const State& state, const Continuation& from, const OutputCallback& on_output) {
  Integrate(state, &from, on_output);
}

void Simulator::Integrate(const State& initial, const Continuation* from, const OutputCallback& on_output) {
  const int n = model_.num_bodies();
  const YLayout at(model_);
  const int size = state_size();
  Cvode cv;
  Check(SUNContext_Create(nullptr, &cv.ctx), "SUNContext_Create");
  cv.y = N_VNew_Serial(size, cv.ctx);
  cv.abstol = N_VNew_Serial(size, cv.ctx);
  double* y = N_VGetArrayPointer(cv.y);
  double* atol = N_VGetArrayPointer(cv.abstol);
  for (int i = 0; i < model_.num_positions(); ++i) y[at.q + i] = initial.q[i];
  for (int i = 0; i < model_.num_velocities(); ++i) y[at.v + i] = initial.v[i];
  y[at.energy] = from != nullptr ? from->dissipated : 0.0;
  y[at.energy + 1] = from != nullptr ? from->external_work : 0.0;
  if (from != nullptr) rhs_evaluations_ = from->rhs_evaluations;
  restart_requested_ = false;
  FERRO_THROW_UNLESS(
      initial.aux.size() == num_aux_,
      fmt::format("Run: the initial state holds {} auxiliary states, expected {}", initial.aux.size(), num_aux_));
  for (int i = 0; i < num_aux_; ++i) y[at.aux + i] = initial.aux[i];
  for (int i = 0; i < size; ++i) atol[i] = config_.absolute_tolerance;
  for (int i = 0; i < num_aux_; ++i) atol[at.aux + i] = aux_atol_;
  /* The energy accumulators are checked relative to their size only. */
  atol[at.energy] = atol[at.energy + 1] = 1e3 * config_.absolute_tolerance;

  const bool adams = config_.method == SimulationConfig::Method::kAdams;
  cv.mem = CVodeCreate(adams ? CV_ADAMS : CV_BDF, cv.ctx);
  FERRO_DEMAND(cv.mem != nullptr);
  CallbackData data{this, {}};
  Check(CVodeInit(cv.mem, CvodeRhs, initial.t, cv.y), "CVodeInit");
  Check(CVodeSetUserData(cv.mem, &data), "CVodeSetUserData");
  Check(CVodeSVtolerances(cv.mem, config_.relative_tolerance, cv.abstol), "CVodeSVtolerances");
  Check(CVodeSetMaxNumSteps(cv.mem, config_.max_steps_per_output), "CVodeSetMaxNumSteps");
  if (config_.max_step > 0.0) Check(CVodeSetMaxStep(cv.mem, config_.max_step), "CVodeSetMaxStep");
  if (adams) {
    cv.nls = SUNNonlinSol_FixedPoint(cv.y, 0, cv.ctx);
    Check(CVodeSetNonlinearSolver(cv.mem, cv.nls), "CVodeSetNonlinearSolver");
  } else {
    cv.A = SUNDenseMatrix(size, size, cv.ctx);
    cv.ls = SUNLinSol_Dense(cv.y, cv.A, cv.ctx);
    Check(CVodeSetLinearSolver(cv.mem, cv.ls, cv.A), "CVodeSetLinearSolver");
  }

  std::vector<JointReaction> reactions(model_.joints.size());
  State out_state = initial;
  Workspace out_ws = model_.MakeWorkspace();
  // CVODE counts its steps from its last (re)initialisation; `steps` counts them all.
  long steps_before = from != nullptr ? from->steps : 0;
  long steps = steps_before;
  long output_index = from != nullptr ? from->output_index : 0;
  auto report = [&](double t) {
    out_state.t = t;
    out_state.q = Eigen::Map<const VecX>(y + at.q, model_.num_positions());
    out_state.v = Eigen::Map<const VecX>(y + at.v, model_.num_velocities());
    if (num_aux_ > 0) out_state.aux = Eigen::Map<const VecX>(y + at.aux, num_aux_);
    CalcAccelerations(model_, out_state, &CalcTotalLoads(out_state), &out_ws);
    CalcJointReactions(model_, out_state, out_ws, &reactions);
    OutputSample sample;
    sample.state = &out_state;
    sample.workspace = &out_ws;
    sample.reactions = &reactions;
    sample.energy = CalcEnergy(model_, out_state, out_ws);
    sample.dissipated = y[at.energy];
    sample.external_work = y[at.energy + 1];
    sample.steps = steps;
    sample.rhs_evaluations = rhs_evaluations_;
    sample.output_index = output_index;
    for (int b = 0; b < n; ++b) {
      loads_before_.f_W[b] = loads_.f_W[b];
      loads_before_.t_W[b] = loads_.t_W[b];
    }
    const bool go_on = on_output ? on_output(sample) : true;
    bool changed = false;
    for (int b = 0; b < n; ++b)
      changed = changed || loads_before_.f_W[b] != loads_.f_W[b] || loads_before_.t_W[b] != loads_.t_W[b];
    /* The loads jump at t, or a continuation may start here: restart the multistep history. */
    if (changed || restart_requested_) {
      Check(CVodeReInit(cv.mem, t, cv.y), "CVodeReInit");
      steps_before = steps;
      restart_requested_ = false;
    }
    return go_on;
  };

  const double t0 = from != nullptr ? from->t0 : initial.t;
  if (from == nullptr && !report(initial.t)) return;
  const long n_out = std::lround(std::ceil((config_.t_end - t0) / config_.output_step - 1e-9));
  for (long k = output_index + 1; k <= n_out; ++k) {
    const double t_out = std::min(t0 + k * config_.output_step, config_.t_end);
    double t_reached = 0.0;
    if (config_.stop_at_outputs) Check(CVodeSetStopTime(cv.mem, t_out), "CVodeSetStopTime");
    const int flag = CVode(cv.mem, t_out, cv.y, &t_reached, CV_NORMAL);
    long cvode_steps = 0;
    CVodeGetNumSteps(cv.mem, &cvode_steps);
    steps = steps_before + cvode_steps;
    output_index = k;
    if (flag < 0) {
      std::string why = data.error.empty() ? std::string(CVodeGetReturnFlagName(flag)) : data.error;
      throw NumericalError(fmt::format(
          "t = {:.6g} s (CVODE step {}): the multibody integration failed: {}; hint: {}", t_reached, steps, why,
          flag == CV_TOO_MUCH_WORK
              ? "the model is probably stiff: use method: bdf (simulation.method in a multibody file, "
                "vehicle_integrator.method in a run file), or raise simulation.max_steps_per_output"
              : "check the model for a singular configuration or too stiff elements; try method: bdf "
                "(simulation.method / vehicle_integrator.method) or tighter tolerances"));
    }
    const std::string bad = FindNonFinite(model_, y, num_aux_);
    if (!bad.empty()) {
      throw NumericalError(
          fmt::format("t = {:.6g} s (CVODE step {}): non-finite value in {}; hint: check the stiffness and mass "
                      "values, or reduce the tolerances",
                      t_reached, steps, bad));
    }
    data.error.clear();  // a recoverable RHS failure that CVODE got past is not this output's cause
    if (!report(t_reached)) return;
  }
}

StaticResult SolveStaticEquilibrium(const Model& model, const ExternalLoads* loads, const StaticConfig& config,
                                    State* state) {
  /* Unknowns: the position increments x (6n: translations, body-frame rotations) and the
     multipliers λ (m). Residual R = [h(q) − D(q)ᵀ λ ; s Φ(q)] at v = 0 (s scales the
     constraint rows to forces). Damped Gauss–Newton (Levenberg–Marquardt) steps with the
     forward-difference Jacobian in x and the exact −Dᵀ in λ. */
  const int dof = model.num_velocities();
  const int m = model.num_constraints();
  Workspace ws = model.MakeWorkspace();
  ws.freeze_motion = true;
  state->v.setZero();
  double weight = 0.0;
  for (const auto& b : model.bodies) weight = std::max(weight, b.mass * model.gravity_W.norm());
  const double tol = config.force_tolerance * (1.0 + weight);
  constexpr double kPhiTolerance = 1e-10;  // m (or rad), the assembly tolerance
  double scale = 1.0;

  auto residual = [&](const State& s, const VecX& lambda, VecX* r, MatX* D) {
    CalcKinematics(model, s, &ws);
    CalcConstraints(model, s, &ws);
    CalcAppliedForces(model, s, loads, &ws);
    r->resize(dof + m);
    r->head(dof) = ws.h;
    if (m > 0) {
      const MatX Dd = DenseJacobian(model, ws);
      r->head(dof) -= Dd.transpose() * lambda;
      r->tail(m) = scale * ws.phi;
      if (D != nullptr) *D = Dd;
    }
  };
  auto perturbed = [&](const State& s, const VecX& dx) {
    State out = s;
    AddPositionIncrement(model, dx, &out.q);
    return out;
  };
  auto converged = [&](const VecX& r) {
    return r.head(dof).cwiseAbs().maxCoeff() <= tol &&
           (m == 0 || r.tail(m).cwiseAbs().maxCoeff() <= scale * kPhiTolerance);
  };

  /* Initial multipliers: least squares D Dᵀ λ = D h; the scale from the stiffness found. */
  VecX lambda = VecX::Zero(m);
  VecX r, r_try, r_pert;
  MatX D;
  residual(*state, lambda, &r, &D);
  if (m > 0) lambda = (D * D.transpose()).ldlt().solve(D * ws.h);
  constexpr double kStep = 1e-7;  // m or rad, forward-difference step
  MatX J = MatX::Zero(dof + m, dof + m);
  StaticResult result;
  double mu = 1e-8;
  for (int it = 0; it < config.max_iterations; ++it) {
    residual(*state, lambda, &r, &D);
    result.iterations = it;
    result.residual = r.head(dof).cwiseAbs().maxCoeff();
    if (converged(r)) {
      result.converged = true;
      break;
    }
    for (int c = 0; c < dof; ++c) {
      VecX dx = VecX::Zero(dof);
      dx[c] = kStep;
      residual(perturbed(*state, dx), lambda, &r_pert, nullptr);
      J.col(c) = (r_pert - r) / kStep;
    }
    if (it == 0 && m > 0) {
      /* Scale the constraint rows like the stiffness, and redo their columns' entries. */
      scale = std::max(1.0, J.topLeftCorner(dof, dof).diagonal().cwiseAbs().maxCoeff());
      residual(*state, lambda, &r, &D);
      for (int c = 0; c < dof; ++c) J.col(c).tail(m) *= scale;
    }
    if (m > 0) {
      J.topRightCorner(dof, m) = -D.transpose();
      J.bottomRightCorner(m, m).setZero();
    }
    /* First the Newton step, by column-pivoting QR of J itself (the normal equations would
       square its condition number, ~1e7 for a vehicle); directions without stiffness (a
       wheel's spin) get no step. If it does not reduce |R|, damped steps follow. */
    bool accepted = false;
    auto try_step = [&](const VecX& step) {
      const State trial = perturbed(*state, step.head(dof));
      const VecX lambda_trial = lambda + step.tail(m);
      residual(trial, lambda_trial, &r_try, nullptr);
      if (!(r_try.norm() < r.norm())) return false;
      *state = trial;
      lambda = lambda_trial;
      return true;
    };
    Eigen::ColPivHouseholderQR<MatX> qr(J);
    qr.setThreshold(1e-12);
    accepted = try_step(-qr.solve(r));
    if (accepted) mu = std::max(mu / 10.0, 1e-14);
    const MatX JtJ = accepted ? MatX() : MatX(J.transpose() * J);
    const VecX g = accepted ? VecX() : VecX(J.transpose() * r);
    const double diag_max = accepted ? 0.0 : JtJ.diagonal().maxCoeff();
    for (int tries = 0; tries < 40 && !accepted; ++tries) {
      MatX H = JtJ;
      H.diagonal().array() += mu * (JtJ.diagonal().array() + 1e-14 * diag_max);
      if (try_step(-H.ldlt().solve(g))) {
        mu = std::max(mu / 10.0, 1e-14);
        accepted = true;
      } else {
        mu *= 10.0;
      }
    }
    if (!accepted) break;
  }
  AssembleConfiguration(model, state);
  /* The final residual, with multipliers refitted at the assembled configuration. */
  residual(*state, lambda, &r, &D);
  if (m > 0) {
    lambda = (D * D.transpose()).ldlt().solve(D * ws.h);
    residual(*state, lambda, &r, &D);
  }
  result.residual = r.head(dof).cwiseAbs().maxCoeff();
  result.converged = result.residual <= tol;
  return result;
}

}  // namespace ferro::multibody
