#include "contact/wheel_rail_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

void CalcWheelForces(const WheelsetTrackGeometry& g, const ContactModelParameters& p, Side side,
                     const WheelsetState& ws_state, const RailState& rail, ContactSearchWorkspace* ws,
                     ContactMemory* memory, WheelForces* out) {
  g.CalcWheelContacts(side, ws_state.X_TS, rail.X_TR, ws, &out->geometry);
  CalcForcesAtContacts(g, p, side, ws_state, rail, memory, out);
}

void MoveContactsWithRail(const Eigen::Isometry3d& X_TR_from, const Eigen::Isometry3d& X_TR_to, WheelContacts* c) {
  const Eigen::Isometry3d motion = X_TR_to * X_TR_from.inverse();
  for (int k = 0; k < c->count; ++k) {
    ContactPoint& cp = c->points[static_cast<size_t>(k)];
    const Vec3 moved = motion * cp.p_TCr;
    // The gap is measured along the rail normal Cz (into the wheel): the rail point moving by Δ
    // along Cz closes the gap by Cz·Δ.
    cp.gap -= cp.R_TC.col(2).dot(moved - cp.p_TCr);
    cp.p_TCr = moved;
  }
}

void CalcForcesAtContacts(const WheelsetTrackGeometry& g, const ContactModelParameters& p, Side side,
                          const WheelsetState& ws_state, const RailState& rail, ContactMemory* memory,
                          WheelForces* out) {
  const int si = static_cast<int>(side);
  out->count = 0;
  out->f_T.setZero();
  const double E_star = EffectiveModulus(p.wheel_material, p.rail_material);
  const double Gw = p.wheel_material.shear_modulus(), Gr = p.rail_material.shear_modulus();
  const double G = 2.0 / (1.0 / Gw + 1.0 / Gr);
  const double nu = 0.5 * G * (p.wheel_material.poisson_ratio / Gw + p.rail_material.poisson_ratio / Gr);
  const Vec3 p_TSo = ws_state.X_TS.translation();
  const Vec3 w_TA = ws_state.w_TS + ws_state.spin_rate * ws_state.X_TS.linear().col(1);
  std::array<double, kMaxContactsPerWheel> impact{};
  std::array<double, kMaxContactsPerWheel> s_w_now{};
  for (int k = 0; k < out->geometry.count; ++k) {
    ContactPoint c = out->geometry.points[k];
    if (c.gap + c.ridge_depth >= 0.0) continue;
    ContactForces& cf = out->contacts[out->count];
    cf.penetration = -(c.gap + c.ridge_depth);
    const double s_w_search = c.s_w;
    cf.pressure_centre = 0.0;
    const bool kik_piotrowski = p.normal_model == NormalModel::kKikPiotrowski;
    KikPiotrowskiPatch patch;
    if (kik_piotrowski) {
      // The patch of the profiles' virtual interpenetration; the force acts at its pressure
      // centre. Two points of one valley split its depth as for Hertz (docs/contact.md §2), and
      // each patch spans its own virtual region: continuous as a point is born or swaps.
      LateralGap gap;
      CalcLateralGap(g, side, ws_state.X_TS, rail.X_TR, c, p.kik_piotrowski.epsilon * cf.penetration, &gap);
      // The first evaluation after the search fixes the sampled range for the later ones.
      GapSampling& kept = out->geometry.points[k].gap_sampling;
      if (!kept.sampled()) kept = gap.walk;
      CalcKikPiotrowskiPatch(gap, cf.penetration, E_star, p.kik_piotrowski, &patch);
      MoveToPressureCentre(g, side, gap, patch, &c);
      cf.pressure_centre = patch.pressure_centre;
    }
    cf.point = c;
    const Vec3 p_TC = 0.5 * (c.p_TCw + c.p_TCr);
    const Vec3 v_Cw = ws_state.v_TS + w_TA.cross(p_TC - p_TSo);
    const Vec3 v_Cr = rail.v_TR + rail.w_TR.cross(p_TC - rail.X_TR.translation());
    const Vec3 slip_C = c.R_TC.transpose() * (v_Cw - v_Cr);
    cf.penetration_rate = -slip_C.z();
    // Impact velocity: kept from the step where this contact (same place on the wheel) began.
    double v0 = std::max(0.0, cf.penetration_rate);
    for (int q = 0; q < memory->previous_count[si]; ++q)
      if (std::abs(memory->previous_s_w[si][q] - s_w_search) < 2e-3) v0 = memory->impact_velocity[si][q];
    impact[out->count] = v0;
    s_w_now[out->count] = s_w_search;
    if (kik_piotrowski) {
      // The damping law scales the static force N_KP(δ) as it scales Hertz's K_H δ^{3/2}.
      const double stiffness = patch.normal_force / std::pow(cf.penetration, 1.5);
      cf.hertz_clamped = false;
      cf.normal_force = NormalForce(stiffness, cf.penetration, cf.penetration_rate, v0, p.normal);
      cf.a = patch.a_equivalent;
      cf.b = patch.b_equivalent;
      cf.area = patch.area;
      cf.max_pressure = patch.normal_force > 0.0 ? patch.p0 * cf.normal_force / patch.normal_force : 0.0;
    } else {
      const double B =
          EffectiveLateralCurvature(0.5 * (c.kappa_wy + c.kappa_ry), -c.gap, c.zone_half_width, c.zone_resolution);
      const HertzEllipse h = CalcHertzEllipse(0.5 * (c.kappa_wx + c.kappa_rx), B, E_star);
      cf.hertz_clamped = h.clamped;
      cf.normal_force = NormalForce(h.stiffness, cf.penetration, cf.penetration_rate, v0, p.normal);
      h.SemiAxes(cf.normal_force, &cf.a, &cf.b);
      cf.area = kPi * cf.a * cf.b;
      cf.max_pressure = cf.area > 0.0 ? 1.5 * cf.normal_force / cf.area : 0.0;
    }
    const double V = std::max(p.min_speed, std::abs(ws_state.v_TS.dot(c.R_TC.col(0))));
    cf.xi_x = slip_C.x() / V;
    cf.xi_y = slip_C.y() / V;
    cf.phi = (w_TA - rail.w_TR).dot(c.R_TC.col(2)) / V;
    if (cf.normal_force > 0.0 && cf.a > 0.0) {
      CreepInput in;
      in.a = cf.a;
      in.b = cf.b;
      in.N = cf.normal_force;
      in.G = G;
      in.nu = std::clamp(nu, 0.0, 0.5);
      in.mu = p.friction;
      in.xi_x = cf.xi_x;
      in.xi_y = cf.xi_y;
      in.phi = cf.phi;
      in.speed = V;
      cf.creep = kik_piotrowski && p.creep_model == CreepModel::kFastsim
                     ? CalcKikPiotrowskiFastsim(patch, cf.normal_force, in, p.fastsim.nx)
                     : CalcCreepForce(p.creep_model, in, p.polach, p.fastsim);
    } else {
      cf.creep = {};
    }
    cf.f_T = c.R_TC * Vec3(cf.creep.fx, cf.creep.fy, cf.normal_force);
    cf.t_T = c.R_TC.col(2) * cf.creep.mz;
    out->f_T += cf.f_T;
    ++out->count;
  }
  memory->previous_count[si] = out->count;
  for (int k = 0; k < out->count; ++k) {
    memory->impact_velocity[si][k] = impact[k];
    memory->previous_s_w[si][k] = s_w_now[k];
  }
}

const char* ToString(NormalModel model) { return model == NormalModel::kKikPiotrowski ? "kik_piotrowski" : "hertz"; }

WheelsetState RollingState(const WheelsetTrackGeometry& g, const WheelsetPose& pose, double speed) {
  WheelsetState s;
  s.X_TS = g.PoseToTransform(pose);
  s.v_TS = Vec3(speed, 0.0, 0.0);
  s.spin_rate = speed / (0.5 * (g.nominal_radius(Side::kLeft) + g.nominal_radius(Side::kRight)));
  return s;
}

WheelsetPose SolveLoadedContact(const WheelsetTrackGeometry& g, const ContactModelParameters& p, double y, double yaw,
                                double wheel_load, double speed, ContactSearchWorkspace* ws,
                                std::array<WheelForces, 2>* forces) {
  FERRO_THROW_UNLESS(wheel_load > 0.0, "wheel_load must be > 0");
  std::array<WheelContacts, 2> rigid;
  WheelsetPose pose = SolveRigidContact(g, y, yaw, ws, &rigid);
  const double bc = 0.5 * (g.tape_offset(Side::kLeft) + g.tape_offset(Side::kRight));
  double h[2] = {pose.z + bc * pose.roll, pose.z - bc * pose.roll};
  h[0] -= 0.05e-3;
  h[1] -= 0.05e-3;
  ContactMemory memory;
  // Per wheel: Newton on its height with the contact stiffness, safeguarded by a bracket
  // [too deep, too high] (bisection when the Newton step leaves it); the two wheels are coupled
  // only weakly through the roll.
  double lower[2] = {-1e9, -1e9}, upper[2] = {1e9, 1e9};
  double h_prev[2] = {0.0, 0.0}, f_prev[2] = {0.0, 0.0};
  bool have_prev[2] = {false, false};
  for (int it = 0; it < 200; ++it) {
    pose.z = 0.5 * (h[0] + h[1]);
    pose.roll = (h[0] - h[1]) / (2.0 * bc);
    const WheelsetState state = RollingState(g, pose, speed);
    double worst = 0.0;
    double h_new[2] = {h[0], h[1]};
    for (int i = 0; i < 2; ++i) {
      const Side side = static_cast<Side>(i);
      RailState rail;
      rail.X_TR = g.X_TR(side);
      WheelForces& wf = (*forces)[i];
      CalcWheelForces(g, p, side, state, rail, ws, &memory, &wf);
      const double fz = wf.f_T.z();
      if (fz > wheel_load)
        lower[i] = std::max(lower[i], h[i]);  // too deep: the solution is higher
      else
        upper[i] = std::min(upper[i], h[i]);
      double stiffness = 0.0;  // dFz/d(depth)
      for (int k = 0; k < wf.count; ++k) {
        const ContactForces& c = wf.contacts[k];
        const double nz = c.point.R_TC(2, 2);
        stiffness += 1.5 * c.normal_force / c.penetration * nz * nz;
      }
      // Secant slope when the previous iterate is usable (the creep forces' vertical parts and
      // the curvature change make the Hertz estimate approximate), else the Hertz stiffness.
      if (have_prev[i] && std::abs(h[i] - h_prev[i]) > 1e-15 && fz > 0.0 && f_prev[i] > 0.0) {
        const double sec = -(fz - f_prev[i]) / (h[i] - h_prev[i]);
        if (sec > 0.2 * stiffness && sec < 5.0 * stiffness) stiffness = sec;
      }
      h_prev[i] = h[i];
      f_prev[i] = fz;
      have_prev[i] = true;
      double proposal = stiffness > 0.0 ? h[i] + (fz - wheel_load) / stiffness : h[i] - 0.02e-3;
      if (lower[i] > -1e8 && upper[i] < 1e8 && !(proposal > lower[i] && proposal < upper[i]))
        proposal = 0.5 * (lower[i] + upper[i]);
      h_new[i] = proposal;
      // Converged: the load is met, or the bracket has closed on a jump of the force (a contact
      // patch appearing, or the curvature of a measured profile changing under the contact).
      if (!(upper[i] - lower[i] < 1e-10)) worst = std::max(worst, std::abs(fz - wheel_load) / wheel_load);
    }
    if (worst < 1e-9) return pose;
    // The brackets hold for the other wheel's current height only: widen them slightly when the
    // other wheel moves, so that the coupling cannot lock a wrong interval.
    for (int i = 0; i < 2; ++i) {
      const double move = std::abs(h_new[1 - i] - h[1 - i]);
      lower[i] -= move;
      upper[i] += move;
    }
    h[0] = h_new[0];
    h[1] = h_new[1];
  }
  throw NumericalError(
      fmt::format("y = {:.4f} mm, yaw = {:.4f} mrad: the loaded contact (wheel load {} N) did not "
                  "converge in 200 iterations; try a larger load or check the profiles",
                  y * 1e3, yaw * 1e3, wheel_load));
}

std::vector<double> CalcRollingRadiusDifference(const WheelsetTrackGeometry& g, const std::vector<double>& ys,
                                                RigidSeat seat) {
  std::vector<double> out;
  ContactSearchWorkspace ws;
  std::array<WheelContacts, 2> contacts;
  for (double y : ys) {
    SolveRigidContact(g, y, 0.0, &ws, &contacts, seat);
    out.push_back(contacts[0].points[0].rolling_radius - contacts[1].points[0].rolling_radius);
  }
  return out;
}

const char* ToString(ConicityMethod method) {
  switch (method) {
    case ConicityMethod::kNonlinearIntegration: return "nonlinear_integration";
    case ConicityMethod::kHarmonicLinearisation: return "harmonic_linearisation";
    case ConicityMethod::kLinearRegression: return "linear_regression";
  }
  return "?";
}

namespace {

/* Δr(y) linear between the uniform samples, and its integral F(y) = ∫ Δr dy from ys.front(),
   exact for that piecewise-linear Δr (a quadratic in each interval). */
class SampledDeltaR {
 public:
  SampledDeltaR(const std::vector<double>& ys, const std::vector<double>& dr)
      : y_lo_(ys.front()), step_((ys.back() - ys.front()) / (ys.size() - 1)), dr_(dr), cumulative_(dr.size(), 0.0) {
    for (size_t i = 1; i < dr.size(); ++i) cumulative_[i] = cumulative_[i - 1] + 0.5 * step_ * (dr[i - 1] + dr[i]);
  }
  double y_lo() const { return y_lo_; }
  double y_hi() const { return y_lo_ + step_ * (dr_.size() - 1); }
  double Value(double y) const {
    size_t i;
    const double t = Locate(y, &i);
    return dr_[i] + t * (dr_[i + 1] - dr_[i]);
  }
  double Integral(double y) const {
    size_t i;
    const double t = Locate(y, &i);
    return cumulative_[i] + step_ * t * (dr_[i] + 0.5 * t * (dr_[i + 1] - dr_[i]));
  }

 private:
  double Locate(double y, size_t* i) const {
    const double x = std::clamp((y - y_lo_) / step_, 0.0, static_cast<double>(dr_.size() - 1));
    *i = std::min(static_cast<size_t>(x), dr_.size() - 2);
    return x - *i;
  }
  double y_lo_, step_;
  const std::vector<double>& dr_;
  std::vector<double> cumulative_;
};

/* Bisection for a root of f on [lo, hi] (f(lo), f(hi) of opposite signs), 60 halvings. */
template <class F>
double Bisect(const F& f, double lo, double hi) {
  const bool lo_negative = f(lo) <= 0.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((f(mid) <= 0.0) == lo_negative)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/* The root in [lo, hi] of `balance` that places the oscillation: `centred` (the value for an
   oscillation about the track centre) when balance vanishes there already (symmetric or flat
   Δr), else the bisected root; NaN without one. */
template <class F>
double OscillationCentre(const F& balance, double centred, double lo, double hi) {
  if (!(lo < hi)) return kNaN;
  centred = std::clamp(centred, lo, hi);
  if (std::abs(balance(centred)) < 1e-15) return centred;
  if ((balance(lo) <= 0.0) == (balance(hi) <= 0.0)) return kNaN;
  return Bisect(balance, lo, hi);
}

/* EN 15302 reference procedure (integration of the nonlinear kinematic equation, its Annex B):
   the wheelset rolling without slip obeys y'' = −Δr(y)/(2 e0 r0) along the track; between its
   turning points y1 and y2 = y1 + 2ŷ (∫ Δr dy = 0 over [y1, y2], the energy balance) the
   heading is ψ² = (F(y1) − F(y))/(e0 r0), so the wavelength is λ = 2 √(e0 r0) J with
   J = ∫ dy/√(F(y1) − F(y)), and the cone of the same wavelength (Klingel, λ = 2π √(e0 r0/tan γe))
   has tan γe = (π/J)², independent of e0 and r0. J by the midpoint rule in u, y = c + ŷ sin u,
   which removes the 1/√ end-point singularities. Returns 0 when Δr vanishes over the whole
   oscillation (no steering: infinite wavelength), NaN when no oscillation of that amplitude exists
   (also when Δr falls with y: negative conicity has no kinematic oscillation). */
double NonlinearIntegrationConicity(const SampledDeltaR& d, double amp, double* centre) {
  const auto balance = [&](double y1) { return d.Integral(y1 + 2.0 * amp) - d.Integral(y1); };
  const double y1 = OscillationCentre(balance, -amp, d.y_lo(), d.y_hi() - 2.0 * amp);
  *centre = y1 + amp;
  if (std::isnan(y1)) return kNaN;
  constexpr int kNodes = 4000;
  const double f1 = d.Integral(y1);
  double j = 0.0, largest = 0.0, smallest = 0.0;
  bool turns_back = false;
  for (int k = 0; k < kNodes; ++k) {
    const double u = kPi * ((k + 0.5) / kNodes - 0.5);
    const double q = f1 - d.Integral(*centre + amp * std::sin(u));  // (e0 r0) ψ²
    largest = std::max(largest, q);
    smallest = std::min(smallest, q);
    if (q <= 0.0)
      turns_back = true;
    else
      j += amp * std::cos(u) / std::sqrt(q);
  }
  // Δr ≡ 0 over the oscillation (1e-18 m²: far below any profile's Δr). A Δr that falls with y
  // (negative conicity: a hollow-worn tread) gives ψ² < 0 throughout: no oscillation, NaN below.
  if (largest < 1e-18 && smallest > -1e-18) return 0.0;
  if (turns_back) return kNaN;  // the heading vanishes inside: Δr not monotonic enough for this ŷ
  j *= kPi / kNodes;
  return (kPi / j) * (kPi / j);
}

/* Harmonic linearisation: the centre y0 makes the mean of Δr(y0 + ŷ sin t) zero, and
   tan γe = (1/(2ŷ)) (1/π) ∫₀^{2π} Δr(y0 + ŷ sin t) sin t dt (720-point midpoint rule). */
double HarmonicLinearisationConicity(const SampledDeltaR& d, double amp, double* centre) {
  constexpr int kQuad = 720;
  const auto mean = [&](double y0) {
    double m = 0.0;
    for (int k = 0; k < kQuad; ++k) m += d.Value(y0 + amp * std::sin(2.0 * kPi * (k + 0.5) / kQuad));
    return m / kQuad;
  };
  *centre = OscillationCentre(mean, 0.0, d.y_lo() + amp, d.y_hi() - amp);
  if (std::isnan(*centre)) return kNaN;
  double first = 0.0;  // (1/π) ∫ Δr sin t dt
  for (int k = 0; k < kQuad; ++k) {
    const double t = 2.0 * kPi * (k + 0.5) / kQuad;
    first += 2.0 * d.Value(*centre + amp * std::sin(t)) * std::sin(t) / kQuad;
  }
  return first / (2.0 * amp);
}

/* Linear regression (EN 15302 Annex C, informative): the least-squares line through Δr sampled
   uniformly over the oscillation of the reference procedure, [c − ŷ, c + ŷ]; tan γe = slope/2. */
double LinearRegressionConicity(const SampledDeltaR& d, double amp, double* centre) {
  double c = kNaN;
  NonlinearIntegrationConicity(d, amp, &c);
  *centre = c;
  if (std::isnan(c)) return kNaN;
  constexpr int kSamples = 2001;
  double sy = 0.0, sr = 0.0, syy = 0.0, syr = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double y = -amp + 2.0 * amp * k / (kSamples - 1);
    const double r = d.Value(c + y);
    sy += y;
    sr += r;
    syy += y * y;
    syr += y * r;
  }
  const double slope = (kSamples * syr - sy * sr) / (kSamples * syy - sy * sy);
  return 0.5 * slope;
}

}  // namespace

std::vector<double> CalcEquivalentConicity(const std::vector<double>& ys, const std::vector<double>& dr,
                                           const std::vector<double>& amplitudes, ConicityMethod method,
                                           std::vector<double>* centres) {
  FERRO_THROW_UNLESS(ys.size() == dr.size() && ys.size() >= 3, "conicity: expected matching y and dr, >= 3 points");
  const SampledDeltaR d(ys, dr);
  std::vector<double> out;
  if (centres) centres->clear();
  for (double amp : amplitudes) {
    double centre = kNaN, value = kNaN;
    if (amp > 0.0) {
      switch (method) {
        case ConicityMethod::kNonlinearIntegration: value = NonlinearIntegrationConicity(d, amp, &centre); break;
        case ConicityMethod::kHarmonicLinearisation: value = HarmonicLinearisationConicity(d, amp, &centre); break;
        case ConicityMethod::kLinearRegression: value = LinearRegressionConicity(d, amp, &centre); break;
      }
    }
    out.push_back(value);
    if (centres) centres->push_back(centre);
  }
  return out;
}

}  // namespace ferro::contact
