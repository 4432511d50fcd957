// The complete wheel evaluation and the wheelset solutions: the equivalent conicity of a linear
// Δr(y) is its slope (with and without an offset); the loaded Manchester wheelset carries its
// wheel load; creep forces oppose the slip; the centred Manchester case against the exact
// (non-Hertzian) normal load of the Manchester Contact Benchmark [Shackleton & Iwnicki 2008].

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <utility>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "contact_test_models.h"
#include "contact/profile_reader.h"
#include "contact/standard_profiles.h"
#include "contact/wheel_rail_contact.h"

/* Counts heap allocations (the time-step kernel must not allocate, docs/style.md §7). */
static long g_allocations = 0;
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace ferro::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr ConicityMethod kAllMethods[] = {ConicityMethod::kNonlinearIntegration, ConicityMethod::kHarmonicLinearisation,
                                          ConicityMethod::kLinearRegression};

TEST(EquivalentConicity, LinearDeltaRGivesTheConeSlopeByEveryMethod) {
  std::vector<double> ys, dr;
  for (int k = -200; k <= 200; ++k) {
    ys.push_back(k * 0.05e-3);
    dr.push_back(2.0 * 0.05 * ys.back());
  }
  // Each quadrature is exact to round-off for a cone: the midpoint rule on sin² (harmonic), least
  // squares of a line, and a constant integrand after y = ŷ sin u (nonlinear integration), whose
  // F(y1) − F(y) is a difference of cumulative sums that vanishes at the turning points (1e-10).
  for (ConicityMethod method : kAllMethods) {
    const double kQuadrature = method == ConicityMethod::kNonlinearIntegration ? 1e-10 : 1e-12;
    std::vector<double> centres;
    const auto t = CalcEquivalentConicity(ys, dr, {1e-3, 3e-3, 6e-3}, method, &centres);
    for (size_t i = 0; i < t.size(); ++i) {
      EXPECT_NEAR(t[i], 0.05, kQuadrature * test::TolScale()) << ToString(method);
      EXPECT_NEAR(centres[i], 0.0, 1e-12 + kQuadrature * test::TolScale()) << ToString(method);
    }
  }
}

TEST(EquivalentConicity, RadiusOffsetMovesTheCentreNotTheConicity) {
  // Wheels of 460 and 459 mm radius on a cone of slope 0.05: Δr = 2γy + 1 mm, centred at −10 mm.
  std::vector<double> ys, dr;
  for (int k = -400; k <= 400; ++k) {
    ys.push_back(k * 0.05e-3);
    dr.push_back(2.0 * 0.05 * ys.back() + 1e-3);
  }
  constexpr double kBisection = 1e-9;  // m, the centre's bisection tolerance
  for (ConicityMethod method : kAllMethods) {
    std::vector<double> centres;
    const auto t = CalcEquivalentConicity(ys, dr, {2e-3, 5e-3}, method, &centres);
    for (size_t i = 0; i < t.size(); ++i) {
      EXPECT_NEAR(t[i], 0.05, 1e-9 * test::TolScale()) << ToString(method);
      EXPECT_NEAR(centres[i], -0.010, kBisection * test::TolScale()) << ToString(method);
    }
    EXPECT_TRUE(std::isnan(CalcEquivalentConicity(ys, dr, {30e-3}, method, nullptr)[0]));  // beyond the Δr range
  }
}

/* Δr = k y³ (no linear part): the kinematic oscillation y'' = −k y³/(2 e0 r0) has the exact
   period 4√(2/c) I/ŷ with c = k/(2 e0 r0) and I = ∫₀¹ du/√(1 − u⁴) = Γ(1/4)²/(4√(2π)), so the
   reference procedure gives tan γe = π² k ŷ²/(16 I²) = 0.3589 k ŷ², while the first harmonic of
   k ŷ³ sin³ t gives 3/8 k ŷ² = 0.375 k ŷ²: the two methods differ by 4.5 %, and each is checked. */
TEST(EquivalentConicity, CubicDeltaRSeparatesTheNonlinearIntegrationFromTheFirstHarmonic) {
  const double k = 2.0e4;  // 1/m²: Δr = 2.5 mm at 5 mm
  std::vector<double> ys, dr;
  for (int i = -1000; i <= 1000; ++i) {
    ys.push_back(i * 0.01e-3);
    dr.push_back(k * std::pow(ys.back(), 3));
  }
  const double lemniscate_i = std::pow(std::tgamma(0.25), 2) / (4.0 * std::sqrt(2.0 * kPi));
  // Sampling Δr at 0.01 mm and interpolating linearly: relative error ~(h/ŷ)², below 1e-4 here.
  constexpr double kSampling = 1e-4;
  for (double amp : {2e-3, 5e-3}) {
    const double exact = kPi * kPi * k * amp * amp / (16.0 * lemniscate_i * lemniscate_i);
    const double first_harmonic = 3.0 * k * amp * amp / 8.0;
    const double nonlinear = CalcEquivalentConicity(ys, dr, {amp}, ConicityMethod::kNonlinearIntegration, nullptr)[0];
    const double harmonic = CalcEquivalentConicity(ys, dr, {amp}, ConicityMethod::kHarmonicLinearisation, nullptr)[0];
    EXPECT_NEAR(nonlinear / exact, 1.0, kSampling * test::TolScale()) << "amplitude " << amp;
    EXPECT_NEAR(harmonic / first_harmonic, 1.0, kSampling * test::TolScale()) << "amplitude " << amp;
  }
}

TEST(EquivalentConicity, FlatDeltaRHasZeroConicity) {
  // A cylindrical band (Δr ≡ 0 for |y| < 2 mm, as wheel I on rail A): no steering, infinite
  // wavelength, tan γe = 0 for amplitudes inside the band; a cone beyond it.
  std::vector<double> ys, dr;
  for (int i = -400; i <= 400; ++i) {
    ys.push_back(i * 0.025e-3);
    const double y = ys.back();
    dr.push_back(std::abs(y) < 2e-3 ? 0.0 : 0.2 * (y - std::copysign(2e-3, y)));
  }
  std::vector<double> centre;
  EXPECT_EQ(CalcEquivalentConicity(ys, dr, {1.5e-3}, ConicityMethod::kNonlinearIntegration, &centre)[0], 0.0);
  EXPECT_EQ(centre[0], 0.0);  // symmetric: about the track centre
  EXPECT_GT(CalcEquivalentConicity(ys, dr, {4e-3}, ConicityMethod::kNonlinearIntegration, nullptr)[0], 0.01);
}

TEST(LoadedContact, EachWheelCarriesItsLoadAndCreepOpposesSlip) {
  const auto g = test::S1002On60E1At1To40();
  ContactModelParameters p;
  p.wheel_material = p.rail_material = {2.0992e11, 0.28};
  ContactSearchWorkspace ws;
  std::array<WheelForces, 2> f;
  SolveLoadedContact(g, p, 2e-3, 4e-3, 10e3, 2.0, &ws, &f);
  constexpr double kLoad = 1e-8;  // relative, the solver's tolerance is 1e-9
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(f[i].f_T.z(), 10e3, kLoad * 10e3 * test::TolScale());
    ASSERT_GE(f[i].count, 1);
    const auto& c = f[i].contacts[0];
    // The creep force does no positive work on the slip: F · ξ ≤ 0.
    EXPECT_LE(c.creep.fx * c.xi_x + c.creep.fy * c.xi_y, 0.0);
    EXPECT_LE(std::hypot(c.creep.fx, c.creep.fy), p.friction * c.normal_force * (1.0 + 1e-9));
  }
  // Shifted left at positive yaw: the left wheel rolls on the larger radius.
  EXPECT_GT(f[0].contacts[0].point.rolling_radius, f[1].contacts[0].point.rolling_radius);
}

TEST(WheelForces, CompleteEvaluationDoesNotAllocate) {
  const auto g = test::S1002On60E1At1To40();
  // Every creep law with Hertz, and FASTSIM / Polach with the Kik–Piotrowski patch (fixed arrays).
  const std::pair<NormalModel, CreepModel> models[] = {
      {NormalModel::kHertz, CreepModel::kKalkerLinear},    {NormalModel::kHertz, CreepModel::kShenHedrickElkins},
      {NormalModel::kHertz, CreepModel::kPolach},          {NormalModel::kHertz, CreepModel::kFastsim},
      {NormalModel::kKikPiotrowski, CreepModel::kFastsim}, {NormalModel::kKikPiotrowski, CreepModel::kPolach}};
  for (const auto& [normal, model] : models) {
    ContactModelParameters p;
    p.normal_model = normal;
    p.creep_model = model;
    ContactSearchWorkspace ws;
    ContactMemory memory;
    WheelForces out;
    RailState rail;
    rail.X_TR = g.X_TR(Side::kLeft);
    WheelsetPose pose;
    pose.z = -0.2e-3;
    CalcWheelForces(g, p, Side::kLeft, RollingState(g, pose, 30.0), rail, &ws, &memory, &out);  // warm up
    const long before = g_allocations;
    for (int k = 0; k < 100; ++k) {
      pose.y = 1e-5 * k;
      pose.yaw = 1e-5 * k;
      CalcWheelForces(g, p, Side::kLeft, RollingState(g, pose, 30.0), rail, &ws, &memory, &out);
    }
    EXPECT_EQ(g_allocations - before, 0) << ToString(normal) << " " << ToString(model);
    EXPECT_GT(out.count, 0);
  }
}

TEST(LoadedContact, CentredManchesterWheelAgainstTheExactNormalLoad) {
  // [Shackleton & Iwnicki 2008]: exact (non-Hertzian) solution of the centred case FN ≈ 9997 N per
  // wheel (benchmark's own SIMPACK profiles). Our Hertz solution: the sum of the normal loads.
  Diagnostics d;
  const auto g = test::ManchesterSimpackGeometry(&d);
  ASSERT_TRUE(g.ok()) << d.Format();
  ContactModelParameters p;
  p.wheel_material = p.rail_material = {2.0992e11, 0.28};
  p.friction = 0.3;
  ContactSearchWorkspace ws;
  std::array<WheelForces, 2> f;
  SolveLoadedContact(g, p, 0.0, 0.0, 10e3, 2.0, &ws, &f);
  double n = 0.0, p0 = 0.0;
  for (int k = 0; k < f[0].count; ++k) {
    const auto& c = f[0].contacts[k];
    n += c.normal_force;
    p0 = std::max(p0, 1.5 * c.normal_force / (M_PI * c.a * c.b));
  }
  std::printf("centred A-2.2: N = %.1f N in %d contact(s), Hertz peak pressure %.1f MPa (exact: 9997 N, 338 MPa)\n", n,
              f[0].count, p0 * 1e-6);
  constexpr double kModel = 2e-3;  // relative: the load is set, only the angle 1.2° and creep differ
  EXPECT_NEAR(n, 9997.0, kModel * 9997.0 * test::TolScale());
}

}  // namespace
}  // namespace ferro::contact
