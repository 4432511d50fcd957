#pragma once
/// @file EN 14363 post-processing of wheel–rail forces: the low-pass filtering of Y and Q, the
/// 2 m sliding mean over distance, section statistics (percentiles, quasi-static values) and the
/// running-safety and track-loading limits with pass/fail.
///
/// Signal processing (EN 14363:2005 as transcribed by gensys.se, "Acceptance test according to
/// UIC 518 and EN 14363"; the 2016 edition was not available to us: UNVERIFIED there):
///
/// | quantity                       | filter              | method                       | statistic           |
/// |--------------------------------|---------------------|------------------------------|---------------------|
/// | (ΣY)_2m track shift force      | low-pass ≥ 20 Hz    | 2 m sliding mean, 0.5 m step | P0.15 %, P99.85 %   |
/// | (Y/Q)_2m per wheel             | low-pass ≥ 20 Hz    | 2 m sliding mean, 0.5 m step | P0.15 %, P99.85 %   |
/// | Q wheel force                  | low-pass 20 Hz      | —                            | P99.85 %            |
/// | Y_qst, Q_qst quasi-static      | low-pass ≥ 20 Hz    | —                            | P50 % (median)      |
/// | ÿ*, z̈* car-body accelerations  | band-pass 0.4–10 Hz | —                            | P0.15/P99.85, r.m.s.|
///
/// The filter type and order are not in that transcription: we use a Butterworth low-pass of
/// order 4 (UNVERIFIED), applied forward in time (causal).
///
/// Limits (EN 14363 / Prud'homme; docs/assessment.md §5):
/// <pre>
///   (ΣY)_lim = α (10 kN + P/3)      P static axle load (kN), α = 1 (passenger stock, locomotives), 0.85 (freight)
///   (Y/Q)_lim = 0.8                 curve radius R ≥ 250 m (straight track: R = ∞)
/// </pre>
/// For R < 250 m the standard's small-radius criterion is not implemented (UNVERIFIED): the
/// wheel's Y/Q check is then reported as "no limit".
///
/// Track-loading and ride limits (UNVERIFIED: the values as commonly quoted from EN 14363:2005 /
/// UIC 518 for passenger coaches, not checked against the standard's text; docs/assessment.md §5.3):
/// <pre>
///   Q_lim = min(90 kN + Q0, Q_V)    Q_V = 200, 190, 180, 170, 160 kN for V ≤ 160, 200, 250, 300, > 300 km/h
///   Y_qst,lim = 60 kN,  Q_qst,lim = 145 kN
///   ÿ*_max,lim = 2.5 m/s²,  z̈*_max,lim = 2.5 m/s²,  ÿ*_rms,lim = 0.5 m/s²,  z̈*_rms,lim = 0.75 m/s²
/// </pre>
///
/// Running stability (the instability criterion; gensys.se's transcription gives its processing,
/// "ΣY, f0 ± 2 Hz, sliding r.m.s."; the window, step and limits are the forms commonly quoted
/// from EN 14363:2005 / UIC 518, UNVERIFIED against the standard's text; docs/assessment.md §5.4):
/// <pre>
///   x_f = band-pass of x at f0 ± 2 Hz        (Butterworth band-pass, prototype order 4: UNVERIFIED order)
///   x_rms(c) = √( (1/L) ∫_{c−L/2}^{c+L/2} x_f² ds ),   L = 100 m, centres every 10 m
///   (ΣY)_rms,lim = (ΣY)_2m,lim / 2 = α (10 kN + P/3) / 2                    per axle (normal method)
///   ÿ+_rms,lim  = (12 − m+/5) / 2 m/s²,  m+ the bogie mass in t              bogie frame over each wheelset (simplified)
/// </pre>
/// f0 is the frequency of the instability; a simulated run need not have one, so f0 is taken as
/// the centre, in [3, 15] Hz every 0.5 Hz, whose band gives the largest sliding r.m.s.: for a
/// hunting run the hunting frequency, otherwise the worst band (conservative).
///
/// Units: forces in N, distances in m, frequencies in Hz. Y is the lateral wheel–rail force on
/// the wheel in the track frame T (positive along Ty, to the left), Q the vertical one (≥ 0);
/// ΣY the sum of the two wheels' Y of one axle (docs/cosim.md).

#include <optional>
#include <span>

#include "common/eigen_types.h"

namespace ferro::assessment {

/// The window and step of the sliding mean over distance.
struct SlidingMeanOptions {
  double window_m{2.0};  ///< window length L, m (> 0).
  double step_m{0.5};    ///< distance between window centres, m (> 0).
};

/// The sliding mean over distance of a signal x(s) sampled at increasing positions s_j:
/// <pre>
///   x̄(c) = (1/L) ∫_{c−L/2}^{c+L/2} x(s) ds,    c = s_0 + L/2 + k·step,  c + L/2 ≤ s_{n−1}
/// </pre>
/// with x linear between samples (the integral is exact for piecewise-linear x; O(h²) for a
/// smooth one, h the sample spacing). Only full windows are evaluated.
/// @param s (dim n ≥ 2) positions, m, strictly increasing.
/// @param x (dim n) values.
/// @param centres_m if not null, receives the window centres c (dim m).
/// @returns (dim m) the means x̄(c); empty if the record is shorter than L.
/// @throws ferro::Error if the sizes differ, n < 2, s does not increase strictly, or an option ≤ 0.
VecX SlidingMeanOverDistance(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& x,
                             const SlidingMeanOptions& options = {}, VecX* centres_m = nullptr);

/// Percentiles of a signal over a section (EN 14363's statistical values).
struct SectionStatistics {
  double p_low{0.0};    ///< P0.15 %.
  double median{0.0};   ///< P50 % (the quasi-static value).
  double p_high{0.0};   ///< P99.85 %.
  double max_abs{0.0};  ///< max(|P0.15 %|, |P99.85 %|): the value checked against a limit.
};

/// Percent points of the statistics.
struct SectionPercentiles {
  double low{0.15};
  double high{99.85};
};

/// The section statistics of `values` (any order).
/// @throws ferro::Error if values is empty.
SectionStatistics CalcSectionStatistics(const Eigen::Ref<const VecX>& values, const SectionPercentiles& p = {});

/// The instability criterion's processing (see the file comment).
struct StabilityOptions {
  double half_band_hz{2.0};  ///< the band is f0 ± half_band_hz (> 0).
  int order{4};              ///< order of the Butterworth band-pass's low-pass prototype (UNVERIFIED), 1 … 8.
  SlidingMeanOptions sliding{100.0, 10.0};  ///< the sliding r.m.s.: 100 m windows every 10 m.
  double f0_min_hz{3.0};                    ///< lowest band centre tried, Hz (> half_band_hz).
  double f0_max_hz{15.0};                   ///< highest band centre tried, Hz (≥ f0_min_hz).
  double f0_step_hz{
      0.5};  ///< between the centres tried, Hz (> 0; the band is flat to 2e-5 within ±0.25 Hz of its centre).
};

/// The instability criterion applied to one signal.
struct StabilityAssessment {
  bool evaluated{false};  ///< false: the section is shorter than one window (nothing else is set).
  double f0_hz{0.0};      ///< the band centre of the largest sliding r.m.s., Hz.
  double max_rms{0.0};    ///< the largest sliding r.m.s. in that band (unit of the signal).
  double at_m{0.0};       ///< where it is: its window centre, as a position s (m).
  double limit{0.0};      ///< its limit (unit of the signal).
  bool pass{true};        ///< max_rms ≤ limit (true when not evaluated).
};

/// The filtering and evaluation of EN 14363 wheel and axle forces.
struct En14363Options {
  double lowpass_hz{20.0};       ///< low-pass cut-off, Hz (> 0; the 2005 table says ≥ 20 Hz for ΣY, Y/Q).
  int lowpass_order{4};          ///< Butterworth order (UNVERIFIED), 1 … 16.
  SlidingMeanOptions sliding{};  ///< 2 m window, 0.5 m step.
  SectionPercentiles percentiles{};
  double accel_highpass_hz{0.4};  ///< lower edge of the ÿ*, z̈* band-pass, Hz (> 0).
  double accel_lowpass_hz{10.0};  ///< upper edge, Hz (> accel_highpass_hz).
  int accel_order{4};             ///< Butterworth order of each edge (UNVERIFIED), 1 … 8.
  StabilityOptions stability{};   ///< the instability criterion.
};

/// Running-safety check of one wheel over a section.
struct WheelAssessment {
  SectionStatistics y_over_q_2m{};         ///< statistics of (Y/Q)_2m.
  std::optional<double> y_over_q_limit{};  ///< 0.8 for R ≥ 250 m; none for R < 250 m.
  bool y_over_q_pass{true};                ///< y_over_q_2m.max_abs ≤ limit (true if there is no limit).
  double y_qst_n{0.0};                     ///< quasi-static Y (P50 of the filtered Y), N.
  double q_qst_n{0.0};                     ///< quasi-static Q (P50 of the filtered Q), N.
  double q_max_n{0.0};                     ///< P99.85 of the filtered Q, N.
};

/// Track-loading check of one axle over a section.
struct AxleAssessment {
  SectionStatistics sum_y_2m{};  ///< statistics of (ΣY)_2m, N.
  double sum_y_limit_n{0.0};     ///< α (10 kN + P/3), N.
  bool sum_y_pass{true};         ///< sum_y_2m.max_abs ≤ limit.
};

/// The EN 14363 track-loading limits of one wheel (UNVERIFIED values, see the file comment).
struct WheelForceLimits {
  double q_max_n{0.0};      ///< Q_lim = min(90 kN + Q0, Q_V), N.
  double y_qst_n{60.0e3};   ///< Y_qst,lim, N.
  double q_qst_n{145.0e3};  ///< Q_qst,lim, N.
};

/// The track-loading limits for the static wheel load Q0 (N, ≥ 0) at the speed V (m/s, ≥ 0).
/// @throws ferro::Error if Q0 or V is negative or not finite.
WheelForceLimits TrackLoadingLimits(double static_wheel_load_n, double speed_m_s);

/// The ride limits of the car-body accelerations ÿ*, z̈* (UNVERIFIED values), m/s².
struct RideAccelerationLimits {
  double lateral_max{2.5};
  double vertical_max{2.5};
  double lateral_rms{0.5};
  double vertical_rms{0.75};
};

/// One car-body acceleration over a section: the 0.4–10 Hz band-passed signal's statistics.
struct AccelerationAssessment {
  SectionStatistics band{};    ///< P0.15, P50, P99.85 of the band-passed acceleration, m/s².
  double rms_m_s2{0.0};        ///< r.m.s. of the band-passed acceleration, m/s².
  double max_limit_m_s2{0.0};  ///< limit of band.max_abs.
  double rms_limit_m_s2{0.0};  ///< limit of rms_m_s2.
  bool max_pass{true};
  bool rms_pass{true};
};

/// The EN 14363 acceleration band-pass (Butterworth high-pass at options.accel_highpass_hz and
/// low-pass at options.accel_lowpass_hz, each of options.accel_order) applied to a at fs_hz,
/// starting from the steady state of a[0] (gravity or a constant curving acceleration is removed
/// without a transient).
/// @throws ferro::Error if fs_hz ≤ 2·accel_lowpass_hz or the band is empty.
VecX BandPassAcceleration(double fs_hz, const Eigen::Ref<const VecX>& a, const En14363Options& options = {});

/// Band-passes a car-body acceleration (m/s², at fs_hz) and checks its max(|P0.15|, |P99.85|)
/// against max_limit and its r.m.s. against rms_limit (m/s², > 0).
/// @throws ferro::Error as BandPassAcceleration, and if a is empty or a limit is not > 0.
AccelerationAssessment AssessCarbodyAcceleration(double fs_hz, const Eigen::Ref<const VecX>& a, double max_limit_m_s2,
                                                 double rms_limit_m_s2, const En14363Options& options = {});

/// (Y/Q)_lim for the curve radius R (m, > 0; +∞ for straight track): 0.8 for R ≥ 250 m, none
/// below (UNVERIFIED small-radius criterion, not implemented).
std::optional<double> YOverQLimit(double curve_radius_m);

/// (ΣY)_lim = α (10 kN + P/3) in N, for the static axle load P in N (≥ 0) and α in (0, 1].
/// @throws ferro::Error if P < 0 or α is outside (0, 1].
double TrackShiftForceLimit(double static_axle_load_n, double alpha = 1.0);

/// Filters Y and Q (low-pass), forms Y/Q (set to 0 where the filtered Q ≤ 0, a lifted wheel,
/// which the Q statistics show), takes its 2 m sliding mean and checks it against YOverQLimit.
/// @param fs_hz sampling rate of y_n and q_n, Hz (> 2·lowpass_hz).
/// @param s (dim n) position of the wheel along the track, m, strictly increasing.
/// @param y_n, q_n (dim n) lateral and vertical wheel–rail force, N.
/// @param y_over_q_2m if not null, receives the 2 m means (Y/Q)_2m, one per window (centres as
///        SlidingMeanOverDistance's).
/// @param q_filtered_n if not null, receives the low-passed Q, N (dim n).
/// @throws ferro::Error if the sizes differ, fs_hz ≤ 2·lowpass_hz, or the section is shorter than 2 m.
WheelAssessment AssessWheel(double fs_hz, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& y_n,
                            const Eigen::Ref<const VecX>& q_n, double curve_radius_m,
                            const En14363Options& options = {}, VecX* y_over_q_2m = nullptr,
                            VecX* q_filtered_n = nullptr);

/// Filters ΣY (low-pass), takes its 2 m sliding mean and checks it against
/// TrackShiftForceLimit(P, α).
/// @param sum_y_2m if not null, receives the 2 m means (ΣY)_2m, N, one per window.
/// @throws ferro::Error as AssessWheel, and if P < 0 or α is outside (0, 1].
AxleAssessment AssessAxle(double fs_hz, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& sum_y_n,
                          double static_axle_load_n, double alpha = 1.0, const En14363Options& options = {},
                          VecX* sum_y_2m = nullptr);

/// (ΣY)_rms,lim = TrackShiftForceLimit(P, α) / 2 in N: the instability criterion's limit of an
/// axle's sliding r.m.s. of ΣY (UNVERIFIED form, the file comment).
/// @throws ferro::Error as TrackShiftForceLimit.
double TrackShiftForceRmsLimit(double static_axle_load_n, double alpha = 1.0);

/// The bogie mass from which (12 − m+/5) is no longer > 0: no ÿ+ limit, kg.
inline constexpr double kBogieMassWithoutYPlusLimitKg = 60.0e3;

/// ÿ+_rms,lim = (12 − m+/5)/2 m/s² for the bogie mass m+ (kg; in tonnes in the formula): the
/// simplified instability criterion's limit of the bogie frame's lateral acceleration (UNVERIFIED).
/// @throws ferro::Error if m+ is not in (0, kBogieMassWithoutYPlusLimitKg) (the limit would not be > 0).
double BogieFrameAccelerationRmsLimit(double bogie_mass_kg);

/// The band-pass of the instability criterion, f0 ± options.half_band_hz (ButterworthBandPass of
/// options.order: flat across the band, −3 dB at its edges), applied to x at fs_hz from the
/// steady state of x[0] (a quasi-static curving force or acceleration passes without a transient).
/// @throws ferro::Error if f0 ≤ half_band, fs_hz ≤ 2 (f0 + half_band) or the order is outside [1, 8].
VecX BandPassAround(double fs_hz, const Eigen::Ref<const VecX>& x, double f0_hz, const StabilityOptions& options = {});

/// The instability criterion on the signal x(s) sampled at fs_hz at the positions s (m, strictly
/// increasing): for each band centre f0 tried, the sliding r.m.s. of the band-passed x; the band
/// with the largest one decides (f0_hz, max_rms), checked against `limit` (> 0).
/// @param rms if not null, receives that band's sliding r.m.s. values (one per window).
/// @throws ferro::Error as BandPassAround and SlidingMeanOverDistance, and if limit ≤ 0 or the
///         f0 range is empty.
StabilityAssessment AssessStability(double fs_hz, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& x,
                                    double limit, const StabilityOptions& options = {}, VecX* rms = nullptr);

/// The simplified statistical evaluation of a test zone (EN 14363:2005 as commonly described;
/// the method's constants are UNVERIFIED against the standard's text; docs/assessment.md §5.5):
/// from one value x_i per section of the zone (its statistical value, e.g. max(|P0.15|, |P99.85|)),
/// <pre>
///   x̄ = (1/n) Σ x_i,   s = √(Σ (x_i − x̄)² / (n − 1)),   x̂ = x̄ + k s
/// </pre>
/// with k = kTestZoneSafetyFactor for running safety and track loading, kTestZoneRideFactor for
/// the ride characteristics.
inline constexpr double kTestZoneSafetyFactor = 3.0;
inline constexpr double kTestZoneRideFactor = 2.2;

/// The estimate of one quantity over a test zone.
struct TestZoneEstimate {
  int sections{0};
  double mean{0.0}, std_dev{0.0}, k{0.0}, estimate{0.0};
  double largest{0.0};  ///< the largest section value, for comparison
};

/// x̂ = x̄ + k s over the section values (n ≥ 2, finite; k ≥ 0).
/// @throws ferro::Error if there are fewer than 2 values, one is not finite, or k < 0.
TestZoneEstimate EstimateTestZone(std::span<const double> section_values, double k);

/// The EN 14363 force low-pass (Butterworth of options.lowpass_order at options.lowpass_hz)
/// applied to x at fs_hz, starting from the steady state of x[0].
/// @throws ferro::Error if fs_hz ≤ 2·lowpass_hz.
VecX LowPassForce(double fs_hz, const Eigen::Ref<const VecX>& x, const En14363Options& options = {});

}  // namespace ferro::assessment
