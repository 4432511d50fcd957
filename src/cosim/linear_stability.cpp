#include "cosim/linear_stability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "common/error.h"

namespace ferro::cosim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void DemandPositive(double v, const char* name) {
  FERRO_THROW_UNLESS(v > 0.0 && std::isfinite(v),
                     fmt::format("linear stability: {}: expected a number > 0, got {}", name, v));
}
void DemandNonNegative(double v, const char* name) {
  FERRO_THROW_UNLESS(v >= 0.0 && std::isfinite(v),
                     fmt::format("linear stability: {}: expected a number >= 0, got {}", name, v));
}

void Check(const WheelsetParameters& w) {
  DemandPositive(w.mass, "wheelset.mass");
  DemandPositive(w.yaw_inertia, "wheelset.yaw_inertia");
  DemandPositive(w.rolling_radius, "wheelset.rolling_radius");
  DemandPositive(w.contact_half_distance, "wheelset.contact_half_distance");
  DemandPositive(w.conicity, "wheelset.conicity");
  DemandPositive(w.f11, "wheelset.f11");
  DemandPositive(w.f22, "wheelset.f22");
}
void Check(const PrimarySuspension& p) {
  DemandNonNegative(p.k_y, "primary.k_y");
  DemandNonNegative(p.k_psi, "primary.k_psi");
  DemandNonNegative(p.c_y, "primary.c_y");
  DemandNonNegative(p.c_psi, "primary.c_psi");
}

/* Adds wheelset w's inertia and creep terms at DOFs (iy, ipsi). */
void AddWheelset(const WheelsetParameters& w, Eigen::Index iy, Eigen::Index ipsi, LinearSystem* s) {
  const double b = w.contact_half_distance;
  s->M(iy, iy) += w.mass;
  s->M(ipsi, ipsi) += w.yaw_inertia;
  // Lateral creep 2 f22 (ẏ/V − ψ); longitudinal creep yaw moment 2 f11 b (b ψ̇/V + λ_e y/r0).
  s->C1(iy, iy) += 2.0 * w.f22;
  s->K(iy, ipsi) += -2.0 * w.f22;
  s->C1(ipsi, ipsi) += 2.0 * w.f11 * b * b;
  s->K(ipsi, iy) += 2.0 * w.f11 * b * w.conicity / w.rolling_radius;
}

LinearSystem Zero(Eigen::Index n) {
  LinearSystem s;
  s.M = MatX::Zero(n, n);
  s.C0 = MatX::Zero(n, n);
  s.C1 = MatX::Zero(n, n);
  s.K = MatX::Zero(n, n);
  return s;
}

/* Adds ½ k (gᵀq)² to K (and the same with c to C0): a spring along the generalised direction g. */
void AddSpring(const Eigen::VectorXd& g, double k, double c, LinearSystem* s) {
  s->K += k * g * g.transpose();
  s->C0 += c * g * g.transpose();
}

double MaxRealPart(const LinearSystem& system, double speed) {
  return -CalcLinearModes(system, speed).front().decay_rate;
}

}  // namespace

double KlingelWavelength(double r0, double b, double conicity) {
  DemandPositive(r0, "rolling_radius");
  DemandPositive(b, "contact_half_distance");
  DemandPositive(conicity, "conicity");
  return 2.0 * std::numbers::pi * std::sqrt(r0 * b / conicity);
}

LinearSystem FreeWheelsetSystem(const WheelsetParameters& w) {
  return ConstrainedWheelsetSystem(w, PrimarySuspension{});
}

LinearSystem ConstrainedWheelsetSystem(const WheelsetParameters& w, const PrimarySuspension& p) {
  Check(w);
  Check(p);
  LinearSystem s = Zero(2);
  s.dofs = {"ws.y", "ws.psi"};
  AddWheelset(w, 0, 1, &s);
  s.K(0, 0) += p.k_y;
  s.K(1, 1) += p.k_psi;
  s.C0(0, 0) += p.c_y;
  s.C0(1, 1) += p.c_psi;
  return s;
}

LinearSystem BogieSystem(const BogieParameters& bp) {
  Check(bp.wheelset);
  Check(bp.primary);
  DemandPositive(bp.semi_wheelbase, "semi_wheelbase");
  DemandPositive(bp.frame_mass, "frame_mass");
  DemandPositive(bp.frame_yaw_inertia, "frame_yaw_inertia");
  DemandNonNegative(bp.secondary_k_y, "secondary_k_y");
  DemandNonNegative(bp.secondary_k_psi, "secondary_k_psi");
  DemandNonNegative(bp.secondary_c_y, "secondary_c_y");
  DemandNonNegative(bp.secondary_c_psi, "secondary_c_psi");
  constexpr Eigen::Index kYf = 4, kPsif = 5;
  LinearSystem s = Zero(6);
  s.dofs = {"ws1.y", "ws1.psi", "ws2.y", "ws2.psi", "frame.y", "frame.psi"};
  const double x[2] = {bp.semi_wheelbase, -bp.semi_wheelbase};
  for (int i = 0; i < 2; ++i) {
    const Eigen::Index iy = 2 * i, ipsi = 2 * i + 1;
    AddWheelset(bp.wheelset, iy, ipsi, &s);
    // Primary lateral: y_i − (y_f + x_i ψ_f); primary yaw: ψ_i − ψ_f.
    Eigen::VectorXd g = Eigen::VectorXd::Zero(6);
    g(iy) = 1.0;
    g(kYf) = -1.0;
    g(kPsif) = -x[i];
    AddSpring(g, bp.primary.k_y, bp.primary.c_y, &s);
    g.setZero();
    g(ipsi) = 1.0;
    g(kPsif) = -1.0;
    AddSpring(g, bp.primary.k_psi, bp.primary.c_psi, &s);
  }
  s.M(kYf, kYf) = bp.frame_mass;
  s.M(kPsif, kPsif) = bp.frame_yaw_inertia;
  s.K(kYf, kYf) += bp.secondary_k_y;
  s.K(kPsif, kPsif) += bp.secondary_k_psi;
  s.C0(kYf, kYf) += bp.secondary_c_y;
  s.C0(kPsif, kPsif) += bp.secondary_c_psi;
  return s;
}

std::vector<LinearMode> CalcLinearModes(const LinearSystem& system, double speed) {
  DemandPositive(speed, "speed");
  const Eigen::Index n = system.M.rows();
  FERRO_THROW_UNLESS(
      n > 0 && system.M.cols() == n && system.K.rows() == n && system.C0.rows() == n && system.C1.rows() == n,
      "linear stability: M, C0, C1 and K must be square and of equal size");
  // State x = [q, q̇]: ẋ = [[0, 1], [−M⁻¹K, −M⁻¹C(V)]] x.
  const Eigen::PartialPivLU<MatX> lu(system.M);
  MatX A = MatX::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -lu.solve(system.K);
  A.bottomRightCorner(n, n) = -lu.solve(system.C0 + system.C1 / speed);
  Eigen::EigenSolver<MatX> es(A, /*computeEigenvectors=*/false);
  FERRO_THROW_UNLESS(es.info() == Eigen::Success,
                     fmt::format("linear stability: the eigenvalue solver failed at V = {} m/s", speed));
  std::vector<LinearMode> modes;
  for (Eigen::Index k = 0; k < 2 * n; ++k) {
    const std::complex<double> s = es.eigenvalues()(k);
    if (s.imag() < 0.0) continue;  // one per conjugate pair
    LinearMode m;
    m.eigenvalue = s;
    m.frequency = s.imag() / (2.0 * std::numbers::pi);
    m.wavelength = m.frequency > 0.0 ? speed / m.frequency : kInf;
    m.decay_rate = -s.real();
    m.damping_ratio = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 0.0;
    modes.push_back(m);
  }
  std::sort(modes.begin(), modes.end(),
            [](const LinearMode& a, const LinearMode& b) { return a.decay_rate < b.decay_rate; });
  return modes;
}

LinearMode CalcHuntingMode(const LinearSystem& system, double speed) {
  for (const LinearMode& m : CalcLinearModes(system, speed)) {
    if (m.eigenvalue.imag() > 0.0) return m;
  }
  FERRO_THROW_UNLESS(false, fmt::format("linear stability: no oscillatory mode at V = {} m/s", speed));
  return {};
}

CriticalSpeedResult CalcLinearCriticalSpeed(const LinearSystem& system, double v_min, double v_max, double tol,
                                            int n_scan) {
  FERRO_THROW_UNLESS(v_min > 0.0 && v_max > v_min && tol > 0.0 && n_scan >= 2,
                     fmt::format("linear stability: critical speed search: expected 0 < v_min < v_max, tol > 0, "
                                 "n_scan >= 2; got v_min = {}, v_max = {}, tol = {}, n_scan = {}",
                                 v_min, v_max, tol, n_scan));
  CriticalSpeedResult r;
  auto finish = [&](double v) {
    const LinearMode m = CalcLinearModes(system, v).front();
    r.speed = v;
    r.frequency = m.frequency;
    r.wavelength = m.wavelength;
    return r;
  };
  if (MaxRealPart(system, v_min) > 0.0) {
    r.unstable_at_v_min = true;
    return finish(v_min);
  }
  double lo = v_min;
  for (int k = 1; k < n_scan; ++k) {
    const double v = v_min + (v_max - v_min) * k / (n_scan - 1);
    if (MaxRealPart(system, v) > 0.0) {
      double hi = v;
      while (hi - lo > tol) {
        const double mid = 0.5 * (lo + hi);
        (MaxRealPart(system, mid) > 0.0 ? hi : lo) = mid;
      }
      r.found = true;
      return finish(0.5 * (lo + hi));
    }
    lo = v;
  }
  return finish(v_max);
}

Eigen::Matrix<double, 5, 1> ConstrainedWheelsetQuartic(const WheelsetParameters& w, const PrimarySuspension& p,
                                                       double speed) {
  Check(w);
  Check(p);
  DemandPositive(speed, "speed");
  const double b = w.contact_half_distance;
  // (m s² + A s + k_y)(I s² + B s + k_ψ) + a00.
  const double m = w.mass, I = w.yaw_inertia;
  const double A = p.c_y + 2.0 * w.f22 / speed;
  const double B = p.c_psi + 2.0 * w.f11 * b * b / speed;
  const double a00 = 4.0 * w.f11 * w.f22 * b * w.conicity / w.rolling_radius;
  Eigen::Matrix<double, 5, 1> a;
  a << m * I, m * B + I * A, m * p.k_psi + A * B + I * p.k_y, A * p.k_psi + B * p.k_y, p.k_y * p.k_psi + a00;
  return a;
}

double ConstrainedWheelsetHurwitz(const WheelsetParameters& w, const PrimarySuspension& p, double speed) {
  const auto a = ConstrainedWheelsetQuartic(w, p, speed);
  return a(1) * a(2) * a(3) - a(0) * a(3) * a(3) - a(1) * a(1) * a(4);
}

double ConstrainedWheelsetCriticalSpeedClosedForm(const WheelsetParameters& w, const PrimarySuspension& p) {
  Check(w);
  Check(p);
  FERRO_THROW_UNLESS(p.c_y == 0.0 && p.c_psi == 0.0,
                     fmt::format("linear stability: the closed form has no dampers; expected c_y = c_psi = 0, got "
                                 "{} and {}",
                                 p.c_y, p.c_psi));
  DemandPositive(p.k_y, "primary.k_y");
  DemandPositive(p.k_psi, "primary.k_psi");
  const double m = w.mass, I = w.yaw_inertia, b = w.contact_half_distance;
  const double alpha = 2.0 * (m * w.f11 * b * b + I * w.f22);
  const double beta = 2.0 * (w.f22 * p.k_psi + w.f11 * b * b * p.k_y);
  const double B = 4.0 * w.f11 * w.f22 * b * b;
  const double A0 = m * p.k_psi + I * p.k_y;
  const double a0 = p.k_y * p.k_psi + 4.0 * w.f11 * w.f22 * b * w.conicity / w.rolling_radius;
  const double den = m * I * beta * beta + alpha * alpha * a0 - alpha * beta * A0;
  if (den <= 0.0) return kInf;
  return std::sqrt(alpha * beta * B / den);
}

}  // namespace ferro::cosim
