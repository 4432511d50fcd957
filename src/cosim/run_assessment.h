#pragma once
/// @file The EN 14363 and EN 12299 assessment of a vehicle–track run (docs/assessment.md §7): the
/// run's histories recorded into buffers sized before the run (no allocation in the time-step
/// loop), then post-processed once at the end with src/assessment — the same code as
/// `ferro comfort`.
///
/// Recorded at every output frame (sampling rate f_s = 1 / (run.time_step · run.output_every)):
/// - per wheelset k its arc length s_k (m); per wheel w = 2k + side the forces Y_w (lateral, on
///   the rail, + left, N) and Q_w (vertical, + down, N) in the track frame T;
/// - the car body's floor at the EN 12299 measuring points — on the floor (run file
///   vehicle.floor_height above the top of rail) over the front bogie centre, at the car centre
///   and over the rear bogie centre — as an accelerometer fixed to the floor measures it: the
///   specific force f = a − g of that point, in the car-body frame V, m/s²:
///   <pre>
///     a_P = a_Vo + α × r + ω × (ω × r),   r = R_WV p_VP,   f_V = R_WVᵀ (a_P − g_W)
///   </pre>
///   (a_z at rest is +9.81 m/s²; the weightings and band-passes remove the constant);
/// - per bogie frame G (vehicle.bogie_frames) the specific force at its origin in G, lateral and
///   vertical, m/s²; and per wheelset the lateral specific force of its bogie frame (the nearest
///   in x at t = 0) at the point of G above the wheelset's centre (EN 14363's ÿ+ over the axle);
/// - per wheelset its lateral shift y and yaw angle in T (the angle of attack), and per wheel the
///   contact angle of its largest contact (the curving table).
///
/// The assessment is of the section after run.skip_time (the transient of the release left out):
/// - EN 14363 per wheel (Y/Q)_2m, Y_qst, Q_qst, Q_max (P99.85), ΔQ/Q of the 20 Hz low-passed Q;
///   per axle (ΣY)_2m against α (10 kN + P/3); the car-body ÿ*, z̈* over the bogies (0.4–10 Hz);
///   the bogie frames' ÿ+, z̈+ (0.4–10 Hz, reported without a limit); the instability criterion:
///   per axle the sliding r.m.s. of ΣY and per wheelset that of its bogie frame's ÿ+ over it,
///   f0 ± 2 Hz over 100 m (assessment::AssessStability), against (ΣY)_2m,lim/2 and (12 − m+/5)/2;
/// - EN 12299 at each floor point: N_MV (standard method), Cc, Sperling's Wz. A section shorter
///   than 5 min gives a partial-period N_MV, flagged (RideComfortResult::partial).
/// The sliding means run over s_k(t) = s_k(0) + V t, so that every wheel's windows sit at the
/// same distances travelled.
///
/// Contact chatter: per wheel the r.m.s. rate of change of the unfiltered Q, the largest over
/// the section's 0.5 s windows;
/// above kChatterRate Q0/s the run's unfiltered maxima of Q, Y/Q and ΣY are those of a contact
/// rattling, not of rolling (WheelRunAssessment::chatter; docs/assessment.md §7.2).
///
/// Curving (docs/assessment.md §7.1): on a curve, the quasi-static values of its constant part —
/// the frames after skip_time in which every wheelset is on the arc of the sharpest curve
/// travelled (|κ| within 1 % of its largest value) — are the medians (P50) there of: each
/// wheelset's lateral shift and angle of attack, each wheel's 20 Hz Y and Q and contact angle,
/// and each axle's 20 Hz ΣY; with the share of frames in which a wheel's contact angle is at or
/// above 45° (flange contact). Beside them the force balance of steady curving: the rails carry
/// the vehicle's weight and centrifugal force, F = M (V² κ − g) on the vehicle (κ the curvature
/// vector of the centreline, V the speed on the arc from the wheelsets' s), so that the wheels'
/// ΣY = −F·n_T and ΣQ = F·b_T in T at the arc's middle.

#include <array>
#include <string>
#include <vector>

#include "assessment/en14363.h"
#include "assessment/ride_comfort.h"
#include "cosim/cosimulation.h"

namespace ferro::cosim {

/// The floor measuring points of EN 12299, in this order.
inline constexpr int kFloorPoints = 3;
inline constexpr const char* kFloorPointNames[kFloorPoints] = {"front", "centre", "rear"};

/// The points of the car body above the front bogie centre, at the car centre and above the rear
/// bogie centre (the mean x of each half of the wheelsets at t = 0), at the height `height_V`
/// above the car body's origin, in V (m). Without a car body or with fewer than 2 wheelsets: zeros.
std::array<Vec3, kFloorPoints> CarbodyMeasuringPoints(const CoupledModel& model, double height_V);

/// The bogie frame of each wheelset, for EN 14363's ÿ+ over the axle: the index into
/// model.bogie_frames of the frame nearest to the wheelset in x at t = 0 (−1 without bogie
/// frames), and the point of that frame above the wheelset's centre, in G (m; y = z = 0).
struct AxleBogieFrame {
  int bogie{-1};
  Vec3 p_G{Vec3::Zero()};
};
std::vector<AxleBogieFrame> BogieFramesOverWheelsets(const CoupledModel& model);

/// The acceleration in W of the point p_BP (m, in B) fixed in body `body`, from the state and
/// the accelerations vdot of the multibody output sample: a_Bo + R (α × p + ω × (ω × p)), with ω
/// and α in B (multibody/state_layout.h).
Vec3 CalcPointAcceleration(const multibody::State& state, const VecX& vdot, int body, const Vec3& p_BP);

/// The histories a run's assessment needs, one row per output frame. Sized once (Reserve); the
/// recorder fills rows without allocating.
struct RunHistory {
  Eigen::Index size{0};  ///< frames recorded.
  VecX t_s;              ///< (capacity) time, s.
  MatX s_m;              ///< (capacity x n_wheelsets) arc length of each wheelset, m.
  MatX y_n;              ///< (capacity x n_wheels) Y per wheel w = 2k + side, N.
  MatX q_n;              ///< (capacity x n_wheels) Q per wheel, N.
  MatX floor_m_s2;  ///< (capacity x 3 kFloorPoints) specific force at point i, axis j (x, y, z): column 3i + j, in V.
  MatX
      bogie_m_s2;  ///< (capacity x 2 n_bogies) lateral (2b) and vertical (2b + 1) specific force of bogie frame b, in G.
  MatX
      bogie_over_axle_m_s2;  ///< (capacity x n_wheelsets, or 0 columns without bogies) lateral specific force of wheelset k's bogie frame above it, in G.
  MatX lateral_m;            ///< (capacity x n_wheelsets) lateral shift y of each wheelset in T, m.
  MatX yaw_rad;              ///< (capacity x n_wheelsets) yaw of each wheelset in T (angle of attack), rad.
  MatX contact_angle_rad;    ///< (capacity x n_wheels) contact angle of each wheel's largest contact, rad.
  bool has_carbody{false};

  /// Allocates `capacity` rows for n_wheelsets, n_bogies (and the floor points if has_carbody).
  void Reserve(Eigen::Index capacity, int num_wheelsets, int num_bogies, bool carbody);
  Eigen::Index capacity() const { return t_s.size(); }
};

/// Records a RunHistory from the run's frames (a RunObserver: pair it with the result writer).
/// OnFrame allocates nothing while the frames fit the capacity reserved for the run's duration;
/// past it (a run longer than announced) the buffers grow by doubling.
class RunHistoryRecorder final : public RunObserver {
 public:
  /// `bogie_frames`: body indices of the bogie frames (may be empty). References are kept.
  RunHistoryRecorder(const CoupledModel& model, const RunParameters& parameters);
  bool OnFrame(const RunFrame& frame) override;
  void SaveState(const std::string& prefix, StateArchive* archive) const override;
  void RestoreState(const std::string& prefix, const StateArchive& archive) override;
  const RunHistory& history() const { return history_; }
  /// The floor measuring points in V, m.
  const std::array<Vec3, kFloorPoints>& floor_points() const { return floor_points_; }

 private:
  const CoupledModel& model_;
  RunHistory history_{};
  std::array<Vec3, kFloorPoints> floor_points_{};
  std::vector<AxleBogieFrame> axle_bogies_{};
};

/// What the assessment needs besides the histories.
struct RunAssessmentInput {
  double sampling_rate_hz{1000.0};           ///< f_s of the history, Hz.
  double speed_m_s{25.0};                    ///< V, m/s (> 0).
  double skip_time_s{1.0};                   ///< the section starts here, s.
  std::vector<double> static_wheel_loads{};  ///< (n_wheels) Q0, N.
  std::vector<double> bogie_masses{};        ///< (n_bogies) kg (reported; the ÿ+ limit).
  std::vector<int> axle_bogie{};             ///< (n_wheelsets) index of each wheelset's bogie frame, −1 none.
  double min_curve_radius_m{0.0};            ///< smallest |R| under the vehicle in the section, m (+∞ straight).
  /// The constant part of the sharpest curve travelled (has_arc false on straight track).
  bool has_arc{false};
  double arc_s_begin_m{0.0}, arc_s_end_m{0.0};  ///< its extent along the centreline, m.
  double arc_radius_m{0.0};                     ///< 1/|κ| there, m.
  double arc_cant_angle_rad{0.0};               ///< roll of T about its x axis there, rad (+ left rail up).
  Vec3 arc_curvature_T{Vec3::Zero()};           ///< κ = dt/ds in T at the arc's middle, 1/m.
  Vec3 arc_gravity_T{Vec3::Zero()};             ///< gravity in T there, m/s².
  double vehicle_mass_kg{0.0};                  ///< M, the sum of the vehicle's bodies' masses.
};

/// Options: the standards' defaults.
struct RunAssessmentOptions {
  assessment::En14363Options en14363{};
  assessment::RideComfortOptions comfort{};
  assessment::RideAccelerationLimits ride_limits{};
  double track_shift_alpha{1.0};  ///< α of (ΣY)_lim: 1 passenger stock, 0.85 freight.
  double unloading_limit{0.6};    ///< (ΔQ/Q)_lim, as summary.json's raw check.
};

/// One wheel's EN 14363 values.
struct WheelRunAssessment {
  assessment::WheelAssessment forces{};
  assessment::WheelForceLimits limits{};
  double max_unloading{0.0};  ///< −P0.15 of (Q_f − Q0)/Q0 (Q_f the 20 Hz low-passed Q).
  bool q_max_pass{true}, y_qst_pass{true}, q_qst_pass{true}, unloading_pass{true};
  /// The unfiltered wheel load's rate of change ΔQ/Δt between frames: the largest of its
  /// r.m.s. values over the section's windows of kChatterWindow, N/s; above kChatterRate · Q0 the
  /// contact chatters (the file comment).
  double q_rate_rms{0.0};
  bool chatter{false};
};

/// The wheel-load rate (the largest r.m.s. of ΔQ/Δt over a window, in units of Q0 per second)
/// above which a wheel's contact is reported as chattering: a sustained oscillation of amplitude
/// Q0 at 56 Hz, which rolling on track does not make (the realistic-track runs: 17–110 Q0/s,
/// dipped welds included; a wheel rattling between its flange root and flange flank,
/// 1100–1350 Q0/s on rigid track and 430–550 Q0/s on the FE track; docs/assessment.md §7.2).
inline constexpr double kChatterRate = 250.0;
/// The window of that r.m.s., s: long enough that a wheel rolling over a dipped weld (a P2
/// oscillation of 1.4 Q0 at 60 Hz lasting 50 ms: 120 Q0/s over the window) is not reported.
inline constexpr double kChatterWindow = 0.5;

/// Quasi-static curving on the constant part of the curve (see the file comment). Medians over
/// the part; `evaluated` false (and `note` why) on straight track or when the part is shorter
/// than 2 m of travel.
struct CurvingAssessment {
  bool evaluated{false};
  std::string note{};
  double radius_m{0.0}, cant_angle_rad{0.0};
  double arc_s_begin_m{0.0}, arc_s_end_m{0.0};        ///< the arc along the centreline, m
  double t_start_s{0.0}, t_end_s{0.0};                ///< the frames with every wheelset on it, s
  double length_m{0.0};                               ///< travelled in them, m
  double speed_m_s{0.0};                              ///< V on the arc (wheelset 0's Δs/Δt), m/s
  std::vector<double> lateral_m{}, yaw_rad{};         ///< (n_wheelsets) P50 of y and of the yaw
  std::vector<double> y_qst_n{}, q_qst_n{};           ///< (n_wheels) P50 of the 20 Hz Y and Q
  std::vector<double> contact_angle_rad{};            ///< (n_wheels) P50 of the largest contact's angle
  std::vector<double> flange_share{};                 ///< (n_wheels) share of frames with that angle ≥ 45°
  std::vector<double> sum_y_qst_n{};                  ///< (n_wheelsets) P50 of the 20 Hz ΣY per axle
  double sum_y_n{0.0}, sum_q_n{0.0};                  ///< Σ over the wheels of their Y_qst, Q_qst
  double balance_sum_y_n{0.0}, balance_sum_q_n{0.0};  ///< the same from M (V² κ − g)
};

/// The run's assessment. Empty vectors where a part could not be evaluated (`notes` says why).
struct RunAssessment {
  bool evaluated{false};             ///< the EN 14363 section was long enough (≥ 2 m).
  std::vector<std::string> notes{};  ///< what was not evaluated, and why; short records.
  double section_t_start_s{0.0}, section_t_end_s{0.0}, section_length_m{0.0};
  double curve_radius_m{0.0};
  std::vector<WheelRunAssessment> wheels{};         ///< (n_wheels)
  std::vector<assessment::AxleAssessment> axles{};  ///< (n_wheelsets)
  VecX window_distance_m;                           ///< (n_windows) window centres, distance travelled since t = 0, m.
  VecX window_t_s;                                  ///< (n_windows) time the wheelsets pass the window centre, s.
  MatX y_over_q_2m;                                 ///< (n_windows x n_wheels) (Y/Q)_2m.
  MatX sum_y_2m_n;                                  ///< (n_windows x n_wheelsets) (ΣY)_2m, N.
  /// Car body ÿ* (0) and z̈* (1) over the front (0) and rear (1) bogie: carbody[point][axis].
  std::vector<std::array<assessment::AccelerationAssessment, 2>> carbody{};
  /// Bogie frame ÿ+ (0) and z̈+ (1), 0.4–10 Hz, without a limit (max_pass, rms_pass true).
  std::vector<std::array<assessment::AccelerationAssessment, 2>> bogies{};
  /// The instability criterion per axle: ΣY (normal method) and its bogie frame's ÿ+ over it
  /// (simplified method; not evaluated without a bogie frame). Not evaluated when the section
  /// is shorter than 100 m.
  std::vector<assessment::StabilityAssessment> axle_stability{}, bogie_stability{};
  VecX accel_t_s;          ///< (n_section) times of the band-passed accelerations, s.
  MatX carbody_band_m_s2;  ///< (n_section x 4) ÿ*_front, ÿ*_rear, z̈*_front, z̈*_rear.
  std::vector<assessment::RideComfortResult> comfort{};  ///< (kFloorPoints) or empty.
  double comfort_duration_s{0.0};
  bool comfort_short{false};  ///< the section is shorter than the 5 min EN 12299 asks.
  bool all_pass{true};        ///< every EN 14363 check with a limit passed.
  CurvingAssessment curving{};
};

/// Post-processes the histories (docs/assessment.md §7).
/// @throws ferro::Error if the input's sizes do not match the history or V ≤ 0.
RunAssessment AssessRun(const RunHistory& history, const RunAssessmentInput& input,
                        const RunAssessmentOptions& options = {});

/// The input of AssessRun for a run of `model` with `parameters` (Q0 from the vehicle side, the
/// curve radius from the track reference over the section travelled).
RunAssessmentInput MakeRunAssessmentInput(const CoupledModel& model, const RunParameters& parameters,
                                          const std::vector<double>& static_wheel_loads);

}  // namespace ferro::cosim
