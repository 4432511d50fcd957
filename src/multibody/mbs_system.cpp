#include "multibody/mbs_system.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::multibody {
namespace {

using Mat3x12 = Eigen::Matrix<double, 3, 12>;
using Row12 = Eigen::Matrix<double, 1, 12>;

/* Kinematics of a point or a vector fixed on one body (or the difference of two): value,
   time derivative, the part of the second derivative that does not depend on v̇ ("quad"),
   and the Jacobian with respect to v of bodies [i | j] (Nikravesh §7.2, body-frame ω'). */
struct Kin {
  Vec3 val{Vec3::Zero()};
  Vec3 dot{Vec3::Zero()};
  Vec3 quad{Vec3::Zero()};
  Mat3x12 J{Mat3x12::Zero()};
};

/* One scalar: value, derivative, quad part of the second derivative and Jacobian row. */
struct Scalar {
  double val{0.0};
  double dot{0.0};
  double quad{0.0};
  Row12 D{Row12::Zero()};
};

void PointKin(const State& state, const Workspace& ws, BodyIndex b, int side, const Vec3& s_B, Kin* k) {
  k->J.setZero();
  if (b.is_ground()) {
    k->val = s_B;
    k->dot.setZero();
    k->quad.setZero();
    return;
  }
  const Mat3& A = ws.R_WB[b.value];
  const Vec3& w = ws.w_WB_B[b.value];
  const Vec3 ws_ = w.cross(s_B);
  k->val = Position(state.q, b) + A * s_B;
  k->dot = Velocity(state.v, b) + A * ws_;
  k->quad = A * w.cross(ws_);
  k->J.block<3, 3>(0, 6 * side).setIdentity();
  k->J.block<3, 3>(0, 6 * side + 3) = -A * Skew(s_B);
}

void VectorKin(const Workspace& ws, BodyIndex b, int side, const Vec3& u_B, Kin* k) {
  k->J.setZero();
  if (b.is_ground()) {
    k->val = u_B;
    k->dot.setZero();
    k->quad.setZero();
    return;
  }
  const Mat3& A = ws.R_WB[b.value];
  const Vec3& w = ws.w_WB_B[b.value];
  const Vec3 wu = w.cross(u_B);
  k->val = A * u_B;
  k->dot = A * wu;
  k->quad = A * w.cross(wu);
  k->J.block<3, 3>(0, 6 * side + 3) = -A * Skew(u_B);
}

Kin Difference(const Kin& a, const Kin& b) {
  Kin d;
  d.val = a.val - b.val;
  d.dot = a.dot - b.dot;
  d.quad = a.quad - b.quad;
  d.J = a.J - b.J;
  return d;
}

/* aᵀb (Nikravesh's dot-1 when both are vectors, dot-2 when b is a point difference). */
Scalar Dot(const Kin& a, const Kin& b) {
  Scalar s;
  s.val = a.val.dot(b.val);
  s.dot = a.dot.dot(b.val) + a.val.dot(b.dot);
  s.quad = a.quad.dot(b.val) + a.val.dot(b.quad) + 2.0 * a.dot.dot(b.dot);
  s.D = b.val.transpose() * a.J + a.val.transpose() * b.J;
  return s;
}

void WriteRow(const Scalar& s, int joint, int row, int e, Workspace* ws) {
  ws->phi[row + e] = s.val;
  ws->phi_dot[row + e] = s.dot;
  ws->gamma[row + e] = -s.quad;
  ws->D[joint].row(e) = s.D;
}

void WriteSpherical(const Kin& d, int joint, int row, Workspace* ws) {
  for (int c = 0; c < 3; ++c) {
    Scalar s;
    s.val = d.val[c];
    s.dot = d.dot[c];
    s.quad = d.quad[c];
    s.D = d.J.row(c);
    WriteRow(s, joint, row, c, ws);
  }
}

/* Adds a force f_W applied at p_W to the generalised force of body b. */
void AddForceAt(const State& state, BodyIndex b, const Vec3& f_W, const Vec3& p_W, Workspace* ws) {
  if (b.is_ground()) return;
  Linear(ws->h, b) += f_W;
  const Vec3 arm_W = p_W - Position(state.q, b);
  Angular(ws->h, b) += ws->R_WB[b.value].transpose() * arm_W.cross(f_W);
}

void AddTorque(BodyIndex b, const Vec3& t_W, Workspace* ws) {
  if (b.is_ground()) return;
  Angular(ws->h, b) += ws->R_WB[b.value].transpose() * t_W;
}

Vec3 PointVelocity(const State& state, const Workspace& ws, BodyIndex b, const Vec3& p_W) {
  if (b.is_ground()) return Vec3::Zero();
  const Vec3 w_W = ws.R_WB[b.value] * ws.w_WB_B[b.value];
  return Velocity(state.v, b) + w_W.cross(p_W - Position(state.q, b));
}

Vec3 AngularVelocityW(const Workspace& ws, BodyIndex b) {
  if (b.is_ground()) return Vec3::Zero();
  return ws.R_WB[b.value] * ws.w_WB_B[b.value];
}

/* Force and energy of a stiffness law: linear k δ or the table f(δ). */
void SpringLaw(const ForceElement& e, double delta, double* f, double* energy) {
  if (!e.force_table.empty()) {
    *f = e.force_table.Eval(delta);
    *energy = e.force_table.Integral(delta);
  } else {
    *f = e.stiffness * delta;
    *energy = 0.5 * e.stiffness * delta * delta;
  }
}

double DamperLaw(const ForceElement& e, double rate) {
  return e.damping_table.empty() ? e.damping * rate : e.damping_table.Eval(rate);
}

void CalcElement(const Model& model, const State& state, const ForceElement& e, Workspace* ws, ForceOutput* out) {
  Vec3 p_i, p_j;
  Mat3 R_i, R_j;
  FrameInWorld(model, state, *ws, e.body_i, e.frame_i, &p_i, &R_i);
  FrameInWorld(model, state, *ws, e.body_j, e.frame_j, &p_j, &R_j);
  out->p_i_W = p_i;
  out->p_j_W = p_j;
  out->actuator_power = 0.0;
  out->t_W.setZero();
  const Vec3 d = p_j - p_i;
  const Vec3 d_dot = PointVelocity(state, *ws, e.body_j, p_j) - PointVelocity(state, *ws, e.body_i, p_i);
  switch (e.type) {
    case ForceType::kSpringDamper:
    case ForceType::kSeriesSpring: {
      const double l = d.norm();
      const Vec3 u = l > 1e-12 ? Vec3(d / l) : Vec3::Zero();
      const double l_dot = u.dot(d_dot);
      const double delta = l - e.free_length;
      double fs = 0.0, energy = 0.0;
      if (e.type == ForceType::kSeriesSpring) {
        double compliance = 0.0;
        for (double k : e.series_stiffness) compliance += 1.0 / k;
        const double k_eq = compliance > 0.0 ? 1.0 / compliance : 0.0;
        fs = k_eq * delta;
        energy = 0.5 * k_eq * delta * delta;
      } else {
        SpringLaw(e, delta, &fs, &energy);
      }
      const double fd = DamperLaw(e, l_dot);
      const double fa = e.type == ForceType::kSpringDamper ? e.actuator_force : 0.0;
      out->force = fs + fd + fa;
      out->deflection = delta;
      out->energy = energy;
      out->dissipated_power = fd * l_dot;
      out->actuator_power = -fa * l_dot;
      out->f_W = -out->force * u;
      break;
    }
    case ForceType::kBushing: {
      const Vec3 delta = R_i.transpose() * d;
      const Vec3 w_i = AngularVelocityW(*ws, e.body_i);
      const Vec3 delta_dot = R_i.transpose() * (d_dot - w_i.cross(d));
      const Eigen::AngleAxisd aa(Mat3(R_i.transpose() * R_j));
      const Vec3 theta = aa.angle() * aa.axis();
      const Vec3 w_rel = R_i.transpose() * (AngularVelocityW(*ws, e.body_j) - w_i);
      const Vec3 k_t = e.stiffness6.head<3>(), k_r = e.stiffness6.tail<3>();
      const Vec3 c_t = e.damping6.head<3>(), c_r = e.damping6.tail<3>();
      const Vec3 f_F = e.preload - (k_t.cwiseProduct(delta) + c_t.cwiseProduct(delta_dot));
      const Vec3 t_F = -(k_r.cwiseProduct(theta) + c_r.cwiseProduct(w_rel));
      out->f_W = R_i * f_F;
      out->t_W = R_i * t_F;
      out->force = f_F.norm();
      out->deflection = delta.norm();
      out->energy = 0.5 * (k_t.dot(delta.cwiseAbs2()) + k_r.dot(theta.cwiseAbs2())) - e.preload.dot(delta);
      out->dissipated_power = c_t.dot(delta_dot.cwiseAbs2()) + c_r.dot(w_rel.cwiseAbs2());
      break;
    }
    case ForceType::kBumpStop: {
      const Vec3 axis = R_i.col(2);
      const double g = axis.dot(d) - e.free_length;
      const Vec3 w_i = AngularVelocityW(*ws, e.body_i);
      const double g_dot = axis.dot(d_dot) + w_i.cross(axis).dot(d);
      const double sign = g >= 0.0 ? 1.0 : -1.0;
      const double excess = std::abs(g) - e.clearance;
      const bool active = excess > 0.0 && (e.side == 0 || e.side == static_cast<int>(sign));
      out->deflection = active ? excess : 0.0;
      out->force = 0.0;
      out->energy = 0.0;
      out->dissipated_power = 0.0;
      out->f_W.setZero();
      if (active) {
        double fs = 0.0, energy = 0.0;
        SpringLaw(e, excess, &fs, &energy);
        const double rate = sign * g_dot;  // > 0 while compressing further
        const double fd = e.damping * rate;
        const double f = std::max(0.0, fs + fd);
        out->force = f;
        out->energy = energy;
        out->dissipated_power = (f - fs) * rate;
        out->f_W = -sign * f * axis;
      }
      break;
    }
  }
  AddForceAt(state, e.body_j, out->f_W, p_j, ws);
  AddForceAt(state, e.body_i, -out->f_W, p_j, ws);
  if (e.type == ForceType::kBushing) {
    AddTorque(e.body_j, out->t_W, ws);
    AddTorque(e.body_i, -out->t_W, ws);
  }
}

}  // namespace

double Table::Eval(double X) const {
  const size_t n = x.size();
  if (n == 0) return 0.0;
  if (n == 1) return y[0];
  size_t k = 0;
  if (X >= x[n - 1]) {
    k = n - 2;
  } else if (X > x[0]) {
    k = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), X) - x.begin()) - 1;
  }
  return y[k] + (y[k + 1] - y[k]) * (X - x[k]) / (x[k + 1] - x[k]);
}

double Table::Integral(double X) const {
  const size_t n = x.size();
  if (n == 0) return 0.0;
  if (n == 1) return y[0] * X;
  /* P(X) = ∫ from x[0] to X, exact for the piecewise-linear (extrapolated) function. */
  auto primitive = [&](double xx) {
    if (xx <= x[0]) return 0.5 * (xx - x[0]) * (y[0] + Eval(xx));
    double sum = 0.0;
    for (size_t k = 0; k + 1 < n; ++k) {
      const double hi = (k + 2 == n) ? xx : std::min(xx, x[k + 1]);
      if (hi <= x[k]) break;
      sum += 0.5 * (hi - x[k]) * (y[k] + Eval(hi));
      if (xx <= x[k + 1]) break;
    }
    return sum;
  };
  return primitive(X) - primitive(0.0);
}

void Motion::Eval(double t, double* g, double* g_dot, double* g_ddot) const {
  const double w = 2.0 * std::numbers::pi * frequency;
  const double arg = w * t + phase;
  *g = velocity * t + 0.5 * acceleration * t * t + amplitude * (std::sin(arg) - std::sin(phase));
  *g_dot = velocity + acceleration * t + amplitude * w * std::cos(arg);
  *g_ddot = acceleration - amplitude * w * w * std::sin(arg);
}

int NumEquations(JointType type) {
  switch (type) {
    case JointType::kSpherical: return 3;
    case JointType::kRevolute: return 5;
    case JointType::kTranslational: return 5;
    case JointType::kCylindrical: return 4;
    case JointType::kUniversal: return 4;
    case JointType::kFixed: return 6;
    case JointType::kTranslationDriver: return 1;
    case JointType::kRotationDriver: return 1;
  }
  return 0;
}

const char* JointTypeName(JointType type) {
  switch (type) {
    case JointType::kSpherical: return "spherical";
    case JointType::kRevolute: return "revolute";
    case JointType::kTranslational: return "translational";
    case JointType::kCylindrical: return "cylindrical";
    case JointType::kUniversal: return "universal";
    case JointType::kFixed: return "fixed";
    case JointType::kTranslationDriver: return "translation_driver";
    case JointType::kRotationDriver: return "rotation_driver";
  }
  return "?";
}

const char* ForceTypeName(ForceType type) {
  switch (type) {
    case ForceType::kSpringDamper: return "spring_damper";
    case ForceType::kBushing: return "bushing";
    case ForceType::kSeriesSpring: return "series_spring";
    case ForceType::kBumpStop: return "bump_stop";
  }
  return "?";
}

int Model::BodyByName(const std::string& name) const {
  for (int i = 0; i < num_bodies(); ++i)
    if (bodies[i].name == name) return i;
  return -1;
}

void Model::Finalize() {
  num_constraints_ = 0;
  body_joints_.assign(bodies.size(), {});
  for (size_t k = 0; k < joints.size(); ++k) {
    joints[k].row = num_constraints_;
    num_constraints_ += NumEquations(joints[k].type);
    if (!joints[k].body_i.is_ground()) body_joints_[joints[k].body_i.value].push_back({static_cast<int>(k), 0});
    if (!joints[k].body_j.is_ground()) body_joints_[joints[k].body_j.value].push_back({static_cast<int>(k), 1});
  }
  J_inv_.resize(bodies.size());
  for (size_t b = 0; b < bodies.size(); ++b) J_inv_[b] = bodies[b].I_Bcm_B.inverse();
}

Workspace Model::MakeWorkspace() const {
  const int n = num_bodies();
  const int m = num_constraints_;
  Workspace ws;
  ws.R_WB.assign(n, Mat3::Identity());
  ws.w_WB_B.assign(n, Vec3::Zero());
  ws.h = VecX::Zero(num_velocities());
  ws.vdot = VecX::Zero(num_velocities());
  ws.phi = VecX::Zero(m);
  ws.phi_dot = VecX::Zero(m);
  ws.gamma = VecX::Zero(m);
  ws.lambda = VecX::Zero(m);
  ws.rhs = VecX::Zero(m);
  ws.D.assign(joints.size(), Eigen::Matrix<double, 6, 12>::Zero());
  ws.schur = MatX::Zero(m, m);
  ws.llt = Eigen::LLT<MatX>(m);
  ws.forces.assign(elements.size(), ForceOutput{});
  return ws;
}

State Model::MakeState() const {
  State s;
  s.q = VecX::Zero(num_positions());
  s.v = VecX::Zero(num_velocities());
  for (int i = 0; i < num_bodies(); ++i) EulerParameters(s.q, BodyIndex{i})[0] = 1.0;
  return s;
}

void AddPositionIncrement(const Model& model, const Eigen::Ref<const VecX>& dx, VecX* q) {
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyIndex b{i};
    Position(*q, b) += Linear(dx, b);
    EulerParameters(*q, b) = RotateInBodyFrame(EulerParameters(*q, b), Angular(dx, b));
  }
}

void FrameInWorld(const Model& /*model*/, const State& state, const Workspace& ws, BodyIndex b, const BodyFrame& frame,
                  Vec3* p_WF, Mat3* R_WF) {
  if (b.is_ground()) {
    *p_WF = frame.p_BF;
    *R_WF = frame.R_BF;
    return;
  }
  const Mat3& A = ws.R_WB[b.value];
  *p_WF = Position(state.q, b) + A * frame.p_BF;
  *R_WF = A * frame.R_BF;
}

void CalcKinematics(const Model& model, const State& state, Workspace* ws) {
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyIndex b{i};
    ws->R_WB[i] = RotationFromEulerParameters(EulerParameters(state.q, b));
    ws->w_WB_B[i] = AngularVelocity(state.v, b);
  }
}

void CalcConstraints(const Model& model, const State& state, Workspace* ws) {
  for (size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& jt = model.joints[k];
    const int joint = static_cast<int>(k);
    const int row = jt.row;
    ws->D[k].setZero();
    Kin p_i, p_j, x_i, y_i, z_i, x_j, y_j, z_j;
    PointKin(state, *ws, jt.body_i, 0, jt.frame_i.p_BF, &p_i);
    PointKin(state, *ws, jt.body_j, 1, jt.frame_j.p_BF, &p_j);
    const Kin d = Difference(p_j, p_i);
    VectorKin(*ws, jt.body_i, 0, jt.frame_i.R_BF.col(0), &x_i);
    VectorKin(*ws, jt.body_i, 0, jt.frame_i.R_BF.col(1), &y_i);
    VectorKin(*ws, jt.body_i, 0, jt.frame_i.R_BF.col(2), &z_i);
    VectorKin(*ws, jt.body_j, 1, jt.frame_j.R_BF.col(0), &x_j);
    VectorKin(*ws, jt.body_j, 1, jt.frame_j.R_BF.col(1), &y_j);
    VectorKin(*ws, jt.body_j, 1, jt.frame_j.R_BF.col(2), &z_j);
    double g = 0.0, g_dot = 0.0, g_ddot = 0.0;
    jt.motion.Eval(state.t, &g, &g_dot, &g_ddot);
    if (ws->freeze_motion) g_dot = g_ddot = 0.0;
    switch (jt.type) {
      case JointType::kSpherical: WriteSpherical(d, joint, row, ws); break;
      case JointType::kRevolute:
        WriteSpherical(d, joint, row, ws);
        WriteRow(Dot(x_i, z_j), joint, row, 3, ws);
        WriteRow(Dot(y_i, z_j), joint, row, 4, ws);
        break;
      case JointType::kTranslational:
      case JointType::kCylindrical:
        WriteRow(Dot(x_i, z_j), joint, row, 0, ws);
        WriteRow(Dot(y_i, z_j), joint, row, 1, ws);
        WriteRow(Dot(x_i, d), joint, row, 2, ws);
        WriteRow(Dot(y_i, d), joint, row, 3, ws);
        if (jt.type == JointType::kTranslational) WriteRow(Dot(x_i, y_j), joint, row, 4, ws);
        break;
      case JointType::kUniversal:
        WriteSpherical(d, joint, row, ws);
        WriteRow(Dot(x_i, y_j), joint, row, 3, ws);
        break;
      case JointType::kFixed:
        WriteSpherical(d, joint, row, ws);
        WriteRow(Dot(x_i, z_j), joint, row, 3, ws);
        WriteRow(Dot(y_i, z_j), joint, row, 4, ws);
        WriteRow(Dot(x_i, y_j), joint, row, 5, ws);
        break;
      case JointType::kTranslationDriver: {
        Scalar s = Dot(z_i, d);
        s.val -= jt.initial_value + g;
        s.dot -= g_dot;
        s.quad -= g_ddot;
        WriteRow(s, joint, row, 0, ws);
        break;
      }
      case JointType::kRotationDriver: {
        /* θ = atan2(y_iᵀx_j, x_iᵀx_j); Φ = cos θ* · s − sin θ* · c = sin(θ − θ*). */
        const Scalar c = Dot(x_i, x_j);
        const Scalar s = Dot(y_i, x_j);
        const double target = jt.initial_value + g;
        const double C = std::cos(target), S = std::sin(target);
        const double along = S * s.val + C * c.val;
        Scalar r;
        r.val = C * s.val - S * c.val;
        r.D = C * s.D - S * c.D;
        r.dot = C * s.dot - S * c.dot - g_dot * along;
        r.quad =
            C * s.quad - S * c.quad - 2.0 * g_dot * (S * s.dot + C * c.dot) - g_ddot * along - g_dot * g_dot * r.val;
        WriteRow(r, joint, row, 0, ws);
        break;
      }
    }
  }
}

void CalcAppliedForces(const Model& model, const State& state, const ExternalLoads* loads, Workspace* ws) {
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyIndex b{i};
    const Body& body = model.bodies[i];
    const Vec3& w = ws->w_WB_B[i];
    Linear(ws->h, b) = body.mass * model.gravity_W;
    Angular(ws->h, b) = -w.cross(body.I_Bcm_B * w);
  }
  if (loads != nullptr) {
    for (int i = 0; i < model.num_bodies(); ++i) {
      const BodyIndex b{i};
      Linear(ws->h, b) += loads->f_W[i];
      Angular(ws->h, b) += ws->R_WB[i].transpose() * loads->t_W[i];
    }
  }
  for (size_t e = 0; e < model.elements.size(); ++e) CalcElement(model, state, model.elements[e], ws, &ws->forces[e]);
}

void CalcAccelerations(const Model& model, const State& state, const ExternalLoads* loads, Workspace* ws) {
  CalcKinematics(model, state, ws);
  CalcConstraints(model, state, ws);
  CalcAppliedForces(model, state, loads, ws);
  const int n = model.num_bodies();
  const auto& J_inv = model.inverse_inertia();
  /* v̇ ← M⁻¹ h (unconstrained accelerations). */
  for (int i = 0; i < n; ++i) {
    const BodyIndex b{i};
    Linear(ws->vdot, b) = Linear(ws->h, b) / model.bodies[i].mass;
    Angular(ws->vdot, b) = J_inv[i] * Angular(ws->h, b);
  }
  const int m = model.num_constraints();
  if (m == 0) return;
  /* Schur complement D M⁻¹ Dᵀ, block by block over the bodies the joints share. */
  ws->schur.setZero();
  const auto& body_joints = model.body_joints();
  for (int b = 0; b < n; ++b) {
    const double inv_m = 1.0 / model.bodies[b].mass;
    for (const auto& [k, sk] : body_joints[b]) {
      const Mat6 Bk = ws->D[k].block<6, 6>(0, 6 * sk);
      Mat6 BkM;
      BkM.leftCols<3>() = Bk.leftCols<3>() * inv_m;
      BkM.rightCols<3>() = Bk.rightCols<3>() * J_inv[b];
      const int nk = NumEquations(model.joints[k].type);
      for (const auto& [l, sl] : body_joints[b]) {
        const int nl = NumEquations(model.joints[l].type);
        const Mat6 prod = BkM * ws->D[l].block<6, 6>(0, 6 * sl).transpose();
        ws->schur.block(model.joints[k].row, model.joints[l].row, nk, nl) += prod.topLeftCorner(nk, nl);
      }
    }
  }
  /* rhs = D M⁻¹ h − (γ − 2α Φ̇ − β² Φ). */
  const double a2 = 2.0 * model.baumgarte_alpha;
  const double b2 = model.baumgarte_beta * model.baumgarte_beta;
  for (size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& jt = model.joints[k];
    const int nk = NumEquations(jt.type);
    Vec6 y = Vec6::Zero();
    if (!jt.body_i.is_ground()) y += ws->D[k].block<6, 6>(0, 0) * Spatial(ws->vdot, jt.body_i);
    if (!jt.body_j.is_ground()) y += ws->D[k].block<6, 6>(0, 6) * Spatial(ws->vdot, jt.body_j);
    for (int e = 0; e < nk; ++e) {
      const int r = jt.row + e;
      ws->rhs[r] = y[e] - (ws->gamma[r] - a2 * ws->phi_dot[r] - b2 * ws->phi[r]);
    }
  }
  ws->llt.compute(ws->schur);
  if (ws->llt.info() != Eigen::Success) {
    throw NumericalError(
        fmt::format("t = {:.6g} s: the constraint matrix D M⁻¹ Dᵀ is singular (the joints became redundant "
                    "or the mechanism reached a singular configuration); check the joints' axes and "
                    "the driving constraints",
                    state.t));
  }
  ws->lambda = ws->rhs;
  ws->llt.solveInPlace(ws->lambda);
  /* v̇ = M⁻¹ (h − Dᵀ λ). */
  for (size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& jt = model.joints[k];
    const int nk = NumEquations(jt.type);
    Vec6 lam = Vec6::Zero();
    lam.head(nk) = ws->lambda.segment(jt.row, nk);
    const BodyIndex sides[2] = {jt.body_i, jt.body_j};
    for (int s = 0; s < 2; ++s) {
      const BodyIndex b = sides[s];
      if (b.is_ground()) continue;
      const Vec6 gen = ws->D[k].block<6, 6>(0, 6 * s).transpose() * lam;
      Linear(ws->vdot, b) -= gen.head<3>() / model.bodies[b.value].mass;
      Angular(ws->vdot, b) -= J_inv[b.value] * gen.tail<3>();
    }
  }
}

void CalcPositionDerivative(const Model& model, const State& state, Eigen::Ref<VecX> qdot) {
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyIndex b{i};
    const Vec4 p = EulerParameters(state.q, b);
    Position(qdot, b) = Velocity(state.v, b);
    /* ṗ = ½ Lᵀ ω' plus a first-order pull of |p| back to 1 (rate 1/s). */
    EulerParameters(qdot, b) = 0.5 * EulerL(p).transpose() * AngularVelocity(state.v, b) + (1.0 - p.squaredNorm()) * p;
  }
}

void CalcJointReactions(const Model& model, const State& state, const Workspace& ws, std::vector<JointReaction>* out) {
  out->resize(model.joints.size());
  for (size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& jt = model.joints[k];
    const int nk = NumEquations(jt.type);
    Vec6 lam = Vec6::Zero();
    lam.head(nk) = ws.lambda.segment(jt.row, nk);
    const bool on_j = !jt.body_j.is_ground();
    const int side = on_j ? 1 : 0;
    const BodyIndex b = on_j ? jt.body_j : jt.body_i;
    JointReaction& r = (*out)[k];
    if (b.is_ground()) {
      r = JointReaction{};
      continue;
    }
    const Vec6 gen = -(ws.D[k].block<6, 6>(0, 6 * side).transpose() * lam);
    Vec3 p_F;
    Mat3 R_F;
    FrameInWorld(model, state, ws, b, on_j ? jt.frame_j : jt.frame_i, &p_F, &R_F);
    const Vec3 t_cm_W = ws.R_WB[b.value] * gen.tail<3>();
    const Vec3 f_W = gen.head<3>();
    const double sign = on_j ? 1.0 : -1.0;  // always: the reaction on body j
    r.f_W = sign * f_W;
    r.t_W = sign * (t_cm_W - (p_F - Position(state.q, b)).cross(f_W));
  }
}

Energy CalcEnergy(const Model& model, const State& state, const Workspace& ws) {
  Energy e;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyIndex b{i};
    const Body& body = model.bodies[i];
    const Vec3 w = AngularVelocity(state.v, b);
    e.kinetic += 0.5 * body.mass * Velocity(state.v, b).squaredNorm() + 0.5 * w.dot(body.I_Bcm_B * w);
    e.gravity -= body.mass * model.gravity_W.dot(Position(state.q, b));
  }
  for (const auto& f : ws.forces) e.elastic += f.energy;
  return e;
}

double CalcExternalPower(const Model& model, const State& state, const ExternalLoads& loads, const Workspace& ws) {
  double p = 0.0;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyIndex b{i};
    p += loads.f_W[i].dot(Velocity(state.v, b)) + loads.t_W[i].dot(ws.R_WB[i] * AngularVelocity(state.v, b));
  }
  return p;
}

MatX DenseJacobian(const Model& model, const Workspace& ws) {
  MatX D = MatX::Zero(model.num_constraints(), model.num_velocities());
  for (size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& jt = model.joints[k];
    const int nk = NumEquations(jt.type);
    if (!jt.body_i.is_ground())
      D.block(jt.row, VelocityStart(jt.body_i), nk, kVelocitiesPerBody) += ws.D[k].block(0, 0, nk, 6);
    if (!jt.body_j.is_ground())
      D.block(jt.row, VelocityStart(jt.body_j), nk, kVelocitiesPerBody) += ws.D[k].block(0, 6, nk, 6);
  }
  return D;
}

bool CheckConstraintRank(const Model& model, const State& state, Diagnostics* diagnostics) {
  if (model.num_constraints() == 0) return true;
  Workspace ws = model.MakeWorkspace();
  CalcKinematics(model, state, &ws);
  CalcConstraints(model, state, &ws);
  const MatX D = DenseJacobian(model, ws);
  constexpr double kRankThreshold = 1e-9;  // relative to the largest pivot
  bool ok = true;
  int rank_before = 0;
  for (size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& jt = model.joints[k];
    const int rows = jt.row + NumEquations(jt.type);
    Eigen::FullPivLU<MatX> lu(D.topRows(rows));
    lu.setThreshold(kRankThreshold);
    const int rank = static_cast<int>(lu.rank());
    const int lost = rank_before + NumEquations(jt.type) - rank;
    if (lost > 0) {
      ok = false;
      diagnostics->Error(
          jt.where, fmt::format("joints.{}", jt.name),
          fmt::format("{} of the {} equations of this {} joint repeat constraints already imposed "
                      "by the joints before it (redundant constraints: the Jacobian has rank {} "
                      "instead of {} for these rows); hint: the bodies '{}' and '{}' are over-constrained, use a "
                      "joint with fewer equations (e.g. spherical or cylindrical) or remove it",
                      lost, NumEquations(jt.type), JointTypeName(jt.type), rank, rows,
                      jt.body_i.is_ground() ? std::string("ground") : model.bodies[jt.body_i.value].name,
                      jt.body_j.is_ground() ? std::string("ground") : model.bodies[jt.body_j.value].name));
    }
    rank_before = rank;
  }
  return ok;
}

void InitializeDriverValues(Model* model, const State& state) {
  Workspace ws = model->MakeWorkspace();
  CalcKinematics(*model, state, &ws);
  for (Joint& jt : model->joints) {
    if (jt.type != JointType::kTranslationDriver && jt.type != JointType::kRotationDriver) continue;
    Vec3 p_i, p_j;
    Mat3 R_i, R_j;
    FrameInWorld(*model, state, ws, jt.body_i, jt.frame_i, &p_i, &R_i);
    FrameInWorld(*model, state, ws, jt.body_j, jt.frame_j, &p_j, &R_j);
    double g = 0.0, gd = 0.0, gdd = 0.0;
    jt.motion.Eval(state.t, &g, &gd, &gdd);
    if (jt.type == JointType::kTranslationDriver) {
      jt.initial_value = R_i.col(2).dot(p_j - p_i) - g;
    } else {
      jt.initial_value = std::atan2(R_i.col(1).dot(R_j.col(0)), R_i.col(0).dot(R_j.col(0))) - g;
    }
  }
}

void AssembleConfiguration(const Model& model, State* state, double tolerance, int max_iterations) {
  const int m = model.num_constraints();
  if (m == 0) return;
  Workspace ws = model.MakeWorkspace();
  double worst = 0.0;
  for (int it = 0; it <= max_iterations; ++it) {
    CalcKinematics(model, *state, &ws);
    CalcConstraints(model, *state, &ws);
    worst = ws.phi.cwiseAbs().maxCoeff();
    if (worst <= tolerance) break;
    if (it == max_iterations) {
      int row = 0;
      ws.phi.cwiseAbs().maxCoeff(&row);
      std::string name = "?";
      for (const auto& jt : model.joints)
        if (row >= jt.row && row < jt.row + NumEquations(jt.type)) name = jt.name;
      throw NumericalError(
          fmt::format("t = {:.6g} s: the joints cannot all be satisfied (largest residual {:.3e} in joint "
                      "'{}' after {} Gauss-Newton iterations): the constraints conflict, or the initial "
                      "positions are far from an assembled configuration; hint: check the joint points and "
                      "axes and the bodies' initial positions",
                      state->t, worst, name, max_iterations));
    }
    const MatX D = DenseJacobian(model, ws);
    const VecX dx = D.completeOrthogonalDecomposition().solve(-ws.phi);
    AddPositionIncrement(model, dx, &state->q);
  }
  /* Velocities: one minimum-norm correction makes Φ̇ = D v + Φ_t vanish (linear in v). */
  CalcKinematics(model, *state, &ws);
  CalcConstraints(model, *state, &ws);
  const MatX D = DenseJacobian(model, ws);
  state->v -= D.completeOrthogonalDecomposition().solve(ws.phi_dot);
}

}  // namespace ferro::multibody
