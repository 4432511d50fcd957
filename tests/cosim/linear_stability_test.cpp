// Independent linear references for hunting (src/cosim/linear_stability.h): Klingel's wavelength
// against hand values, the free wheelset's eigenvalues against a closed form and against
// Klingel at low speed, the constrained wheelset's critical speed against the Routh–Hurwitz
// closed form, the bogie on a rigidly held frame against the constrained wheelset, the linear
// critical speeds of the Manchester and Alfa Pendular-class bogies (printed), and the exact
// linear response analysed by hunting_analysis against the eigenvalue it came from.

#include "cosim/linear_stability.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "../common/tolerance.h"
#include "common/error.h"
#include "contact/creep.h"
#include "contact/hertz.h"
#include "cosim/hunting_analysis.h"

namespace ferro::cosim {
namespace {

using ferro::test::TolScale;
constexpr double kPi = std::numbers::pi;

/* Manchester vehicle 1 wheelset [Iwnicki 1998] (docs/vehicles.md §2) on a new tread: Kalker's f11, f22 for the
   Hertz ellipse of a 0.46 m wheel (conical tread, flat across) on the R300 rail crown under
   the static wheel load (32 000 + 2·2615 + 4·1813 kg over 8 wheels), E = 210 GPa, ν = 0.28. */
WheelsetParameters ManchesterWheelset(double conicity = 0.2) {
  WheelsetParameters w;
  const double N = (32000.0 + 2 * 2615.0 + 4 * 1813.0) * 9.81 / 8.0;
  const contact::ElasticMaterial steel{210e9, 0.28};
  const double E_star = contact::EffectiveModulus(steel, steel);
  const contact::HertzEllipse e = contact::CalcHertzEllipse(0.5 / 0.46, 0.5 / 0.300, E_star);
  double a = 0, b = 0;
  e.SemiAxes(N, &a, &b);
  const contact::KalkerCoefficients c = contact::CalcKalkerCoefficients(a / b, 0.28);
  const double G = steel.shear_modulus();
  w.f11 = G * a * b * c.c11;
  w.f22 = G * a * b * c.c22;
  w.conicity = conicity;
  return w;
}

/* Manchester primary per wheelset: 2 axleboxes × (k_x = 31.391 MN/m at d = 1.0 m, k_y = 3.884 MN/m). */
PrimarySuspension ManchesterPrimary() {
  PrimarySuspension p;
  p.k_y = 2 * 3.884e6;
  p.k_psi = 2 * 31.391e6 * 1.0 * 1.0;
  return p;
}

TEST(KlingelWavelength, MatchesHandValues) {
  // r0 = 0.46 m, b = 0.75 m: λ = 0.2 → 2π √1.725 = 2π · 1.3133925 = 8.252289 m;
  // λ = 0.05 → 2π √6.9 = 2π · 2.6267851 = 16.504578 m (hand, 7 digits: tolerance 1e-6 m).
  constexpr double kHandTol = 1e-6;
  EXPECT_NEAR(KlingelWavelength(0.46, 0.75, 0.2), 8.252289, kHandTol * TolScale());
  EXPECT_NEAR(KlingelWavelength(0.46, 0.75, 0.05), 16.504578, kHandTol * TolScale());
  EXPECT_THROW(KlingelWavelength(0.46, 0.75, 0.0), ferro::Error);
}

// With f22/m = f11 b²/I (=: a) the free wheelset's quartic factors:
//   (s² + a s/V)² + a d = 0,  d = 2 f11 b λ_e/(I r0)  ⇒  s = [−a/V ± √(a²/V² ∓ 4i √(a d))]/2.
// EigenSolver on the 4×4 state matrix must find these four roots (relative 1e-9: the state
// matrix's entries span a/V ~ 1e4 to a d ~ 1e7, a condition of ~1e6 on eps).
TEST(FreeWheelset, EigenvaluesMatchTheClosedFormOfTheSymmetricCase) {
  WheelsetParameters w = ManchesterWheelset();
  const double b = w.contact_half_distance;
  w.yaw_inertia = w.mass * b * b * w.f11 / w.f22;  // makes f22/m = f11 b²/I
  const LinearSystem sys = FreeWheelsetSystem(w);
  for (double V : {2.0, 20.0, 60.0}) {
    const double a = 2 * w.f22 / w.mass;
    const double d = 2 * w.f11 * b * w.conicity / (w.yaw_inertia * w.rolling_radius);
    const std::complex<double> X = a / V, q = std::sqrt(a * d), I(0, 1);
    std::vector<std::complex<double>> roots;
    for (double sg : {1.0, -1.0}) {
      const std::complex<double> r = std::sqrt(X * X - sg * 4.0 * I * q);
      roots.push_back(0.5 * (-X + r));
      roots.push_back(0.5 * (-X - r));
    }
    const std::vector<LinearMode> modes = CalcLinearModes(sys, V);
    ASSERT_EQ(modes.size(), 2u);  // two conjugate pairs, one listed each
    for (const LinearMode& m : modes) {
      double best = 1e300;
      for (const auto& r : roots) best = std::min(best, std::abs(m.eigenvalue - r) / std::abs(r));
      EXPECT_LT(best, 1e-9 * TolScale()) << "V = " << V << ", s = " << m.eigenvalue;
    }
  }
}

// At low speed the hunting wavelength tends to Klingel's, the frequency to V/λ_w, and the free
// wheelset is (weakly) unstable with Re s ∝ V³ (Wickens). The correction to λ_w is of relative
// order (ω m V/(2 f22))² ≈ 6e-9 at 1 m/s (measured 1.2e-8); the required tolerance 1e-3 is
// kept, and the check prints the true error.
constexpr double kKlingelRelTol = 1e-3;
// Re s(2V)/Re s(V) → 2³ = 8; the next term is of relative order V²: 1 % of 8 is ample.
constexpr double kCubicRatioTol = 0.08;
TEST(FreeWheelset, LowSpeedWavelengthIsKlingels) {
  const WheelsetParameters w = ManchesterWheelset();
  const LinearSystem sys = FreeWheelsetSystem(w);
  const double klingel = KlingelWavelength(w.rolling_radius, w.contact_half_distance, w.conicity);
  const LinearMode m1 = CalcHuntingMode(sys, 1.0);
  const LinearMode m2 = CalcHuntingMode(sys, 2.0);
  std::printf("free wheelset f11 = %.4g N, f22 = %.4g N; V = 1 m/s: λ = %.9f m (Klingel %.9f), rel. error %.2e\n",
              w.f11, w.f22, m1.wavelength, klingel, m1.wavelength / klingel - 1.0);
  EXPECT_NEAR(m1.wavelength / klingel, 1.0, kKlingelRelTol * TolScale());
  EXPECT_NEAR(m1.frequency, 1.0 / klingel, kKlingelRelTol / klingel * TolScale());
  EXPECT_LT(m1.decay_rate, 0.0);  // unstable at every speed
  EXPECT_NEAR(m2.decay_rate / m1.decay_rate, 8.0, kCubicRatioTol * TolScale());
  // And at a running speed the free wheelset is still unstable.
  EXPECT_LT(CalcHuntingMode(sys, 40.0).decay_rate, 0.0);
}

/* A soft primary (k_y = 1 MN/m, k_ψ = 5 MN m/rad) for which the wheelset on a frame moving
   straight has a critical speed below 200 m/s at every conicity tested. */
PrimarySuspension SoftPrimary() {
  PrimarySuspension p;
  p.k_y = 1e6;
  p.k_psi = 5e6;
  return p;
}

// Constrained wheelset: V_c by eigenvalue bisection vs the closed form of the Routh–Hurwitz
// boundary Δ3 = 0, and Δ3 changes sign there. At the boundary the quartic has the root s = iω
// with ω² = a1/a3 (Hurwitz), which must be the frequency found.
TEST(ConstrainedWheelset, CriticalSpeedMatchesRouthHurwitz) {
  for (double conicity : {0.05, 0.2, 0.4}) {
    const WheelsetParameters w = ManchesterWheelset(conicity);
    const PrimarySuspension p = SoftPrimary();
    const double vc_closed = ConstrainedWheelsetCriticalSpeedClosedForm(w, p);
    ASSERT_TRUE(std::isfinite(vc_closed));
    const CriticalSpeedResult r = CalcLinearCriticalSpeed(ConstrainedWheelsetSystem(w, p), 1.0, 3 * vc_closed, 1e-6);
    ASSERT_TRUE(r.found);
    std::printf(
        "constrained wheelset λ_e = %.2f: V_c = %.6f m/s (%.2f km/h) eigen, %.6f m/s Routh–Hurwitz, "
        "f = %.4f Hz\n",
        conicity, r.speed, 3.6 * r.speed, vc_closed, r.frequency);
    // Bisection to 1e-6 m/s: the two agree to that (relative 1e-7 on ~50 m/s).
    EXPECT_NEAR(r.speed, vc_closed, 2e-6 * TolScale());
    EXPECT_GT(ConstrainedWheelsetHurwitz(w, p, 0.99 * vc_closed), 0.0);
    EXPECT_LT(ConstrainedWheelsetHurwitz(w, p, 1.01 * vc_closed), 0.0);
    const auto a = ConstrainedWheelsetQuartic(w, p, vc_closed);
    const double f_hurwitz = std::sqrt(a(3) / a(1)) / (2 * kPi);
    EXPECT_NEAR(r.frequency, f_hurwitz, 1e-6 * f_hurwitz * TolScale());
  }
}

// With the stiff Manchester primary (k_ψ = 62.8 MN m/rad) the Routh–Hurwitz denominator is
// negative: the wheelset on a frame moving straight is stable at every speed, and the
// eigenvalue scan must agree (no crossing up to 300 m/s).
TEST(ConstrainedWheelset, StiffManchesterPrimaryIsStableAtEverySpeed) {
  const WheelsetParameters w = ManchesterWheelset();
  const PrimarySuspension p = ManchesterPrimary();
  EXPECT_TRUE(std::isinf(ConstrainedWheelsetCriticalSpeedClosedForm(w, p)));
  const CriticalSpeedResult r = CalcLinearCriticalSpeed(ConstrainedWheelsetSystem(w, p), 1.0, 300.0);
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.unstable_at_v_min);
  EXPECT_GT(ConstrainedWheelsetHurwitz(w, p, 300.0), 0.0);
}

// With dampers there is no closed form, but the Hurwitz determinant still marks the boundary.
TEST(ConstrainedWheelset, DampedCriticalSpeedIsWhereHurwitzChangesSign) {
  const WheelsetParameters w = ManchesterWheelset();
  PrimarySuspension p = SoftPrimary();
  p.c_y = 2 * 2e3;  // Manchester primary c_y per axlebox 2 kN s/m
  const CriticalSpeedResult r = CalcLinearCriticalSpeed(ConstrainedWheelsetSystem(w, p), 1.0, 300.0, 1e-6);
  ASSERT_TRUE(r.found);
  EXPECT_GT(ConstrainedWheelsetHurwitz(w, p, r.speed * (1 - 1e-5)), 0.0);
  EXPECT_LT(ConstrainedWheelsetHurwitz(w, p, r.speed * (1 + 1e-5)), 0.0);
  EXPECT_THROW(ConstrainedWheelsetCriticalSpeedClosedForm(w, p), ferro::Error);
}

// A bogie whose frame is held by a very stiff, well-damped secondary to an immovable carbody
// (frame modes at 31.6 rad/s, ζ = 0.5, frame motion ~1e-8 of the wheelsets') is two
// constrained wheelsets: the same critical speed to the bisection tolerance plus that 1e-8.
TEST(Bogie, RigidlyHeldFrameGivesTheConstrainedWheelset) {
  BogieParameters bp;
  bp.wheelset = ManchesterWheelset();
  bp.primary = SoftPrimary();
  bp.frame_mass = 1e12;
  bp.frame_yaw_inertia = 1e12;
  bp.secondary_k_y = bp.secondary_k_psi = 1e15;
  bp.secondary_c_y = bp.secondary_c_psi = 2 * 0.5 * std::sqrt(1e15 * 1e12);
  const double vc = ConstrainedWheelsetCriticalSpeedClosedForm(bp.wheelset, bp.primary);
  const CriticalSpeedResult r = CalcLinearCriticalSpeed(BogieSystem(bp), 1.0, 3 * vc, 1e-6);
  ASSERT_TRUE(r.found);
  // Relative: the bisection's 1e-6 m/s on V_c (≤ 1e-7 of it) plus the frame's 1e-8, with margin.
  constexpr double kHeldFrameRelTol = 1e-5;
  EXPECT_NEAR(r.speed, vc, kHeldFrameRelTol * vc * TolScale());
}

/* The Manchester vehicle 1 bogie [Iwnicki 1998] (docs/vehicles.md §2) on a fixed carbody, all
   per-element values summed over the bogie: primary per wheelset k_y = 2 ky, k_ψ = 2 kx d²,
   c_y = 2 cy, c_ψ = 2 cx d² (d = 1.0 m); secondary lateral 2 × 160 kN/m, yaw 2 (10.5e3 +
   kx d²) N m/rad with kx = 160 kN/m at d = 1.0 m, lateral damping 2 × 32 kN s/m. */
BogieParameters ManchesterBogie(double conicity) {
  BogieParameters bp;
  bp.wheelset = ManchesterWheelset(conicity);
  bp.primary = ManchesterPrimary();
  bp.primary.c_y = 2 * 2e3;
  bp.primary.c_psi = 2 * 15e3 * 1.0 * 1.0;
  bp.secondary_k_y = 2 * 160e3;
  bp.secondary_k_psi = 2 * (10.5e3 + 160e3 * 1.0 * 1.0);
  bp.secondary_c_y = 2 * 32e3;
  return bp;
}

// The Manchester bogie: its wheelsets alone on a frame moving straight never hunt (the stiff
// primary, previous test), but the bogie frame's own yaw and lateral freedom gives a finite
// critical speed (the classical bogie hunting); just above it the least-damped mode grows, just
// below it decays. Numbers printed for docs/validation.md; no published value to compare with
// (the benchmark's published results were not available to us, docs/references.md).
TEST(Bogie, ManchesterBogieHuntsWhileItsWheelsetOnAFixedFrameDoesNot) {
  // S1002/60E1 1:40 (EN 15302, `ferro conicity examples/manchester-vehicle1/contact.yaml`) at
  // ŷ = 3, 2, 1.5 and 1.2 mm; the last two are the conicities of the limit cycles the stability
  // diagram finds at 280 and 260 km/h (1.53 and 1.20 mm; docs/validation.md).
  for (double conicity : {0.180, 0.226, 0.273, 0.320}) {
    const BogieParameters bp = ManchesterBogie(conicity);
    const CriticalSpeedResult r = CalcLinearCriticalSpeed(BogieSystem(bp), 1.0, 200.0, 1e-4);
    std::printf("Manchester bogie, λ_e = %.3f: V_c = %.3f m/s (%.1f km/h), f = %.3f Hz, λ = %.2f m\n", conicity,
                r.speed, 3.6 * r.speed, r.frequency, r.wavelength);
    ASSERT_TRUE(r.found);
    EXPECT_TRUE(std::isinf(ConstrainedWheelsetCriticalSpeedClosedForm(bp.wheelset, ManchesterPrimary())));
    EXPECT_LT(CalcLinearModes(BogieSystem(bp), r.speed * 1.01).front().decay_rate, 0.0);
    EXPECT_GT(CalcLinearModes(BogieSystem(bp), r.speed * 0.99).front().decay_rate, 0.0);
  }
}

/* The Alfa Pendular-class trailer bogie of examples/alfa-pendular (docs/vehicles.md), linearised:
   wheelset 1400 kg, I_z 700 kg m², r0 = 0.445 m, wheel load 45 960 g/8; primary per axlebox
   kx = 2 × 9.90e6 (traction rods) + 2 × 0.12e6 (coils) N/m at d = 1.0 m, ky = 3.24e6 N/m; frame
   3200 kg, I_z 3900 kg m², semi-wheelbase 1.35 m; secondary 4 coils kx = ky = 0.11e6 N/m at
   (±0.25, ±1.0) m, transversal dampers 2 × 30 kN s/m, anti-yaw dampers 2 × 4e5 N s/m at
   y = ±1.4 m below their blow-off (linear: c_ψ = 2 c y²). */
BogieParameters AlfaPendularBogie(double conicity, bool yaw_dampers) {
  BogieParameters bp;
  bp.wheelset = ManchesterWheelset(conicity);  // f11, f22 recomputed below for this wheelset
  bp.wheelset.mass = 1400.0;
  bp.wheelset.yaw_inertia = 700.0;
  bp.wheelset.rolling_radius = 0.445;
  const double N = 45960.0 * 9.81 / 8.0;
  const contact::ElasticMaterial steel{210e9, 0.28};
  const contact::HertzEllipse e =
      contact::CalcHertzEllipse(0.5 / 0.445, 0.5 / 0.300, contact::EffectiveModulus(steel, steel));
  double a = 0, b = 0;
  e.SemiAxes(N, &a, &b);
  const contact::KalkerCoefficients c = contact::CalcKalkerCoefficients(a / b, 0.28);
  bp.wheelset.f11 = steel.shear_modulus() * a * b * c.c11;
  bp.wheelset.f22 = steel.shear_modulus() * a * b * c.c22;
  bp.primary.k_y = 2 * 3.24e6;
  bp.primary.k_psi = 2 * (2 * 9.90e6 + 2 * 0.12e6) * 1.0 * 1.0;
  bp.semi_wheelbase = 1.35;
  bp.frame_mass = 3200.0;
  bp.frame_yaw_inertia = 3900.0;
  bp.secondary_k_y = 4 * 0.11e6;
  bp.secondary_k_psi = 4 * 0.11e6 * (1.0 * 1.0 + 0.25 * 0.25);
  bp.secondary_c_y = 2 * 30e3;
  bp.secondary_c_psi = yaw_dampers ? 2 * 4e5 * 1.4 * 1.4 : 0.0;
  return bp;
}

// The paper's conclusion (§9) in the linear reference: at 90 km/h the Alfa Pendular-class bogie's
// hunting decays, and its critical speed lies above 90 km/h, with and without the anti-yaw
// dampers. σ and f at 25 m/s are printed: the nonlinear demonstration (carbody free, real
// contact) is compared with them in docs/validation.md.
TEST(Bogie, AlfaPendularBogieIsStableAt90KmH) {
  for (bool dampers : {true, false}) {
    const BogieParameters bp = AlfaPendularBogie(0.226, dampers);
    const LinearMode h = CalcHuntingMode(BogieSystem(bp), 25.0);
    const CriticalSpeedResult r = CalcLinearCriticalSpeed(BogieSystem(bp), 1.0, 300.0, 1e-4);
    std::printf(
        "Alfa Pendular bogie (%s anti-yaw dampers), λ_e = 0.226: at 25 m/s σ = %.3f 1/s, f = %.3f Hz, "
        "λ = %.2f m; V_c = %.2f m/s (%.1f km/h)%s\n",
        dampers ? "with" : "without", h.decay_rate, h.frequency, h.wavelength, r.speed, 3.6 * r.speed,
        r.found ? "" : " (none found)");
    EXPECT_GT(h.decay_rate, 0.0);
    EXPECT_GT(r.speed, 25.0);
    EXPECT_FALSE(r.unstable_at_v_min);
  }
}

/* The exact free response y(t) of a linear system from q(0) = (y0, 0, …), q̇(0) = 0, by modal
   superposition x(t) = Σ v_k e^{s_k t} (V⁻¹ x0)_k, sampled every dt on [0, duration]. */
std::vector<double> FreeResponse(const LinearSystem& sys, double speed, double y0, double dt, double duration,
                                 std::vector<double>* t) {
  const Eigen::Index n = sys.M.rows();
  MatX A = MatX::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -sys.M.lu().solve(sys.K);
  A.bottomRightCorner(n, n) = -sys.M.lu().solve(sys.C0 + sys.C1 / speed);
  Eigen::EigenSolver<MatX> es(A);
  const Eigen::MatrixXcd V = es.eigenvectors();
  Eigen::VectorXcd x0 = Eigen::VectorXcd::Zero(2 * n);
  x0(0) = y0;
  const Eigen::VectorXcd c = V.partialPivLu().solve(x0);
  std::vector<double> y;
  for (int i = 0; i <= static_cast<int>(std::lround(duration / dt)); ++i) {
    const double ti = i * dt;
    std::complex<double> yi = 0;
    for (Eigen::Index k = 0; k < 2 * n; ++k) yi += V(0, k) * std::exp(es.eigenvalues()(k) * ti) * c(k);
    t->push_back(ti);
    y.push_back(yi.real());
  }
  return y;
}

// The two halves of the hunting check against each other: the exact response of the linear
// constrained wheelset (below V_c: decaying) and of the free wheelset (growing), analysed by
// hunting_analysis as a `ferro run` time series would be, give the least-damped eigenvalue's
// σ and f. The faster modes have died out after the 1 s skip (their σ is > 10× larger), so the
// record is one damped sinusoid to ~1e-6: σ to 1e-4, f to 1e-5 relative.
constexpr double kEigenRateRelTol = 1e-4;
constexpr double kEigenFrequencyRelTol = 1e-5;
TEST(LinearStability, HuntingAnalysisOfTheLinearResponseGivesTheEigenvalue) {
  const WheelsetParameters w = ManchesterWheelset();
  const LinearSystem constrained = ConstrainedWheelsetSystem(w, SoftPrimary());
  const double vc = ConstrainedWheelsetCriticalSpeedClosedForm(w, SoftPrimary());
  struct Case {
    const LinearSystem* sys;
    double speed;
    HuntingVerdict verdict;
  };
  const LinearSystem free_ws = FreeWheelsetSystem(w);
  for (const Case& c :
       {Case{&constrained, 0.8 * vc, HuntingVerdict::kDecaying}, Case{&free_ws, 10.0, HuntingVerdict::kGrowing}}) {
    std::vector<double> t;
    const std::vector<double> y = FreeResponse(*c.sys, c.speed, 2e-3, 1e-3, 8.0, &t);
    HuntingAnalysisOptions o;
    o.speed = c.speed;
    const HuntingMetrics m = AnalyseHunting(t, y, o);
    const std::vector<LinearMode> modes = CalcLinearModes(*c.sys, c.speed);
    const LinearMode& h = modes.front();
    ASSERT_GT(modes.size(), 1u);
    ASSERT_GT(std::abs(modes[1].decay_rate), 10 * std::abs(h.decay_rate));  // the premise above
    std::printf("V = %.2f m/s: eigen σ = %.6f 1/s, f = %.6f Hz; hunting analysis σ = %.6f, f = %.6f (%s)\n", c.speed,
                h.decay_rate, h.frequency, m.decay_rate, m.frequency, ToString(m.verdict));
    EXPECT_EQ(m.verdict, c.verdict);
    EXPECT_NEAR(m.decay_rate, h.decay_rate, kEigenRateRelTol * std::abs(h.decay_rate) * TolScale());
    EXPECT_NEAR(m.frequency, h.frequency, kEigenFrequencyRelTol * h.frequency * TolScale());
    EXPECT_NEAR(m.wavelength, h.wavelength, kEigenFrequencyRelTol * h.wavelength * TolScale());
  }
}

TEST(LinearStability, BadParametersAreRejectedByName) {
  WheelsetParameters w = ManchesterWheelset();
  w.f22 = -1.0;
  try {
    FreeWheelsetSystem(w);
    FAIL() << "expected ferro::Error";
  } catch (const ferro::Error& e) {
    EXPECT_NE(std::string(e.what()).find("wheelset.f22: expected a number > 0, got -1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CalcLinearModes(FreeWheelsetSystem(ManchesterWheelset()), 0.0), ferro::Error);
  EXPECT_THROW(CalcLinearCriticalSpeed(FreeWheelsetSystem(ManchesterWheelset()), 10.0, 5.0), ferro::Error);
}

}  // namespace
}  // namespace ferro::cosim
