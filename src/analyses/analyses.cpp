// The analyses of Ferro as library calls (analyses/analyses.h), shared by the CLI and the Python module.

#include "analyses/analyses.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/interrupt.h"
#include "cosim/child_process.h"
#include "cosim/mapped_channel.h"
#include "cosim/mapped_deployment.h"
#include "fem/sparse_cholesky.h"
#include "io/checkpoint_file.h"
#include "results/critical_speed_results.h"
#include "results/stability_diagram_results.h"
#include "results/dynamic_results.h"
#include "results/mbs_results.h"
#include "results/run_results.h"
#include "io/run_file.h"
#include "results/static_results.h"
#include "io/track_model_file.h"

namespace fs = std::filesystem;

namespace ferro::analyses {

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/* Why a run stopped early by its caller: a signal recorded by the CLI's handler
   (common/interrupt.h), or the caller's own choice (a Python progress callback, say). */
std::string StopDescription() {
  const int signal = InterruptSignal();
  return signal != 0 ? fmt::format("interrupted by {}", InterruptSignalName(signal))
                     : std::string("stopped by the caller");
}

/* `text` as a JSON string, quotes and backslashes escaped (a failure message quotes names). */
std::string JsonString(const std::string& text) { return nlohmann::json(text).dump(); }

}  // namespace

void MakeOutputDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(fmt::format("--out: error: cannot create the output directory '{}': {}\n", dir, ec.message()));
}

std::unique_ptr<LoadedTrack> LoadTrackFile(const ModelSource& source, const std::vector<schema::Override>& overrides,
                                           Diagnostics* diagnostics) {
  auto loaded = std::make_unique<LoadedTrack>();
  loaded->spec = source.text ? io::ParseTrackModel(*source.text, source.path, source.base_dir, overrides, diagnostics)
                             : io::LoadTrackModel(source.path, overrides, diagnostics);
  if (diagnostics->has_errors()) return nullptr;
  loaded->resolved = io::FormatResolvedTrackModel(loaded->spec);
  return loaded;
}

track::TrackModel BuildTrackModel(const track::TrackSpec& spec) {
  Diagnostics diagnostics;
  auto model = track::TrackModel::Build(spec, &diagnostics);
  if (!model) throw InputError(diagnostics.Format());
  return std::move(*model);
}

TrackStaticRun RunTrackStatic(const LoadedTrack& loaded, const std::string& out_dir) {
  MakeOutputDirectory(out_dir);
  const auto t0 = Clock::now();
  const track::TrackModel model = BuildTrackModel(loaded.spec);
  const double build_seconds = SecondsSince(t0);
  TrackStaticRun r;
  r.num_nodes = model.mesh().num_nodes();
  r.num_dofs = model.mesh().num_dofs();
  r.num_beams = static_cast<int>(model.mesh().beams.size());
  r.num_springs = static_cast<int>(model.mesh().springs.size());
  r.build_seconds = build_seconds;
  r.solution = track::SolveStatic(model);
  r.solution.timings.build = build_seconds;
  // A non-finite displacement is a numerical failure, never a result (a huge load or stiffness).
  for (Eigen::Index i = 0; i < r.solution.u.size(); ++i)
    if (!std::isfinite(r.solution.u[i]))
      throw NumericalError(fmt::format(
          "static analysis: non-finite displacement at {} (relative residual {:.2e}); hint: check the loads, gravity "
          "and stiffness values for their units",
          fem::DofName(static_cast<int>(i)), r.solution.residual_norm));
  const fs::path out(out_dir);
  results::WriteStaticSummaryJson(model, r.solution, loaded.resolved, (out / "summary.json").string());
  results::WriteNodesCsv(model, r.solution.u, (out / "nodes.csv").string());
  results::WriteTrackVtk(model, r.solution.u, 0.0, (out / "track_undeformed.vtk").string());
  results::WriteTrackVtk(model, r.solution.u, loaded.spec.constants.deformation_scale_factor,
                         (out / "track_deformed.vtk").string());
  return r;
}

TrackDynamicRun RunTrackDynamic(const std::string& path, const LoadedTrack& loaded, const std::string& out_dir,
                                const std::function<void(const TrackDynamicSetup&)>& on_setup,
                                const StepProgressFn& on_step) {
  const auto& dyn = loaded.spec.dynamic_analysis;
  if (!dyn.present)
    throw InputError(
        fmt::format("{}: error: dynamic_analysis: missing section; expected a "
                    "'dynamic_analysis:' section (docs/model-format.md); hint: see "
                    "examples/track-dynamics/\n",
                    path));
  MakeOutputDirectory(out_dir);
  std::ofstream((fs::path(out_dir) / "resolved_model.yaml").string()) << loaded.resolved;
  TrackDynamicSetup setup;
  const auto t0 = Clock::now();
  const track::TrackModel model = BuildTrackModel(loaded.spec);
  setup.build_seconds = SecondsSince(t0);
  setup.num_nodes = model.mesh().num_nodes();
  setup.num_dofs = model.mesh().num_dofs();
  const auto t1 = Clock::now();
  track::TrackDynamics td(model, dyn);
  setup.initialise_seconds = SecondsSince(t1);
  setup.dynamics = &td;
  if (on_setup) on_setup(setup);

  results::DynamicHistoryWriter history(td, (fs::path(out_dir) / "history.csv").string());
  std::unique_ptr<results::VtkSeriesWriter> vtk;
  if (dyn.vtk_every > 0) {
    vtk = std::make_unique<results::VtkSeriesWriter>(model, out_dir, loaded.spec.constants.deformation_scale_factor);
    vtk->Write(td.state().t, td.state().u);
  }
  history.Write({});
  const long n = td.num_steps();
  double step_seconds = 0.0;
  long total_iterations = 0, total_solves = 0;
  int max_iterations = 0;
  long done = 0;
  std::string numerical_failure;  // a step that failed: written to summary.json, then rethrown
  for (long i = 1; i <= n; ++i) {
    const auto ts = Clock::now();
    track::StepReport r;
    try {
      r = td.Step();
    } catch (const NumericalError& e) {
      numerical_failure = e.what();
      break;
    }
    step_seconds += SecondsSince(ts);
    done = i;
    total_iterations += r.iterations;
    total_solves += r.solves;
    max_iterations = std::max(max_iterations, r.iterations);
    const bool history_row = i % dyn.output_every == 0 || i == n;
    const bool vtk_frame = vtk && (i % dyn.vtk_every == 0 || i == n);
    if (history_row) history.Write(r);
    if (vtk_frame) vtk->Write(td.state().t, td.state().u);
    if (on_step && !on_step(i, n, td.state().t)) {
      // The state reached is the last row and frame, unless it was written already.
      if (!history_row) history.Write(r);
      if (vtk && !vtk_frame) vtk->Write(td.state().t, td.state().u);
      break;
    }
  }
  TrackDynamicRun out;
  out.completed = done == n;
  out.t_end = td.state().t;
  if (!out.completed)
    out.failure = numerical_failure.empty() ? fmt::format("{} after step {} of {}", StopDescription(), done, n)
                                            : numerical_failure;
  out.num_dofs = setup.num_dofs;
  out.steps = done;
  out.time_step = dyn.integrator.time_step;
  const double steps = static_cast<double>(std::max(done, 1L));
  out.step_ms_mean = 1e3 * step_seconds / steps;
  out.iterations_mean = static_cast<double>(total_iterations) / steps;
  out.iterations_max = max_iterations;
  out.solves_mean = static_cast<double>(total_solves) / steps;
  out.vtk_frames = vtk ? vtk->frames() : 0;
  out.summary_json = fmt::format(
      "{{\n  \"completed\": {},\n{}  \"t_end\": {},\n  \"dofs\": {},\n  \"steps\": {},\n  \"time_step\": {},\n"
      "  \"step_ms_mean\": {:.4f},\n  \"iterations_mean\": {:.3f},\n  \"iterations_max\": {},\n"
      "  \"solves_mean\": {:.3f},\n  \"vtk_frames\": {}\n}}\n",
      out.completed, out.completed ? std::string() : fmt::format("  \"failure\": {},\n", JsonString(out.failure)),
      out.t_end, out.num_dofs, out.steps, out.time_step, out.step_ms_mean, out.iterations_mean, out.iterations_max,
      out.solves_mean, out.vtk_frames);
  std::ofstream((fs::path(out_dir) / "summary.json").string()) << out.summary_json;
  if (!numerical_failure.empty()) throw NumericalError(numerical_failure);
  return out;
}

std::unique_ptr<io::MbsSpec> LoadMbsFile(const ModelSource& source, const std::vector<schema::Override>& overrides,
                                         Diagnostics* diagnostics) {
  auto spec = std::make_unique<io::MbsSpec>(
      source.text ? io::ParseMbsModel(*source.text, source.path, source.base_dir, overrides, diagnostics)
                  : io::LoadMbsModel(source.path, overrides, diagnostics));
  if (diagnostics->has_errors()) return nullptr;
  return spec;
}

MbsRun RunMbs(io::MbsSpec* spec, const std::string& out_dir,
              const std::function<bool(const multibody::OutputSample&, double balance_error)>& on_sample) {
  namespace mb = multibody;
  MakeOutputDirectory(out_dir);
  MbsRun out;
  if (spec->static_equilibrium) {
    const auto t0 = Clock::now();
    out.static_solved = true;
    out.static_result = mb::SolveStaticEquilibrium(spec->model, nullptr, mb::StaticConfig{}, &spec->initial);
    out.static_seconds = SecondsSince(t0);
  }
  mb::Simulator sim(spec->model, spec->simulation);
  results::MbsResultWriter writer(spec->model, out_dir, spec->vtk_every);
  const auto start = Clock::now();
  // T + V + E_d − W_a is conserved; its change since the start is the balance error.
  std::optional<double> balance_0;
  const double t_end = spec->simulation.t_end;
  double t_reached = spec->initial.t;
  bool stopped = false;
  std::string numerical_failure;  // the integration failed: written to summary.json, then rethrown
  try {
    sim.Run(spec->initial, [&](const mb::OutputSample& s) {
      writer.Write(s);
      t_reached = s.state->t;
      const double balance = s.energy.total() + s.dissipated - s.external_work;
      if (!balance_0) balance_0 = balance;
      const bool go_on = on_sample ? on_sample(s, balance - *balance_0) : true;
      stopped = !go_on;
      return go_on;
    });
  } catch (const NumericalError& e) {
    numerical_failure = e.what();
  }
  out.wall_seconds = SecondsSince(start);
  out.rhs_evaluations = sim.rhs_evaluations();
  out.completed = numerical_failure.empty() && (!stopped || t_reached >= t_end - 1e-12);
  out.t_end = t_reached;
  if (!out.completed) out.failure = numerical_failure.empty() ? StopDescription() : numerical_failure;
  writer.Finish(
      spec->resolved,
      fmt::format("\"wall_time_s\": {:.6g},\n  \"rhs_evaluations\": {},\n  \"completed\": {},\n  "
                  "\"t_end\": {:.9g}{}",
                  out.wall_seconds, out.rhs_evaluations, out.completed, out.t_end,
                  out.completed ? std::string() : fmt::format(",\n  \"failure\": {}", JsonString(out.failure))));
  out.samples = writer.samples();
  if (!numerical_failure.empty()) throw NumericalError(numerical_failure);
  return out;
}

std::unique_ptr<LoadedContactCase> LoadContactCaseFile(const ModelSource& source,
                                                       const std::vector<schema::Override>& overrides,
                                                       Diagnostics* diagnostics) {
  auto loaded = std::make_unique<LoadedContactCase>();
  loaded->spec = source.text ? io::ParseContactCase(*source.text, source.path, source.base_dir, overrides, diagnostics)
                             : io::LoadContactCase(source.path, overrides, diagnostics);
  if (diagnostics->has_errors()) return nullptr;
  Diagnostics geometry;
  loaded->geometry = contact::WheelsetTrackGeometry::Build(loaded->spec.setup, &geometry);
  for (const auto& item : geometry.items()) {
    SourceLocation where = item.where;
    if (where.file.empty()) where = {source.path, 0, 0};
    if (item.severity == Diagnostic::Severity::kError)
      diagnostics->Error(where, item.key_path, item.message);
    else
      diagnostics->Warning(where, item.key_path, item.message);
  }
  if (diagnostics->has_errors()) return nullptr;
  return loaded;
}

std::unique_ptr<LoadedRun> LoadRunAndModel(const ModelSource& source, const std::vector<schema::Override>& overrides,
                                           TrackChoice track, DeploymentChoice deployment, Diagnostics* diagnostics) {
  using cosim::TrackFlexibility;
  auto out = std::make_unique<LoadedRun>();
  out->source = source;
  out->overrides = overrides;
  out->spec = source.text ? io::ParseRunFile(*source.text, source.path, source.base_dir, overrides, diagnostics)
                          : io::LoadRunFile(source.path, overrides, diagnostics);
  if (diagnostics->has_errors()) return nullptr;
  cosim::RunSpec& run = out->spec.run;
  if (track == TrackChoice::kFlexible) run.tracks = {TrackFlexibility::kFlexible};
  if (track == TrackChoice::kRigid) run.tracks = {TrackFlexibility::kRigid};
  if (track == TrackChoice::kBoth) run.tracks = {TrackFlexibility::kFlexible, TrackFlexibility::kRigid};
  if (deployment == DeploymentChoice::kMapped) run.deployment = cosim::Deployment::kMapped;
  if (deployment == DeploymentChoice::kInProcess) run.deployment = cosim::Deployment::kInProcess;
  out->model = io::BuildCoupledModel(out->spec, diagnostics);
  if (diagnostics->has_errors()) return nullptr;
  return out;
}

const char* TrackLabel(cosim::TrackFlexibility track) {
  return track == cosim::TrackFlexibility::kFlexible ? "flexible" : "rigid";
}

namespace {

/* A run on the flexible track with the track code as its own program (`ferro track-server`),
   exchanging through a memory-mapped file in `dir`. */
cosim::RunOutcome RunMapped(const LoadedRun& run, const cosim::RunParameters& parameters, const std::string& dir,
                            const TrackProgram& program, cosim::RunObserver* observer) {
  const std::string exchange = fs::absolute(fs::path(dir) / "exchange.mmap").string();
  // Each side waits through the other's whole computation (a track iteration, a vehicle step):
  // spin up to 2 ms before blocking, so that a wake-up does not cost a scheduler round trip.
  cosim::MappedChannelOptions channel_options;
  channel_options.spin_time = 2e-3;
  cosim::MappedChannel channel = cosim::MappedChannel::Create(exchange, cosim::MaxExchangeRequest(),
                                                              cosim::MaxExchangeResponse(), channel_options);
  std::vector<std::string> args = {"track-server", run.source.path, "--exchange", exchange};
  if (run.source.text) {
    // The track program reads the same text against the same base folder.
    const std::string text_path = (fs::path(dir) / "track-server-run.yaml").string();
    std::ofstream(text_path, std::ios::binary) << *run.source.text;
    args = {"track-server", text_path, "--base-dir", run.source.base_dir.empty() ? "." : run.source.base_dir,
            "--exchange",   exchange};
  }
  for (const schema::Override& o : run.overrides) {
    args.push_back("--set");
    args.push_back(o.key_path + "=" + o.value);
  }
  cosim::ChildOptions log;
  log.log_file = (fs::path(dir) / "track-server.log").string();
  std::error_code ec;
  fs::remove(log.log_file, ec);  // the log of this run only
  cosim::ChildProcess child = cosim::ChildProcess::Spawn(program.executable, args, log);
  // Two cores or more: one program on each, so that the spinning side does not take the
  // other's core.
  if (cosim::AvailableCpus() >= 2) {
    try {
      cosim::SetCpuAffinity(0, 0);
      cosim::SetCpuAffinity(child.pid(), 1);
    } catch (const Error&) {
      // Unpinned, the run is slower but the same.
    }
  }
  cosim::MappedTrack coupling(&channel);
  cosim::RunOutcome outcome;
  try {
    outcome = cosim::RunVehicle(run.model, parameters, &coupling, observer);
  } catch (...) {
    channel.Close();
    child.Kill();
    throw;
  }
  channel.Close();
  const cosim::ChildExit ex = child.WaitOrKill(60.0);
  if (!ex.ok() && outcome.completed) {
    outcome.completed = false;
    outcome.failure = fmt::format("the track program ended badly ({}); see {}", ex.Describe(), log.log_file);
  }
  return outcome;
}

/* The caller's observer, and whether it or an interrupt (SIGINT, SIGTERM: InterruptSignal, 0
   unless the program installed the handler) asked to stop the run. */
class StopRecorder final : public cosim::RunObserver {
 public:
  explicit StopRecorder(cosim::RunObserver* inner) : inner_(inner) {}
  bool OnFrame(const cosim::RunFrame& frame) override {
    const bool go_on = (inner_ == nullptr || inner_->OnFrame(frame)) && InterruptSignal() == 0;
    if (!go_on) stopped_ = true;
    return go_on;
  }
  bool stopped() const { return stopped_; }

 private:
  cosim::RunObserver* inner_;
  bool stopped_{false};
};

/* A folder of a track model's results from an earlier run: its summary.json or wheelsets.csv. */
bool HoldsRunResults(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "summary.json", ec) || fs::is_regular_file(dir / "wheelsets.csv", ec);
}

}  // namespace

cosim::RunOutcome RunOnTrack(const LoadedRun& run, const cosim::RunParameters& parameters,
                             cosim::TrackFlexibility track, const std::string& dir, bool progress,
                             const TrackProgram& program, cosim::RunObserver* also, std::string* summary_json,
                             bool* stopped, TrackRunCheckpoints checkpoints) {
  const bool mapped =
      track == cosim::TrackFlexibility::kFlexible && run.model.run.deployment == cosim::Deployment::kMapped;
  const std::string checkpoint_path = (fs::path(dir) / io::kCheckpointFileName).string();
  // What identifies the run a checkpoint belongs to: its resolved run file and track model.
  const std::string identity = std::string(TrackLabel(track)) + "\n" + io::FormatResolvedRun(run.spec);
  std::optional<StateArchive> resume_from;
  if (checkpoints.resume) {
    if (mapped)
      throw InputError(
          fmt::format("{}: error: run.deployment: a mapped run has no checkpoints to resume from; "
                      "expected in_process, got mapped\n",
                      run.source.path));
    resume_from = io::ReadCheckpointFile(checkpoint_path);
    if (!resume_from->Has("run.identity") || resume_from->Text("run.identity") != identity)
      throw InputError(fmt::format(
          "{}: error: the checkpoint is of another run: expected the run of {} on {} track as resolved now "
          "(resolved-run.yaml), found one whose model or settings differ; hint: the same run file and --set "
          "options, or a run without --resume\n",
          checkpoint_path, run.source.path, TrackLabel(track)));
  }
  results::RunResultWriter writer(run.model, parameters, dir, TrackLabel(track), progress,
                                  resume_from ? results::ResultFileMode::kAppend : results::ResultFileMode::kNew);
  StopRecorder caller(also);
  cosim::RunObserverPair observer(&writer, &caller);
  cosim::RunCheckpoints every;
  if (checkpoints.write && !mapped && run.model.run.checkpoint_every > 0.0) {
    every.every = run.model.run.checkpoint_every;
    every.write = [&](StateArchive* a) {
      a->PutText("run.identity", identity);
      io::WriteCheckpointFile(checkpoint_path, *a);
    };
  }
  if (resume_from) every.resume_from = &*resume_from;
  cosim::RunOutcome outcome;
  if (mapped)
    outcome = RunMapped(run, parameters, dir, program, &observer);
  else
    outcome = cosim::RunInProcess(run.model, parameters, track, &observer, &every);
  if (caller.stopped() && !outcome.completed)
    outcome.failure = fmt::format("{} at t = {} s", StopDescription(), outcome.t_end);
  if (stopped != nullptr) *stopped = caller.stopped() && !outcome.completed;
  *summary_json = writer.Finish(outcome);
  if (outcome.completed) {
    std::error_code ec;
    fs::remove(checkpoint_path, ec);  // nothing left to resume
  }
  return outcome;
}

void PrepareRunFolder(const std::string& out_dir, const std::vector<cosim::TrackFlexibility>& tracks, bool force) {
  using cosim::TrackFlexibility;
  MakeOutputDirectory(out_dir);
  const fs::path out(out_dir);
  std::error_code ec;
  for (TrackFlexibility t : {TrackFlexibility::kFlexible, TrackFlexibility::kRigid}) {
    const fs::path dir = out / TrackLabel(t);
    const bool ours = std::find(tracks.begin(), tracks.end(), t) != tracks.end();
    if (!fs::exists(dir, ec)) continue;
    if (!HoldsRunResults(dir)) {
      if (ours && !fs::is_empty(dir, ec))
        throw InputError(fmt::format(
            "--out: error: '{}' exists and holds no run results; expected an empty folder or one of an earlier run's "
            "results; hint: choose another --out\n",
            dir.string()));
      continue;
    }
    if (!ours && !force)
      throw InputError(fmt::format(
          "--out: error: '{}' holds the {}-track results of an earlier run, which this run (on {} track) would not "
          "replace and the plots would show beside its own; expected a folder without them; hint: another --out, or "
          "--force to remove them\n",
          dir.string(), TrackLabel(t), tracks.empty() ? "no" : TrackLabel(tracks.front())));
    fs::remove_all(dir, ec);
    if (ec) throw InputError(fmt::format("--out: error: cannot clear '{}': {}\n", dir.string(), ec.message()));
  }
  for (const auto& entry : fs::directory_iterator(out, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".png") fs::remove(entry.path(), ec);
}

namespace {

/* Thrown out of a study's run that the caller or an interrupt stopped: the study ends there, its
   finished runs in its CSV file. */
class StudyStopped : public Error {
 public:
  using Error::Error;
};

/* One run of a study into `dir`, its frames to the study's `recorder` and to the caller's `also`;
   a run that the caller or an interrupt stopped ends the study (StudyStopped, naming `which`). */
cosim::RunOutcome RunStudyRun(const LoadedRun& run, const cosim::RunParameters& p, cosim::TrackFlexibility track,
                              const std::string& dir, const TrackProgram& program, cosim::RunObserver* recorder,
                              cosim::RunObserver* also, const std::string& which) {
  cosim::RunObserverPair observers(recorder, also);
  std::string summary;
  bool stopped = false;
  const cosim::RunOutcome outcome = RunOnTrack(run, p, track, dir, false, program, &observers, &summary, &stopped);
  if (stopped) throw StudyStopped(fmt::format("{} (the run {})", outcome.failure, which));
  // A run stopped by a model outside its validity is no verdict on the vehicle (the judgement,
  // cosim::AssessCriticalSpeedRun, refuses it too); refused here first, as bad input of this file.
  if (outcome.outside_validity)
    throw InputError(
        fmt::format("{}: error: the run {} stopped with a model outside its validity, so it says nothing "
                    "about hunting: {}\n",
                    run.source.path, which, outcome.failure));
  return outcome;
}

/* Runs a study makes at a time: two on rigid track on two cores when no caller's observer (of
   unknown thread safety) watches them (the same runs and result). The flexible track's runs stay
   one at a time: their two-thread safety (CHOLMOD, the mapped deployment's pinning) is untested. */
int StudyRunsAtATime(cosim::TrackFlexibility track, const cosim::RunObserver* also) {
  return track == cosim::TrackFlexibility::kRigid && also == nullptr && std::thread::hardware_concurrency() >= 2 ? 2
                                                                                                                 : 1;
}

/* The outcome of a completed run from its summary.json (a resumed study keeps it). */
cosim::RunOutcome CompletedOutcome(const nlohmann::json& summary) {
  cosim::RunOutcome o;
  o.completed = true;
  o.t_end = summary.value("t_end", 0.0);
  o.steps = summary.value("exchange_steps", 0L);
  o.vehicle_rhs = summary.value("vehicle_rhs_evaluations", 0L);
  o.wall_seconds = summary.value("wall_seconds", 0.0);
  return o;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

void RunOnEveryTrack(const LoadedRun& run, const std::string& out_dir, bool progress, const TrackProgram& program,
                     cosim::RunObserver* also,
                     const std::function<void(const std::string& label, const cosim::RunOutcome& outcome,
                                              const std::string& summary_json)>& on_track_done,
                     bool force, bool resume) {
  const fs::path resolved_path = fs::path(out_dir) / "resolved-run.yaml";
  const std::string resolved = io::FormatResolvedRun(run.spec);
  if (resume) {
    std::error_code ec;
    if (!fs::is_regular_file(resolved_path, ec))
      throw InputError(
          fmt::format("--out: error: '{}' holds no run to resume (no resolved-run.yaml); expected the "
                      "folder of an interrupted `ferro run`; hint: run without --resume\n",
                      out_dir));
    if (ReadText(resolved_path) != resolved)
      throw InputError(fmt::format(
          "--out: error: '{}' holds the results of another run: its resolved-run.yaml differs from this run's; "
          "expected the same run file and --set options as the interrupted run; hint: run without --resume\n",
          resolved_path.string()));
  } else {
    PrepareRunFolder(out_dir, run.model.run.tracks, force);
    std::ofstream(resolved_path) << resolved;
  }
  for (cosim::TrackFlexibility t : run.model.run.tracks) {
    std::string summary;
    const fs::path dir = fs::path(out_dir) / TrackLabel(t);
    TrackRunCheckpoints checkpoints{true, false};
    if (resume) {
      std::error_code ec;
      const fs::path summary_path = dir / "summary.json";
      if (fs::is_regular_file(summary_path, ec)) {
        summary = ReadText(summary_path);
        const nlohmann::json j = nlohmann::json::parse(summary, nullptr, false);
        if (j.is_object() && j.value("completed", false)) {  // done before the interruption
          if (on_track_done) on_track_done(TrackLabel(t), CompletedOutcome(j), summary);
          continue;
        }
      }
      if (fs::is_regular_file(dir / io::kCheckpointFileName, ec)) {
        checkpoints.resume = true;
      } else if (fs::exists(dir, ec)) {
        // Stopped before its first checkpoint: nothing to continue from, so from the start.
        std::fprintf(stderr, "ferro: %s has no checkpoint (the run stopped before t = %g s): running it from t = 0\n",
                     dir.string().c_str(), run.model.run.checkpoint_every);
        fs::remove_all(dir, ec);
      }
    }
    bool stopped = false;
    const cosim::RunOutcome outcome = RunOnTrack(run, cosim::DefaultRunParameters(run.model.run), t, dir.string(),
                                                 progress, program, also, &summary, &stopped, checkpoints);
    if (on_track_done) on_track_done(TrackLabel(t), outcome, summary);
    if (stopped) break;  // the caller asked to stop: not the next track model either
  }
}

std::vector<std::pair<std::string, cosim::CriticalSpeedSearch>> RunCriticalSpeedSearches(
    const LoadedRun& run, const std::string& out_dir, const TrackProgram& program, cosim::RunObserver* also,
    const std::function<void(const std::string& label, const cosim::CriticalSpeedRun&)>& on_run, std::string* stopped) {
  MakeOutputDirectory(out_dir);
  const cosim::CriticalSpeedSpec& spec = run.spec.critical_speed;
  results::CriticalSpeedCsvWriter csv((fs::path(out_dir) / "critical_speed.csv").string());
  std::vector<std::pair<std::string, cosim::CriticalSpeedSearch>> searches;
  std::string failure;
  for (cosim::TrackFlexibility t : run.model.run.tracks) {
    const std::string label = TrackLabel(t);
    cosim::CriticalSpeedHooks hooks;
    hooks.run = [&](const cosim::RunParameters& p, cosim::RunObserver* recorder) {
      const std::string dir = (fs::path(out_dir) / fmt::format("{}-{:.0f}kmh", label, 3.6 * p.speed)).string();
      return RunStudyRun(run, p, t, dir, program, recorder, also, fmt::format("at {:.1f} km/h", 3.6 * p.speed));
    };
    hooks.on_run = [&](const cosim::CriticalSpeedRun& r) {
      csv.Write(label, r);
      if (on_run) on_run(label, r);
    };
    hooks.runs_at_a_time = StudyRunsAtATime(t, also);
    try {
      searches.emplace_back(label, cosim::FindCriticalSpeed(run.model, t, spec, hooks));
    } catch (const StudyStopped& e) {
      failure = e.what();
      break;
    }
  }
  results::WriteCriticalSpeedJson((fs::path(out_dir) / "critical_speed.json").string(), searches, spec, failure);
  if (stopped != nullptr) *stopped = failure;
  return searches;
}

std::vector<std::pair<std::string, cosim::StabilityDiagram>> RunStabilityDiagrams(
    const LoadedRun& run, const std::string& out_dir, const TrackProgram& program, cosim::RunObserver* also,
    const std::function<void(const std::string& label, const cosim::CriticalSpeedRun&, double initial_offset)>& on_run,
    std::string* stopped) {
  MakeOutputDirectory(out_dir);
  const cosim::StabilityDiagramSpec& spec = run.spec.stability_diagram;
  results::StabilityDiagramCsvWriter csv((fs::path(out_dir) / "stability_diagram.csv").string());
  std::vector<std::pair<std::string, cosim::StabilityDiagram>> diagrams;
  std::string failure;
  for (cosim::TrackFlexibility t : run.model.run.tracks) {
    const std::string label = TrackLabel(t);
    cosim::StabilityDiagramHooks hooks;
    hooks.run = [&](const cosim::RunParameters& p, cosim::RunObserver* recorder) {
      const std::string dir = (fs::path(out_dir) / fmt::format("{}-{:.0f}kmh-from-{:g}mm", label, 3.6 * p.speed,
                                                               1e3 * p.initial_lateral_offset))
                                  .string();
      return RunStudyRun(run, p, t, dir, program, recorder, also,
                         fmt::format("at {:.1f} km/h from {:g} mm", 3.6 * p.speed, 1e3 * p.initial_lateral_offset));
    };
    hooks.on_run = [&](const cosim::CriticalSpeedRun& r, double initial_offset) {
      csv.Write(label, r, initial_offset, spec);
      if (on_run) on_run(label, r, initial_offset);
    };
    hooks.runs_at_a_time = StudyRunsAtATime(t, also);  // the two runs of a speed together
    try {
      diagrams.emplace_back(label, cosim::FindStabilityDiagram(run.model, t, spec, hooks));
    } catch (const StudyStopped& e) {
      failure = e.what();
      break;
    }
  }
  results::WriteStabilityDiagramJson((fs::path(out_dir) / "stability_diagram.json").string(), diagrams, spec, failure);
  if (stopped != nullptr) *stopped = failure;
  return diagrams;
}

}  // namespace ferro::analyses
