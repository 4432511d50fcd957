// The track dynamics commands of `ferro`: track-dynamic, track-modes, track-receptance.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.h"
#include "common/diagnostics.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "analyses/analyses.h"
#include "results/dynamic_results.h"
#include "results/static_results.h"
#include "io/track_model_file.h"
#include "track/track_dynamics.h"
#include "track/track_modes.h"
#include "track/track_model.h"

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
using ferro::cli::kExitOk;

struct Options {
  std::string model_path;
  std::string out_dir;
  std::vector<std::string> sets;
  bool no_plots = false;
  bool no_progress = false;
};

using Loaded = ferro::cli::LoadedTrack;
using ferro::analyses::BuildTrackModel;
using ferro::cli::LoadTrack;

void PrepareOut(const std::string& dir, const Loaded& loaded) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw ferro::InputError(
        fmt::format("--out: error: cannot create the output directory '{}': {}\n", dir, ec.message()));
  std::ofstream((fs::path(dir) / "resolved_model.yaml").string()) << loaded.resolved;
  std::cout << "# Resolved model (defaults included)\n" << loaded.resolved << "\n";
}

void Plot(bool plots, const std::string& script, const std::string& dir) {
  if (!plots) return;
  ferro::results::RunPlotScript({script, {dir}, "the CSV and VTK results are complete"});
}

/* A one-line progress bar with the time remaining, on stderr. */
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), start_(Clock::now()), last_(start_) {}
  void Update(long done, long total, const std::string& extra, bool force = false) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < 0.25) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double frac = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
    const double remaining = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(std::lround(frac * kWidth));
    std::fprintf(stderr, "\r[%s%s] %5.1f%% %s, elapsed %.1f s, remaining %.1f s   ",
                 std::string(static_cast<size_t>(filled), '#').c_str(),
                 std::string(static_cast<size_t>(kWidth - filled), '-').c_str(), 100 * frac, extra.c_str(), elapsed,
                 remaining);
    if (done >= total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  Clock::time_point start_, last_;
};

int RunTrackDynamic(const Options& o) {
  const Loaded loaded = LoadTrack(o.model_path, o.sets);
  if (loaded.spec.dynamic_analysis.present)
    std::cout << "# Resolved model (defaults included)\n" << loaded.resolved << "\n";
  const auto& dyn = loaded.spec.dynamic_analysis;
  Progress progress(!o.no_progress);
  const auto start = Clock::now();
  ferro::InstallInterruptHandlers();
  const ferro::analyses::TrackDynamicRun run = ferro::analyses::RunTrackDynamic(
      o.model_path, loaded, o.out_dir,
      [&](const ferro::analyses::TrackDynamicSetup& setup) {
        const auto& c = setup.dynamics->integrator().coefficients();
        std::cout << fmt::format("mesh and assembly: {} nodes, {} DOFs ({:.2f} s)\n", setup.num_nodes, setup.num_dofs,
                                 setup.build_seconds);
        std::cout << fmt::format(
            "initial static state and K_eff factorisation: {:.2f} s; beta = {}, gamma = {}, "
            "alpha_m = {}, alpha_f = {}; {} steps of {} s\n",
            setup.initialise_seconds, c.beta, c.gamma, c.alpha_m, c.alpha_f, setup.dynamics->num_steps(),
            dyn.integrator.time_step);
      },
      [&](long i, long n, double t) {
        // The wall time per step here includes the output; the summary's excludes it.
        const double ms = 1e3 * std::chrono::duration<double>(Clock::now() - start).count() / static_cast<double>(i);
        progress.Update(i, n, fmt::format("t = {:.4f} s, step {}/{}, {:.2f} ms/step", t, i, n, ms), i == n);
        return ferro::InterruptSignal() == 0;
      });
  if (!run.completed) {
    const int signal = ferro::InterruptSignal();
    std::cerr << fmt::format(
        "\nferro: {} (t = {} s); {}/history.csv ends there and summary.json says "
        "\"completed\": false\n",
        run.failure, run.t_end, o.out_dir);
    return signal != 0 ? ferro::InterruptExitCode(signal) : ferro::cli::kExitRuntime;
  }
  std::cout << fmt::format(
      "done: {} steps, {:.3f} ms per step (integration only), {:.2f} iterations and {:.2f} solves "
      "per step on average (max {} iterations)\n",
      run.steps, run.step_ms_mean, run.iterations_mean, run.solves_mean, run.iterations_max);
  Plot(!o.no_plots, "plot_track_dynamic.py", o.out_dir);
  std::cout << fmt::format("results: {}/history.csv, summary.json, resolved_model.yaml{}{}\n", o.out_dir,
                           run.vtk_frames > 0 ? ", track.pvd + vtk/*.vtk" : "", o.no_plots ? "" : ", *.png");
  return kExitOk;
}

int RunTrackModes(const Options& o) {
  const Loaded loaded = LoadTrack(o.model_path, o.sets);
  PrepareOut(o.out_dir, loaded);
  const auto model = BuildTrackModel(loaded.spec);
  const auto& ms = loaded.spec.modes;
  // The eigensolver needs num_modes < n_dof − 1; a short track with many modes is the file's problem.
  const long max_modes = static_cast<long>(model.mesh().num_dofs()) - 2;
  if (ms.num_modes > max_modes) {
    ferro::Diagnostics d;
    d.Error(ms.where, "modes.num_modes",
            fmt::format("more modes than the track has; expected at most {} (the model's {} DOFs − 2), got {}",
                        max_modes, model.mesh().num_dofs(), ms.num_modes));
    d.ThrowIfErrors();
  }
  const auto t0 = Clock::now();
  std::cout << fmt::format("{} DOFs: computing the {} modes nearest {} Hz (Lanczos, shift-invert)...\n",
                           model.mesh().num_dofs(), ms.num_modes, ms.shift_hz);
  const auto modes = ferro::track::CalcModes(model.system().K, model.system().M, ms.num_modes, ms.shift_hz);
  std::cout << fmt::format("{} modes in {:.2f} s\n", ms.num_modes,
                           std::chrono::duration<double>(Clock::now() - t0).count());
  ferro::results::WriteModesCsv(model, modes, (fs::path(o.out_dir) / "modes.csv").string());
  for (int i = 0; i < modes.frequencies_hz.size(); ++i) {
    const auto ch = ferro::track::ClassifyMode(model, modes.shapes.col(i));
    std::cout << fmt::format("  mode {:3d}: {:9.3f} Hz  {}\n", i + 1, modes.frequencies_hz[i], ch.label);
  }
  fs::create_directories(fs::path(o.out_dir) / "vtk");
  for (int i = 0; i < std::min<int>(ms.vtk_modes, static_cast<int>(modes.frequencies_hz.size())); ++i) {
    ferro::VecX phi = modes.shapes.col(i);
    double umax = 0.0;
    for (int k = 0; k < phi.size(); ++k)
      if (k % 6 < 3) umax = std::max(umax, std::abs(phi[k]));
    if (umax > 0) phi *= 1.0 / umax;  // largest translation 1 m, drawn at scale 0.1
    ferro::results::WriteTrackVtk(model, phi, 0.1,
                                  (fs::path(o.out_dir) / fmt::format("vtk/mode_{:03d}.vtk", i + 1)).string());
  }
  Plot(!o.no_plots, "plot_track_modes.py", o.out_dir);
  std::cout << fmt::format("results: {}/modes.csv, vtk/mode_*.vtk{}\n", o.out_dir, o.no_plots ? "" : ", modes.png");
  return kExitOk;
}

int RunTrackReceptance(const Options& o) {
  const Loaded loaded = LoadTrack(o.model_path, o.sets);
  PrepareOut(o.out_dir, loaded);
  const auto model = BuildTrackModel(loaded.spec);
  const auto& rs = loaded.spec.receptance;
  std::cout << fmt::format("{} DOFs: receptance at {} frequencies from {} to {} Hz (one sparse LU each)\n",
                           model.mesh().num_dofs(), rs.num_frequencies, rs.f_min_hz, rs.f_max_hz);
  Progress progress(!o.no_progress);
  const auto r = ferro::track::CalcReceptance(model, rs, [&](int done, int total) {
    progress.Update(done, total, fmt::format("frequency {}/{}", done, total), done == total);
  });
  ferro::results::WriteReceptance(r, o.out_dir);
  std::cout << fmt::format(
      "points: above the sleeper at s = {} m, mid-span at s = {} m; pinned-pinned formula "
      "f_pp = {:.1f} Hz\n",
      r.sleeper_s, r.mid_span_s, r.pinned_pinned_hz);
  for (const auto& res : r.resonances)
    std::cout << fmt::format("  peak {:24s} {:9.2f} Hz |H| = {:.3e} m/N  {}\n", res.curve, res.frequency_hz,
                             res.magnitude, res.feature);
  Plot(!o.no_plots, "plot_track_modes.py", o.out_dir);
  std::cout << fmt::format("results: {}/receptance.csv, resonances.csv, receptance.json{}\n", o.out_dir,
                           o.no_plots ? "" : ", receptance.png");
  return kExitOk;
}

}  // namespace

namespace ferro::cli {

void AddTrackDynamicsCommands(CLI::App& app, std::vector<Command>* commands) {
  auto options = std::make_shared<Options>();
  const std::string set_help =
      "Override a model value, e.g. --set dynamic_analysis.speed_kmh=120 or "
      "--set dynamic_analysis.integrator.time_step=5e-5 (repeatable; the value is read as YAML)";
  const auto common = [&](CLI::App* sub) {
    sub->add_option("MODEL", options->model_path, "Track model file (YAML)")->required()->check(CLI::ExistingFile);
    sub->add_option("--out", options->out_dir, "Output directory (created if missing)")->required();
    sub->add_option("--set", options->sets, set_help);
    sub->add_flag("--no-plots", options->no_plots,
                  "Do not make the PNG plots (they need /usr/bin/python3 with matplotlib)");
  };
  auto* dyn = app.add_subcommand(
      "track-dynamic",
      "Time integration of the flexible track under moving loads (Newmark / HHT-alpha / generalised-alpha with\n"
      "predictor-corrector iterations, paper section 5). Needs a 'dynamic_analysis:' section. Writes\n"
      "DIR/history.csv (deflection under each load, chosen points, pad and foundation forces), summary.json,\n"
      "track.pvd + vtk/ (if outputs.vtk_every > 0) and PNG plots, as the run goes");
  common(dyn);
  dyn->add_flag("--no-progress", options->no_progress, "Do not draw the progress bar");
  commands->push_back({dyn, [options] { return RunTrackDynamic(*options); }});

  auto* modes = app.add_subcommand(
      "track-modes",
      "Lowest eigenfrequencies and mode shapes of the track (section 'modes:', defaults 20 modes from 0 Hz).\n"
      "Writes DIR/modes.csv, vtk/mode_*.vtk and a PNG plot");
  common(modes);
  commands->push_back({modes, [options] { return RunTrackModes(*options); }});

  auto* rec = app.add_subcommand(
      "track-receptance",
      "Vertical and lateral point receptance of a rail above a sleeper and at mid-span over a frequency range\n"
      "(section 'receptance:'), with the resonances identified (track on foundation, rail on pads,\n"
      "pinned-pinned). Writes DIR/receptance.csv, resonances.csv and receptance.png. Cost: one sparse LU per\n"
      "frequency, so use a short track (30-60 m) for it");
  common(rec);
  rec->add_flag("--no-progress", options->no_progress, "Do not draw the progress bar");
  commands->push_back({rec, [options] { return RunTrackReceptance(*options); }});
}

}  // namespace ferro::cli
