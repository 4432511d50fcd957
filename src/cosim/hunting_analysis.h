#pragma once
/// @file Hunting analysis of a wheelset's lateral displacement y(t): peaks, frequency,
/// wavelength, decay rate, logarithmic decrement, damping ratio and a verdict (decaying /
/// sustained / growing / too small to tell); docs/cosim.md, "Hunting analysis". Depends only on
/// common/.
///
/// Model the analysis is exact for (a damped sinusoid about an equilibrium y_eq):
/// <pre>
///   y(t) = y_eq + A e^{−σ t} sin(ω t + φ),   f = ω/2π,  T = 1/f,  λ_w = V/f,
///   δ = σ T (logarithmic decrement per period),  ζ = δ / √(4π² + δ²)
/// </pre>
/// σ > 0 decays, σ < 0 grows. For this signal the crossings of the level y_eq are exactly T/2
/// apart and successive extrema satisfy |p_{k+1} − y_eq| = e^{−σT/2} |p_k − y_eq|, so:
///  - y_eq comes from Aitken's Δ² on three successive extrema,
///   y_eq = (p_k p_{k+2} − p_{k+1}²)/(p_k + p_{k+2} − 2 p_{k+1}) (exact for a geometric
///   alternating sequence; the median over all triples is used);
///  - f comes from a least-squares line through the crossing times vs their half-cycle index
///    (slope T/2), each crossing weighted by ẏ² there (noise moves it by noise/|ẏ|), one pass of
///    outlier rejection (5 % of T/2); a half-cycle lost in the noise advances the index by the
///    rounded gap;
///  - σ comes from a least-squares line through ln|p_k − y_eq| vs t_k (slope −σ), each extremum
///    weighted by |p_k − y_eq|² (noise moves ln|p| by noise/|p|).
/// Crossings use a Schmitt trigger (hysteresis band ±h: the largest of an absolute threshold, a
/// fraction of the amplitude and a multiple of the noise σ_n = 1.4826 median|Δ²y|/√6 estimated
/// from the samples), so noise does not create crossings; each crossing is then the root of a
/// least-squares cubic through the samples within ±T/16 of it (recentred until it stays put;
/// the same window at every crossing makes its small bias cancel in f). Extrema within ±h are
/// ignored; each extremum is the vertex of a least-squares parabola through the samples within
/// ±T/12 of the maximum of the box-filtered |y − y_eq| of its half-cycle (a single noisy sample
/// cannot mark it; for a flat-topped, clipped limit cycle: the middle of the plateau). An
/// extremum of the open half-cycles at the record's ends counts only if the end sample is less
/// extreme.
///
/// Verdict (thresholds in HuntingAnalysisOptions); HuntingMetrics::verdict_basis says which
/// rule decided and verdict_decay_rate the σ it used:
///  1. max |y − y_eq| after the skip < settled_amplitude                 → kTooSmallToTell;
///  2. the oscillation found is not a hunting motion, or the record cannot show what the
///     hunting does → kNotAnalysed, with a note:
///     a. its wavelength V/f < min_wavelength (2 m). Wheelset hunting is kinematic: its
///        wavelength is at least Klingel's λ_K = 2π √(r0 b/λ_e) (a wheelset in a bogie:
///        λ_K √(1 + (a/b)²), longer still), and r0 ≥ 0.3 m, b ≥ 0.5 m (metre gauge) and an
///        equivalent conicity λ_e ≤ 1 give λ_K ≥ 2.4 m; real wheelsets hunt at 5 … 50 m. Below
///        2 m lie the sleeper passing (0.6 m) and rail corrugation (< 0.3 m), not hunting;
///     b. the window after the skip holds fewer than min_periods (2) periods 1/f: σ_late fits the
///        later half of the extrema, so 2 periods (5 extrema) are the least for which it spans a
///        full cycle of its own after the first one (a 0.1 s record of a 1.7 Hz hunting motion
///        holds a sixth of a period: whatever it shows, it is not the hunting's decay);
///     c. no oscillation was found (f unknown: fewer than 2 crossings and 2 extrema) and the
///        window covers less travel V (t_end − t_start) than max_wavelength (50 m): a hunting
///        motion of any plausible wavelength would have shown a full cycle only over a longer
///        record (a bogie's kinematic wavelength λ_K √(1 + (a/b)²) is 44 m at λ_e = 0.03,
///        r0 = 0.46 m, b = 0.75 m, a = 1.35 m), so the absence of a cycle says nothing yet;
///  3. fewer than 3 extrema (no full cycle): the envelope decides: RMS of the last 20 % of the
///     window vs the first 20 %: < 1/growth_ratio → kDecaying, > growth_ratio → kGrowing,
///     otherwise kSustained (the equilibrium is then taken as y = 0, the centreline); no σ;
///  4. otherwise the decrement of the later half of the extrema, δ_late = σ_late T (the record's
///     end decides: a signal that grows into a flange-contact limit cycle is sustained):
///     δ_late > sustained_decrement → kDecaying, δ_late < −sustained_decrement → kGrowing,
///     else kSustained. If the last extremum is already below settled_amplitude and σ of all the
///     extrema is > 0, the motion has died out → kDecaying (decided by σ, not σ_late).
///
/// Quasi-static part (a curving offset). On a curve of radius R the wheelset runs offset towards
/// the outer rail by y_qs ≈ r0 b/(λ_e R) (4–6 mm at R = 1000 m), 0 on the straights and varying
/// through the transitions over ≥ 50–100 m of travel; hunting is the oscillation about it, at
/// 5 … 50 m. y_qs is estimated first as the centred moving average of y over quasi_static_length
/// L_qs (50 m = max_wavelength) of travel, i.e. over L_qs/V in time (at the record's ends the full
/// window is shifted inside it): it passes a transition of ≥ L_qs, keeps a hunting wave of
/// λ ≤ 50 m out to within λ/(π L_qs) of its amplitude (exactly for λ = L_qs/k), and, being linear
/// and time-invariant, leaves σ and f of a damped sinusoid unchanged. It rounds a transition's
/// kinks off by Δk L_qs/8 (Δk the change of slope dy_qs/ds), more than a decayed hunting motion,
/// so up to 4 passes add the midline of the oscillation about it: (p_{k−1} + 2 p_k + p_{k+1})/4
/// at t_k from the extrema of y − y_qs (exact for a level linear over them, 0 for a sinusoid,
/// (1 − q)²/4 of the amplitude for a decay q per half-cycle), linear in between; with fewer than
/// 3 extrema about the moving average the whole motion is quasi-static (y_qs = y). The verdict is
/// made on y − y_qs (curving_offset_removed) only if y_qs rises, after the skip, by more than
/// quasi_static_threshold (0.5 mm) above its value at the skip and by more than max |y − y_qs|:
/// on straight track neither a hunting motion about y_eq (its moving average leaks ≤ λ/(π L_qs))
/// nor an overdamped return to the centreline (y_qs falls) does, so their results are those of y
/// itself, bit for bit. The midline resolves a kink only to the half-cycle spacing: y − y_qs keeps
/// ~ΔẏT/8 (Δẏ the change of dy_qs/dt) for about a period around it (test: σ to 8 %).
///
/// Failure modes: a record that holds fewer than 3 full cycles gives rough σ; σ of a limit
/// cycle of clipped shape is ~0 but its "frequency" is that of the fundamental; a hunting motion
/// buried under a larger short-wavelength oscillation is reported as not analysed (rule 2a).

#include <span>
#include <string>
#include <vector>

namespace ferro::cosim {

/// What the hunting motion does after the skip time.
enum class HuntingVerdict {
  kDecaying,        ///< The oscillation dies out: stable at this speed.
  kSustained,       ///< Constant amplitude: a limit cycle (flange contact) or neutral stability.
  kGrowing,         ///< The amplitude grows: unstable at this speed.
  kTooSmallToTell,  ///< The amplitude is below settled_amplitude: already settled.
  kNotAnalysed,     ///< No verdict: the oscillation is not hunting or the record is too short (see the note).
};

/// "decaying", "sustained", "growing", "too_small_to_tell", "not_analysed".
const char* ToString(HuntingVerdict verdict);

/// Which rule of the verdict decided (file comment, "Verdict").
enum class HuntingVerdictBasis {
  kSettledAmplitude,  ///< Rule 1: max |y − y_eq| < settled_amplitude; no σ.
  kNotAnalysed,       ///< Rule 2: λ < min_wavelength, < min_periods periods, or no cycle in a short travel; no σ.
  kEnvelopeRmsRatio,  ///< Rule 3: fewer than 3 extrema; the RMS ratio of the last and first 20 %; no σ.
  kLateHalfOfPeaks,   ///< Rule 4: σ_late of the later half of the extrema.
  kAllPeaks,          ///< Rule 4, died out: σ of all the extrema (the last one below settled_amplitude).
};

/// "settled_amplitude", "not_analysed", "envelope_rms_ratio", "late_half_of_peaks", "all_peaks".
const char* ToString(HuntingVerdictBasis basis);

/// Options of AnalyseHunting.
struct HuntingAnalysisOptions {
  double skip_time{1.0};           ///< Samples with t < t[0] + skip_time are ignored, s, ≥ 0.
  double speed{0.0};               ///< Running speed V for the wavelength, m/s, > 0.
  double settled_amplitude{1e-5};  ///< Below this amplitude the motion is "settled", m, > 0.
  double noise_threshold{1e-7};    ///< Absolute hysteresis band of the crossings, m, ≥ 0.
  double noise_fraction{
      0.02};  ///< Relative band, in [0, 0.5): h = max(noise_threshold, noise_fraction·max|y − y_eq|, noise_sigmas·σ_n).
  double noise_sigmas{5.0};          ///< Band in units of the estimated noise σ_n, ≥ 0.
  double sustained_decrement{0.02};  ///< |δ| per period below which the motion counts as sustained, > 0.
  double growth_ratio{1.5};          ///< Envelope ratio for records without a full cycle, > 1.
  double min_wavelength{2.0};        ///< λ = V/f below this is not hunting (rule 2a), m, ≥ 0.
  double min_periods{2.0};           ///< Periods 1/f the window must hold for a verdict (rule 2b), ≥ 0.
  double max_wavelength{50.0};       ///< Travel the window must cover when no oscillation is found (rule 2c), m, ≥ 0.
  double quasi_static_length{
      50.0};  ///< Travel window L_qs of the quasi-static (curving) part's moving average, m, > 0.
  double quasi_static_threshold{
      5e-4};  ///< Rise of the quasi-static part above which it is removed, m, ≥ 0 (+∞: never).
};

/// One extremum of y (relative to nothing: y is the raw value).
struct HuntingPeak {
  double t{0.0};  ///< s
  double y{0.0};  ///< m
};

/// Everything AnalyseHunting finds. Quantities that need at least 3 extrema (one full cycle)
/// are NaN when there are fewer (n_peaks < 3); the verdict is always set.
struct HuntingMetrics {
  HuntingVerdict verdict{HuntingVerdict::kTooSmallToTell};
  HuntingVerdictBasis verdict_basis{HuntingVerdictBasis::kSettledAmplitude};  ///< The rule that decided.
  /// The σ the verdict was made from (decay_rate_late or decay_rate), 1/s; NaN for the bases without σ.
  double verdict_decay_rate{0.0};
  double envelope_rms_ratio{0.0};    ///< RMS of y − y_eq over the last 20 % of the window / over the first 20 %, −.
  std::string note{};                ///< Why there is no verdict (kNotAnalysed), else empty.
  std::vector<HuntingPeak> peaks{};  ///< Extrema after the skip, in time order, alternating.
  std::vector<double> crossings{};   ///< Times of the crossings of y_eq, s.
  double equilibrium{0.0};           ///< y_eq, m.
  double frequency{0.0};             ///< f from the least-squares fit of the crossings, Hz.
  double frequency_zero_crossings{0.0};  ///< f = (n_c − 1)/(2 (t_last − t_first)) of the crossings, Hz.
  double frequency_peaks{0.0};           ///< f from the first and last extremum, Hz.
  double wavelength{0.0};                ///< V/f, m.
  double decay_rate{0.0};                ///< σ from all extrema, 1/s (> 0 decays).
  double decay_rate_late{0.0};           ///< σ from the later half of the extrema, 1/s.
  double log_decrement{0.0};             ///< δ = σ/f (all extrema), −.
  double damping_ratio{0.0};             ///< ζ = δ/√(4π² + δ²), −.
  double amplitude_start{0.0};  ///< |p − y_eq| of the first extremum (or max |y − y_eq| in the first 20 %), m.
  double amplitude_end{0.0};    ///< |p − y_eq| of the last extremum (or max |y − y_eq| in the last 20 %), m.
  double max_abs{0.0};          ///< max |y| after the skip, m.
  double rms{0.0};              ///< RMS of y − y_eq after the skip, m.
  double noise_level{0.0};      ///< σ_n, white-noise estimate from the second differences, m.
  double t_start{0.0};          ///< First time analysed, s.
  double t_end{0.0};            ///< Last time analysed, s.
  int n_samples{0};             ///< Samples analysed.
  /// The quasi-static (curving) part y_qs was removed: everything above except max_abs is of
  /// y − y_qs (file comment, "Quasi-static part"); false: of y itself, as on straight track.
  bool curving_offset_removed{false};
  double quasi_static_max_abs{0.0};  ///< max |y_qs| after the skip (the moving average when not removed), m.
  double quasi_static_end{0.0};      ///< Mean of y_qs over the last 20 % of the window, m.
};

/// Analyses y(t) after the skip time (see the file comment for the method and the verdict).
/// @param t  sample times, s (dim n ≥ 2, strictly increasing, finite).
/// @param y  lateral displacement of one wheelset, m (dim n, finite).
/// @throws ferro::Error if t and y differ in size; if t is not strictly increasing or a value is
///   not finite (the message names the index); if fewer than 8 samples remain after the skip;
///   if an option is out of its range (the message names it).
HuntingMetrics AnalyseHunting(std::span<const double> t, std::span<const double> y,
                              const HuntingAnalysisOptions& options);

}  // namespace ferro::cosim
