// Quasi-static curving against the pure-rolling solution: a free wheelset with conical wheels
// (rolling-radius gradient λ) on a level curve of radius R takes the lateral offset at which its
// rolling radius difference makes it roll round the curve without longitudinal creep,
//   2 λ y0 = 2 r0 b / R   →   y0 = r0 b / (λ R),
// (the yaw moment of the longitudinal creep forces vanishes there; the lateral creep force
// balances the small centrifugal force with a yaw angle, which does not move y0). The run's
// hunting analysis must report that offset as curving, and the oscillation about it, not the
// offset, as the hunting motion.

#include <array>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "cosim/hunting_analysis.h"
#include "cosim_test_models.h"
#include "track/alignment.h"
#include "track/irregularities.h"

namespace ferro::cosim {
namespace {

/* The free 1500 kg wheelset with conical wheels (cosim_test_models.h) at V, starting centred at
   s = 10 m, output every 1 ms. */
CoupledModel CentredConeWheelset(double V, double duration) {
  CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, V, duration, 400.0);
  m.run.initial_lateral_offset = 0.0;
  m.run.start_s = 10.0;
  m.run.track_time_step = 1e-3;
  m.contact_parameters.normal.min_impact_velocity = 1.0;
  return m;
}

/* The wheelset's own rolling-radius gradient |dΔr/dy|/2 over [y − half, y + half] (rigid contact
   of the rolled wheelset, y of the axle centre: the steady offset is a static pose): the cones'
   slope plus what the wheelset's roll on the crowns adds. */
double RollingRadiusGradient(const CoupledModel& m, double y, double half) {
  const std::vector<double> dr =
      contact::CalcRollingRadiusDifference(m.contact_geometry, {y - half, y + half}, contact::RigidSeat::kWheelset);
  return std::abs(dr.back() - dr.front()) / (2.0 * 2.0 * half);
}

TEST(FreeWheelset, ConicalWheelsetOnACurveTakesThePureRollingOffset) {
  // Cones λ = 0.05 on crowned rails (r0 = 0.46 m, b = 0.75 m), 1500 kg, 5 m/s; 20 m straight, a
  // 40 m clothoid and a 340 m arc of R = 600 m, level (the centrifugal force, 62 N, is
  // balanced by a lateral creep force of a 1e-5 rad yaw angle). λ in y0 is the wheelset's own
  // rolling-radius gradient λ_e at the offset (CalcRollingRadiusDifference).
  const double V = 5.0, R = 600.0;
  CoupledModel m = CentredConeWheelset(V, 40.0);
  Diagnostics d;
  ASSERT_TRUE(test::PutOnCurve(&m, 20.0, 40.0, R, 340.0, &d)) << d.Format();
  test::LateralRecorder rec;
  const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &rec);
  ASSERT_TRUE(out.completed) << out.failure;
  const double b = m.contact_geometry.tape_offset(contact::Side::kLeft);
  // The wheelset's own rolling-radius gradient about the offset (rigid contact, EN 15302's Δr):
  // the cones' slope λ = 0.05 plus what the wheelset's roll on the crowns adds.
  const double lambda_e = RollingRadiusGradient(m, -(test::kR0 * b / (test::kConeSlope * R)), 2e-3);
  // Outwards: to the right (−y) on this left-hand curve.
  const double y0 = -test::kR0 * b / (lambda_e * R);
  std::printf("  rolling-radius gradient λ_e = %.5f (cone slope %.3f)\n", lambda_e, test::kConeSlope);
  HuntingAnalysisOptions o;
  o.skip_time = 1.0;
  o.speed = V;
  const HuntingMetrics h = AnalyseHunting(rec.t, rec.y, o);
  // The offset's mean over the last 10 s (50 m of arc, three Klingel wavelengths of 16.5 m).
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < rec.t.size(); ++i)
    if (rec.t[i] >= 30.0) {
      sum += rec.y[i];
      ++n;
    }
  const double mean = sum / n;
  std::printf(
      "  R = %.0f m: y0 = −r0 b/(λ_e R) = %.3f mm; run: mean y over the last 10 s %.3f mm (%+.2f %%), "
      "hunting analysis: curving offset removed %s, quasi-static at the end %.3f mm, verdict %s (sigma %.4g 1/s, end "
      "amplitude %.3g mm; whole record sigma %.5g 1/s, f %.5g Hz)\n",
      R, 1e3 * y0, 1e3 * mean, 100.0 * (mean / y0 - 1.0), h.curving_offset_removed ? "yes" : "no",
      1e3 * h.quasi_static_end, ToString(h.verdict), h.verdict_decay_rate, 1e3 * h.amplitude_end, h.decay_rate,
      h.frequency);
  // Measured: the run's mean 0.00 %, the analysis's quasi-static offset +0.03 % from y0 (with the
  // cone slope 0.05 instead of λ_e the formula is 3.1 % off: the roll of the wheelset on the
  // crowns steepens the gradient). Tolerance 1 %: the mean of a sustained (free-wheelset) hunting
  // motion over three wavelengths, and the spin creep (which moved the offset by < 0.01 %).
  EXPECT_NEAR(mean / y0, 1.0, 0.01 * ferro::test::TolScale());
  EXPECT_TRUE(h.curving_offset_removed);
  EXPECT_NEAR(h.quasi_static_end / y0, 1.0, 0.01 * ferro::test::TolScale());
  // The oscillation about the offset is the free wheelset's own, which grows slowly at every
  // speed: its decrement per period σ/f against the linear free wheelset with the cones'
  // gravitational stiffness (test::LinearConeWheelsetHunting; its frequency 0.3029 Hz is the
  // run's 0.3032 Hz, so about the offset the oscillation sees the cones' slope 0.05): −0.0225
  // per period, measured from the last part of the record −0.0203 (−10 %; the whole record,
  // which begins with the clothoid's forced response, is not a free decay). Tolerance 20 %: the
  // late window's fit on a 1.8 mm oscillation. Were the curving offset taken for growth, the
  // decrement would be of order −1 (the offset is 6 times the oscillation).
  EXPECT_NE(h.verdict, HuntingVerdict::kNotAnalysed);
  const LinearMode linear = test::LinearConeWheelsetHunting(1500.0, V);
  std::printf("  linear free wheelset: decrement %.4g per period, %.4g Hz (run: %.4g, %.4g Hz)\n",
              linear.decay_rate / linear.frequency, linear.frequency, h.verdict_decay_rate / h.frequency, h.frequency);
  constexpr double kDecrementRelTol = 0.2;
  EXPECT_NEAR((h.verdict_decay_rate / h.frequency) / (linear.decay_rate / linear.frequency), 1.0,
              kDecrementRelTol * ferro::test::TolScale());
}

TEST(FreeWheelset, FollowsALongAlignmentWaveKinematically) {
  // The same free conical wheelset at 5 m/s on straight track whose rails wave laterally,
  // y_a = a sin(2π s/L), a = 5 mm, L = 60 m. Kinematically (Klingel) the wheelset obeys
  //   y'' + (λ_e/(r0 b)) (y − y_a) = 0   (' = d/ds),
  // so it follows the wave in phase with the amplitude ratio 1/(1 − (L_K/L)²), L_K = 2π √(r0 b/λ_e)
  // its kinematic wavelength (16.25 m: ratio 1.079). Measured by a least-squares fit at the wave's
  // spatial frequency over 4 wavelengths (the free Klingel oscillation left by the fade-in is at
  // another frequency and averages out). Tolerance 1.5 %: creep (the wheelset is not purely
  // kinematic at 5 m/s: its lateral creep damps and lags it) and the leakage of the free motion.
  const double V = 5.0, L = 60.0, a = 5e-3;
  CoupledModel m = CentredConeWheelset(V, 52.0);
  track::IrregularitySetSpec spec;
  spec.present = true;
  spec.taper_length = 30.0;
  track::MeasuredIrregularitySpec r;
  r.component = track::IrregularityComponent::kAlignment;
  for (int k = 0; k <= 4000; ++k) {
    r.s.push_back(0.1 * k);
    r.value.push_back(a * std::sin(2.0 * M_PI * r.s.back() / L));
  }
  spec.measured.push_back(r);
  Diagnostics d;
  m.irregularities = track::IrregularityField::Build(spec, 0.0, 400.0, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  test::LateralRecorder rec;
  const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &rec);
  ASSERT_TRUE(out.completed) << out.failure;
  // λ_e about the centre, as the wave's amplitude sweeps it.
  const double lambda_e = RollingRadiusGradient(m, 0.0, 5e-3);
  const double b = m.contact_geometry.tape_offset(contact::Side::kLeft);
  const double L_K = 2.0 * M_PI * std::sqrt(test::kR0 * b / std::abs(lambda_e));
  const double expected = 1.0 / (1.0 - (L_K / L) * (L_K / L));
  // Fit y = c1 cos(2π s/L) + c2 sin(2π s/L) + c0 over s in [100, 340] m (after the fade-in).
  Eigen::MatrixXd A(0, 3);
  std::vector<std::array<double, 4>> rows;
  for (size_t i = 0; i < rec.t.size(); ++i) {
    const double s = m.run.start_s + V * rec.t[i];
    if (s < 100.0 || s > 340.0) continue;
    rows.push_back({std::cos(2.0 * M_PI * s / L), std::sin(2.0 * M_PI * s / L), 1.0, rec.y[i]});
  }
  A.resize(static_cast<Eigen::Index>(rows.size()), 3);
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) << rows[i][0], rows[i][1], rows[i][2];
    y[static_cast<Eigen::Index>(i)] = rows[i][3];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  const double ratio = std::hypot(c[0], c[1]) / a;
  const double phase = std::atan2(c[0], c[1]);  // 0: in phase with sin(2π s/L)
  std::printf("  λ_e %.4f, L_K %.2f m: amplitude ratio %.4f (kinematic %.4f, %+.2f %%), phase %.2f°\n", lambda_e, L_K,
              ratio, expected, 100.0 * (ratio / expected - 1.0), phase * 180.0 / M_PI);
  EXPECT_NEAR(ratio / expected, 1.0, 0.015 * ferro::test::TolScale());
  EXPECT_LT(std::abs(phase), 5.0 * M_PI / 180.0);
}

}  // namespace
}  // namespace ferro::cosim
