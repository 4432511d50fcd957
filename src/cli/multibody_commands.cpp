// The multibody-vehicle commands of `ferro`: mbs.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.h"
#include "common/diagnostics.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "analyses/analyses.h"
#include "io/mbs_model_file.h"
#include "multibody/mbs_simulator.h"

namespace fs = std::filesystem;

namespace {

namespace mb = ferro::multibody;

struct MbsOptions {
  std::string model_path;
  std::string out_dir;
  std::vector<std::string> sets;
  bool no_plots = false;
  bool quiet = false;
};

std::unique_ptr<ferro::io::MbsSpec> LoadModel(const MbsOptions& o) {
  ferro::Diagnostics diagnostics;
  const std::vector<ferro::schema::Override> overrides = ferro::schema::ParseOverrideArguments(o.sets, &diagnostics);
  ferro::cli::ReportDiagnostics(&diagnostics);
  auto spec = ferro::analyses::LoadMbsFile(ferro::analyses::ModelSource::File(o.model_path), overrides, &diagnostics);
  ferro::cli::ReportDiagnostics(&diagnostics);
  return spec;
}

int RunMbs(const MbsOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto spec = LoadModel(o);
  ferro::analyses::MakeOutputDirectory(o.out_dir);
  std::cout << "# Resolved configuration (defaults included) of " << o.model_path << "\n"
            << spec->resolved << std::flush;
  const auto start = Clock::now();
  auto last_print = start;
  const double t_end = spec->simulation.t_end;
  ferro::InstallInterruptHandlers();
  const ferro::analyses::MbsRun run =
      ferro::analyses::RunMbs(spec.get(), o.out_dir, [&](const mb::OutputSample& s, double balance) {
        const auto now = Clock::now();
        const bool last = s.state->t >= t_end - 1e-12;
        if (!o.quiet && (last || std::chrono::duration<double>(now - last_print).count() > 1.0 || s.state->t == 0.0)) {
          last_print = now;
          std::cout << fmt::format(
                           "t = {:9.4f} s ({:5.1f} %)  steps {:7d}  rhs {:8d}  energy-balance error {:+.3e} J  wall "
                           "{:.2f} s\n",
                           s.state->t, 100.0 * s.state->t / t_end, s.steps, s.rhs_evaluations, balance,
                           std::chrono::duration<double>(now - start).count())
                    << std::flush;
        }
        return ferro::InterruptSignal() == 0;
      });
  if (run.static_solved) {
    const mb::StaticResult& r = run.static_result;
    std::cout << fmt::format("static equilibrium: {} after {} iterations, residual {:.3e} N ({:.3f} s)\n",
                             r.converged ? "converged" : "NOT converged", r.iterations, r.residual, run.static_seconds);
    if (!r.converged)
      std::cerr << "warning: the static equilibrium did not converge; the run starts from the best configuration "
                   "found (check for a mechanism without stiffness, e.g. a body held by nothing)\n";
  }
  if (!run.completed) {
    const int signal = ferro::InterruptSignal();
    std::cerr << fmt::format(
        "ferro: {} at t = {:.6g} s; the CSV files end there and summary.json says "
        "\"completed\": false\n",
        run.failure, run.t_end);
    return signal != 0 ? ferro::InterruptExitCode(signal) : ferro::cli::kExitRuntime;
  }
  std::cout << fmt::format("done: {} samples, {} right-hand-side evaluations, {:.3f} s wall\n", run.samples,
                           run.rhs_evaluations, run.wall_seconds);
  if (!o.no_plots) {
    ferro::results::RunPlotScript({"plot_mbs.py", {o.out_dir}, "the CSV, JSON and VTK results are complete"});
  }
  std::cout << fmt::format("results: {}/bodies.csv, forces.csv, joints.csv, energy.csv, summary.json{}{}\n", o.out_dir,
                           spec->vtk_every > 0 ? ", mbs.pvd + vtk/" : "", o.no_plots ? "" : ", *.png");
  return ferro::cli::kExitOk;
}

}  // namespace

namespace ferro::cli {

void AddMultibodyCommands(CLI::App& app, std::vector<Command>* commands) {
  auto o = std::make_shared<MbsOptions>();
  auto* mbs = app.add_subcommand(
      "mbs",
      "Run a multibody model on its own (bodies, joints, force elements, subsystems; model format in\n"
      "docs/model-format.md, multibody section). Solves the static equilibrium first if\n"
      "simulation.static_equilibrium is true, then integrates with CVODE (Adams or BDF) to simulation.t_end,\n"
      "writing at every simulation.output_step (flushed as the run goes):\n"
      "  DIR/bodies.csv  positions, angles, velocities, accelerations of every body\n"
      "  DIR/forces.csv  force, deflection, energy and dissipated power of every force element\n"
      "  DIR/joints.csv  joint reaction forces and moments (on body_j, at the joint, world frame)\n"
      "  DIR/energy.csv  kinetic, gravity, elastic, dissipated energy, external work, balance, constraint violation\n"
      "  DIR/mbs.pvd + DIR/vtk/*.vtk  bodies as boxes and elements as lines, for ParaView\n"
      "  DIR/summary.json and, unless --no-plots, DIR/*.png\n"
      "Progress is printed about once a second. Exit codes: 0 ok, 1 numerical failure, 2 invalid input.");
  mbs->add_option("MODEL", o->model_path, "Multibody model file (YAML); subsystem files are found relative to it")
      ->required()
      ->check(CLI::ExistingFile);
  mbs->add_option("--out", o->out_dir, "Output directory (created if missing)")->required();
  mbs->add_option("--set", o->sets,
                  "Override a value of the model file before it is read, e.g. --set simulation.t_end=5 or "
                  "--set bodies[0].mass=12 or --set force_elements[2].stiffness=2e5 (repeatable; the value is read as "
                  "YAML; applies to the main file, not to subsystem files)");
  mbs->add_flag("--no-plots", o->no_plots, "Do not make the PNG plots (they need /usr/bin/python3 with matplotlib)");
  mbs->add_flag("--quiet", o->quiet, "Do not print the progress lines");
  commands->push_back({mbs, [o] { return RunMbs(*o); }});
}

}  // namespace ferro::cli
