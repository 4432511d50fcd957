#pragma once
/// @file The vehicle–track run (paper §8–9): which vehicle, which track, which contact, how fast
/// and for how long; what one run may change (RunParameters) and the critical-speed search's
/// settings. Filled by io/ from a run file (docs/model-format.md, "Run file"); SI inside.

#include <string>
#include <vector>

#include "common/diagnostics.h"

namespace ferro::cosim {

/// How the track under the vehicle is modelled.
enum class TrackFlexibility {
  kRigid,     ///< The rails are the nominal geometry plus irregularities; no deformation.
  kFlexible,  ///< The FE track (paper §4–6), co-simulated with the vehicle (paper §8).
};

/// Where the two codes run.
enum class Deployment {
  kInProcess,  ///< One program (the default).
  kMapped,     ///< Two programs exchanging through a memory-mapped file (paper §8).
};

/// The FE track used under the vehicle.
enum class FlexibleTrackExtent {
  kWholeTrack,  ///< Every sleeper of the track model is integrated at every step.
  kWindow,  ///< A window of the track's structure travelling with the vehicle (any track of one track type; docs/cosim.md §2a).
};

/// Rigid track's rails as a mass on spring–dampers under each wheel, moving with it (the "track
/// body" of commercial codes; docs/cosim.md §1): the contact then acts in series with the
/// track's receptance at low frequency instead of against an immovable rail, which bounds the
/// wheel–rail forces on irregular track and damps the wheelset's bounce on its Hertz springs.
/// Per wheel, in the track frame T:  m ÿ_r + c_y ẏ_r + k_y y_r = F_y,  m z̈_r + c_z ż_r + k_z z_r = F_z,
/// F the contact force on the rail. Defaults: vertical M_t, K_t, C_t of Jenkins et al. (1974) for
/// UK concrete-sleeper track (docs/references.md), K_t also the static vertical stiffness of the
/// shipped FE track under one wheel (149 MN/m); lateral k_y the shipped FE track's static lateral
/// stiffness at the rail axis (70 MN/m), c_y for the vertical damping ratio 0.144.
struct RailBodySpec {
  bool enabled{true};
  double mass{245.0};                  ///< kg per wheel, > 0
  double vertical_stiffness{150.0e6};  ///< N/m, > 0
  double vertical_damping{55.4e3};     ///< N s/m, ≥ 0
  double lateral_stiffness{70.0e6};    ///< N/m, > 0
  double lateral_damping{37.8e3};      ///< N s/m, ≥ 0
};

/// Limits that stop a run as a derailment, judged on accepted states (docs/cosim.md §5). The
/// defaults are geometric: new S1002 wheels on 60E1 touch the gauge corner with the flange at
/// about 7 mm of lateral shift, and at 45 mm the flange (32.5 mm thick) has passed the gauge
/// corner onto the rail head; 30 mm above the rail is more than a flange height (28 mm).
struct DerailmentLimits {
  double lateral{0.045};  ///< |y| of a wheelset beyond this: the flange has climbed, m
  double lift{0.030};     ///< a wheel's gap to its rail beyond this, m
};

struct VehicleRunSpec {
  std::string model_file{};              ///< Multibody model file (resolved path).
  std::vector<std::string> wheelsets{};  ///< Body names, front to back.
  std::string carbody{};                 ///< Body name for the carbody accelerations.
  /// Bodies of the bogie frames, front to back (their accelerations ÿ+, z̈+; may be empty).
  std::vector<std::string> bogie_frames{};
  /// Height of the car-body floor above the top of rail at assembly, m: the EN 12299 measuring
  /// points (and ÿ*, z̈*) are on the floor there.
  double floor_height{1.2};
  SourceLocation where{};
};

struct RunSpec {
  std::string name{};
  std::string file{};  ///< The run file.
  VehicleRunSpec vehicle{};
  std::string track_file{};    ///< Track model file (resolved path).
  std::string contact_file{};  ///< Contact case file (resolved path).
  std::vector<TrackFlexibility> tracks{TrackFlexibility::kFlexible, TrackFlexibility::kRigid};
  Deployment deployment{Deployment::kInProcess};
  FlexibleTrackExtent extent{FlexibleTrackExtent::kWindow};
  double window_length{60.0};          ///< m, window extent (kWindow).
  double rail_axis_depth{0.09105};     ///< top of rail to the rail beam axis, m (60E1).
  double speed{25.0};                  ///< m/s, > 0.
  double duration{20.0};               ///< s, > 0.
  double start_s{0.0};                 ///< Arc length of the carbody centre at t = 0, m.
  double initial_lateral_offset{0.0};  ///< Lateral offset of the whole vehicle at t = 0, m.
  double initial_yaw{0.0};             ///< rad.
  double skip_time{1.0};               ///< The transient omitted from plots and metrics, s.
  /// Irregularities fade in (raised cosine) over this length ahead of the front wheelset's start,
  /// and are 0 behind it: the car starts settled on the design geometry, m (0: no fade).
  double irregularity_run_in{20.0};
  double track_time_step{1e-4};  ///< Δt of the track and of the exchange, s.
  /// The track's predictor–corrector stop test in a coupled run (replacing the track file's):
  /// the default ε_v = ε_d·γ/(βΔt) makes the two criteria equally strict (docs/cosim.md §2).
  double track_tol_displacement{1e-9};  ///< ε_d, m
  double track_tol_velocity{2e-5};      ///< ε_v, m/s
  int track_max_iterations{30};
  RailBodySpec rail_body{};  ///< rigid-track runs only
  DerailmentLimits derailment{};
  /* Vehicle integrator (CVODE). */
  bool vehicle_bdf{false};
  double vehicle_rtol{1e-6};
  double vehicle_atol{1e-8};
  double vehicle_max_step{0.0};
  int output_every{10};  ///< CSV row every n exchange steps.
  int vtk_every{0};      ///< VTK frame every n exchange steps (0: none).
  /// Simulated s between the checkpoints of `ferro run` (a run resumes from its last one; 0: none).
  double checkpoint_every{1.0};
  SourceLocation where{};
};

/// What may differ between two runs of the same coupled model (a critical-speed search varies
/// them): passed to each run beside the model, which stays as built. DefaultRunParameters gives
/// the run file's values.
struct RunParameters {
  double speed{25.0};                  ///< V, m/s, > 0.
  double duration{20.0};               ///< s, > 0.
  double initial_lateral_offset{0.0};  ///< Lateral offset of the whole vehicle at t = 0, m.
  double initial_yaw{0.0};             ///< Yaw of the whole vehicle at t = 0, rad.
  double skip_time{1.0};               ///< The transient omitted from the metrics, s, ≥ 0.
  int vtk_every{0};                    ///< VTK frame every n exchange steps (0: none).
};

/// The run file's parameters of a run.
inline RunParameters DefaultRunParameters(const RunSpec& run) {
  RunParameters p;
  p.speed = run.speed;
  p.duration = run.duration;
  p.initial_lateral_offset = run.initial_lateral_offset;
  p.initial_yaw = run.initial_yaw;
  p.skip_time = run.skip_time;
  p.vtk_every = run.vtk_every;
  return p;
}

/// The critical-speed search of `ferro critical-speed` (cosim/critical_speed.h): bisection on
/// the speed V in [from, to] down to `resolution`, each a run of up to `duration` from the
/// lateral offset `lateral_offset`. The run file's critical_speed section (from_kmh, to_kmh,
/// resolution_kmh, duration, lateral_offset_mm); SI here.
struct CriticalSpeedSpec {
  double from{100.0 / 3.6};      ///< m/s, > 0
  double to{400.0 / 3.6};        ///< m/s, > from
  double resolution{5.0 / 3.6};  ///< Width of the final bracket, m/s, > 0.
  double duration{6.0};          ///< s per run, > 0 (shorter at high speed, so that the run stays on the track)
  double lateral_offset{5e-3};   ///< Initial lateral offset of every run, m, > 0.
};

/// The stability (bifurcation) diagram of `ferro stability-diagram` (cosim/stability_diagram.h):
/// at every speed from `from` to `to` in steps of `step`, one run from a small and one from a
/// large lateral offset, each of up to `duration`. The run file's stability_diagram section
/// (from_kmh, to_kmh, step_kmh, duration, small_offset_mm, large_offset_mm); SI here.
struct StabilityDiagramSpec {
  double from{100.0 / 3.6};     ///< m/s, > 0
  double to{300.0 / 3.6};       ///< m/s, > from
  double step{20.0 / 3.6};      ///< m/s, > 0; at most 200 speeds
  double duration{6.0};         ///< s per run, > 0 (shorter at high speed, as for the critical speed)
  double small_offset{0.5e-3};  ///< m, > 0: the small disturbance (the linear, growing-from-small branch)
  double large_offset{8e-3};    ///< m, > small_offset: the large one (the decaying-from-large branch)
};

}  // namespace ferro::cosim
