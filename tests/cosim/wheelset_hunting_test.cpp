// The free wheelset on rigid track against Klingel's kinematic wavelength:
// conical wheels (λ_e = tan γ exactly) and S1002 on 60E1 1:40 (λ_e from the harmonic
// linearisation of its Δr(y) at the simulated amplitude).

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "cosim/hunting_analysis.h"
#include "cosim/linear_stability.h"
#include "cosim_test_models.h"
#include "../common/tolerance.h"

namespace ferro::cosim {
namespace {

using test::FreeWheelsetModel;
using test::LateralRecorder;

HuntingMetrics Analyse(const LateralRecorder& r, double speed, double skip) {
  HuntingAnalysisOptions o;
  o.skip_time = skip;
  o.speed = speed;
  return AnalyseHunting(r.t, r.y, o);
}

TEST(FreeWheelset, ConicalWheelsHuntAtKlingelsWavelength) {
  const double V = 5.0;
  const CoupledModel m = FreeWheelsetModel(test::ConeSetup(), 1500.0, V, 12.0);
  LateralRecorder rec;
  const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &rec);
  ASSERT_TRUE(out.completed) << out.failure;
  const HuntingMetrics h = Analyse(rec, V, 1.0);
  const double klingel = 2.0 * M_PI * std::sqrt(test::kR0 * 0.75 / test::kConeSlope);
  std::printf(
      "  cone: wavelength %.3f m (Klingel %.3f m, %+.2f %%), %d peaks, decay rate %.3g 1/s, wall %.2f s, %ld RHS\n",
      h.wavelength, klingel, 100.0 * (h.wavelength / klingel - 1.0), static_cast<int>(h.peaks.size()), h.decay_rate,
      out.wall_seconds, out.vehicle_rhs);
  ASSERT_GE(h.peaks.size(), 4u);
  // At 5 m/s the wheelset's inertia lengthens the kinematic wavelength by well under 1 %
  // (linear free wheelset, cosim/linear_stability.h); 1 % bounds it with the measurement error.
  constexpr double kKlingelRelTol = 0.01;
  EXPECT_NEAR(h.wavelength / klingel, 1.0, kKlingelRelTol * ferro::test::TolScale());
  // The growth of the free wheelset (unstable at every speed) against the linear model with the
  // gravitational stiffness of the cones on their crowns: σ −0.00682 1/s (−0.00747 without it),
  // measured −0.00675 (1 %). Tolerance 4 %: over the 11 s analysed the amplitude grows by 7.7 %,
  // so a 0.2 % error in the peak amplitudes moves σ by 2.6 %; the neglected spin creep and yaw
  // gravitational stiffness (0.3 %). Without k_g the model is 11 % off.
  const LinearMode linear = test::LinearConeWheelsetHunting(1500.0, V);
  std::printf("  linear free wheelset with gravitational stiffness: decay rate %.5g 1/s, %.5g Hz (run: %.5g 1/s)\n",
              linear.decay_rate, linear.frequency, h.decay_rate);
  constexpr double kGrowthRelTol = 0.04;
  EXPECT_NEAR(h.decay_rate / linear.decay_rate, 1.0, kGrowthRelTol * ferro::test::TolScale());
}

}  // namespace
}  // namespace ferro::cosim
