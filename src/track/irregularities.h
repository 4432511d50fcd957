#pragma once
/// @file Track irregularities as functions of the track arc length s (docs/geometry.md §3): the sum of the
/// measured records and the synthetic realisations of an IrregularitySetSpec, with the taper at
/// both ends. Used by the FE preprocessor (rail node positions) and by the wheel–rail coupling on
/// rigid or flexible track (rail positions seen by the contact), so both see the same track.
/// Components and signs: track/irregularity_spec.h.

#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "track/irregularity_spec.h"

namespace ferro::track {

/// The four components at one s, m.
struct IrregularityValues {
  double vertical_profile{0.0};
  double alignment{0.0};
  double cross_level{0.0};
  double gauge{0.0};
};

/// The displacement of one rail, in its own (n lateral-left, b up) directions, m.
struct RailOffset {
  double lateral{0.0};
  double vertical{0.0};
};

/// The irregularities of a track (immutable once built). Sampled on a uniform grid of each
/// component and interpolated by the not-a-knot cubic spline through the samples (second
/// derivatives solved once in Build), so that the contact sees a continuous rail slope *and*
/// curvature (C²): a Hermite interpolant with finite-difference slopes is only C¹, and its
/// curvature steps at every node excite the wheelset on its Hertz spring at v/Δs.
class IrregularityField {
 public:
  IrregularityField() = default;  ///< No irregularities (every value 0).

  /// Builds the field on [s_begin, s_end]: measured records resampled, synthetic ones generated
  /// from their spectra and seeds. Problems (a record outside the track, an empty band) go to
  /// `diagnostics` at the spec's location; returns an empty field then.
  static IrregularityField Build(const IrregularitySetSpec& spec, double s_begin, double s_end,
                                 Diagnostics* diagnostics);

  bool empty() const { return empty_; }
  /// The four components at s (0 outside [s_begin, s_end]), with the taper applied.
  IrregularityValues Evaluate(double s) const;
  /// d/ds of the four components at s (1/1).
  IrregularityValues EvaluateSlope(double s) const;
  /// The right (side 0) or left (side 1) rail's offset at s, from the four components.
  RailOffset Rail(int side, double s) const;
  RailOffset RailSlope(int side, double s) const;

  /// The same field faded in from 0 at s_run_in to full over `length` (raised cosine, as the
  /// taper; 0 before s_run_in): a vehicle that starts at rest on the design geometry behind
  /// s_run_in meets the irregularities gradually (a coupled run's start, docs/cosim.md §1).
  IrregularityField WithRunIn(double s_run_in, double length) const;

  double s_begin() const { return s_begin_; }
  double s_end() const { return s_end_; }
  /// Spacing of the internal grid, m (the smallest of the synthetic spacings and the measured
  /// records' smallest sample spacing, shrunk so that the grid ends at s_end).
  double grid_spacing() const { return ds_; }

 private:
  /* Taper weight at s and its derivative. */
  void Taper(double s, double* w, double* dw) const;
  /* The four components at s (order 0) or their slopes d/ds (order 1), tapered. */
  IrregularityValues EvaluateOrder(double s, int order) const;
  /* Spline interpolation of component c: value and d/ds, without the taper. */
  void Interpolate(int c, double s, double* v, double* dv) const;

  bool empty_{true};
  double s_begin_{0.0}, s_end_{0.0}, taper_{0.0};
  double run_in_begin_{-1e300}, run_in_length_{0.0};
  double ds_{0.0};
  /* (4 components) uniformly spaced samples from s_begin_, and the spline's second
     derivatives d²/ds² at them (1/m). */
  std::vector<double> values_[4]{};
  std::vector<double> curvatures_[4]{};
};

/// One-sided spectral density S(Ω) of a component, in m²/(rad/m), at spatial angular frequency
/// Ω = 2π/λ (rad/m), as defined in docs/geometry.md for each spectrum (its normalisation checked
/// against the original definitions there). kGauge and kCrossLevel are supported where the
/// spectrum defines them.
double IrregularityPsd(IrregularitySpectrum spectrum, int fra_class, IrregularityComponent component, double omega);

/// One realisation of a synthetic irregularity on s = s_begin + k·spacing (k = 0..n−1), m,
/// multiplied by spec.scale. Sum of cosines (Shinozuka): x(s) = Σ_k a_k cos(Ω_k s + φ_k) with
/// Ω_k uniformly random inside the k-th of N equal bins of width ΔΩ over [Ω_min, Ω_max],
/// a_k = sqrt(2 S(Ω_k) ΔΩ) and φ_k uniform in [0, 2π); the draws come from std::mt19937_64
/// seeded with spec.seed and the component, so a realisation is the same on every platform.
/// The same seed gives the same values at the same s whatever s_begin is, as long as N is the
/// same (N depends on n·spacing when spec.num_frequencies = 0).
/// @pre the spec is valid (ValidateSyntheticIrregularity), n ≥ 1.
std::vector<double> GenerateIrregularity(const SyntheticIrregularitySpec& spec, IrregularityComponent component,
                                         double s_begin, int n);

/// Checks a synthetic spec (class 1..6, components, band, spacing); problems go to
/// `diagnostics` at spec.where under `key_path`. @returns true if valid.
bool ValidateSyntheticIrregularity(const SyntheticIrregularitySpec& spec, const std::string& key_path,
                                   Diagnostics* diagnostics);

/// ∫ S(Ω) dΩ over [omega_min, omega_max] (adaptive Gauss–Kronrod), m²: the variance of a
/// realisation band-limited to that band.
double IrregularityBandVariance(IrregularitySpectrum spectrum, int fra_class, IrregularityComponent component,
                                double omega_min, double omega_max);

/// EN 13848-1 wavelength bands of the longitudinal level and alignment, m: D1 3–25 m, D2 25–70 m.
constexpr double kBandD1Min = 3.0, kBandD1Max = 25.0;
constexpr double kBandD2Min = 25.0, kBandD2Max = 70.0;

/// Standard deviation of the synthetic irregularity `spec` (scale included) in the wavelength
/// band [lambda_min, lambda_max] ∩ [spec.wavelength_min, spec.wavelength_max], m: the square root
/// of scale²·IrregularityBandVariance over that band (0 if the bands do not overlap).
double IrregularityBandSigma(const SyntheticIrregularitySpec& spec, IrregularityComponent component, double lambda_min,
                             double lambda_max);

/// Standard deviation of the record x (uniform spacing ds, m) band-passed to wavelengths in
/// [lambda_min, lambda_max], m: the DFT of x zero-padded to a length with factors 2, 3, 5 only,
/// every bin outside the band (the mean included) zeroed, the RMS of the inverse over the
/// n = x.size() samples. No window: within about lambda_max of each end the band-passed record
/// is distorted by the step to the padding (a bias of order lambda_max / (n·ds)).
double BandPassSigma(const std::vector<double>& x, double ds, double lambda_min, double lambda_max);

/// A one-sided PSD estimate in the units of IrregularityPsd.
struct PsdEstimate {
  std::vector<double> omega{};  ///< rad/m, the DFT bins 1..m/2 of a segment.
  std::vector<double> psd{};    ///< m²/(rad/m).
};

/// Welch estimate of the one-sided PSD of x (uniform spacing ds, m): Hann-windowed segments of
/// `segment` samples (even, ≥ 16, ≤ x.size()) overlapping by half, not detrended (a mean of x
/// shows in bin 1 only: the periodic Hann window's transform vanishes at bins ≥ 2);
/// S(Ω_j) = 2 Δs |X_j|² / (2π Σ w²) averaged over the segments, so that Σ S ΔΩ ≈ var(x).
PsdEstimate EstimatePsdWelch(const std::vector<double>& x, double ds, int segment);

/// Names used in files and messages: "vertical_profile", "alignment", "cross_level", "gauge";
/// "fra", "db_low", "db_high".
const char* ComponentName(IrregularityComponent component);
const char* SpectrumName(IrregularitySpectrum spectrum);

}  // namespace ferro::track
