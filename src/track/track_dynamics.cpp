#include "track/track_dynamics.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"
#include "fem/mesh.h"
#include "fem/sparse_cholesky.h"

namespace ferro::track {
namespace {

/* True if A and B have the same size and the same stored pattern. */
bool SamePattern(const SparseMat& A, const SparseMat& B) {
  if (A.rows() != B.rows() || A.cols() != B.cols() || A.nonZeros() != B.nonZeros()) return false;
  for (Eigen::Index j = 0; j <= A.cols(); ++j)
    if (A.outerIndexPtr()[j] != B.outerIndexPtr()[j]) return false;
  for (Eigen::Index p = 0; p < A.nonZeros(); ++p)
    if (A.innerIndexPtr()[p] != B.innerIndexPtr()[p]) return false;
  return true;
}

/* Index of the largest |x_i| and the value. */
int WorstIndex(const VecX& x, double* value) {
  Eigen::Index i = 0;
  *value = x.size() > 0 ? x.cwiseAbs().maxCoeff(&i) : 0.0;
  return static_cast<int>(i);
}

}  // namespace

std::string DynamicDofName(int dof) { return fem::DofName(dof); }

SchemeCoefficients CalcSchemeCoefficients(const IntegratorSpec& spec) {
  SchemeCoefficients c;
  switch (spec.scheme) {
    case IntegrationScheme::kNewmark:
      FERRO_THROW_UNLESS(spec.beta > 0.0 && spec.beta <= 0.5,
                         fmt::format("Newmark beta: expected a number in (0, 0.5], got {}", spec.beta));
      FERRO_THROW_UNLESS(spec.gamma >= 0.5 && spec.gamma <= 1.0,
                         fmt::format("Newmark gamma: expected a number in [0.5, 1], got {}", spec.gamma));
      c.beta = spec.beta;
      c.gamma = spec.gamma;
      break;
    case IntegrationScheme::kHht: {
      const double a = spec.hht_alpha;
      FERRO_THROW_UNLESS(a >= -1.0 / 3.0 && a <= 0.0,
                         fmt::format("HHT alpha: expected a number in [-1/3, 0], got {}", a));
      c.alpha_f = -a;
      c.beta = 0.25 * (1.0 - a) * (1.0 - a);
      c.gamma = 0.5 - a;
      break;
    }
    case IntegrationScheme::kGeneralizedAlpha: {
      const double r = spec.rho_infinity;
      FERRO_THROW_UNLESS(r >= 0.0 && r <= 1.0,
                         fmt::format("generalised-alpha rho_infinity: expected a number in [0, 1], got {}", r));
      c.alpha_m = (2.0 * r - 1.0) / (r + 1.0);
      c.alpha_f = r / (r + 1.0);
      c.gamma = 0.5 - c.alpha_m + c.alpha_f;
      c.beta = 0.25 * (1.0 - c.alpha_m + c.alpha_f) * (1.0 - c.alpha_m + c.alpha_f);
      break;
    }
  }
  return c;
}

void NewmarkIntegrator::Initialize(const SparseMat& M, const SparseMat& D, const SparseMat& K,
                                   const VecX& constant_force, const IntegratorSpec& spec) {
  FERRO_THROW_UNLESS(M.rows() == M.cols() && M.rows() > 0, "M must be square and non-empty");
  FERRO_THROW_UNLESS(SamePattern(M, K) && SamePattern(D, K), "M, D and K must have the same size and sparsity pattern");
  FERRO_THROW_UNLESS(constant_force.size() == K.rows(),
                     fmt::format("constant force: expected dim {}, got {}", K.rows(), constant_force.size()));
  FERRO_THROW_UNLESS(spec.max_iterations >= 1,
                     fmt::format("max_iterations: expected >= 1, got {}", spec.max_iterations));
  FERRO_THROW_UNLESS(spec.tol_displacement > 0.0 && spec.tol_velocity > 0.0, "tolerances eps_d and eps_v must be > 0");
  coef_ = CalcSchemeCoefficients(spec);
  spec_ = spec;
  n_ = static_cast<int>(K.rows());
  M_ = M;
  D_ = D;
  K_ = K;
  M_.makeCompressed();
  D_.makeCompressed();
  K_.makeCompressed();
  K_eff_ = K_;
  f_const_ = constant_force;
  for (VecX* v : {&u_tilde_, &v_tilde_, &x_u_, &x_v_, &r0_, &rhs_, &a_new_, &u_est_, &v_est_, &f_ext_, &f_prev_, &tmp_})
    v->setZero(n_);
  state_.t = 0.0;
  state_.step = 0;
  state_.u.setZero(n_);
  state_.u_dot.setZero(n_);
  state_.u_ddot.setZero(n_);
  state_.f = f_const_;
  ldlt_.analyzePattern(K_eff_);
  SetTimeStep(spec.time_step);
}

void NewmarkIntegrator::SetTimeStep(double dt) {
  FERRO_THROW_UNLESS(dt > 0.0 && std::isfinite(dt), fmt::format("time step: expected > 0 s, got {}", dt));
  dt_ = dt;
  const double cm = 1.0 - coef_.alpha_m;
  const double cd = (1.0 - coef_.alpha_f) * coef_.gamma * dt;
  const double ck = (1.0 - coef_.alpha_f) * coef_.beta * dt * dt;
  double* e = K_eff_.valuePtr();
  const double* m = M_.valuePtr();
  const double* d = D_.valuePtr();
  const double* k = K_.valuePtr();
  for (Eigen::Index p = 0; p < K_.nonZeros(); ++p) e[p] = cm * m[p] + cd * d[p] + ck * k[p];
  ldlt_.factorize(K_eff_);
  // vectorD() returns a copy: keep 1/D in the workspace for the allocation-free solve.
  inv_d_ = ldlt_.vectorD().cwiseInverse();
  if (ldlt_.info() != Eigen::Success || (ldlt_.vectorD().array() <= 0.0).any()) {
    throw NumericalError(
        fmt::format("the effective matrix M + γΔt D + βΔt² K is not positive definite (Δt = {} s); "
                    "check that the mass and stiffness are >= 0 and that every DOF carries mass",
                    dt));
  }
}

void NewmarkIntegrator::SetState(double t, const VecX& u, const VecX& u_dot, const VecX& u_ddot, const VecX& f_ext) {
  FERRO_THROW_UNLESS(u.size() == n_ && u_dot.size() == n_ && u_ddot.size() == n_ && f_ext.size() == n_,
                     fmt::format("state: expected vectors of dim {}", n_));
  state_.t = t;
  state_.u = u;
  state_.u_dot = u_dot;
  state_.u_ddot = u_ddot;
  state_.f = f_const_ + f_ext;
}

void NewmarkIntegrator::RestoreState(const DynamicState& state) {
  FERRO_THROW_UNLESS(
      state.u.size() == n_ && state.u_dot.size() == n_ && state.u_ddot.size() == n_ && state.f.size() == n_,
      fmt::format("restored state: expected vectors of dim {}", n_));
  state_ = state;
}

void NewmarkIntegrator::SetStaticState(double t, const ExternalForceFn& f_ext, bool loads_in_equilibrium) {
  VecX zero = VecX::Zero(n_);
  VecX fe = VecX::Zero(n_);
  if (f_ext) f_ext(t, zero, zero, &fe);
  const VecX f_total = f_const_ + fe;
  const VecX f_static = loads_in_equilibrium ? f_total : f_const_;
  fem::SparseCholesky chol;
  chol.Analyse(K_);
  if (!chol.Factorise(K_)) {
    throw NumericalError(
        fmt::format("static initial state: K is singular or not positive definite{}; "
                    "the track is a mechanism (check pads and foundations)",
                    chol.failed_column() >= 0 ? " at " + fem::DofName(chol.failed_column()) : std::string()));
  }
  VecX u(n_);
  chol.Solve(f_static, &u);
  VecX a = VecX::Zero(n_);
  if (!loads_in_equilibrium) {
    fem::SparseCholesky mchol;
    mchol.Analyse(M_);
    FERRO_THROW_UNLESS(mchol.Factorise(M_), "M is not positive definite");
    VecX r = f_total - K_ * u;
    mchol.Solve(r, &a);
  }
  SetState(t, u, zero, a, fe);
}

void NewmarkIntegrator::CalcCombinedProduct(const VecX& x_u, const VecX& x_v, const VecX& x_a, double c_m,
                                            VecX* y) const {
  // The matrices are symmetric: column j holds row j, so each y_j is a gather over column j.
  const int* outer = K_.outerIndexPtr();
  const int* inner = K_.innerIndexPtr();
  const double* k = K_.valuePtr();
  const double* d = D_.valuePtr();
  const double* m = M_.valuePtr();
  const double* pu = x_u.data();
  const double* pv = x_v.data();
  const double* pa = x_a.data();
  double* py = y->data();
  if (c_m == 0.0) {
    for (int j = 0; j < n_; ++j) {
      double s = 0.0;
      for (int p = outer[j]; p < outer[j + 1]; ++p) {
        const int i = inner[p];
        s += k[p] * pu[i] + d[p] * pv[i];
      }
      py[j] = s;
    }
  } else {
    for (int j = 0; j < n_; ++j) {
      double s = 0.0;
      for (int p = outer[j]; p < outer[j + 1]; ++p) {
        const int i = inner[p];
        s += k[p] * pu[i] + d[p] * pv[i] + c_m * m[p] * pa[i];
      }
      py[j] = s;
    }
  }
}

void NewmarkIntegrator::SolveEffective(const VecX& b, VecX* x) {
  // x = P⁻¹ L⁻ᵀ D⁻¹ L⁻¹ P b with preallocated storage (Eigen's solve() would allocate).
  tmp_.noalias() = ldlt_.permutationP() * b;
  ldlt_.matrixL().solveInPlace(tmp_);
  tmp_.array() *= inv_d_.array();
  ldlt_.matrixU().solveInPlace(tmp_);
  x->noalias() = ldlt_.permutationPinv() * tmp_;
}

StepReport NewmarkIntegrator::Step(const ExternalForceFn& f_ext) {
  const double h = dt_;
  const double b = coef_.beta, g = coef_.gamma, am = coef_.alpha_m, af = coef_.alpha_f;
  const double t_np1 = state_.t + h;
  const VecX& u = state_.u;
  const VecX& v = state_.u_dot;
  const VecX& a = state_.u_ddot;

  // Predictor, eqs. (4)–(5).
  u_tilde_ = u + h * v + (0.5 * h * h * (1.0 - 2.0 * b)) * a;
  v_tilde_ = v + (h * (1.0 - g)) * a;
  // The state-independent part of the right-hand side of eq. (3).
  x_u_ = (1.0 - af) * u_tilde_ + af * u;
  x_v_ = (1.0 - af) * v_tilde_ + af * v;
  CalcCombinedProduct(x_u_, x_v_, a, am, &r0_);
  r0_ = af * state_.f - r0_;

  StepReport report;
  u_est_ = u_tilde_;
  v_est_ = v_tilde_;
  bool converged = false;
  int worst = 0;
  for (int k = 1; k <= spec_.max_iterations; ++k) {
    report.iterations = k;
    f_ext_.setZero();
    if (f_ext) f_ext(t_np1, u_est_, v_est_, &f_ext_);
    if (k > 1 && f_ext_ == f_prev_) {
      // Same force as the last solve: the solve would return the same ü, so nothing changes.
      report.change_u = 0.0;
      report.change_u_dot = 0.0;
      converged = true;
      break;
    }
    rhs_ = r0_ + (1.0 - af) * (f_const_ + f_ext_);
    SolveEffective(rhs_, &a_new_);
    ++report.solves;
    // Corrector, eqs. (6)–(7); the change since the last estimate decides convergence.
    tmp_ = u_tilde_ + (b * h * h) * a_new_;
    x_u_ = tmp_ - u_est_;
    u_est_ = tmp_;
    tmp_ = v_tilde_ + (g * h) * a_new_;
    x_v_ = tmp_ - v_est_;
    v_est_ = tmp_;
    f_prev_ = f_ext_;
    report.change_u = x_u_.lpNorm<Eigen::Infinity>();
    report.change_u_dot = x_v_.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(report.change_u) || !std::isfinite(report.change_u_dot)) break;
    if (report.change_u < spec_.tol_displacement && report.change_u_dot < spec_.tol_velocity) {
      converged = true;
      break;
    }
  }
  if (!converged || !u_est_.allFinite() || !v_est_.allFinite()) {
    double worst_value = 0.0;
    if (!u_est_.allFinite() || !v_est_.allFinite()) {
      for (int i = 0; i < n_; ++i)
        if (!std::isfinite(u_est_[i]) || !std::isfinite(v_est_[i])) {
          worst = i;
          break;
        }
      throw NumericalError(
          fmt::format("t = {:.6f} s (step {}): non-finite track displacement or velocity in track FE; first at {}; "
                      "check the external (contact) forces and try a smaller time_step",
                      t_np1, state_.step + 1, fem::DofName(worst)));
    }
    const bool u_bad = report.change_u >= spec_.tol_displacement;
    worst = WorstIndex(u_bad ? x_u_ : x_v_, &worst_value);
    throw NumericalError(
        fmt::format("t = {:.6f} s (step {}): predictor-corrector iterations did not converge in {} iterations "
                    "(max |du| = {:.3e} m vs eps_d = {:.3e}, max |du_dot| = {:.3e} m/s vs eps_v = {:.3e}) in track FE; "
                    "worst DOF {}; try a smaller time_step, larger tolerances or more max_iterations",
                    t_np1, state_.step + 1, spec_.max_iterations, report.change_u, spec_.tol_displacement,
                    report.change_u_dot, spec_.tol_velocity, fem::DofName(worst)));
  }
  // Accept: ü_{n+1} from eq. (6) inverted (the last solve's ü).
  state_.u_ddot = a_new_;
  state_.u = u_est_;
  state_.u_dot = v_est_;
  state_.f = f_const_ + f_ext_;
  state_.t = t_np1;
  ++state_.step;
  return report;
}

TrackDynamics::TrackDynamics(const TrackModel& model, const DynamicAnalysisSpec& spec)
    : model_(&model), spec_(spec), loads_(model, spec.moving_loads, spec.speed) {
  const VecX g = spec.include_gravity ? model.gravity_load() : VecX::Zero(model.mesh().num_dofs());
  integrator_.Initialize(model.system().M, model.system().D, model.system().K, g, spec.integrator);
  all_forces_ = [this](double t, const VecX& u, const VecX& u_dot, VecX* f) {
    loads_.AddForces(t, f);
    if (contact_ != nullptr && *contact_) (*contact_)(t, u, u_dot, f);
  };
  integrator_.SetStaticState(0.0, all_forces_, spec.initial_state == InitialState::kStaticGravityAndLoads);
}

StepReport TrackDynamics::Step(const ExternalForceFn& contact) {
  contact_ = &contact;
  const StepReport r = integrator_.Step(all_forces_);
  contact_ = nullptr;
  return r;
}

long TrackDynamics::num_steps() const { return std::max(1L, std::lround(spec_.duration / spec_.integrator.time_step)); }

}  // namespace ferro::track
