// EN 14363 post-processing (assessment/en14363.h): the 2 m sliding mean over distance against
// closed forms (a step, sines of known wavelength, non-uniform sampling), the 20 Hz force
// low-pass against its transfer function, the section statistics and the limits with pass/fail.

#include "assessment/en14363.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "common/error.h"

namespace ferro::assessment {
namespace {

using test::TolScale;
constexpr double kPi = std::numbers::pi;
constexpr double kEps = 2.220446049250313e-16;

TEST(SlidingMeanOverDistance, StepIsAveragedExactly) {
  // x = 0 up to s = 9.99 m, 1 from s = 10 m (h = 0.01 m: linear in between). Windows of 2 m
  // centred at c = 1, 1.5, … m (their ends are multiples of 0.5 m, never inside the ramp). The
  // integral of the piecewise-linear x is exact: x̄(c) = (c + 1 − 10 + h/2)/2 while the window
  // holds the ramp, clipped to [0, 1].
  const double h = 0.01;
  const Eigen::Index n = 2001;  // 0 … 20 m
  VecX s(n), x(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    s[j] = h * static_cast<double>(j);
    x[j] = j >= 1000 ? 1.0 : 0.0;
  }
  VecX centres;
  const VecX mean = SlidingMeanOverDistance(s, x, {}, &centres);
  ASSERT_EQ(mean.size(), 37);  // c = 1 … 19 m every 0.5 m
  for (Eigen::Index k = 0; k < mean.size(); ++k) {
    const double c = centres[k];
    EXPECT_NEAR(c, 1.0 + 0.5 * k, 1e-12);
    const double expected = std::clamp((c + 1.0 - 10.0 + h / 2.0) / 2.0, 0.0, 1.0);
    EXPECT_NEAR(mean[k], expected, 1e3 * kEps * TolScale()) << "c = " << c;
  }
}

TEST(SlidingMeanOverDistance, SineOfKnownWavelength) {
  // (1/L) ∫_{c−L/2}^{c+L/2} sin(ks) ds = sin(kc) · sin(kL/2)/(kL/2), L = 2 m. The trapezoidal
  // rule on samples h apart errs by ≤ h² k²/12 (times the amplitude 1): the tolerance.
  for (double wavelength : {2.0, 4.0, 5.0, 25.0}) {
    const double k = 2.0 * kPi / wavelength, h = 0.05;
    const Eigen::Index n = 2001;  // 0 … 100 m
    VecX s(n), x(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      s[j] = h * static_cast<double>(j);
      x[j] = std::sin(k * s[j]);
    }
    VecX centres;
    const VecX mean = SlidingMeanOverDistance(s, x, {}, &centres);
    const double attenuation = std::sin(k) / k;  // sin(kL/2)/(kL/2) with L/2 = 1 m
    for (Eigen::Index i = 0; i < mean.size(); ++i)
      ASSERT_NEAR(mean[i], std::sin(k * centres[i]) * attenuation, (h * h * k * k / 12.0) * TolScale() + 1e-14)
          << "wavelength " << wavelength << " m, c = " << centres[i];
  }
}

TEST(SlidingMeanOverDistance, NonUniformSampling) {
  // Positions from a varying speed (s = 30 t + 0.5 sin(3t), 1 kHz): the same closed form holds,
  // with the largest spacing h_max in the trapezoidal bound.
  const double k = 2.0 * kPi / 3.0;
  const Eigen::Index n = 2001;
  VecX s(n), x(n);
  double h_max = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double t = 1e-3 * static_cast<double>(j);
    s[j] = 30.0 * t + 0.5 * std::sin(3.0 * t);
    x[j] = std::sin(k * s[j]);
    if (j > 0) h_max = std::max(h_max, s[j] - s[j - 1]);
  }
  VecX centres;
  const VecX mean = SlidingMeanOverDistance(s, x, {2.0, 0.25}, &centres);
  ASSERT_GT(mean.size(), 200);
  for (Eigen::Index i = 0; i < mean.size(); ++i)
    ASSERT_NEAR(mean[i], std::sin(k * centres[i]) * std::sin(k) / k,
                (h_max * h_max * k * k / 12.0) * TolScale() + 1e-14);
}

TEST(SlidingMeanOverDistance, ShortRecordAndBadInput) {
  VecX s = VecX::LinSpaced(11, 0.0, 1.0), x = VecX::Ones(11);
  EXPECT_EQ(SlidingMeanOverDistance(s, x).size(), 0);  // 1 m < 2 m
  VecX s2 = VecX::LinSpaced(21, 0.0, 2.0), x2 = VecX::Ones(21);
  EXPECT_EQ(SlidingMeanOverDistance(s2, x2).size(), 1);  // exactly one window
  VecX bad = s;
  bad[5] = bad[4];
  EXPECT_THROW(SlidingMeanOverDistance(bad, x), Error);
  EXPECT_THROW(SlidingMeanOverDistance(s, VecX::Ones(10)), Error);
  EXPECT_THROW(SlidingMeanOverDistance(s, x, {0.0, 0.5}), Error);
}

TEST(LowPassForce, SineAmplitudeFollowsTheButterworthTransferFunction) {
  // The default 4th-order 20 Hz Butterworth at 1 kHz: the steady amplitude of a sine is
  // |H_d(f)| = 1/√(1 + (tan(πf/fs)/tan(π·20/fs))^8) (the pre-warped digital filter exactly;
  // transient after 1 s < 1e-20; measured as the r.m.s. of whole periods × √2) and close to the
  // analogue 1/√(1 + (f/20)^8) (−3.01 dB at 20 Hz in both).
  const double fs = 1000.0;
  for (double f : {5.0, 10.0, 20.0, 40.0}) {
    const Eigen::Index n = 3000;
    VecX x(n);
    for (Eigen::Index k = 0; k < n; ++k) x[k] = 10e3 * std::sin(2.0 * kPi * f * k / fs);
    const VecX y = LowPassForce(fs, x);
    const double amplitude = std::sqrt(2.0) * std::sqrt(y.tail(2000).squaredNorm() / 2000.0) / 10e3;
    const double digital = 1.0 / std::sqrt(1.0 + std::pow(std::tan(kPi * f / fs) / std::tan(kPi * 20.0 / fs), 8));
    const double analog = 1.0 / std::sqrt(1.0 + std::pow(f / 20.0, 8));
    EXPECT_NEAR(amplitude / digital, 1.0, 1e-9 * TolScale() + 1e3 * kEps) << f << " Hz";
    EXPECT_NEAR(
        amplitude / analog, 1.0,
        4.0 * 1.1 * std::abs(std::pow(kPi * f / fs, 2) - std::pow(kPi * 20.0 / fs, 2)) / 3.0 * TolScale() + 1e-9)
        << f << " Hz";
  }
  EXPECT_THROW(LowPassForce(30.0, VecX::Ones(10)), Error);  // fs below 2 × 20 Hz
}

TEST(Limits, TrackShiftForceAndYOverQ) {
  // Prud'homme: α (10 kN + P/3); P = 160 kN (a 16 t axle): 63.33 kN; α = 0.85: 53.83 kN.
  EXPECT_NEAR(TrackShiftForceLimit(160e3), 10e3 + 160e3 / 3.0, 1e-9);
  EXPECT_NEAR(TrackShiftForceLimit(160e3, 0.85), 0.85 * (10e3 + 160e3 / 3.0), 1e-9);
  EXPECT_THROW(TrackShiftForceLimit(-1.0), Error);
  EXPECT_THROW(TrackShiftForceLimit(160e3, 1.2), Error);
  EXPECT_EQ(YOverQLimit(250.0), 0.8);
  EXPECT_EQ(YOverQLimit(std::numeric_limits<double>::infinity()), 0.8);
  EXPECT_FALSE(YOverQLimit(249.0).has_value());
  EXPECT_THROW(YOverQLimit(0.0), Error);
}

TEST(SectionStatistics, PercentilesOfAKnownDistribution) {
  // 0, 1, …, 10000: P_p = 100 p exactly (type 7), median 5000, max_abs = P99.85.
  const VecX v = VecX::LinSpaced(10001, 0.0, 10000.0);
  const SectionStatistics st = CalcSectionStatistics(v);
  EXPECT_NEAR(st.p_low, 15.0, 1e-9);
  EXPECT_NEAR(st.median, 5000.0, 1e-9);
  EXPECT_NEAR(st.p_high, 9985.0, 1e-9);
  EXPECT_NEAR(st.max_abs, 9985.0, 1e-9);
  const SectionStatistics neg = CalcSectionStatistics(-v);
  EXPECT_NEAR(neg.max_abs, 9985.0, 1e-9);
  EXPECT_THROW(CalcSectionStatistics(VecX()), Error);
}

/* 100 m at 30 m/s sampled at 1 kHz: positions and a force = mean + ripple at 41.7 Hz (sleeper
   passing at 0.72 m), which the 20 Hz low-pass and the 2 m mean remove. The ripple fades in over
   0.5 s (a raised cosine): an abrupt start would excite the filter's transient, which the
   P99.85 would then pick. */
struct Section {
  VecX s, ripple;
};
Section MakeSection() {
  Section sec;
  const Eigen::Index n = 3334;
  sec.s.resize(n);
  sec.ripple.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    sec.s[k] = 30.0 * 1e-3 * static_cast<double>(k);
    const double t = 1e-3 * static_cast<double>(k);
    const double fade = t < 0.5 ? 0.5 * (1.0 - std::cos(kPi * t / 0.5)) : 1.0;
    sec.ripple[k] = fade * std::sin(2.0 * kPi * 41.7 * t);
  }
  return sec;
}

TEST(AssessAxle, PassAndFailAgainstTheTrackShiftForceLimit) {
  // A 16 t axle (P = 156.96 kN): limit 62.32 kN. ΣY = 30 kN ± 20 kN ripple passes (the ripple
  // is filtered and averaged away: (ΣY)_2m ≈ 30 kN); 70 kN fails.
  const Section sec = MakeSection();
  const double p = 16e3 * 9.81;
  const AxleAssessment ok = AssessAxle(1000.0, sec.s, (30e3 + 20e3 * sec.ripple.array()).matrix(), p);
  EXPECT_NEAR(ok.sum_y_limit_n, 10e3 + p / 3.0, 1e-9);
  // The ripple left: 20 kN × 0.053 (the filter at 41.7 Hz) × 0.072 (the 2 m mean of a 0.72 m
  // wavelength, |sin(kL/2)/(kL/2)|) ≈ 76 N.
  EXPECT_NEAR(ok.sum_y_2m.max_abs, 30e3, 100.0);
  EXPECT_TRUE(ok.sum_y_pass);
  const AxleAssessment bad = AssessAxle(1000.0, sec.s, VecX::Constant(sec.s.size(), 70e3), p);
  EXPECT_NEAR(bad.sum_y_2m.max_abs, 70e3, 1e-6);
  EXPECT_FALSE(bad.sum_y_pass);
}

TEST(AssessWheel, PassAndFailAgainstTheYOverQLimit) {
  const Section sec = MakeSection();
  const VecX q = (80e3 + 10e3 * sec.ripple.array()).matrix();
  const WheelAssessment ok = AssessWheel(1000.0, sec.s, 0.5 * VecX::Constant(sec.s.size(), 80e3), q, 1000.0);
  EXPECT_NEAR(ok.y_over_q_2m.median, 0.5, 1e-3);
  EXPECT_TRUE(ok.y_over_q_pass);
  EXPECT_NEAR(ok.q_qst_n, 80e3, 100.0);
  EXPECT_NEAR(ok.y_qst_n, 40e3, 1e-6);
  EXPECT_GT(ok.q_max_n, 80e3);  // P99.85 of the (attenuated) ripple
  const WheelAssessment bad = AssessWheel(1000.0, sec.s, 0.9 * VecX::Constant(sec.s.size(), 80e3), q, 1000.0);
  EXPECT_FALSE(bad.y_over_q_pass);
  const WheelAssessment tight = AssessWheel(1000.0, sec.s, 0.9 * VecX::Constant(sec.s.size(), 80e3), q, 200.0);
  EXPECT_FALSE(tight.y_over_q_limit.has_value());  // R < 250 m: no limit implemented
  EXPECT_TRUE(tight.y_over_q_pass);
  EXPECT_THROW(AssessWheel(1000.0, sec.s, q, VecX::Ones(5), 1000.0), Error);
}

TEST(TrackLoadingLimits, NinetyKilonewtonsAboveTheStaticLoadCappedBySpeedBand) {
  // Q_lim = min(90 kN + Q0, Q_V): at 90 km/h Q0 = 60 kN gives 150 kN (below the 200 kN cap);
  // Q0 = 120 kN at 250 km/h gives the cap 180 kN; at 250.1 km/h the next band, 170 kN.
  EXPECT_DOUBLE_EQ(TrackLoadingLimits(60e3, 90.0 / 3.6).q_max_n, 150e3);
  EXPECT_DOUBLE_EQ(TrackLoadingLimits(120e3, 250.0 / 3.6).q_max_n, 180e3);
  EXPECT_DOUBLE_EQ(TrackLoadingLimits(120e3, 250.1 / 3.6).q_max_n, 170e3);
  EXPECT_DOUBLE_EQ(TrackLoadingLimits(120e3, 400.0 / 3.6).q_max_n, 160e3);
  EXPECT_DOUBLE_EQ(TrackLoadingLimits(60e3, 90.0 / 3.6).y_qst_n, 60e3);
  EXPECT_THROW(TrackLoadingLimits(-1.0, 10.0), Error);
  EXPECT_THROW(TrackLoadingLimits(1.0, -10.0), Error);
}

TEST(BandPassAcceleration, RemovesAConstantAndRejectsAnEmptyBand) {
  // Gravity alone (a constant, the filter starting in its steady state) gives exactly zero.
  const VecX g = VecX::Constant(2000, 9.81);
  EXPECT_LT(BandPassAcceleration(1000.0, g).cwiseAbs().maxCoeff(), 1e-12);
  En14363Options o;
  o.accel_lowpass_hz = 0.3;  // below the 0.4 Hz high-pass
  EXPECT_THROW(BandPassAcceleration(1000.0, g, o), Error);
  EXPECT_THROW(BandPassAcceleration(15.0, g), Error);  // 10 Hz low-pass above Nyquist
}

/* The digital Butterworth band-pass of the instability criterion at f (Hz): edges f0 ∓ 2 Hz,
   prototype order 4, pre-warped at the band's centre fc = √(f_lo f_hi) (iir_filter.h): the
   analogue |H|² = 1/(1 + Ω^8), Ω = (f_a² − f_lo f_hi)/((f_hi − f_lo) f_a), at the frequency
   f_a = fc tan(π f/fs)/tan(π fc/fs) that the bilinear transform maps f to. */
double BandGain(double f, double f0, double fs) {
  const double lo = f0 - 2.0, hi = f0 + 2.0, fc = std::sqrt(lo * hi);
  const double fa = fc * std::tan(kPi * f / fs) / std::tan(kPi * fc / fs);
  const double omega = (fa * fa - lo * hi) / ((hi - lo) * fa);
  return 1.0 / std::sqrt(1.0 + std::pow(omega, 8));
}

TEST(BandPassAround, SineAmplitudeFollowsTheButterworthBandPass) {
  // f0 = 7 Hz at 1 kHz: the steady amplitude of sines of 3 … 12 Hz is BandGain (the slowest
  // pole decays at ≥ sin(π/8)·2π·(4 Hz)/2 ≈ 5 1/s, below 1e-20 after 10 s; measured as √2 × the
  // r.m.s. over the last 10 s, whole periods of every f used).
  const double fs = 1000.0, f0 = 7.0;
  for (double f : {3.0, 5.0, 7.0, 9.0, 12.0}) {
    const Eigen::Index n = 20000;
    VecX x(n);
    for (Eigen::Index k = 0; k < n; ++k) x[k] = std::sin(2.0 * kPi * f * k / fs);
    const VecX y = BandPassAround(fs, x, f0);
    const double amplitude = std::sqrt(2.0) * std::sqrt(y.tail(10000).squaredNorm() / 10000.0);
    EXPECT_NEAR(amplitude / BandGain(f, f0, fs), 1.0, 1e-11 * TolScale() + 1e3 * kEps) << f << " Hz";
  }
  // Flat across the band (the middle of a 4 Hz band is not attenuated as by a high-pass and a
  // low-pass in cascade), −3.01 dB at its edges up to the pre-warping's 1e-4 shift.
  EXPECT_NEAR(BandGain(f0, f0, fs), 1.0, 1e-6);
  EXPECT_NEAR(BandGain(5.0, f0, fs), std::sqrt(0.5), 2e-3);
  EXPECT_NEAR(BandGain(9.0, f0, fs), std::sqrt(0.5), 2e-3);
  EXPECT_LT(BandPassAround(fs, VecX::Constant(5000, 30e3), f0).cwiseAbs().maxCoeff(), 1e-8);  // a curving force
  EXPECT_THROW(BandPassAround(fs, VecX::Ones(100), 1.5), Error);                              // f0 − 2 Hz ≤ 0
  EXPECT_THROW(BandPassAround(20.0, VecX::Ones(100), 9.0), Error);                            // 11 Hz above Nyquist
}

TEST(AssessStability, SlidingRmsOfASineIsItsAmplitudeOverRootTwoInTheBestBand) {
  // x = A sin(2π·6 t) sampled at 1 kHz, V = 50 m/s (100 m = 2 s = 12 periods; the windows end at
  // samples, so the trapezoid of sin² over whole periods is exact): once the filter's transient
  // has died out (slowest pole ≈ 4.8 1/s: below 1e-12 from 6.5 s on) every window's r.m.s. is
  // A g/√2, g = BandGain(6 Hz) of the band chosen. The bands near 6 Hz are flat to 1e-6, so the
  // band chosen is any centre within 0.5 Hz, and the largest r.m.s. is the best band's A g/√2.
  const double fs = 1000.0, V = 50.0, A = 30e3, f = 6.0;
  const Eigen::Index n = 20001;  // 20 s, 1000 m
  VecX s(n), x(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    s[k] = V * k / fs;
    x[k] = A * std::sin(2.0 * kPi * f * k / fs);
  }
  double best_gain = 0.0;
  for (int i = 0; i <= 24; ++i) best_gain = std::max(best_gain, BandGain(f, 3.0 + 0.5 * i, fs));
  const double expected = A * best_gain / std::sqrt(2.0);
  VecX rms;
  const StabilityAssessment r = AssessStability(fs, s, x, 1.01 * expected, {}, &rms);
  ASSERT_TRUE(r.evaluated);
  EXPECT_NEAR(r.f0_hz, f, 0.5);
  ASSERT_EQ(rms.size(), 91);  // centres 50 … 950 m every 10 m
  const double steady = A * BandGain(f, r.f0_hz, fs) / std::sqrt(2.0);
  for (Eigen::Index k = 35; k < rms.size(); ++k) EXPECT_NEAR(rms[k] / steady, 1.0, 1e-11 * TolScale()) << k;
  // The largest is the first window's, which holds the filter's start-up transient (measured
  // +0.85 % of the best band's steady value at 2 s a window): above it, and within 1 %.
  EXPECT_GE(r.max_rms, expected * (1.0 - 1e-9));
  EXPECT_LT(r.max_rms, expected * (1.0 + 0.01 * TolScale()));
  EXPECT_TRUE(r.pass);
  // A limit 1 % below the steady value fails.
  EXPECT_FALSE(AssessStability(fs, s, x, 0.99 * expected).pass);
  // Two tones: the larger one at 10 Hz decides the band.
  VecX two = x;
  for (Eigen::Index k = 0; k < n; ++k) two[k] = 0.5 * x[k] + A * std::sin(2.0 * kPi * 10.0 * k / fs);
  EXPECT_NEAR(AssessStability(fs, s, two, expected).f0_hz, 10.0, 0.5);
  // Shorter than one 100 m window: not evaluated, passes.
  const StabilityAssessment short_record = AssessStability(fs, s.head(1000), x.head(1000), expected);
  EXPECT_FALSE(short_record.evaluated);
  EXPECT_TRUE(short_record.pass);
  EXPECT_THROW(AssessStability(fs, s, x, 0.0), Error);
}

TEST(EstimateTestZone, MeanPlusKStandardDeviationsByHand) {
  // Sections 0.30, 0.42, 0.36, 0.28: x̄ = 0.34, Σ(x − x̄)² = 0.0016 + 0.0064 + 0.0004 + 0.0036 =
  // 0.012, s = √(0.012/3) = 0.063246; x̂ = 0.34 + 3 s = 0.529737 (k = 3), 0.479141 (k = 2.2).
  const std::vector<double> x = {0.30, 0.42, 0.36, 0.28};
  const TestZoneEstimate e = EstimateTestZone(x, kTestZoneSafetyFactor);
  EXPECT_EQ(e.sections, 4);
  EXPECT_NEAR(e.mean, 0.34, 1e-15);
  EXPECT_NEAR(e.std_dev, std::sqrt(0.004), 1e-15);
  EXPECT_NEAR(e.estimate, 0.34 + 3.0 * std::sqrt(0.004), 1e-15);
  EXPECT_DOUBLE_EQ(e.largest, 0.42);
  EXPECT_NEAR(EstimateTestZone(x, kTestZoneRideFactor).estimate, 0.34 + 2.2 * std::sqrt(0.004), 1e-15);
  // Equal sections: s = 0, the estimate is the value.
  EXPECT_DOUBLE_EQ(EstimateTestZone(std::vector<double>{2.0, 2.0, 2.0}, 3.0).estimate, 2.0);
  EXPECT_THROW(EstimateTestZone(std::vector<double>{1.0}, 3.0), Error);
  EXPECT_THROW(EstimateTestZone(std::vector<double>{1.0, std::nan("")}, 3.0), Error);
  EXPECT_THROW(EstimateTestZone(x, -1.0), Error);
}

TEST(Limits, InstabilityCriterionLimits) {
  // (ΣY)_rms,lim = α (10 kN + P/3)/2: P = 160 kN: 31.67 kN. ÿ+_rms,lim = (12 − m+/5)/2: a 3 t bogie
  // frame 5.7 m/s², 2.615 t 5.7385 m/s²; none from 60 t.
  EXPECT_NEAR(TrackShiftForceRmsLimit(160e3), 0.5 * (10e3 + 160e3 / 3.0), 1e-9);
  EXPECT_NEAR(TrackShiftForceRmsLimit(160e3, 0.85), 0.5 * 0.85 * (10e3 + 160e3 / 3.0), 1e-9);
  EXPECT_NEAR(BogieFrameAccelerationRmsLimit(3000.0), 5.7, 1e-12);
  EXPECT_NEAR(BogieFrameAccelerationRmsLimit(2615.0), 5.7385, 1e-12);
  EXPECT_THROW(BogieFrameAccelerationRmsLimit(0.0), Error);
  EXPECT_THROW(BogieFrameAccelerationRmsLimit(60e3), Error);
}

}  // namespace
}  // namespace ferro::assessment
