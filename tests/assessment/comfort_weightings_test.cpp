// The EN 12299 weightings and Sperling's weighting (assessment/comfort_weightings.h): the
// analogue sections against an independent evaluation of the defining transfer functions and
// against ISO 2631-1's tabulated factors; the digital filters against the analogue response at
// 0.5–32 Hz with the bilinear warping bound as tolerance.

#include "assessment/comfort_weightings.h"

#include <cmath>
#include <numbers>
#include <span>
#include <string>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "assessment_test_data.h"
#include "common/error.h"

namespace ferro::assessment {
namespace {

using test::TolScale;
constexpr double kPi = std::numbers::pi;
constexpr double kEps = 2.220446049250313e-16;
constexpr Weighting kAll[] = {Weighting::kWb, Weighting::kWc, Weighting::kWd, Weighting::kWp};

/* The pre-warping constant c of a section (the rule of iir_filter.h) and the analogue frequency
   f_a = c tan(πf/fs)/(2π) that the bilinear transform maps to the digital frequency f. */
double PrewarpConstant(const AnalogSection& s, double fs) {
  if (s.prewarp_hz > 0.0 && s.prewarp_hz < 0.45 * fs)
    return 2.0 * kPi * s.prewarp_hz / std::tan(kPi * s.prewarp_hz / fs);
  return 2.0 * fs;
}
double MappedFrequency(const AnalogSection& s, double f, double fs) {
  return PrewarpConstant(s, fs) * std::tan(kPi * f / fs) / (2.0 * kPi);
}

/* The first-order bound on the digital magnitude error in dB: each section's relative frequency
   error f_a/f − 1 times its slope d ln|H_k|/d ln f (central difference), summed in magnitude;
   ×1.1 for the second-order term. For f, f_w ≪ fs the frequency error is
   ((πf/fs)² − (πf_w/fs)²)/3. */
double WarpingBoundDb(std::span<const AnalogSection> sections, double f, double fs) {
  constexpr double kStep = 1e-5;  // in ln f
  double nepers = 0.0;
  for (const AnalogSection& s : sections) {
    const double slope =
        (std::log(std::abs(s.Response(f * std::exp(kStep)))) - std::log(std::abs(s.Response(f * std::exp(-kStep))))) /
        (2.0 * kStep);
    nepers += std::abs(slope) * std::abs(MappedFrequency(s, f, fs) / f - 1.0);
  }
  return 1.1 * 20.0 / std::log(10.0) * nepers;
}

double Db(double ratio) { return 20.0 * std::log10(ratio); }

TEST(ComfortWeightings, AnalogueMatchesAnIndependentEvaluation) {
  // weighting_reference.csv: each weighting as one rational function of s in numpy (README);
  // printed to 16 digits, so the two evaluations agree to rounding.
  constexpr double kTol = 1e3 * kEps;
  const auto table = test::ReadAssessmentTable("weighting_reference.csv");
  ASSERT_EQ(table.count("f_hz"), 1u) << "tests/data/assessment/weighting_reference.csv missing";
  const char* columns[] = {"wb", "wc", "wd", "wp"};
  for (int w = 0; w < 4; ++w) {
    const auto sections = WeightingSections(ParametersOf(kAll[w]));
    for (size_t i = 0; i < table.at("f_hz").size(); ++i) {
      const double f = table.at("f_hz")[i];
      const double expected = table.at(columns[w])[i];
      EXPECT_NEAR(std::abs(AnalogResponse(sections, f)) / expected, 1.0, kTol * TolScale())
          << ToString(kAll[w]) << " at " << f << " Hz";
    }
  }
  for (size_t i = 0; i < table.at("f_hz").size(); ++i) {
    const double f = table.at("f_hz")[i];
    EXPECT_NEAR(SperlingWeightingMagnitude(SperlingDirection::kVertical, f) / table.at("b_vertical")[i], 1.0,
                kTol * TolScale());
    EXPECT_NEAR(SperlingWeightingMagnitude(SperlingDirection::kLateral, f) / table.at("b_lateral")[i], 1.0,
                kTol * TolScale());
  }
}

TEST(ComfortWeightings, WdAndWcMatchIso2631Table) {
  // ISO 2631-1 Tables 3 and 4 (×1000, three significant digits) at the nominal band frequencies:
  // the analogue magnitude agrees within half a unit of the last digit. The one row flagged in
  // the data (Wd, 10 Hz: 212) is checked against 202 (README.md explains why).
  const auto table = test::ReadAssessmentTable("iso2631_1_weighting_factors.csv");
  ASSERT_EQ(table.count("f_nominal_hz"), 1u) << "tests/data/assessment/iso2631_1_weighting_factors.csv missing";
  const auto wd = WeightingSections(ParametersOf(Weighting::kWd));
  const auto wc = WeightingSections(ParametersOf(Weighting::kWc));
  const auto half_unit = [](double v) { return 0.5 * std::pow(10.0, std::floor(std::log10(v)) - 2.0); };
  int suspect_rows = 0;
  for (size_t i = 0; i < table.at("f_nominal_hz").size(); ++i) {
    const double f = table.at("f_nominal_hz")[i];
    double wd_table = table.at("wd_x1000")[i];
    if (table.at("wd_suspect")[i] != 0.0) {
      ++suspect_rows;
      EXPECT_EQ(f, 10.0);
      EXPECT_GT(std::abs(1000.0 * std::abs(AnalogResponse(wd, f)) - wd_table), 10.0);  // really off
      wd_table = 202.0;
    }
    const double wc_table = table.at("wc_x1000")[i];
    EXPECT_NEAR(1000.0 * std::abs(AnalogResponse(wd, f)), wd_table, half_unit(wd_table) * TolScale() + 1e-9)
        << "Wd at " << f << " Hz";
    EXPECT_NEAR(1000.0 * std::abs(AnalogResponse(wc, f)), wc_table, half_unit(wc_table) * TolScale() + 1e-9)
        << "Wc at " << f << " Hz";
  }
  EXPECT_EQ(table.at("f_nominal_hz").size(), 30u);
  EXPECT_EQ(suspect_rows, 1);
}

TEST(ComfortWeightings, DigitalIsTheAnalogueAtTheWarpedFrequencies) {
  // The defining property of the bilinear transform, per section: H_d(f) = H_a(f_a). Rounding is
  // amplified by the 0.4 Hz high-pass's poles close to z = 1, ∝ (fs/2πf1)² ≈ 1.6e5 at 1 kHz.
  const double fs = 1000.0;
  const double tol = 1e3 * kEps * std::pow(fs / (2.0 * kPi * 0.4), 2);
  for (Weighting w : kAll) {
    const auto sections = WeightingSections(ParametersOf(w));
    const IirCascade filter = DesignWeighting(w, fs);
    for (double f : {0.1, 0.5, 2.0, 8.0, 32.0, 80.0, 200.0, 450.0}) {
      std::complex<double> expected(1.0, 0.0);
      for (const AnalogSection& s : sections) expected *= s.Response(MappedFrequency(s, f, fs));
      EXPECT_NEAR(std::abs(filter.Response(f) / expected - 1.0), 0.0, tol * TolScale()) << ToString(w) << " " << f;
    }
  }
}

TEST(ComfortWeightings, DigitalFollowsTheAnalogueWithinTheWarpingBound) {
  // 0.5–32 Hz at 1 kHz (the run's output rate) and at 500 Hz, against the first-order warping
  // bound; and the figure docs/assessment.md §2.2 quotes: < 0.03 dB up to 32 Hz at 1 kHz.
  double worst_1khz = 0.0;
  for (double fs : {1000.0, 500.0}) {
    for (Weighting w : kAll) {
      const auto sections = WeightingSections(ParametersOf(w));
      const IirCascade filter = DesignWeighting(w, fs);
      for (double f : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0}) {
        const double error_db = Db(std::abs(filter.Response(f)) / std::abs(filter.AnalogResponse(f)));
        EXPECT_LE(std::abs(error_db), WarpingBoundDb(sections, f, fs) * TolScale() + 1e-9)
            << ToString(w) << " at " << f << " Hz, fs " << fs << " Hz";
        if (fs == 1000.0) worst_1khz = std::max(worst_1khz, std::abs(error_db));
      }
    }
  }
  EXPECT_LT(worst_1khz, 0.03);
  EXPECT_GT(worst_1khz, 0.02);  // 0.024 dB (Wd, Wp at 32 Hz): the quoted figure is not loose
}

TEST(ComfortWeightings, CharacteristicValues) {
  // Readable anchors of the curves (analogue): Wd is ≈ 1 at 1 Hz and falls as 1/f above 2 Hz;
  // Wb is K = 0.4 at low frequency and K (f6/f5)² = 1.024 (ISO 8041's K) well above f6.
  const auto wd = WeightingSections(ParametersOf(Weighting::kWd));
  EXPECT_NEAR(std::abs(AnalogResponse(wd, 1.0)), 1.011, 5e-4);
  EXPECT_NEAR(std::abs(AnalogResponse(wd, 16.0)) * 16.0 / (std::abs(AnalogResponse(wd, 8.0)) * 8.0), 1.0, 0.02);
  WeightingParameters no_band = ParametersOf(Weighting::kWb);
  no_band.f1_hz = 0.0;  // remove the band limits to see the step's asymptotes
  no_band.f2_hz = 1e6;
  no_band.f3_hz = no_band.f4_hz = 1e5;
  const auto wb = WeightingSections(no_band);
  EXPECT_NEAR(std::abs(AnalogResponse(wb, 0.01)), 0.4, 1e-4);
  EXPECT_NEAR(std::abs(AnalogResponse(wb, 500.0)), 0.4 * std::pow(4.0 / 2.5, 2), 1e-3);
}

TEST(SperlingWeighting, FactoredFilterHasTheClosedFormMagnitude) {
  // The cubic denominator factored numerically into a pole pair and a real pole: the analogue
  // sections reproduce B(f) to rounding; the digital filter follows within the warping bound.
  constexpr double kTol = 1e3 * kEps;
  for (SperlingDirection d : {SperlingDirection::kVertical, SperlingDirection::kLateral}) {
    const auto sections = SperlingSections(d);
    ASSERT_EQ(sections.size(), 2u);
    EXPECT_NEAR(sections[0].prewarp_hz, 6.128, 1e-3);   // √γ of the pole pair
    EXPECT_NEAR(sections[1].prewarp_hz, 0.7237, 1e-4);  // the real pole
    for (double f : {0.1, 0.5, 1.0, 2.0, 4.0, 5.5, 8.0, 16.0, 30.0, 80.0})
      EXPECT_NEAR(std::abs(AnalogResponse(sections, f)) / SperlingWeightingMagnitude(d, f), 1.0, kTol * TolScale())
          << f << " Hz";
    const IirCascade filter = DesignSperlingFilter(d, 1000.0);
    for (double f : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0})
      EXPECT_LE(std::abs(Db(std::abs(filter.Response(f)) / SperlingWeightingMagnitude(d, f))),
                WarpingBoundDb(sections, f, 1000.0) * TolScale() + 1e-9)
          << f << " Hz";
  }
}

TEST(ComfortWeightings, RejectLowSamplingRates) {
  EXPECT_THROW(DesignWeighting(Weighting::kWb, 100.0), Error);
  EXPECT_THROW(DesignSperlingFilter(SperlingDirection::kVertical, 159.0), Error);
  EXPECT_NO_THROW(DesignWeighting(Weighting::kWd, 160.0));
  WeightingParameters bad = ParametersOf(Weighting::kWd);
  bad.q4 = 0.0;
  EXPECT_THROW(WeightingSections(bad), Error);
}

}  // namespace
}  // namespace ferro::assessment
