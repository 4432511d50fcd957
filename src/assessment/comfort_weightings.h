#pragma once
/// @file Frequency weightings for ride comfort: the EN 12299 weightings Wb, Wc, Wd, Wp and
/// Sperling's B(f) weighting, as analogue transfer functions (cascades of AnalogSection) and as
/// digital filters for a sampled acceleration (IirCascade, bilinear transform with pre-warping).
///
/// EN 12299:2009 Annex A (after ISO 8041 / ISO 2631): each weighting is the product of
/// <pre>
///   band limiting   H_h(s) = s² / (s² + ω1 s/Q1 + ω1²)            (high-pass, Q1 = 1/√2)
///                   H_l(s) = ω2² / (s² + ω2 s/Q1 + ω2²)           (low-pass,  Q1 = 1/√2)
///   a-v transition  H_t(s) = (ω4²/ω3 · s + ω4²) / (s² + ω4 s/Q4 + ω4²)
///   upward step     H_s(s) = K (s²/ω5² + s/(Q5 ω5) + 1) / (s²/ω6² + s/(Q6 ω6) + 1)
/// </pre>
/// with ωi = 2π fi (rad/s). Without an upward step, K multiplies the whole filter. K is the gain
/// below f5 (ISO 8041 writes the step with unit gain above f6 and K·(f6/f5)² = 1.024 for Wb;
/// the two forms are the same filter for the same Q values).
///
/// | weighting | f1 Hz | f2 Hz | f3 Hz | f4 Hz | Q4   | f5 Hz | f6 Hz | Q5  | Q6  | K   | use (EN 12299)            |
/// |-----------|-------|-------|-------|-------|------|-------|-------|-----|-----|-----|---------------------------|
/// | Wb        | 0.4   | 100   | 16    | 16    | 0.63 | 2.5   | 4     | 0.8 | 0.8 | 0.4 | vertical (z), floor, seat |
/// | Wc        | 0.4   | 100   | 8     | 8     | 0.63 | —     | —     | —   | —   | 1   | longitudinal seat back    |
/// | Wd        | 0.4   | 100   | 2     | 2     | 0.63 | —     | —     | —   | —   | 1   | lateral/longitudinal (x, y) |
/// | Wp        | —     | 100   | 2     | 2     | 0.63 | —     | —     | —   | —   | 1   | roll velocity (P_CT)      |
///
/// Source of the parameters: docs/assessment.md §2.1. The values are those of comfpy's
/// filters.py (an implementation of EN 12299, read for its parameters only). Wc and Wd are
/// checked against ISO 2631-1's tabulated weighting factors (which use the same parameters)
/// in tests/assessment/comfort_weightings_test.cpp. The EN 12299 text itself was not available
/// to us: the Wb and Wp parameters are UNVERIFIED against it. Note: ISO 2631-4:2001 / ISO 8041
/// give Wb with Q4 = 0.55, Q5 = 0.9, Q6 = 0.95 (the same f's and gains); EN 12299's Wb is the
/// ENV 12299 one above.
///
/// Sperling's ride index weighting (the closed form of comfpy's weighting.py, vertical; lateral
/// = 1.25 × vertical):
/// <pre>
///   B(f) = 0.588 √[(1.911 f² + (0.25 f²)²) / ((1 − 0.277 f²)² + (1.563 f − 0.0368 f³)²)]   (f in Hz)
/// </pre>
/// This is |H(j f)| of the causal third-order filter, with p = s/(2π) (so p = j f):
/// <pre>
///   H(p) = 0.588 (0.25 p² + √1.911 p) / (0.0368 p³ + 0.277 p² + 1.563 p + 1)
/// </pre>
/// whose denominator is Hurwitz (all roots in the left half plane), so B can be applied in the
/// time domain like the EN 12299 weightings; the cubic is factored numerically at design time.

#include <string_view>
#include <vector>

#include "assessment/iir_filter.h"

namespace ferro::assessment {

/// The EN 12299 frequency weightings.
enum class Weighting { kWb, kWc, kWd, kWp };

/// "Wb", "Wc", "Wd", "Wp".
std::string_view ToString(Weighting w);

/// The parameters of one weighting (frequencies in Hz; 0 means "stage absent").
struct WeightingParameters {
  double f1_hz{0.0};  ///< band-limiting high-pass corner; 0: no high-pass (Wp).
  double f2_hz{0.0};  ///< band-limiting low-pass corner, > 0.
  double q1{0.0};     ///< band-limiting quality factor (1/√2: Butterworth).
  double f3_hz{0.0};  ///< a-v transition zero, > 0.
  double f4_hz{0.0};  ///< a-v transition pole pair, > 0.
  double q4{0.0};     ///< a-v transition quality factor, > 0.
  double f5_hz{0.0};  ///< upward-step zero pair; 0: no upward step.
  double f6_hz{0.0};  ///< upward-step pole pair.
  double q5{0.0};     ///< upward-step zero quality factor.
  double q6{0.0};     ///< upward-step pole quality factor.
  double k{1.0};      ///< gain (below f5 if there is an upward step).
};

/// The EN 12299 parameters of `w` (table above).
WeightingParameters ParametersOf(Weighting w);

/// The analogue weighting as sections (s in rad/s), each with its pre-warping frequency: the
/// high-pass at f1, the low-pass at f2, the transition at f4, the step at f5.
/// @throws ferro::Error if a required frequency or quality factor is not > 0.
std::vector<AnalogSection> WeightingSections(const WeightingParameters& p);

/// The digital weighting `w` for the sampling rate fs_hz (bilinear transform, pre-warped).
/// Valid for fs_hz ≥ 160 Hz (Nyquist above EN 12299's 80 Hz band); the error against the
/// analogue weighting is < 0.03 dB up to 32 Hz at 1 kHz (docs/assessment.md §2.2).
/// @throws ferro::Error if fs_hz < 160 Hz.
IirCascade DesignWeighting(Weighting w, double fs_hz);

/// Direction of Sperling's weighting. The longitudinal axis uses the lateral weighting.
enum class SperlingDirection { kVertical, kLateral };

/// Sperling's B(f) (dimensionless) at f (Hz, ≥ 0), from the closed form above.
double SperlingWeightingMagnitude(SperlingDirection d, double f_hz);

/// Sperling's weighting as analogue sections: a second-order section pre-warped at the
/// complex pole pair's natural frequency (6.13 Hz) and a first-order one at the real pole
/// (0.724 Hz).
std::vector<AnalogSection> SperlingSections(SperlingDirection d);

/// The digital Sperling weighting for the sampling rate fs_hz.
/// @throws ferro::Error if fs_hz < 160 Hz.
IirCascade DesignSperlingFilter(SperlingDirection d, double fs_hz);

/// The lowest sampling rate the weightings accept, Hz (Nyquist frequency = 80 Hz).
inline constexpr double kMinComfortSamplingRateHz = 160.0;

}  // namespace ferro::assessment
