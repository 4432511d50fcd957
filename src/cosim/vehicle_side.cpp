#include "cosim/vehicle_side.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"
#include "math/rotation.h"
#include "multibody/state_layout.h"

namespace ferro::cosim {

namespace {

contact::Side SideOf(int w) { return (w % 2 == 0) ? contact::Side::kLeft : contact::Side::kRight; }

/* IrregularityField numbers the rails right = 0, left = 1 (track::RailSide order). */
int IrregularitySide(int w) { return (w % 2 == 0) ? 1 : 0; }

/* A failure at an integrator's trial state lets the integrator retry; at an accepted one it stops. */
[[noreturn]] void Fail(bool trial, const std::string& message) {
  if (trial) throw RecoverableError(message);
  throw NumericalError(message);
}

/* Exact rotation of a rotation vector (the deviations are small, but the rail frame must stay
   orthonormal for the contact search). */
Mat3 Rotation(const Vec3& theta) {
  const double angle = theta.norm();
  if (angle < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
}

}  // namespace

VehicleSide::VehicleSide(const multibody::Model& model, std::vector<int> wheelsets,
                         const contact::WheelsetTrackGeometry& geometry,
                         const contact::ContactModelParameters& parameters, const TrackReference& reference,
                         const track::IrregularityField& irregularities, std::vector<double> static_wheel_loads,
                         DerailmentLimits limits)
    : model_(&model),
      wheelsets_(std::move(wheelsets)),
      geometry_(&geometry),
      parameters_(&parameters),
      reference_(&reference),
      irregularities_(&irregularities),
      q0_(std::move(static_wheel_loads)),
      limits_(limits) {
  FERRO_THROW_UNLESS(!wheelsets_.empty() && static_cast<int>(wheelsets_.size()) <= kMaxWheelsets,
                     fmt::format("vehicle: 1 to {} wheelsets", kMaxWheelsets));
  FERRO_THROW_UNLESS(static_cast<int>(q0_.size()) == num_wheels(), "vehicle: one static load per wheel");
  for (int b : wheelsets_) FERRO_THROW_UNLESS(b >= 0 && b < model.num_bodies(), "vehicle: wheelset body index");
  s_guess_.fill(reference.s_begin());
}

void VehicleSide::EnableRailBodies(const RailBodySpec& spec) {
  FERRO_THROW_UNLESS(spec.mass > 0.0 && spec.vertical_stiffness > 0.0 && spec.lateral_stiffness > 0.0 &&
                         spec.vertical_damping >= 0.0 && spec.lateral_damping >= 0.0,
                     "rail body: mass and stiffnesses must be > 0, dampings >= 0");
  rail_body_ = spec;
  rail_body_.enabled = true;
  rail_body_force_T_.fill(Vec3::Zero());
}

void VehicleSide::AddRailBody(int w, const multibody::State& state, contact::RailState* rail) const {
  if (!rail_body_.enabled) return;
  const double* a = state.aux.data() + 4 * w;
  rail->X_TR.translation() += Vec3(0.0, a[0], a[1]);
  rail->v_TR += Vec3(0.0, a[2], a[3]);
}

void VehicleSide::SeatOnRailBodies() {
  FERRO_THROW_UNLESS(rail_body_.enabled, "SeatOnRailBodies: the rail bodies are not enabled");
  // Each rail body deflects under its static wheel load and the wheelsets follow their rails
  // down, as on the flexible track's static deflection; the deflection lives in `aux` (the
  // exchanged rail kinematics stay zero on rigid track).
  std::array<RailKinematics, kMaxWheels> rails{};
  initial_.aux = VecX::Zero(num_rail_body_states());
  for (int w = 0; w < num_wheels(); ++w) {
    const double z = -q0_[static_cast<size_t>(w)] / rail_body_.vertical_stiffness;
    rails[static_cast<size_t>(w)].d_T = Vec3(0.0, 0.0, z);
    initial_.aux[4 * w + 1] = z;
  }
  FollowRailsDown(rails);
}

void VehicleSide::CalcRailBodyDerivatives(const multibody::State& state, double* aux_dot) const {
  const RailBodySpec& b = rail_body_;
  for (int w = 0; w < num_wheels(); ++w) {
    const double* a = state.aux.data() + 4 * w;
    const Vec3& F = rail_body_force_T_[static_cast<size_t>(w)];
    double* d = aux_dot + 4 * w;
    d[0] = a[2];
    d[1] = a[3];
    d[2] = (F.y() - b.lateral_stiffness * a[0] - b.lateral_damping * a[2]) / b.mass;
    d[3] = (F.z() - b.vertical_stiffness * a[1] - b.vertical_damping * a[3]) / b.mass;
  }
}

void VehicleSide::CalcWheelsetFrame(const multibody::State& state, int k, WheelsetFrame* out) {
  const multibody::BodyIndex b{wheelsets_[static_cast<size_t>(k)]};
  const Vec3 p_WB = multibody::Position(state.q, b);
  const Mat3 R_WB = math::RotationFromEulerParameters(multibody::EulerParameters(state.q, b));
  const Vec3 v_WB = multibody::Velocity(state.v, b);
  const Vec3 w_WB = R_WB * multibody::AngularVelocity(state.v, b);
  double& guess = s_guess_[static_cast<size_t>(k)];
  out->s = reference_->Project(p_WB, guess);
  guess = out->s;
  out->X_WT = reference_->FrameAt(out->s);
  out->p_WB = p_WB;
  const Mat3 R_TW = out->X_WT.linear().transpose();
  // The contact search takes the wheelset frame without its spin angle (a surface of revolution
  // looks the same at any pitch, and the search's "bottom of the wheel" is −z of that frame):
  // y along the axle, x level in T. The spin stays in the angular velocity.
  const Vec3 axle = (R_TW * R_WB.col(1)).normalized();
  const Vec3 x_S = axle.cross(Vec3::UnitZ()).normalized();
  out->state.X_TS.linear().col(0) = x_S;
  out->state.X_TS.linear().col(1) = axle;
  out->state.X_TS.linear().col(2) = x_S.cross(axle);
  out->state.X_TS.translation() = R_TW * (p_WB - out->X_WT.translation());
  out->state.v_TS = R_TW * v_WB;
  out->state.w_TS = R_TW * w_WB;  // the spin is in w (the wheelset turns in its axlebox joints)
  out->state.spin_rate = 0.0;
}

contact::RailState VehicleSide::RailStateAt(int w, const RailKinematics& kin, double t_kin, double s, double t) const {
  const double dt = t - t_kin;
  const double ds = s - kin.s;
  Vec3 d = kin.d_T + dt * kin.d_dot_T + ds * Vec3(0.0, kin.theta_T.z(), -kin.theta_T.y());
  Vec3 theta = kin.theta_T + dt * kin.theta_dot_T;
  if (!irregularities_->empty()) {
    const int side = IrregularitySide(w);
    const track::RailOffset off = irregularities_->Rail(side, s);
    const track::RailOffset slope = irregularities_->RailSlope(side, s);
    d += Vec3(0.0, off.lateral, off.vertical);
    theta += Vec3(0.0, -slope.vertical, slope.lateral);
  }
  const Eigen::Isometry3d& X_nom = geometry_->X_TR(SideOf(w));
  // The cross-section turns about the rail's beam axis, `depth` below the profile origin.
  const Vec3 lever(0.0, 0.0, reference_->rail_axis_depth());
  const Mat3 R = Rotation(theta);
  contact::RailState rail;
  rail.X_TR.linear() = R * X_nom.linear();
  rail.X_TR.translation() = X_nom.translation() + d + (R - Mat3::Identity()) * lever;
  rail.v_TR = kin.d_dot_T + kin.theta_dot_T.cross(R * lever);
  rail.w_TR = kin.theta_dot_T;
  return rail;
}

void VehicleSide::EvalWheel(int w, const WheelsetFrame& f, const contact::RailState& rail, Memory* memory,
                            contact::WheelForces* out, bool trial) const {
  try {
    contact::CalcWheelForces(*geometry_, *parameters_, SideOf(w), f.state, rail, &memory->search, &memory->contact,
                             out);
  } catch (const contact::NoContactError& e) {
    Fail(trial,
         fmt::format("s = {:.3f} m: wheel {} of wheelset '{}' has left its rail ({}); "
                     "a derailment or a wheelset not seated on the rails",
                     f.s, contact::ToString(SideOf(w)),
                     model_->bodies[static_cast<size_t>(wheelsets_[static_cast<size_t>(w / 2)])].name, e.what()));
  }
}

void VehicleSide::CheckDerailment(int k, const WheelsetFrame& f, const contact::WheelForces* wheel, double t,
                                  bool trial) const {
  const std::string& name = model_->bodies[static_cast<size_t>(wheelsets_[static_cast<size_t>(k)])].name;
  const double y = f.state.X_TS.translation().y();
  // A derailment is a property of the trajectory: judged on accepted states only. At a trial
  // state beyond a limit the forces are still defined; failing there made CVODE shrink its step
  // towards zero at the crossing (200 000 steps, then "too much work" instead of the derailment).
  // A non-finite state is the one trial failure: CVODE retries with a smaller step.
  if (trial) {
    if (!std::isfinite(y))
      Fail(true, fmt::format("t = {:.4f} s: wheelset '{}' has a non-finite lateral position", t, name));
    return;
  }
  if (!std::isfinite(y) || std::abs(y) > limits_.lateral) {
    Fail(trial, fmt::format("t = {:.4f} s, s = {:.3f} m: derailment: wheelset '{}' is {:.1f} mm off the track centre "
                            "(limit {:.1f} mm: the flange has climbed the rail)",
                            t, f.s, name, 1e3 * y, 1e3 * limits_.lateral));
  }
  for (int side = 0; side < 2; ++side) {
    const contact::WheelForces& wf = wheel[side];
    const double gap = wf.geometry.count > 0 ? wf.geometry.points[0].gap : 1e9;
    if (wf.count == 0 && gap > limits_.lift) {
      Fail(trial,
           fmt::format("t = {:.4f} s, s = {:.3f} m: derailment: the {} wheel of wheelset '{}' is {:.1f} mm above its "
                       "rail (limit {:.1f} mm)",
                       t, f.s, contact::ToString(static_cast<contact::Side>(side)), name, 1e3 * gap,
                       1e3 * limits_.lift));
    }
  }
}

void VehicleSide::AddContactForces(const multibody::State& state, multibody::ExternalLoads* loads) {
  for (int k = 0; k < num_wheelsets(); ++k) {
    // The contact search's warm start and the impact velocities come from the last accepted
    // state's evaluation (CalcOutputs), not from the integrator's last trial state: between
    // two outputs the forces are a function of the state alone. Carried over from trial to
    // trial, the warm start made them depend on the integrator's trial history, and in flange
    // contact with several candidates CVODE's error test then fell to ~1e-7 s steps
    // (docs/performance.md, "Rigid track").
    if (has_output_memory_) {
      Memory& m = rhs_memory_[static_cast<size_t>(k)];
      const Memory& accepted = output_memory_[static_cast<size_t>(k)];
      m.search.previous = accepted.search.previous;
      m.contact = accepted.contact;
    }
    WheelsetFrame f;
    CalcWheelsetFrame(state, k, &f);
    const Mat3& R_WT = f.X_WT.linear();
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    for (int side = 0; side < 2; ++side) {
      const int w = 2 * k + side;
      contact::RailState rail = RailStateAt(w, rail_[static_cast<size_t>(w)], t_rail_, f.s, state.t);
      AddRailBody(w, state, &rail);
      EvalWheel(w, f, rail, &rhs_memory_[static_cast<size_t>(k)], &scratch_[static_cast<size_t>(side)], true);
      const contact::WheelForces& wf = scratch_[static_cast<size_t>(side)];
      rail_body_force_T_[static_cast<size_t>(w)] = -wf.f_T;
      for (int c = 0; c < wf.count; ++c) {
        const contact::ContactForces& cf = wf.contacts[static_cast<size_t>(c)];
        const Vec3 f_W = R_WT * cf.f_T;
        const Vec3 p_WC = f.X_WT * (0.5 * (cf.point.p_TCw + cf.point.p_TCr));
        F += f_W;
        M += (p_WC - f.p_WB).cross(f_W) + R_WT * cf.t_T;
      }
    }
    CheckDerailment(k, f, scratch_.data(), state.t, true);
    const size_t b = static_cast<size_t>(wheelsets_[static_cast<size_t>(k)]);
    loads->f_W[b] += F;
    loads->t_W[b] += M;
  }
}

void VehicleSide::InitialLoads(ExchangeBuffers* x) {
  x->n_wheels = num_wheels();
  current_ = &initial_;
  BeginStep(initial_.t, x);
  for (int w = 0; w < num_wheels(); ++w) {
    RailKinematics& r = x->rail[static_cast<size_t>(w)];
    r = RailKinematics{};
    r.s = x->stations[static_cast<size_t>(w)];
  }
  CalcLoads(x);
}

void VehicleSide::SaveState(const std::string& prefix, StateArchive* a) const {
  a->PutBytes(prefix + "rail", rail_);
  a->PutBytes(prefix + "sleepers", sleepers_);
  a->PutNumber(prefix + "t_rail", t_rail_);
  a->PutBytes(prefix + "s_guess", s_guess_);
  a->PutBytes(prefix + "rhs_memory", rhs_memory_);
  a->PutBytes(prefix + "track_memory", track_memory_);
  a->PutBytes(prefix + "output_memory", output_memory_);
  a->PutInteger(prefix + "has_output_memory", has_output_memory_ ? 1 : 0);
  a->PutBytes(prefix + "rail_body_force", rail_body_force_T_);
  a->PutBytes(prefix + "step_frames", step_frames_);
  a->PutBytes(prefix + "step_searched", step_searched_);
  a->PutBytes(prefix + "step_contacts", step_contacts_);
  a->PutBytes(prefix + "step_rail", step_rail_);
}

void VehicleSide::RestoreState(const std::string& prefix, const StateArchive& a) {
  a.GetBytes(prefix + "rail", &rail_);
  // A checkpoint written before the sleeper loads were exchanged has none: zero until the next step.
  if (a.Has(prefix + "sleepers"))
    a.GetBytes(prefix + "sleepers", &sleepers_);
  else
    sleepers_ = {};
  t_rail_ = a.Number(prefix + "t_rail");
  a.GetBytes(prefix + "s_guess", &s_guess_);
  a.GetBytes(prefix + "rhs_memory", &rhs_memory_);
  a.GetBytes(prefix + "track_memory", &track_memory_);
  a.GetBytes(prefix + "output_memory", &output_memory_);
  has_output_memory_ = a.Integer(prefix + "has_output_memory") != 0;
  a.GetBytes(prefix + "rail_body_force", &rail_body_force_T_);
  a.GetBytes(prefix + "step_frames", &step_frames_);
  a.GetBytes(prefix + "step_searched", &step_searched_);
  a.GetBytes(prefix + "step_contacts", &step_contacts_);
  a.GetBytes(prefix + "step_rail", &step_rail_);
}

void VehicleSide::SetInitialRail(const ExchangeBuffers& x) {
  FERRO_THROW_UNLESS(x.n_wheels == num_wheels(), "SetInitialRail: wheel count");
  FollowRailsDown(x.rail);
  rail_ = x.rail;
  sleepers_ = x.sleepers;
  t_rail_ = initial_.t;
}

void VehicleSide::FollowRailsDown(const std::array<RailKinematics, kMaxWheels>& rails) {
  // The track has deflected under the static loads. Each wheelset (with the bodies jointed to
  // it, its axleboxes) follows its two rails down and across — the Hertz contact is far stiffer
  // than the track, so the wheels must keep their penetration to within a micron — and the
  // rest of the vehicle moves down by the wheelsets' mean.
  const double b_c =
      0.5 * (geometry_->tape_offset(contact::Side::kLeft) + geometry_->tape_offset(contact::Side::kRight));
  const int n = model_->num_bodies();
  std::vector<bool> moved(static_cast<size_t>(n), false);
  double dz_sum = 0.0;
  for (int k = 0; k < num_wheelsets(); ++k) {
    const RailKinematics& l = rails[static_cast<size_t>(2 * k)];
    const RailKinematics& r = rails[static_cast<size_t>(2 * k + 1)];
    WheelsetFrame f;
    CalcWheelsetFrame(initial_, k, &f);
    const Mat3& R_WT = f.X_WT.linear();
    const double dz = 0.5 * (l.d_T.z() + r.d_T.z());
    const double dy = 0.5 * (l.d_T.y() + r.d_T.y());
    const double droll = (l.d_T.z() - r.d_T.z()) / (2.0 * b_c);
    dz_sum += dz;
    // Rigid motion: turn about the track's x axis through the axle centre, then translate.
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.linear() = Eigen::AngleAxisd(droll, R_WT.col(0)).toRotationMatrix();
    motion.translation() = f.p_WB - motion.linear() * f.p_WB + R_WT * Vec3(0.0, dy, dz);
    const int b = wheelsets_[static_cast<size_t>(k)];
    std::vector<int> group = {b};
    for (const multibody::Joint& j : model_->joints) {
      if (j.body_i.value == b && !j.body_j.is_ground()) group.push_back(j.body_j.value);
      if (j.body_j.value == b && !j.body_i.is_ground()) group.push_back(j.body_i.value);
    }
    for (int g : group) {
      if (moved[static_cast<size_t>(g)]) continue;
      moved[static_cast<size_t>(g)] = true;
      const multibody::BodyIndex body{g};
      const Mat3 R = math::RotationFromEulerParameters(multibody::EulerParameters(initial_.q, body));
      multibody::Position(initial_.q, body) = motion * Vec3(multibody::Position(initial_.q, body));
      multibody::EulerParameters(initial_.q, body) = math::EulerParametersFromRotation(motion.linear() * R);
    }
  }
  WheelsetFrame f0;
  CalcWheelsetFrame(initial_, 0, &f0);
  const Vec3 shift_W = (dz_sum / num_wheelsets()) * f0.X_WT.linear().col(2);
  for (int b = 0; b < n; ++b)
    if (!moved[static_cast<size_t>(b)]) multibody::Position(initial_.q, multibody::BodyIndex{b}) += shift_W;
}

void VehicleSide::BeginStep(double t, ExchangeBuffers* x) {
  FERRO_THROW_UNLESS(current_ != nullptr, "BeginStep: no current state");
  FERRO_THROW_UNLESS(std::abs(current_->t - t) <= 1e-9 * std::max(1.0, std::abs(t)),
                     fmt::format("BeginStep: the vehicle is at t = {} s, the track asks for t = {} s", current_->t, t));
  x->n_wheels = num_wheels();
  step_searched_.fill(false);
  for (int k = 0; k < num_wheelsets(); ++k) {
    CalcWheelsetFrame(*current_, k, &step_frames_[static_cast<size_t>(k)]);
    x->stations[static_cast<size_t>(2 * k)] = step_frames_[static_cast<size_t>(k)].s;
    x->stations[static_cast<size_t>(2 * k + 1)] = step_frames_[static_cast<size_t>(k)].s;
  }
}

void VehicleSide::CalcLoads(ExchangeBuffers* x) {
  for (int k = 0; k < num_wheelsets(); ++k) {
    const WheelsetFrame& f = step_frames_[static_cast<size_t>(k)];
    for (int side = 0; side < 2; ++side) {
      const int w = 2 * k + side;
      const RailKinematics& kin = x->rail[static_cast<size_t>(w)];
      const contact::RailState rail = RailStateAt(w, kin, current_->t, f.s, current_->t);
      contact::WheelForces& wf = scratch_[static_cast<size_t>(side)];
      // The contact points are searched once per step (at the first iteration, on the predicted
      // rail); the later iterations move them with the rail and re-evaluate the forces, so the
      // iterations see a smooth function of the rail state (docs/cosim.md §2).
      if (!step_searched_[static_cast<size_t>(w)]) {
        EvalWheel(w, f, rail, &track_memory_[static_cast<size_t>(k)], &wf, false);
        step_contacts_[static_cast<size_t>(w)] = wf.geometry;
        step_rail_[static_cast<size_t>(w)] = rail.X_TR;
        step_searched_[static_cast<size_t>(w)] = true;
        FillLoad(w, f, kin, wf, &x->loads[static_cast<size_t>(w)]);
        if (x->want_jacobian[static_cast<size_t>(w)]) CalcLoadJacobian(w, f, kin, x);
        continue;
      } else {
        wf.geometry = step_contacts_[static_cast<size_t>(w)];
        contact::MoveContactsWithRail(step_rail_[static_cast<size_t>(w)], rail.X_TR, &wf.geometry);
        contact::CalcForcesAtContacts(*geometry_, *parameters_, SideOf(w), f.state, rail,
                                      &track_memory_[static_cast<size_t>(k)].contact, &wf);
      }
      FillLoad(w, f, kin, wf, &x->loads[static_cast<size_t>(w)]);
      if (x->want_jacobian[static_cast<size_t>(w)]) CalcLoadJacobian(w, f, kin, x);
    }
  }
}

void VehicleSide::FillLoad(int w, const WheelsetFrame& f, const RailKinematics& kin, const contact::WheelForces& wf,
                           RailLoad* load) const {
  const double depth = reference_->rail_axis_depth();
  load->count = std::min(wf.count, kMaxContactsPerRailLoad);
  const Vec3 axis = geometry_->X_TR(SideOf(w)).translation() + Vec3(0.0, 0.0, -depth) + kin.d_T;
  for (int c = 0; c < load->count; ++c) {
    const contact::ContactForces& cf = wf.contacts[static_cast<size_t>(c)];
    const Vec3 p_TC = 0.5 * (cf.point.p_TCw + cf.point.p_TCr);
    RailContactLoad& rl = load->contacts[static_cast<size_t>(c)];
    rl.s = f.s + p_TC.x();
    rl.f_T = -cf.f_T;
    const Vec3 arm = p_TC - Vec3(p_TC.x(), axis.y(), axis.z());
    rl.m_T = arm.cross(rl.f_T) - cf.t_T;
  }
  for (int c = load->count; c < kMaxContactsPerRailLoad; ++c) load->contacts[static_cast<size_t>(c)] = {};
}

void VehicleSide::CalcLoadJacobian(int w, const WheelsetFrame& f, const RailKinematics& kin, ExchangeBuffers* x) {
  // Forward differences of the load resultant in the rail's six displacement components, each
  // with its velocity change velocity_factor·ε (the Newmark relation inside a step), on the
  // step's contact points (no new search): 6 force evaluations, no heap allocation.
  const int k = w / 2;
  const RailLoad& base_load = x->loads[static_cast<size_t>(w)];
  double s_mean = 0.0;
  const Vec6 base = RailLoadResultant(base_load, f.s, &s_mean);
  std::array<double, 36>& J = x->jacobian[static_cast<size_t>(w)];
  contact::ContactMemory memory = track_memory_[static_cast<size_t>(k)].contact;
  for (int j = 0; j < 6; ++j) {
    const double eps = j < 3 ? 1e-8 : 1e-7;
    RailKinematics p = kin;
    if (j < 3) {
      p.d_T[j] += eps;
      p.d_dot_T[j] += x->velocity_factor * eps;
    } else {
      p.theta_T[j - 3] += eps;
      p.theta_dot_T[j - 3] += x->velocity_factor * eps;
    }
    const contact::RailState rail = RailStateAt(w, p, current_->t, f.s, current_->t);
    jac_forces_.geometry = step_contacts_[static_cast<size_t>(w)];
    contact::MoveContactsWithRail(step_rail_[static_cast<size_t>(w)], rail.X_TR, &jac_forces_.geometry);
    contact::ContactMemory m = memory;
    contact::CalcForcesAtContacts(*geometry_, *parameters_, SideOf(w), f.state, rail, &m, &jac_forces_);
    RailLoad load;
    FillLoad(w, f, p, jac_forces_, &load);
    double sm = 0.0;
    const Vec6 r = RailLoadResultant(load, f.s, &sm);
    for (int i = 0; i < 6; ++i) J[static_cast<size_t>(6 * i + j)] = (r[i] - base[i]) / eps;
  }
}

void VehicleSide::EndStep(const ExchangeBuffers& x) {
  rail_ = x.rail;
  sleepers_ = x.sleepers;
  t_rail_ = current_ != nullptr ? current_->t : t_rail_;
}

void VehicleSide::CalcOutputs(const multibody::State& state, std::array<WheelsetOutput, kMaxWheelsets>* wheelsets,
                              std::array<WheelOutput, kMaxWheels>* wheels) {
  const double r0 =
      0.5 * (geometry_->nominal_radius(contact::Side::kLeft) + geometry_->nominal_radius(contact::Side::kRight));
  for (int k = 0; k < num_wheelsets(); ++k) {
    WheelsetFrame f;
    CalcWheelsetFrame(state, k, &f);
    const Mat3& R_TS = f.state.X_TS.linear();
    WheelsetOutput& o = (*wheelsets)[static_cast<size_t>(k)];
    o.s = f.s;
    o.y = f.state.X_TS.translation().y();
    o.z = f.state.X_TS.translation().z() - r0;
    o.yaw = std::atan2(-R_TS(0, 1), R_TS(1, 1));
    o.roll = std::atan2(R_TS(2, 1), R_TS(1, 1));
    for (int side = 0; side < 2; ++side) {
      const int w = 2 * k + side;
      contact::RailState rail = RailStateAt(w, rail_[static_cast<size_t>(w)], t_rail_, f.s, state.t);
      AddRailBody(w, state, &rail);
      contact::WheelForces& wf = scratch_[static_cast<size_t>(side)];
      EvalWheel(w, f, rail, &output_memory_[static_cast<size_t>(k)], &wf, false);
      WheelOutput& out = (*wheels)[static_cast<size_t>(w)];
      out = WheelOutput{};
      out.n_contacts = wf.count;
      double n_max = -1.0;
      for (int c = 0; c < wf.count; ++c) {
        const contact::ContactForces& cf = wf.contacts[static_cast<size_t>(c)];
        out.Y += -cf.f_T.y();
        out.Q += cf.f_T.z();
        const double tg = -(cf.creep.fx * cf.xi_x + cf.creep.fy * cf.xi_y);
        out.Tgamma += tg;
        out.hertz_energy += 0.4 * cf.normal_force * cf.penetration;
        if (cf.normal_force > n_max) {
          n_max = cf.normal_force;
          out.contact_y = cf.point.y_rail;
          out.contact_angle = cf.point.contact_angle;
          out.penetration = cf.penetration;
        }
      }
      // Kalker's linear law has no friction limit: far beyond μN it describes no real contact
      // (flange contact, large spin), and the forces it gives then drive the vehicle anywhere.
      if (parameters_->creep_model == contact::CreepModel::kKalkerLinear && parameters_->friction > 0.0) {
        // Judged on the wheel's totals (a lightly loaded secondary contact may pass μN alone).
        double creep = 0.0, normal = 0.0, largest = -1.0, angle = 0.0;
        for (int c = 0; c < wf.count; ++c) {
          const contact::ContactForces& cf = wf.contacts[static_cast<size_t>(c)];
          creep += std::hypot(cf.creep.fx, cf.creep.fy);
          normal += cf.normal_force;
          if (cf.normal_force > largest) {
            largest = cf.normal_force;
            angle = cf.point.contact_angle;
          }
        }
        const double ratio = normal > 0.0 ? creep / (parameters_->friction * normal) : 0.0;
        if (ratio > kKalkerLinearLimit) {
          throw ModelValidityError(fmt::format(
              "t = {:.4f} s, s = {:.3f} m: the {} wheel of wheelset '{}': the linear Kalker creep forces are {:.1f} × "
              "μN (N = {:.1f} kN, main contact at {:.1f}°): creep_model kalker_linear is outside its validity (it has "
              "no friction limit); hint: use creep_model: polach or fastsim in the contact file for flange contact, "
              "curves and irregular track",
              state.t, f.s, contact::ToString(SideOf(w)),
              model_->bodies[static_cast<size_t>(wheelsets_[static_cast<size_t>(k)])].name, ratio, 1e-3 * normal,
              angle * 180.0 / M_PI));
        }
      }
      const double sigma = side == 0 ? 1.0 : -1.0;  // the field side of the rail
      out.Y_Q = out.Q > 1.0 ? sigma * out.Y / out.Q : 0.0;
      const double q0 = q0_[static_cast<size_t>(w)];
      out.dQ_Q = q0 > 0.0 ? (out.Q - q0) / q0 : 0.0;
    }
    // The accepted state's verdict (the right-hand side only lets CVODE retry its trial states).
    CheckDerailment(k, f, scratch_.data(), state.t, false);
  }
  has_output_memory_ = true;
}

}  // namespace ferro::cosim
