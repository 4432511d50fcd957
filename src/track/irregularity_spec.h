#pragma once
/// @file Track irregularities (docs/geometry.md §3): the specification filled by io/ from the model file
/// and read by the irregularity generator (track/irregularities.h). SI units inside (m).
///
/// The four components follow EN 13848-1, each a function of the track arc length s:
///   vertical_profile  z_v(s): mean vertical position of the two rails (up positive);
///   alignment         y_a(s): mean lateral position of the two rails (left positive);
///   cross_level       c(s):   z_left − z_right (the height difference of the two rails);
///   gauge             g(s):   gauge deviation, positive = wider (each rail moves g/2 outwards).
/// so that the left rail moves by (y_a + g/2, z_v + c/2) and the right rail by
/// (y_a − g/2, z_v − c/2) in its own (n, b) directions.

#include <cstdint>
#include <string>
#include <vector>

#include "common/diagnostics.h"

namespace ferro::track {

enum class IrregularityComponent { kVerticalProfile, kAlignment, kCrossLevel, kGauge };

/// A measured record of one component: samples (s, value) with strictly increasing s, values
/// converted to m from the unit stated in the file.
struct MeasuredIrregularitySpec {
  IrregularityComponent component{IrregularityComponent::kVerticalProfile};
  std::string file{};           ///< As given in the model file (resolved against it).
  double s_offset{0.0};         ///< Added to the file's distances to give the track's s, m.
  double scale{1.0};            ///< Multiplies the values (e.g. to study amplitude), dimensionless.
  std::vector<double> s{};      ///< m, strictly increasing (filled by io/ from the file).
  std::vector<double> value{};  ///< m.
  SourceLocation where{};
};

/// The one-sided spectral densities we can synthesise from [Hamid et al. 1983; ORE B176 1989]
/// (docs/references.md; the definitions and normalisation are documented in docs/geometry.md §3).
enum class IrregularitySpectrum {
  kFra,     ///< FRA (US Federal Railroad Administration) classes 1–6.
  kDbLow,   ///< German/ERRI B176 "low disturbance" (ORE B176 / DB low).
  kDbHigh,  ///< German/ERRI B176 "high disturbance".
};

/// A synthetic irregularity: one realisation of a stationary Gaussian process with the given
/// spectral density, band-limited to [wavelength_min, wavelength_max], reproducible by seed.
struct SyntheticIrregularitySpec {
  IrregularitySpectrum spectrum{IrregularitySpectrum::kFra};
  int fra_class{6};                                 ///< 1..6 (kFra only).
  std::vector<IrregularityComponent> components{};  ///< At least one.
  double wavelength_min{1.0};                       ///< m, > 0.
  double wavelength_max{120.0};                     ///< m, > wavelength_min.
  std::uint64_t seed{1};
  double sample_spacing{0.25};  ///< Spacing of the generated samples, m, > 0 and ≤ wavelength_min/4.
  double scale{1.0};            ///< Multiplies the generated values.
  /// Target standard deviation of the vertical profile in the EN 13848-1 band D1 (3–25 m ∩ the
  /// band above), m; 0 = none. Model-file key `sigma_D1_mm`: io/ then sets `scale` so that the
  /// spectral σ_D1 of the vertical profile equals it (the same scale multiplies every listed
  /// component); kept here for the resolved echo.
  double sigma_d1{0.0};
  /// Number of cosines of the sum; 0 = automatic (spacing ΔΩ = π/L for a record of length L,
  /// i.e. two cosines per periodogram bin of the whole record; at least 256, at most 65536).
  int num_frequencies{0};
  SourceLocation where{};
};

/// The `irregularities:` section of a track model file. Measured and synthetic contributions of
/// the same component add up.
struct IrregularitySetSpec {
  bool present{false};
  std::vector<MeasuredIrregularitySpec> measured{};
  std::vector<SyntheticIrregularitySpec> synthetic{};
  /// Irregularities fade in over this length from the start of the track and fade out over it at
  /// the end (so the vehicle enters and leaves on the design geometry), m, ≥ 0, 2·taper ≤ length.
  /// The fade is a raised cosine w = (1 − cos(π x/taper))/2 rather than a ramp, so that the
  /// rail slope stays continuous (C¹) where it starts and ends.
  double taper_length{0.0};
  SourceLocation where{};
};

}  // namespace ferro::track
