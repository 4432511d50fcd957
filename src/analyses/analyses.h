#pragma once
/// @file The analyses of Ferro as library calls: read the model file, build the model, run it
/// and write its results into a folder. The command-line program (src/cli) and the Python module
/// (python/) both call these, so that a run from either gives the same files and numbers; they
/// add only their own printing (the CLI) or conversion to arrays (Python).
///
/// Input problems go to a Diagnostics object (file:line:col, key, expected, got) and the
/// functions then return early (a null pointer or `ok == false`); numerical failures throw
/// NumericalError. Units are SI throughout; the result files state theirs in their headers.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "contact/contact_geometry.h"
#include "cosim/cosimulation.h"
#include "cosim/critical_speed.h"
#include "cosim/stability_diagram.h"
#include "io/contact_case_file.h"
#include "io/mbs_model_file.h"
#include "schema/override.h"
#include "io/run_file.h"
#include "multibody/mbs_simulator.h"
#include "track/static_analysis.h"
#include "track/track_dynamics.h"
#include "track/track_model.h"
#include "track/track_spec.h"

namespace ferro::analyses {

/// Where a model file comes from: the file at `path`, or YAML `text` (built from a Python dict,
/// say) that messages name `path` and whose relative file names resolve against `base_dir`.
struct ModelSource {
  std::string path{};
  std::optional<std::string> text{};
  std::string base_dir{};
  static ModelSource File(const std::string& path) { return {path, std::nullopt, ""}; }
};

/// Creates `dir` and its parents. @throws InputError ("--out: ...") if it cannot be created.
void MakeOutputDirectory(const std::string& dir);

// ---------------------------------------------------------------------------------------------
// Track model (track-static, track-dynamic).

/// A track model file read with its overrides, and its resolved echo (defaults included).
struct LoadedTrack {
  track::TrackSpec spec{};
  std::string resolved{};
};

/// Reads and validates a track model file. @returns null after reporting to `diagnostics` if the
/// file is invalid.
std::unique_ptr<LoadedTrack> LoadTrackFile(const ModelSource& source, const std::vector<schema::Override>& overrides,
                                           Diagnostics* diagnostics);

/// Builds the FE track of a validated spec.
/// @throws InputError with every preprocessor problem (file:line:col, key) if it cannot be built.
track::TrackModel BuildTrackModel(const track::TrackSpec& spec);

/// The static analysis K u = f (gravity and the static loads) of a track model, with its result
/// files in `out_dir`: summary.json, nodes.csv (displacements in m, rotations in rad, frame W),
/// track_undeformed.vtk, track_deformed.vtk.
struct TrackStaticRun {
  int num_nodes{0};
  int num_dofs{0};
  int num_beams{0};
  int num_springs{0};
  double build_seconds{0.0};  ///< mesh and assembly, s
  track::StaticSolution solution{};
};
/// @throws InputError with the preprocessor's problems if the FE track cannot be built.
TrackStaticRun RunTrackStatic(const LoadedTrack& loaded, const std::string& out_dir);

/// Progress of a time-stepping analysis: `done` of `total` steps at time `t` (s). Returning
/// false stops the run after this step: its results so far stay written, the state reached is
/// the last output row, and summary.json says "completed": false with t_end and a "failure"
/// ("interrupted by SIGINT …" when a signal was recorded, common/interrupt.h, else "stopped by
/// the caller …"). Called at every step: it must not allocate.
using StepProgressFn = std::function<bool(long done, long total, double t)>;

/// The track under moving loads (dynamic_analysis section), with history.csv (every
/// output_every steps), summary.json (with "completed", "t_end" and, when stopped, "failure")
/// and the VTK series in `out_dir`.
struct TrackDynamicRun {
  bool completed{false};  ///< every step was done (false: stopped by on_step)
  double t_end{0.0};      ///< the time reached, s
  std::string failure{};  ///< why it stopped, when !completed
  int num_dofs{0};
  long steps{0};                ///< steps done (the total unless stopped)
  double time_step{0.0};        ///< s
  double step_ms_mean{0.0};     ///< wall time per step, integration only, ms
  double iterations_mean{0.0};  ///< predictor–corrector iterations per step
  int iterations_max{0};
  double solves_mean{0.0};  ///< linear solves per step
  int vtk_frames{0};
  std::string summary_json{};  ///< the text of summary.json
};
/// What is known once the track and its integrator are set up, before the first step.
struct TrackDynamicSetup {
  int num_nodes{0};
  int num_dofs{0};
  double build_seconds{0.0};       ///< mesh and assembly, s
  double initialise_seconds{0.0};  ///< static state and K_eff factorisation, s
  const track::TrackDynamics* dynamics{nullptr};
};
/// @throws InputError if the file has no dynamic_analysis section (with the file named) or the FE
///   track cannot be built.
TrackDynamicRun RunTrackDynamic(const std::string& path, const LoadedTrack& loaded, const std::string& out_dir,
                                const std::function<void(const TrackDynamicSetup&)>& on_setup,
                                const StepProgressFn& on_step);

// ---------------------------------------------------------------------------------------------
// Multibody model on its own (mbs).

/// Reads a multibody model file. @returns null after reporting to `diagnostics`.
std::unique_ptr<io::MbsSpec> LoadMbsFile(const ModelSource& source, const std::vector<schema::Override>& overrides,
                                         Diagnostics* diagnostics);

/// The multibody run: static equilibrium first when the file asks, then CVODE to t_end, writing
/// bodies.csv, forces.csv, joints.csv, energy.csv, summary.json (and VTK) into `out_dir`.
struct MbsRun {
  bool completed{false};      ///< reached t_end (false: stopped by on_sample)
  double t_end{0.0};          ///< the time reached, s
  std::string failure{};      ///< why it stopped, when !completed
  bool static_solved{false};  ///< the file asked for the static equilibrium
  multibody::StaticResult static_result{};
  double static_seconds{0.0};
  long samples{0};
  long rhs_evaluations{0};
  double wall_seconds{0.0};
};
/// `on_sample` sees every output sample with the energy-balance error T + V + E_d − W_a minus
/// its value at t = 0 (J), and may return false to stop the run (the CSV files end on the
/// sample seen; summary.json says "completed": false with t_end and "failure", as for
/// StepProgressFn). summary.json always has "completed" and "t_end".
MbsRun RunMbs(io::MbsSpec* spec, const std::string& out_dir,
              const std::function<bool(const multibody::OutputSample&, double balance_error)>& on_sample);

// ---------------------------------------------------------------------------------------------
// Contact case (contact, conicity).

/// A contact case and the wheelset-on-track geometry built from it.
struct LoadedContactCase {
  io::ContactCaseSpec spec{};
  contact::WheelsetTrackGeometry geometry{};
};
/// Reads the case and seats the wheelset; geometry problems (which have no line of their own)
/// cite the case file. @returns null after reporting to `diagnostics`.
std::unique_ptr<LoadedContactCase> LoadContactCaseFile(const ModelSource& source,
                                                       const std::vector<schema::Override>& overrides,
                                                       Diagnostics* diagnostics);

// ---------------------------------------------------------------------------------------------
// Vehicle–track run (run, critical-speed, track-server).

/// The track models and deployment a run is made with: as the run file says, or chosen by the
/// caller (the CLI's --track and --deployment).
enum class TrackChoice { kFile, kFlexible, kRigid, kBoth };
enum class DeploymentChoice { kFile, kInProcess, kMapped };

/// A run file and everything it names, compiled; read-only from then on (the per-run values go
/// to each run as RunParameters).
struct LoadedRun {
  ModelSource source{};
  std::vector<schema::Override> overrides{};
  io::RunFileSpec spec{};
  cosim::CoupledModel model{};
};
/// @returns null after reporting to `diagnostics` if the run file or a file it names is invalid.
std::unique_ptr<LoadedRun> LoadRunAndModel(const ModelSource& source, const std::vector<schema::Override>& overrides,
                                           TrackChoice track, DeploymentChoice deployment, Diagnostics* diagnostics);

/// "flexible" or "rigid": the name of a track model's result folder.
const char* TrackLabel(cosim::TrackFlexibility track);

/// How a mapped run starts its track program: `executable` is the `ferro` program (its
/// track-server subcommand), given the run file and the overrides as `--set key=value`. A run
/// built from YAML text (a Python dict) hands its text over as `<dir>/track-server-run.yaml`
/// with `--base-dir` (the folder its file names are relative to): the same text, base and
/// overrides give the track program the same model.
struct TrackProgram {
  std::string executable{};
};

/// Makes `out_dir` ready for a run on `tracks` (PrepareRunFolder): creates it; clears the result
/// folders of these track models (<label>/ with a summary.json or wheelsets.csv: they are
/// rewritten) and `out_dir`/*.png (the plots are remade). A result folder of another track model
/// (flexible/ before a rigid-only run) would be plotted beside the new results: without `force`
/// it is an InputError ("--out: error: … --force …"), with it it is removed. A folder of these
/// names that holds no run results is never touched: an InputError if it is not empty.
void PrepareRunFolder(const std::string& out_dir, const std::vector<cosim::TrackFlexibility>& tracks, bool force);

/// The run of the file on each of its track models (track.run_on, or the caller's choice), into
/// `out_dir`/<label>/ (prepared by PrepareRunFolder with `force`), with the resolved run in
/// `out_dir`/resolved-run.yaml. `on_track_done` sees each finished run with summary.json's text.
/// A run stopped by `also` (OnFrame returned false: its summary.json says "completed": false and
/// "failure": "interrupted by SIGINT at t = … s" or "stopped by the caller at …") is the last:
/// the remaining track models are not run.
/// The run writes a checkpoint (`out_dir`/<label>/checkpoint.cbor) every run.checkpoint_every
/// simulated seconds (in_process deployment), removed when the run completes.
///
/// With `resume`, `out_dir` holds an earlier, interrupted run of the same resolved run
/// (resolved-run.yaml; else an InputError): a track model whose summary.json says "completed":
/// true is kept (on_track_done sees its summary), the interrupted one continues from its
/// checkpoint (its CSV files cut back to the checkpoint's last line; the results are those of an
/// uninterrupted run), and one not started, or stopped before its first checkpoint, runs from t = 0.
void RunOnEveryTrack(const LoadedRun& run, const std::string& out_dir, bool progress, const TrackProgram& program,
                     cosim::RunObserver* also,
                     const std::function<void(const std::string& label, const cosim::RunOutcome& outcome,
                                              const std::string& summary_json)>& on_track_done,
                     bool force = false, bool resume = false);

/// One run with `parameters` on one track model, its results into `dir` (wheelsets.csv,
/// wheels.csv, axles.csv, carbody.csv, rails.csv, summary.json, vehicle/), every frame also to
/// `also` (may be null; OnFrame returning false stops the run, as in RunOnEveryTrack).
/// `progress`: the writer's progress line on stderr. `*stopped` (may be null) is set when `also`
/// stopped the run. @returns the outcome; `*summary_json` gets summary.json's text.
/// Checkpoints of a RunOnTrack: written every run.checkpoint_every s into `dir`/checkpoint.cbor
/// (`write`), and the run continued from that file (`resume`: an InputError if it is missing or
/// of another run).
struct TrackRunCheckpoints {
  bool write{false};
  bool resume{false};
};

cosim::RunOutcome RunOnTrack(const LoadedRun& run, const cosim::RunParameters& parameters,
                             cosim::TrackFlexibility track, const std::string& dir, bool progress,
                             const TrackProgram& program, cosim::RunObserver* also, std::string* summary_json,
                             bool* stopped = nullptr, TrackRunCheckpoints checkpoints = {});

/// The critical-speed search (cosim/critical_speed.h) on every track model of the run, with a
/// result folder per run (`<label>-<speed>kmh`), critical_speed.csv written as it goes and
/// critical_speed.json at the end, in `out_dir`. `on_run` sees each finished run. A run stopped
/// by `also` or by an interrupt (SIGINT, SIGTERM) ends the study: critical_speed.json then says
/// "completed": false with the "failure", holds the searches finished before, and `*stopped`
/// (may be null) gets the failure ("" when the study completed).
/// @returns the search of each track model finished, with its label.
std::vector<std::pair<std::string, cosim::CriticalSpeedSearch>> RunCriticalSpeedSearches(
    const LoadedRun& run, const std::string& out_dir, const TrackProgram& program, cosim::RunObserver* also,
    const std::function<void(const std::string& label, const cosim::CriticalSpeedRun&)>& on_run,
    std::string* stopped = nullptr);

/// The stability diagram (cosim/stability_diagram.h) on every track model of the run, with a
/// result folder per run (`<label>-<speed>kmh-from-<offset>mm`), stability_diagram.csv written as
/// it goes and stability_diagram.json at the end, in `out_dir`. `on_run` sees each finished run
/// with its initial offset (m). A stopped run ends the study as in RunCriticalSpeedSearches
/// (stability_diagram.json "completed": false). @returns the diagram of each track model
/// finished, with its label.
std::vector<std::pair<std::string, cosim::StabilityDiagram>> RunStabilityDiagrams(
    const LoadedRun& run, const std::string& out_dir, const TrackProgram& program, cosim::RunObserver* also,
    const std::function<void(const std::string& label, const cosim::CriticalSpeedRun&, double initial_offset)>& on_run,
    std::string* stopped = nullptr);

}  // namespace ferro::analyses
