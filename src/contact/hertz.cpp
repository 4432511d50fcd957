#include "contact/hertz.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_2.hpp>
#include <fmt/format.h>

#include "common/error.h"

namespace ferro::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

/* The complete elliptic integrals in double precision: Boost's default policy promotes double
   to long double (x87 arithmetic), which made them the costliest part of a Hertz ellipse (the
   eccentricity's secant iterations evaluate them ~10 times per contact, every right-hand side).
   Double precision keeps them to a few ulp (docs/performance.md, "Rigid track"). */
using DoublePolicy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
double EllipticK(double e) { return boost::math::ellint_1(e, DoublePolicy()); }
double EllipticE(double e) { return boost::math::ellint_2(e, DoublePolicy()); }

/* B′/A′ as a function of e, and (K − E)/e² computed without cancellation for small e. */
void RatioOf(double e, double* ratio, double* k_minus_e_over_e2, double* K) {
  if (e < 1e-4) {
    const double e2 = e * e;
    *K = 0.5 * kPi * (1.0 + e2 / 4.0);
    *k_minus_e_over_e2 = 0.25 * kPi * (1.0 + 3.0 * e2 / 8.0);
    // Series of the definitions: ratio = 1 + 3e²/4 + O(e⁴).
    *ratio = 1.0 + 0.75 * e2;
    return;
  }
  const double Kv = EllipticK(e), Ev = EllipticE(e);
  *K = Kv;
  *k_minus_e_over_e2 = (Kv - Ev) / (e * e);
  *ratio = (Ev / (1.0 - e * e) - Kv) / (Kv - Ev);
}

/* u = ln t, t = 1 − e², solving f(u) = ln r(t) − target = 0 (r decreases with t) by the secant
   method safeguarded with a bracket, from u0 and a second point du from it. */
double SolveLogT(double target, double u0, double du) {
  const auto f = [&](double u) {
    const double t = std::exp(u);
    double r = 0.0, km = 0.0, K = 0.0;
    RatioOf(std::sqrt(std::max(0.0, 1.0 - t)), &r, &km, &K);
    return std::log(r) - target;
  };
  double lo = std::log(1e-16), hi = 0.0;  // f(lo) > 0 > f(hi)
  u0 = std::clamp(u0, lo + 1e-3, -1e-12);
  double f0 = f(u0);
  (f0 > 0 ? lo : hi) = u0;
  double u1 = u0 + (f0 > 0 ? du : -du);
  u1 = std::clamp(u1, lo, hi);
  double f1 = f(u1);
  for (int it = 0; it < 100; ++it) {
    (f1 > 0 ? lo : hi) = u1;
    if (std::abs(f1) < 1e-15 || hi - lo < 1e-15) break;
    double u2 = f1 != f0 ? u1 - f1 * (u1 - u0) / (f1 - f0) : 0.5 * (lo + hi);
    if (!(u2 > lo && u2 < hi)) u2 = 0.5 * (lo + hi);
    u0 = u1;
    f0 = f1;
    u1 = u2;
    f1 = f(u1);
  }
  return u1;
}

/* Start values of SolveLogT: u at ln r = k/kSteps, k = 0 … kSize − 1 (r up to e^16 ≈ 9·10⁶),
   solved once from Greenwood's b/a ≈ (A/B)^{2/3}; linear between them the start is within
   ~1e-5 of the root, and the secant then needs two or three iterations instead of six to
   eight (each a pair of elliptic integrals). A fixed array, built on first use (thread-safe
   static initialisation, no heap). */
constexpr int kStartSteps = 128;
constexpr int kStartSize = 16 * kStartSteps + 1;
const std::array<double, kStartSize>& StartTable() {
  static const std::array<double, kStartSize> table = [] {
    std::array<double, kStartSize> u{};
    u[0] = 0.0;
    for (int k = 1; k < kStartSize; ++k) {
      const double target = static_cast<double>(k) / kStartSteps;
      u[static_cast<size_t>(k)] = SolveLogT(target, -4.0 / 3.0 * target, 0.01);
    }
    return u;
  }();
  return table;
}

}  // namespace

double HertzEccentricity(double ratio) {
  FERRO_THROW_UNLESS(std::isfinite(ratio) && ratio >= 1.0, fmt::format("expected B/A >= 1, got {}", ratio));
  if (ratio - 1.0 < 1e-12) return 0.0;
  if (ratio - 1.0 < 1e-8) return std::sqrt((ratio - 1.0) / 0.75);
  const double target = std::log(ratio);
  const double x = target * kStartSteps;
  double u = 0.0;
  if (x < kStartSize - 1) {
    const auto& table = StartTable();
    const int k = static_cast<int>(x);
    const double w = x - k;
    u = SolveLogT(target, (1.0 - w) * table[static_cast<size_t>(k)] + w * table[static_cast<size_t>(k) + 1], 1e-5);
  } else {
    u = SolveLogT(target, -4.0 / 3.0 * target, 0.01);
  }
  return std::sqrt(std::max(0.0, 1.0 - std::exp(u)));
}

void HertzMn(double theta, double* m, double* n) {
  const double c = std::cos(theta);
  const double ratio = (1.0 + c) / std::max(1e-300, 1.0 - c);  // B/A with cos θ = (B − A)/(A + B)
  const double e = HertzEccentricity(ratio);
  const double Ev = e < 1e-4 ? 0.5 * kPi * (1.0 - e * e / 4.0) : EllipticE(e);
  *m = std::cbrt(2.0 * Ev / (kPi * (1.0 - e * e)));
  *n = *m * std::sqrt(1.0 - e * e);
}

HertzEllipse CalcHertzEllipse(double A, double B, double E_star) {
  FERRO_THROW_UNLESS(E_star > 0.0, "E* must be > 0");
  HertzEllipse h;
  if (!(A > kMinRelativeCurvature)) {
    A = kMinRelativeCurvature;
    h.clamped = true;
  }
  if (!(B > kMinRelativeCurvature)) {
    B = kMinRelativeCurvature;
    h.clamped = true;
  }
  h.A = A;
  h.B = B;
  const bool x_major = A <= B;
  const double Ap = std::min(A, B), Bp = std::max(A, B);
  h.e = HertzEccentricity(Bp / Ap);
  double ratio = 0.0, km = 0.0, K = 0.0;
  RatioOf(h.e, &ratio, &km, &K);
  const double a1 = std::cbrt(3.0 * km / (2.0 * kPi * Ap * E_star));  // major per N^{1/3}
  const double b1 = a1 * std::sqrt(1.0 - h.e * h.e);
  // δ = 3 N K / (2π a E*) = c N^{2/3} → N = (δ/c)^{3/2}.
  const double c = 3.0 * K / (2.0 * kPi * a1 * E_star);
  h.stiffness = std::pow(c, -1.5);
  const double Ev = h.e < 1e-4 ? 0.5 * kPi * (1.0 - h.e * h.e / 4.0) : EllipticE(h.e);
  h.m = std::cbrt(2.0 * Ev / (kPi * (1.0 - h.e * h.e)));
  h.n = h.m * std::sqrt(1.0 - h.e * h.e);
  h.a_per_load = x_major ? a1 : b1;
  h.b_per_load = x_major ? b1 : a1;
  return h;
}

double EffectiveLateralCurvature(double B_local, double depth, double zone_half_width, double zone_resolution) {
  if (!(zone_half_width > 0.0) || !(depth > 0.0)) return B_local;
  const double u0 = zone_half_width + 0.25 * zone_resolution;
  const double B_zone = depth / (u0 * u0);
  const double B_pos = std::max(B_local, 0.0);
  if (B_local > kMinRelativeCurvature && B_zone <= kSecantOnset * B_local) return B_local;
  return std::max(B_zone - (kSecantOnset - 1.0) * B_pos, B_local);
}

void HertzEllipse::SemiAxes(double N, double* a, double* b) const {
  const double s = std::cbrt(std::max(0.0, N));
  *a = a_per_load * s;
  *b = b_per_load * s;
}

double EffectiveModulus(const ElasticMaterial& w, const ElasticMaterial& r) {
  FERRO_THROW_UNLESS(w.youngs_modulus > 0.0 && r.youngs_modulus > 0.0, "Young's moduli must be > 0");
  return 1.0 / ((1.0 - w.poisson_ratio * w.poisson_ratio) / w.youngs_modulus +
                (1.0 - r.poisson_ratio * r.poisson_ratio) / r.youngs_modulus);
}

double HysteresisFactor(NormalDampingLaw law, double e) {
  FERRO_THROW_UNLESS(e > 0.0 && e <= 1.0, fmt::format("restitution must be in (0, 1], got {}", e));
  switch (law) {
    case NormalDampingLaw::kLankaraniNikravesh: return 0.75 * (1.0 - e * e);
    case NormalDampingLaw::kHuntCrossley: return 1.5 * (1.0 - e);
    case NormalDampingLaw::kFlores: return 8.0 * (1.0 - e) / (5.0 * e);
    case NormalDampingLaw::kGonthier: return (1.0 - e * e) / e;
    default: return 0.0;
  }
}

double NormalForce(double K_H, double delta, double delta_dot, double impact_velocity, const NormalForceParameters& p) {
  if (delta <= 0.0) return 0.0;
  const double v0 = std::max(std::abs(impact_velocity), p.min_impact_velocity);
  const double f = K_H * delta * std::sqrt(delta) * (1.0 + HysteresisFactor(p.law, p.restitution) * delta_dot / v0);
  return std::max(0.0, f);
}

}  // namespace ferro::contact
