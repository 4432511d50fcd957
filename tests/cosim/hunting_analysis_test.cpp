// Hunting analysis (src/cosim/hunting_analysis.h) on synthetic signals whose decay rate σ,
// frequency f and equilibrium are known exactly: damped, growing, clipped limit cycle, a
// growing motion saturating into a limit cycle, noisy, overdamped, settled; the rate each verdict
// was made from; records that must get no verdict (a short-wavelength oscillation, fewer than two
// periods, a short record without a cycle); a curving offset (decaying, no, growing hunting on a
// curve entry) separated from the hunting, and straight-track records left alone; and broken input.

#include "cosim/hunting_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "common/error.h"
#include "../common/tolerance.h"

namespace ferro::cosim {
namespace {

using ferro::test::TolScale;
constexpr double kPi = std::numbers::pi;

struct Signal {
  std::vector<double> t, y;
};

/* y = y_eq + A e^{−σ t} sin(2π f t + φ), sampled every dt on [0, duration] (the CSV rate of
   `ferro run`: 10 exchange steps of 1e-4 s). */
Signal Damped(double y_eq, double A, double sigma, double f, double phase, double dt = 1e-3, double duration = 10.0) {
  Signal s;
  const int n = static_cast<int>(std::lround(duration / dt)) + 1;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    s.t.push_back(t);
    s.y.push_back(y_eq + A * std::exp(-sigma * t) * std::sin(2 * kPi * f * t + phase));
  }
  return s;
}

HuntingAnalysisOptions Options(double speed = 25.0) {
  HuntingAnalysisOptions o;
  o.skip_time = 1.0;
  o.speed = speed;
  return o;
}

// The peak of each half-cycle is the vertex of a parabola fitted over ±T/12 of samples 1 ms
// apart; its error is the same fraction of every peak (the damped sinusoid is self-similar from
// one peak to the next) up to the sampling phase, which leaves σ exact to ~1e-6 relative. The
// crossings are interpolated linearly where the curvature of y is smallest: f to ~1e-7.
constexpr double kRateRelTol = 1e-5;
constexpr double kFreqRelTol = 1e-6;

TEST(HuntingAnalysis, DampedSinusoidGivesExactRateFrequencyAndEquilibrium) {
  const double sigma = 0.8, f = 1.7, y_eq = 0.3e-3, V = 25.0;
  const Signal s = Damped(y_eq, 2e-3, sigma, f, 0.4);
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options(V));
  EXPECT_EQ(m.verdict, HuntingVerdict::kDecaying);
  EXPECT_NEAR(m.decay_rate, sigma, kRateRelTol * sigma * TolScale());
  EXPECT_NEAR(m.decay_rate_late, sigma, kRateRelTol * sigma * TolScale());
  EXPECT_NEAR(m.frequency, f, kFreqRelTol * f * TolScale());
  EXPECT_NEAR(m.frequency_zero_crossings, f, kFreqRelTol * f * TolScale());
  EXPECT_NEAR(m.frequency_peaks, f, 1e-4 * f * TolScale());  // peak times carry the fit's error
  EXPECT_NEAR(m.wavelength, V / f, kFreqRelTol * V / f * TolScale());
  const double delta = sigma / f;
  EXPECT_NEAR(m.log_decrement, delta, kRateRelTol * delta * TolScale());
  EXPECT_NEAR(m.damping_ratio, delta / std::sqrt(4 * kPi * kPi + delta * delta), kRateRelTol * TolScale());
  // Aitken's Δ² is exact for the geometric extrema; the residual is the peak fit's.
  EXPECT_NEAR(m.equilibrium, y_eq, 1e-9 * TolScale());
  // Extrema above the 2 % band: ln(50)/σ = 4.9 s at 2f = 3.4 per s → 16 (all of them, ±1).
  EXPECT_GE(m.peaks.size(), 15u);
  EXPECT_LE(m.peaks.size(), 17u);
  // An extremum of e^{−σt} sin(ωt + φ) is A e^{−σ t_p} ω/√(ω² + σ²) (where tan(ωt + φ) = ω/σ);
  // the ±T/12 parabola's own error is ~1e-5 relative.
  const double w = 2 * kPi * f;
  const double p_start = 2e-3 * std::exp(-sigma * m.peaks.front().t) * w / std::hypot(w, sigma);
  EXPECT_NEAR(m.amplitude_start, p_start, 1e-4 * p_start * TolScale());
  EXPECT_GE(m.t_start, 1.0);
  EXPECT_LT(m.t_start, 1.0 + 1.5e-3);
  // The verdict comes from the later half of the extrema, and quotes that σ.
  EXPECT_EQ(m.verdict_basis, HuntingVerdictBasis::kLateHalfOfPeaks);
  EXPECT_EQ(m.verdict_decay_rate, m.decay_rate_late);
  EXPECT_TRUE(m.note.empty()) << m.note;
}

TEST(HuntingAnalysis, GrowingSinusoidIsGrowing) {
  const double sigma = -0.3, f = 2.2;
  const Signal s = Damped(0.0, 1e-4, sigma, f, 0.0, 1e-3, 8.0);
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options());
  EXPECT_EQ(m.verdict, HuntingVerdict::kGrowing);
  EXPECT_NEAR(m.decay_rate, sigma, kRateRelTol * std::abs(sigma) * TolScale());
  EXPECT_NEAR(m.frequency, f, kFreqRelTol * f * TolScale());
  EXPECT_LT(m.damping_ratio, 0.0);
}

/* A flange-contact limit cycle: a sine clipped at ±cap (flat tops). */
Signal Clipped(double A, double cap, double f, double growth = 0.0, double duration = 10.0) {
  Signal s;
  for (int i = 0; i <= static_cast<int>(duration / 1e-3); ++i) {
    const double t = i * 1e-3;
    s.t.push_back(t);
    s.y.push_back(std::clamp(A * std::exp(growth * t) * std::sin(2 * kPi * f * t + 0.3), -cap, cap));
  }
  return s;
}

// The clipped limit cycle: every plateau is exactly cap high, so σ is zero to rounding; the
// crossings are those of the sine, exactly T/2 apart. Hence tolerances of rounding only: on σ
// (1/s, from the logarithms of equal plateau heights) and on lengths (m, values of a few mm read
// off the plateaus).
constexpr double kExactRateTol = 1e-9;
constexpr double kExactLengthTol = 1e-12;
TEST(HuntingAnalysis, ClippedLimitCycleIsSustained) {
  const double f = 1.3;
  const Signal s = Clipped(6e-3, 4.5e-3, f);
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options());
  EXPECT_EQ(m.verdict, HuntingVerdict::kSustained);
  EXPECT_NEAR(m.decay_rate, 0.0, kExactRateTol * TolScale());
  EXPECT_NEAR(m.frequency, f, kFreqRelTol * f * TolScale());
  EXPECT_NEAR(m.amplitude_end, 4.5e-3, kExactLengthTol * TolScale());
  EXPECT_NEAR(m.equilibrium, 0.0, kExactLengthTol * TolScale());
}

// A motion that grows (σ = −0.6) and saturates on the flange at 4 mm after ~4 s: the later half
// of the extrema decides, so it is a limit cycle, while the whole-record σ is negative.
TEST(HuntingAnalysis, GrowthIntoFlangeContactIsSustained) {
  const Signal s = Clipped(3.6e-4, 4e-3, 1.5, 0.6, 14.0);
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options());
  EXPECT_EQ(m.verdict, HuntingVerdict::kSustained);
  EXPECT_LT(m.decay_rate, 0.0);
  EXPECT_NEAR(m.decay_rate_late, 0.0, kExactRateTol * TolScale());  // the same flat plateaus
  // The rate to quote next to "sustained" is σ_late ≈ 0, not the whole record's σ < 0 (the
  // console once printed "sustained, decay rate −0.797 1/s").
  EXPECT_EQ(m.verdict_basis, HuntingVerdictBasis::kLateHalfOfPeaks);
  EXPECT_EQ(m.verdict_decay_rate, m.decay_rate_late);
  EXPECT_NE(m.verdict_decay_rate, m.decay_rate);
}

// A motion that has died out: its last extremum is below settled_amplitude, so σ of all the
// extrema decides (its later half is the noisiest part of the record), and that σ is quoted.
TEST(HuntingAnalysis, DiedOutMotionQuotesTheWholeRecordRate) {
  const double sigma = 1.5, f = 1.7;
  const Signal s = Damped(0.0, 2e-3, sigma, f, 0.4);
  HuntingAnalysisOptions o = Options();
  o.settled_amplitude = 2e-4;  // above the last extrema (2e-3 e^{−1.5 t} falls below it after 1.5 s)
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, o);
  ASSERT_GE(m.peaks.size(), 3u);
  ASSERT_LT(m.amplitude_end, o.settled_amplitude);
  EXPECT_EQ(m.verdict, HuntingVerdict::kDecaying);
  EXPECT_EQ(m.verdict_basis, HuntingVerdictBasis::kAllPeaks);
  EXPECT_EQ(m.verdict_decay_rate, m.decay_rate);
  // The ±T/12 parabola's error grows with σ/ω (0.14 here, 0.075 in the first test): 1e-5 → 1e-4.
  EXPECT_NEAR(m.verdict_decay_rate, sigma, 10 * kRateRelTol * sigma * TolScale());
}

// White noise of 2 % of the initial amplitude (fixed seed): the fits over ~50 samples average
// it. Over 60 seeds the errors scatter with a standard deviation of 1.3 % (σ) and 4.2e-4 (f);
// the tolerances are 3 standard deviations.
TEST(HuntingAnalysis, NoisyDampedSinusoidKeepsRateAndFrequency) {
  const double sigma = 0.5, f = 1.6, A = 2e-3;
  Signal s = Damped(0.0, A, sigma, f, 1.0);
  std::mt19937 rng(20261212);
  std::normal_distribution<double> noise(0.0, 0.02 * A);
  for (double& v : s.y) v += noise(rng);
  HuntingAnalysisOptions o = Options();
  o.noise_fraction = 0.1;  // the band must exceed the noise (±3 std) to keep crossings clean
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, o);
  EXPECT_EQ(m.verdict, HuntingVerdict::kDecaying);
  // Measured with this seed: σ +0.63 %, f −0.023 %. The noise (±3 std = 6 % of A) moves each
  // fitted extremum; the tolerances leave it that room rather than fit this one seed.
  constexpr double kNoisyRateRelTol = 4e-2;
  constexpr double kNoisyFrequencyRelTol = 1.3e-3;
  EXPECT_NEAR(m.decay_rate, sigma, kNoisyRateRelTol * sigma * TolScale());
  EXPECT_NEAR(m.frequency, f, kNoisyFrequencyRelTol * f * TolScale());
}

TEST(HuntingAnalysis, SettledSignalIsTooSmallToTell) {
  const Signal s = Damped(0.0, 3e-6, 0.0, 1.5, 0.0);  // sustained, but 3 µm < 10 µm
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options());
  EXPECT_EQ(m.verdict, HuntingVerdict::kTooSmallToTell);
  EXPECT_EQ(m.verdict_basis, HuntingVerdictBasis::kSettledAmplitude);
  EXPECT_TRUE(std::isnan(m.verdict_decay_rate));
}

// An overdamped return to the centreline (no full cycle): the envelope decides.
TEST(HuntingAnalysis, OverdampedReturnIsDecaying) {
  Signal s;
  for (int i = 0; i <= 6000; ++i) {
    s.t.push_back(i * 1e-3);
    s.y.push_back(2e-3 * std::exp(-0.8 * s.t.back()));
  }
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options());
  EXPECT_EQ(m.verdict, HuntingVerdict::kDecaying);
  EXPECT_LT(m.peaks.size(), 3u);
  EXPECT_TRUE(std::isnan(m.decay_rate));
  // No σ: the envelope decided. Its ratio is exact: the last 20 % of the window (1000 samples)
  // is the first 20 % shifted by 4.001 s, so every sample is e^{−0.8·4.001} times smaller.
  EXPECT_EQ(m.verdict_basis, HuntingVerdictBasis::kEnvelopeRmsRatio);
  EXPECT_TRUE(std::isnan(m.verdict_decay_rate));
  EXPECT_NEAR(m.envelope_rms_ratio, std::exp(-0.8 * 4.001), 1e-12 * TolScale());
}

// Rule 2a: the sleeper passing (0.6 m at 25 m/s: 41.7 Hz) as a "hunting" motion — a trial run
// reported it as "hunting λ 0.6 m decaying". Below min_wavelength (2 m) there is no verdict; the
// same signal at 2.5 m (10 Hz) is analysed. Its f and λ are still reported.
TEST(HuntingAnalysis, ShortWavelengthOscillationIsNotHunting) {
  const double V = 25.0;
  const Signal sleepers = Damped(0.0, 5e-4, 3.0, V / 0.6, 0.2, 1e-4, 1.5);
  const HuntingMetrics m = AnalyseHunting(sleepers.t, sleepers.y, Options(V));
  EXPECT_EQ(m.verdict, HuntingVerdict::kNotAnalysed);
  EXPECT_EQ(m.verdict_basis, HuntingVerdictBasis::kNotAnalysed);
  EXPECT_TRUE(std::isnan(m.verdict_decay_rate));
  // Sampled at 240 per period (0.1 ms), as finely as the 1.7 Hz signals at 1 ms: the same tolerances.
  EXPECT_NEAR(m.wavelength, 0.6, kFreqRelTol * 0.6 * TolScale());
  EXPECT_NE(m.note.find("min_wavelength"), std::string::npos) << m.note;
  EXPECT_STREQ(ToString(m.verdict), "not_analysed");
  const Signal longer = Damped(0.0, 5e-4, 3.0, V / 2.5, 0.2, 1e-4, 1.5);
  const HuntingMetrics ml = AnalyseHunting(longer.t, longer.y, Options(V));
  EXPECT_EQ(ml.verdict, HuntingVerdict::kDecaying);
  EXPECT_NEAR(ml.verdict_decay_rate, 3.0, kRateRelTol * 3.0 * TolScale());
}

// Rule 2b: a decaying 1.7 Hz motion is not called decaying from 1.0 s (1.7 periods, 4 extrema)
// but is from 1.3 s (2.2 periods).
TEST(HuntingAnalysis, RecordShorterThanTwoPeriodsIsNotAnalysed) {
  const double f = 1.7;
  const Signal s = Damped(0.0, 2e-3, 0.8, f, 0.4, 1e-3, 2.0);
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options());
  ASSERT_GE(m.peaks.size(), 3u);  // enough for a σ, not for a verdict
  EXPECT_NEAR(m.frequency, f, kFreqRelTol * f * TolScale());
  EXPECT_EQ(m.verdict, HuntingVerdict::kNotAnalysed);
  EXPECT_TRUE(std::isnan(m.verdict_decay_rate));
  EXPECT_NE(m.note.find("min_periods"), std::string::npos) << m.note;
  const Signal s2 = Damped(0.0, 2e-3, 0.8, f, 0.4, 1e-3, 2.3);
  const HuntingMetrics m2 = AnalyseHunting(s2.t, s2.y, Options());
  EXPECT_EQ(m2.verdict, HuntingVerdict::kDecaying);
  EXPECT_EQ(m2.verdict_basis, HuntingVerdictBasis::kLateHalfOfPeaks);
}

// Rule 2c: the first 0.09 s of a 2 mm hunting motion at 1.6 Hz (25 m/s) head back towards the
// centreline without a crossing; the envelope would call that "decaying" (as a 0.1 s trial run
// of `ferro run` did). It covers 2.25 m of travel, far less than a hunting cycle may need.
TEST(HuntingAnalysis, ShortRecordWithoutACycleIsNotAnalysed) {
  Signal s;
  for (int i = 0; i <= 100; ++i) {
    s.t.push_back(i * 1e-3);
    s.y.push_back(2e-3 * std::cos(2 * kPi * 1.6 * s.t.back()));
  }
  HuntingAnalysisOptions o = Options();
  o.skip_time = 0.01;
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, o);
  EXPECT_LT(m.peaks.size(), 3u);
  EXPECT_TRUE(std::isnan(m.frequency));
  EXPECT_EQ(m.verdict, HuntingVerdict::kNotAnalysed);
  EXPECT_NE(m.note.find("max_wavelength"), std::string::npos) << m.note;
}

/* A wheelset entering a curve at V = 27.8 m/s: the quasi-static curving offset is 0 on 50 m of
   straight, rises linearly over an 80 m transition to 5 mm and stays there for 200 m (R ≈ 1000 m),
   plus A e^{−σ t} sin(2π f t + 0.4) with λ = V/f = 12 m. 1 ms samples, 11.9 s. */
constexpr double kCurveSpeed = 27.8, kCurveOffset = 5e-3, kCurveWavelength = 12.0;
Signal CurveEntry(double A, double sigma) {
  Signal s;
  const double duration = (50.0 + 80.0 + 200.0) / kCurveSpeed, f = kCurveSpeed / kCurveWavelength;
  for (int i = 0; i <= static_cast<int>(duration / 1e-3); ++i) {
    const double t = i * 1e-3, x = kCurveSpeed * t;
    const double offset = kCurveOffset * std::clamp((x - 50.0) / 80.0, 0.0, 1.0);
    s.t.push_back(t);
    s.y.push_back(offset + A * std::exp(-sigma * t) * std::sin(2 * kPi * f * t + 0.4));
  }
  return s;
}

// The curving offset is no hunting: a hunting motion that decays on entering the curve is
// decaying, with its σ, and the offset is reported apart (the raw record's RMS and extrema grow
// with the offset: the analysis without the separation called it growing).
TEST(HuntingAnalysis, DecayingHuntingOnACurveEntryIsDecaying) {
  const double sigma = 0.5;
  const Signal s = CurveEntry(2e-3, sigma);
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options(kCurveSpeed));
  EXPECT_EQ(m.verdict, HuntingVerdict::kDecaying) << ToString(m.verdict_basis);
  // The kink at the transition's end (t = 4.7 s, where the motion is down to 0.2 mm) is resolved
  // only to the half-cycle spacing of the extrema: y − y_qs keeps ±0.1 mm there, which moves the
  // nearby extrema by up to 15 % (σ_late 0.540, σ 0.479 1/s). The straight and the full curve
  // leave the extrema a constant 3 % low (the moving average's leak), which σ does not see.
  EXPECT_NEAR(m.verdict_decay_rate, sigma, 0.1 * sigma * TolScale());
  EXPECT_NEAR(m.decay_rate, sigma, 0.05 * sigma * TolScale());
  EXPECT_NEAR(m.wavelength, kCurveWavelength, 1e-3 * kCurveWavelength * TolScale());
  EXPECT_TRUE(m.curving_offset_removed);
  EXPECT_NEAR(m.quasi_static_max_abs, kCurveOffset, 2e-5 * TolScale());  // 5.012 mm
  EXPECT_NEAR(m.quasi_static_end, kCurveOffset, 1e-5 * TolScale());      // 4.9999 mm
}

// The curving offset alone, without any oscillation: nothing is hunting (no longer "growing").
TEST(HuntingAnalysis, CurvingOffsetAloneIsTooSmallToTell) {
  const Signal s = CurveEntry(0.0, 0.0);
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options(kCurveSpeed));
  EXPECT_EQ(m.verdict, HuntingVerdict::kTooSmallToTell) << ToString(m.verdict_basis);
  EXPECT_EQ(m.verdict_basis, HuntingVerdictBasis::kSettledAmplitude);
  EXPECT_TRUE(m.curving_offset_removed);
  // Without an oscillation the moving average returns the plateau itself: rounding only.
  EXPECT_NEAR(m.quasi_static_max_abs, kCurveOffset, kExactLengthTol * TolScale());
  EXPECT_NEAR(m.quasi_static_end, kCurveOffset, kExactLengthTol * TolScale());
  EXPECT_NEAR(m.max_abs, kCurveOffset, kExactLengthTol * TolScale());  // max |y| stays the raw one
}

// A growing hunting motion on the same curve entry (0.1 mm → 1.9 mm) still grows, at its σ.
TEST(HuntingAnalysis, GrowingHuntingOnACurveEntryIsGrowing) {
  const double sigma = -0.25;
  const Signal s = CurveEntry(1e-4, sigma);
  const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options(kCurveSpeed));
  EXPECT_EQ(m.verdict, HuntingVerdict::kGrowing) << ToString(m.verdict_basis);
  EXPECT_NEAR(m.verdict_decay_rate, sigma, 0.1 * std::abs(sigma) * TolScale());  // −0.261 1/s
  EXPECT_TRUE(m.curving_offset_removed);
  EXPECT_NEAR(m.quasi_static_end, kCurveOffset, 1e-5 * TolScale());  // 4.9978 mm
}

// On straight track the quasi-static part is not separated (its moving average does not rise
// by 0.5 mm, or by more than the oscillation about it): the analysis is that of y itself.
TEST(HuntingAnalysis, StraightTrackRecordsKeepTheRawAnalysis) {
  Signal overdamped;
  for (int i = 0; i <= 6000; ++i) {
    overdamped.t.push_back(i * 1e-3);
    overdamped.y.push_back(2e-3 * std::exp(-0.8 * overdamped.t.back()));
  }
  for (const Signal& s : {Damped(0.3e-3, 2e-3, 0.8, 1.7, 0.4), Damped(0.0, 1e-4, -0.3, 2.2, 0.0, 1e-3, 8.0),
                          Clipped(3.6e-4, 4e-3, 1.5, 0.6, 14.0), overdamped}) {
    const HuntingMetrics m = AnalyseHunting(s.t, s.y, Options());
    EXPECT_FALSE(m.curving_offset_removed);
    EXPECT_LT(m.quasi_static_max_abs, 1.5e-3);
  }
}

TEST(HuntingAnalysis, BrokenInputIsRejectedWithTheIndex) {
  Signal s = Damped(0.0, 1e-3, 0.5, 1.5, 0.0, 1e-3, 3.0);
  s.t[1500] = s.t[1499];  // a repeated time stamp
  try {
    AnalyseHunting(s.t, s.y, Options());
    FAIL() << "expected ferro::Error";
  } catch (const ferro::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not strictly increasing at sample 1500"), std::string::npos) << e.what();
  }
  s = Damped(0.0, 1e-3, 0.5, 1.5, 0.0, 1e-3, 3.0);
  s.y[7] = std::nan("");
  EXPECT_THROW(AnalyseHunting(s.t, s.y, Options()), ferro::Error);
  s = Damped(0.0, 1e-3, 0.5, 1.5, 0.0, 1e-3, 3.0);
  s.y.pop_back();
  EXPECT_THROW(AnalyseHunting(s.t, s.y, Options()), ferro::Error);
  s = Damped(0.0, 1e-3, 0.5, 1.5, 0.0, 1e-3, 1.003);  // 4 samples after the skip
  try {
    AnalyseHunting(s.t, s.y, Options());
    FAIL() << "expected ferro::Error";
  } catch (const ferro::Error& e) {
    EXPECT_NE(std::string(e.what()).find("samples after the skip time"), std::string::npos) << e.what();
  }
  s = Damped(0.0, 1e-3, 0.5, 1.5, 0.0, 1e-3, 3.0);
  EXPECT_THROW(AnalyseHunting(s.t, s.y, Options(0.0)), ferro::Error);  // speed must be > 0
  // The verdict's plausibility bounds are checked by name.
  struct Bad {
    double HuntingAnalysisOptions::*field;
    double value;
    const char* name;
  };
  for (const Bad& b : {Bad{&HuntingAnalysisOptions::min_wavelength, -1.0, "min_wavelength"},
                       Bad{&HuntingAnalysisOptions::min_periods, std::nan(""), "min_periods"},
                       Bad{&HuntingAnalysisOptions::max_wavelength, -5.0, "max_wavelength"},
                       Bad{&HuntingAnalysisOptions::quasi_static_length, 0.0, "quasi_static_length"},
                       Bad{&HuntingAnalysisOptions::quasi_static_threshold, -1e-3, "quasi_static_threshold"}}) {
    HuntingAnalysisOptions o = Options();
    o.*b.field = b.value;
    try {
      AnalyseHunting(s.t, s.y, o);
      ADD_FAILURE() << "expected ferro::Error for " << b.name;
    } catch (const ferro::Error& e) {
      EXPECT_NE(std::string(e.what()).find(b.name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ferro::cosim
