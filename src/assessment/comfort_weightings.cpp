#include "assessment/comfort_weightings.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::assessment {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/* Sperling's B(f) as H(p) = g (n2 p² + n1 p) / (d3 p³ + d2 p² + d1 p + d0), p = s/(2π). */
constexpr double kSperlingGainVertical = 0.588;
constexpr double kSperlingLateralFactor = 1.25;
constexpr double kSperlingN2 = 0.25;
constexpr double kSperlingN1Squared = 1.911;
constexpr double kSperlingD3 = 0.0368;
constexpr double kSperlingD2 = 0.277;
constexpr double kSperlingD1 = 1.563;
constexpr double kSperlingD0 = 1.0;

void RequirePositive(double value, const char* name) {
  FERRO_THROW_UNLESS(std::isfinite(value) && value > 0.0,
                     fmt::format("weighting parameter {}: expected a number > 0, got {}", name, value));
}

void RequireSamplingRate(double fs_hz) {
  FERRO_THROW_UNLESS(std::isfinite(fs_hz) && fs_hz >= kMinComfortSamplingRateHz,
                     fmt::format("expected a sampling rate >= {} Hz for the comfort weightings (their band "
                                 "reaches 80 Hz), got {} Hz; hint: record at 200 Hz or more",
                                 kMinComfortSamplingRateHz, fs_hz));
}

}  // namespace

std::string_view ToString(Weighting w) {
  switch (w) {
    case Weighting::kWb: return "Wb";
    case Weighting::kWc: return "Wc";
    case Weighting::kWd: return "Wd";
    case Weighting::kWp: return "Wp";
  }
  return "?";
}

WeightingParameters ParametersOf(Weighting w) {
  WeightingParameters p;
  p.f1_hz = 0.4;
  p.f2_hz = 100.0;
  p.q1 = 1.0 / std::numbers::sqrt2;
  p.q4 = 0.63;
  switch (w) {
    case Weighting::kWb:
      p.f3_hz = p.f4_hz = 16.0;
      p.f5_hz = 2.5;
      p.f6_hz = 4.0;
      p.q5 = p.q6 = 0.8;
      p.k = 0.4;
      break;
    case Weighting::kWc: p.f3_hz = p.f4_hz = 8.0; break;
    case Weighting::kWd: p.f3_hz = p.f4_hz = 2.0; break;
    case Weighting::kWp:
      p.f1_hz = 0.0;  // no band-limiting high-pass
      p.f3_hz = p.f4_hz = 2.0;
      break;
  }
  return p;
}

std::vector<AnalogSection> WeightingSections(const WeightingParameters& p) {
  RequirePositive(p.f2_hz, "f2");
  RequirePositive(p.q1, "Q1");
  RequirePositive(p.f3_hz, "f3");
  RequirePositive(p.f4_hz, "f4");
  RequirePositive(p.q4, "Q4");
  std::vector<AnalogSection> sections;
  if (p.f1_hz > 0.0) {
    const double w1 = kTwoPi * p.f1_hz;  // high-pass s² / (s² + ω1 s/Q1 + ω1²)
    sections.push_back({1.0, 0.0, 0.0, 1.0, w1 / p.q1, w1 * w1, p.f1_hz});
  }
  const double w2 = kTwoPi * p.f2_hz;  // low-pass ω2² / (s² + ω2 s/Q1 + ω2²)
  sections.push_back({0.0, 0.0, w2 * w2, 1.0, w2 / p.q1, w2 * w2, p.f2_hz});
  const double w3 = kTwoPi * p.f3_hz;
  const double w4 = kTwoPi * p.f4_hz;  // transition (ω4²/ω3 s + ω4²) / (s² + ω4 s/Q4 + ω4²)
  AnalogSection transition{0.0, w4 * w4 / w3, w4 * w4, 1.0, w4 / p.q4, w4 * w4, p.f4_hz};
  if (p.f5_hz > 0.0) {
    RequirePositive(p.f6_hz, "f6");
    RequirePositive(p.q5, "Q5");
    RequirePositive(p.q6, "Q6");
    const double w5 = kTwoPi * p.f5_hz;
    const double w6 = kTwoPi * p.f6_hz;
    sections.push_back(transition);
    // Upward step K (s²/ω5² + s/(Q5 ω5) + 1) / (s²/ω6² + s/(Q6 ω6) + 1).
    sections.push_back({p.k / (w5 * w5), p.k / (p.q5 * w5), p.k, 1.0 / (w6 * w6), 1.0 / (p.q6 * w6), 1.0, p.f5_hz});
  } else {
    transition.b1 *= p.k;
    transition.b0 *= p.k;
    sections.push_back(transition);
  }
  return sections;
}

IirCascade DesignWeighting(Weighting w, double fs_hz) {
  RequireSamplingRate(fs_hz);
  const std::vector<AnalogSection> sections = WeightingSections(ParametersOf(w));
  return IirCascade::Design(sections, fs_hz);
}

double SperlingWeightingMagnitude(SperlingDirection d, double f_hz) {
  const double f2 = f_hz * f_hz;
  const double num = kSperlingN1Squared * f2 + (kSperlingN2 * f2) * (kSperlingN2 * f2);
  const double re = kSperlingD0 - kSperlingD2 * f2;
  const double im = kSperlingD1 * f_hz - kSperlingD3 * f2 * f_hz;
  const double g =
      d == SperlingDirection::kVertical ? kSperlingGainVertical : kSperlingLateralFactor * kSperlingGainVertical;
  return g * std::sqrt(num / (re * re + im * im));
}

std::vector<AnalogSection> SperlingSections(SperlingDirection d) {
  // The real root p_r of D(p) = d3 p³ + d2 p² + d1 p + d0 by Newton's method from p = 0 (D is
  // increasing there and D(0) > 0, so the iteration walks down to the single real root), then
  // D(p) = d3 (p − p_r)(p² + β p + γ) by synthetic division.
  const auto D = [](double p) { return ((kSperlingD3 * p + kSperlingD2) * p + kSperlingD1) * p + kSperlingD0; };
  const auto dD = [](double p) { return (3.0 * kSperlingD3 * p + 2.0 * kSperlingD2) * p + kSperlingD1; };
  double pr = 0.0;
  for (int it = 0; it < 100; ++it) {
    const double step = D(pr) / dD(pr);
    pr -= step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(pr))) break;
  }
  FERRO_DEMAND(std::abs(D(pr)) < 1e-12 && pr < 0.0);
  const double beta = kSperlingD2 / kSperlingD3 + pr;  // p² coefficient of the quotient is 1
  const double gamma = kSperlingD1 / kSperlingD3 + beta * pr;
  FERRO_DEMAND(beta > 0.0 && gamma > 0.0);  // the pair is in the left half plane

  const double g =
      d == SperlingDirection::kVertical ? kSperlingGainVertical : kSperlingLateralFactor * kSperlingGainVertical;
  const double inv2pi = 1.0 / kTwoPi;
  // Section 1: (n2 p² + n1 p) / (d3 (p² + β p + γ)) with p = s/(2π).
  AnalogSection pair;
  pair.b2 = kSperlingN2 * inv2pi * inv2pi;
  pair.b1 = std::sqrt(kSperlingN1Squared) * inv2pi;
  pair.b0 = 0.0;
  pair.a2 = kSperlingD3 * inv2pi * inv2pi;
  pair.a1 = kSperlingD3 * beta * inv2pi;
  pair.a0 = kSperlingD3 * gamma;
  pair.prewarp_hz = std::sqrt(gamma);  // |p| of the pole pair, in Hz since p = j f on the axis
  // Section 2: g / (p − p_r).
  AnalogSection real;
  real.b0 = g;
  real.a1 = inv2pi;
  real.a0 = -pr;
  real.prewarp_hz = -pr;
  return {pair, real};
}

IirCascade DesignSperlingFilter(SperlingDirection d, double fs_hz) {
  RequireSamplingRate(fs_hz);
  const std::vector<AnalogSection> sections = SperlingSections(d);
  return IirCascade::Design(sections, fs_hz);
}

}  // namespace ferro::assessment
