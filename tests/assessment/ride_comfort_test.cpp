// EN 12299 N_MV, continuous comfort and Sperling's Wz (assessment/ride_comfort.h) against hand
// calculations with pure sines: the weighted r.m.s. of A sin(2πft) is A/√2·|W(f)|, so
//   N_MV = 6 √(Σ_i (A_i/√2 · |W_i(f_i)|)²),   Cc_i = A_i/√2 · |W_i(f_i)|,   Wz = (100 A B(f))^0.3.

#include "assessment/ride_comfort.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "assessment/comfort_weightings.h"
#include "common/error.h"

namespace ferro::assessment {
namespace {

using test::TolScale;
constexpr double kPi = std::numbers::pi;
constexpr double kFs = 1000.0;

/* A sin(2πf t) + offset, n samples at kFs. */
VecX Sine(double amplitude, double f, double offset, Eigen::Index n) {
  VecX x(n);
  for (Eigen::Index k = 0; k < n; ++k) x[k] = offset + amplitude * std::sin(2.0 * kPi * f * k / kFs);
  return x;
}

double AnalogueGain(Weighting w, double f) { return std::abs(AnalogResponse(WeightingSections(ParametersOf(w)), f)); }

/* The hand calculation's error budget: the digital weighting differs from the analogue by
   ≤ 0.001 dB (1.2e-4) below 4 Hz at 1 kHz (comfort_weightings_test); every 5 s block holds whole
   periods of the sines, so its r.m.s. is exact once the start-up transient has decayed
   (exp(−ζω1 t) with ζω1 = 2π·0.4/√2 = 1.78 /s: 1.4e-4 after 5 s), and the first block is not the
   95th percentile of 60. */
constexpr double kHandTol = 3e-4;

TEST(RideComfort, MeanComfortOfSinesMatchesTheHandCalculation) {
  // 5 min at 1 kHz: a_x = 0.3 sin(2π·1 t), a_y = 0.4 sin(2π·2 t), a_z = 9.81 + 0.5 sin(2π·4 t)
  // (gravity included: the band-limiting high-pass removes it without a transient).
  const Eigen::Index n = static_cast<Eigen::Index>(300 * kFs);
  const VecX ax = Sine(0.3, 1.0, 0.0, n), ay = Sine(0.4, 2.0, 0.0, n), az = Sine(0.5, 4.0, 9.81, n);
  const RideComfortResult r = EvaluateRideComfort(kFs, 0.0, ax, ay, az);
  const Vec3 expected(0.3 / std::sqrt(2.0) * AnalogueGain(Weighting::kWd, 1.0),
                      0.4 / std::sqrt(2.0) * AnalogueGain(Weighting::kWd, 2.0),
                      0.5 / std::sqrt(2.0) * AnalogueGain(Weighting::kWb, 4.0));
  const double n_mv = 6.0 * expected.norm();  // = 2.641
  ASSERT_EQ(r.periods.size(), 1u);
  EXPECT_FALSE(r.partial);
  EXPECT_EQ(r.num_blocks, 60);
  EXPECT_EQ(r.periods[0].num_blocks, 60);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(r.periods[0].a_p95_m_s2[i] / expected[i], 1.0, kHandTol * TolScale()) << "axis " << i;
  EXPECT_NEAR(r.n_mv / n_mv, 1.0, kHandTol * TolScale());
  EXPECT_NEAR(n_mv, 2.641, 0.001);  // the number worked out in docs/assessment.md §3.5
  EXPECT_EQ(ComfortScale(r.n_mv), "medium");
  // Continuous comfort: 5 s windows of whole periods, constant once the window starts after the
  // transient (windows ending from 10 s on: k ≥ 51).
  for (Eigen::Index k = 51; k < r.cc_m_s2.rows(); ++k)
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(r.cc_m_s2(k, i) / expected[i], 1.0, kHandTol * TolScale());
  EXPECT_NEAR(r.cc_t_s[0], 4.999, 1e-12);
  EXPECT_NEAR(r.cc_t_s[1] - r.cc_t_s[0], 0.1, 1e-12);
}

TEST(RideComfort, PercentileIsTakenOverTheBlocksOfAPeriod) {
  // Amplitude stepping every 5 s block: block k (k = 0…59) has amplitude A_k = 0.01 (k+1) at
  // 1 Hz on y only. The 95th percentile of the 60 block values (type 7: rank 56.05) is
  // interpolated between the 57th and 58th: A = 0.01·(57 + 0.05). The step transients leak a
  // little into the next block (≤ 1 %: the tolerance).
  const Eigen::Index nb = 5000;
  VecX ay(60 * nb);
  for (Eigen::Index k = 0; k < 60 * nb; ++k)
    ay[k] = 0.01 * static_cast<double>(k / nb + 1) * std::sin(2.0 * kPi * k / kFs);
  const RideComfortResult r = EvaluateRideComfort(kFs, 0.0, VecX(), ay, VecX());
  const double gain = AnalogueGain(Weighting::kWd, 1.0) / std::sqrt(2.0);
  EXPECT_NEAR(r.periods[0].a_p95_m_s2[1] / (0.01 * 57.05 * gain), 1.0, 0.01 * TolScale());
  EXPECT_EQ(r.periods[0].a_p95_m_s2[0], 0.0);  // absent axes count as 0
  EXPECT_FALSE(r.has_axis[0]);
  EXPECT_TRUE(std::isnan(r.wz[0]));
}

TEST(RideComfort, ShortRecordGivesOnePartialPeriod) {
  // 18 s (the run's length): three 5 s blocks, N_MV from their 95th percentile, flagged.
  const Eigen::Index n = 18001;
  const VecX ay = Sine(0.4, 2.0, 0.0, n);
  const RideComfortResult r = EvaluateRideComfort(kFs, 1.0, VecX(), ay, Sine(0.2, 4.0, 9.81, n));
  EXPECT_TRUE(r.partial);
  EXPECT_EQ(r.num_blocks, 3);
  EXPECT_EQ(r.periods[0].num_blocks, 3);
  EXPECT_EQ(r.unused_blocks, 0);
  EXPECT_NEAR(r.block_end_t_s[2], 16.0, 1e-12);
  const double y = 0.4 / std::sqrt(2.0) * AnalogueGain(Weighting::kWd, 2.0);
  const double z = 0.2 / std::sqrt(2.0) * AnalogueGain(Weighting::kWb, 4.0);
  // With 3 blocks the first (with the sine's start-up transient) enters the percentile: 1e-3.
  EXPECT_NEAR(r.n_mv / (6.0 * std::hypot(y, z)), 1.0, 1e-3 * TolScale());
}

TEST(RideComfort, LongRecordGivesSeveralPeriods) {
  // 11 min: two complete periods, one trailing minute (12 blocks) unused; the amplitude doubles
  // in the second period, which is then the N_MV.
  const Eigen::Index n = static_cast<Eigen::Index>(660 * kFs);
  VecX az = Sine(0.2, 4.0, 0.0, n);
  az.tail(n - static_cast<Eigen::Index>(300 * kFs)) *= 2.0;
  const RideComfortResult r = EvaluateRideComfort(kFs, 0.0, VecX(), VecX(), az);
  ASSERT_EQ(r.periods.size(), 2u);
  EXPECT_EQ(r.unused_blocks, 12);
  EXPECT_EQ(r.n_mv_period, 1);
  EXPECT_NEAR(r.periods[1].n_mv / r.periods[0].n_mv, 2.0, 1e-3 * TolScale());
  EXPECT_NEAR(r.periods[1].t_start_s, 300.0, 1e-9);
}

TEST(SperlingIndex, SineMatchesTheHandCalculationAndSperlingsFormula) {
  // Wz = (100 A B(f))^0.3 for a sine of amplitude A m/s² (B: the digital filter's steady gain is
  // within the warping bound of B(f), ≤ 0.001 dB below 4 Hz; Wz^(10/3) ∝ the mean square, whose
  // start-up transient, energy ≈ τ/T of the total with τ = 0.22 s the real pole's time constant,
  // changes Wz by ≈ 0.15·2τ/T = 2.2e-4 over T = 300 s). Sperling's own single-frequency form
  // 0.896 (a³ F(f)/f)^0.1 (a in cm/s², F piecewise) agrees within 2.5 % over 1–10 Hz: B(f) is a fit
  // of F (docs/assessment.md §3.4).
  const auto f_vertical = [](double f) { return f < 5.9 ? 0.325 * f * f : f < 20.0 ? 400.0 / (f * f) : 1.0; };
  const auto f_lateral = [](double f) { return f < 5.4 ? 0.8 * f * f : f < 26.0 ? 650.0 / (f * f) : 1.0; };
  const Eigen::Index n = static_cast<Eigen::Index>(300 * kFs);
  for (double f : {1.0, 2.0, 4.0, 8.0, 10.0}) {
    const double a = 0.5;  // m/s²
    const RideComfortResult r = EvaluateRideComfort(kFs, 0.0, VecX(), Sine(a, f, 0.0, n), Sine(a, f, 9.81, n));
    const double hand_z = std::pow(100.0 * a * SperlingWeightingMagnitude(SperlingDirection::kVertical, f), 0.3);
    const double hand_y = std::pow(100.0 * a * SperlingWeightingMagnitude(SperlingDirection::kLateral, f), 0.3);
    EXPECT_NEAR(r.wz[2] / hand_z, 1.0, 5e-4 * TolScale()) << f << " Hz";
    EXPECT_NEAR(r.wz[1] / hand_y, 1.0, 5e-4 * TolScale()) << f << " Hz";
    const double a_cm = 100.0 * a;
    EXPECT_NEAR(r.wz[2] / (0.896 * std::pow(a_cm * a_cm * a_cm * f_vertical(f) / f, 0.1)), 1.0, 0.025) << f;
    EXPECT_NEAR(r.wz[1] / (0.896 * std::pow(a_cm * a_cm * a_cm * f_lateral(f) / f, 0.1)), 1.0, 0.025) << f;
  }
}

TEST(RideComfort, RejectsBadInput) {
  const VecX a = VecX::Zero(6000);
  EXPECT_THROW(EvaluateRideComfort(100.0, 0.0, a, a, a), Error);                         // below 160 Hz
  EXPECT_THROW(EvaluateRideComfort(kFs, 0.0, VecX(), VecX(), VecX()), Error);            // no axis
  EXPECT_THROW(EvaluateRideComfort(kFs, 0.0, a, VecX::Zero(5999), a), Error);            // lengths differ
  EXPECT_THROW(EvaluateRideComfort(kFs, 0.0, VecX::Zero(4999), VecX(), VecX()), Error);  // < 5 s
  RideComfortOptions o;
  o.period_s = 1.0;  // shorter than a block
  EXPECT_THROW(EvaluateRideComfort(kFs, 0.0, a, a, a, o), Error);
}

}  // namespace
}  // namespace ferro::assessment
