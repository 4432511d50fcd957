#pragma once
/// @file Modes and receptance of the linear FE track (docs/validation.md, "Track dynamics").
/// <pre>
///   modes:       K φ = ω² M φ, the N eigenpairs nearest σ = (2π f_shift)² (lowest for σ = 0),
///                φᵀ M φ = 1 (mass-normalised);  f = ω / 2π
///   receptance:  H(ω) = u_i / F_i,  (K − ω² M + iω D) u = F e_i   (direct complex solve)
/// </pre>
/// Modes: Spectra's Lanczos (SymGEigsShiftSolver, shift-invert mode) with (K − σM) factorised
/// once by Eigen's SimplicialLDLT [Lehoucq, Sorensen & Yang, ARPACK Users' Guide, 1998].
/// Receptance: the complex-symmetric (non-Hermitian) dynamic stiffness is factorised at each
/// frequency by Eigen's SparseLU with the pattern analysed once; cost ≈ one factorisation per
/// frequency, so long tracks are slow: 30–60 m of track give the point receptance of an infinite
/// track to within a few per cent above ~50 Hz once the damping is realistic.
///
/// Resonances a track engineer looks for: the whole track bouncing on the foundation
/// (~50–150 Hz), the rail on its pads (~200–600 Hz), the pinned–pinned resonance of the rail
/// between sleepers, f_pp ≈ (π/2a²)·√(EI/m) for Euler–Bernoulli [Knothe & Grassie 1993].
///
/// Failure modes: NumericalError if (K − σM) cannot be factorised (σ on an eigenvalue, or a
/// mechanism with σ = 0) or Lanczos does not converge.

#include <functional>
#include <string>
#include <vector>

#include "common/eigen_types.h"
#include "track/track_model.h"
#include "track/track_spec.h"

namespace ferro::track {

struct ModalResult {
  VecX frequencies_hz{};  ///< (N) ascending, Hz.
  MatX shapes{};          ///< (n_dof × N) mass-normalised mode shapes.
  int lanczos_iterations{0};
};

/// The N eigenpairs of K φ = ω² M φ nearest (2π shift_hz)². K, M symmetric (full storage),
/// M positive definite.
/// @throws ferro::Error if N < 1 or N ≥ n_dof − 1; NumericalError on factorisation or Lanczos failure.
ModalResult CalcModes(const SparseMat& K, const SparseMat& M, int num_modes, double shift_hz = 0.0);

/// A mode's character: the shares of its kinetic energy φᵀMφ by part of the track (rails,
/// sleepers) and kind of motion (ux, uy, uz, rotations).
struct ModeCharacter {
  double rail_vertical{0.0};     ///< Share of ½φᵀMφ in rail uz (0..1).
  double rail_lateral{0.0};      ///< Share in rail uy.
  double sleeper_vertical{0.0};  ///< Share in sleeper uz.
  /// The dominant share: "<rail|sleeper> <longitudinal|lateral|vertical|rotation>", with
  /// " (mixed)" when it is below one half.
  std::string label{};
};
ModeCharacter ClassifyMode(const TrackModel& model, const VecX& shape);

/// Point receptance at one rail point.
struct ReceptanceCurve {
  std::string name{};               ///< "above_sleeper" or "mid_span".
  double s{0.0};                    ///< m.
  int direction{2};                 ///< 1 = lateral (uy), 2 = vertical (uz).
  std::vector<double> magnitude{};  ///< |H| in m/N at each frequency.
  std::vector<double> phase_deg{};  ///< arg H in degrees.
};

/// A resonance (local maximum of |H|) with the feature it is attributed to.
struct Resonance {
  std::string curve{};
  double frequency_hz{0.0};
  double magnitude{0.0};
  /// "track on foundation", "rail on pads", "pinned-pinned", "clamped span" (rotationally stiff pads),
  /// the same with " (lateral)", or "".
  std::string feature{};
};

struct ReceptanceResult {
  std::vector<double> frequencies_hz{};
  std::vector<ReceptanceCurve> curves{};  ///< vertical above sleeper, vertical mid-span, lateral ×2.
  std::vector<Resonance> resonances{};
  double pinned_pinned_hz{0.0};  ///< Euler–Bernoulli formula with the rail's EI (vertical) and m and the spacing.
  double pinned_pinned_lateral_hz{0.0};  ///< The same with the lateral EI.
  /// Ratio of the clamped–clamped to the pinned–pinned span frequency, (4.7300/π)² = 2.2667: where
  /// the mid-span peak sits when the pads' rotational stiffness clamps the rail at the sleepers.
  static constexpr double kClampedToPinned = 2.2667;
  double sleeper_s{0.0};
  double mid_span_s{0.0};
};

/// Receptance of the rail spec.receptance.rail at the sleeper nearest spec.receptance.s (or the
/// middle) and at the following mid-span, vertical and lateral, at the nodes (the mid-span is a
/// rail node when the bay has an odd number of elements... otherwise the nearest node).
/// `progress` (may be empty) is called after each frequency with (done, total).
/// @throws NumericalError if the dynamic stiffness is singular at some frequency.
ReceptanceResult CalcReceptance(const TrackModel& model, const ReceptanceSpec& spec,
                                const std::function<void(int, int)>& progress = nullptr);

/// f_pp = (π / 2a²) √(EI/m), Hz: Euler–Bernoulli rail pinned at sleepers of spacing a.
double PinnedPinnedFrequency(double EI, double mass_per_length, double spacing);

}  // namespace ferro::track
