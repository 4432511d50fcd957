// The flexible-track commands of `ferro`, and `check` for every model file: check, track-static, export-ccx.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>
#include <vector>

#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.h"
#include "common/diagnostics.h"
#include "common/error.h"
#include "contact/contact_geometry.h"
#include "analyses/analyses.h"
#include "calculix/calculix_deck.h"
#include "io/contact_case_file.h"
#include "io/mbs_model_file.h"
#include "io/model_file_reference.h"
#include "io/run_file.h"
#include "results/static_results.h"
#include "io/track_model_file.h"
#include "track/static_analysis.h"
#include "track/track_model.h"

namespace fs = std::filesystem;

namespace {

using ferro::cli::kExitOk;

struct TrackOptions {
  std::string model_path;
  std::string out_dir;
  std::vector<std::string> sets;
  bool no_plots = false;
};

using ferro::analyses::BuildTrackModel;
using ferro::cli::LoadedTrack;
using ferro::cli::LoadTrack;

/* `ferro check` on a multibody model, contact case or run file: read it (and the files it names),
   build what it describes, print the resolved file. */
int CheckOtherKind(ferro::io::ModelFileKind kind, const std::string& model_path, const std::vector<std::string>& sets) {
  ferro::Diagnostics d;
  const std::vector<ferro::schema::Override> overrides = ferro::schema::ParseOverrideArguments(sets, &d);
  ferro::cli::ReportDiagnostics(&d);
  std::string resolved, summary;
  switch (kind) {
    case ferro::io::ModelFileKind::kMultibody: {
      const ferro::io::MbsSpec spec = ferro::io::LoadMbsModel(model_path, overrides, &d);
      ferro::cli::ReportDiagnostics(&d);
      resolved = spec.resolved;
      summary = fmt::format("{} bodies, {} joints, {} force elements", spec.model.bodies.size(),
                            spec.model.joints.size(), spec.model.elements.size());
      break;
    }
    case ferro::io::ModelFileKind::kContactCase: {
      const ferro::io::ContactCaseSpec spec = ferro::io::LoadContactCase(model_path, overrides, &d);
      ferro::cli::ReportDiagnostics(&d);
      ferro::contact::WheelsetTrackGeometry::Build(spec.setup, &d);
      ferro::cli::ReportDiagnostics(&d);
      resolved = ferro::io::FormatResolvedContactCase(spec);
      summary = "the wheelset seats on the rails";
      break;
    }
    case ferro::io::ModelFileKind::kRun: {
      const ferro::io::RunFileSpec spec = ferro::io::LoadRunFile(model_path, overrides, &d);
      ferro::cli::ReportDiagnostics(&d);
      const ferro::cosim::CoupledModel model = ferro::io::BuildCoupledModel(spec, &d);
      ferro::cli::ReportDiagnostics(&d);
      resolved = ferro::io::FormatResolvedRun(spec);
      summary = fmt::format("vehicle, contact and track files read; {} wheelsets", model.wheelsets.size());
      break;
    }
    case ferro::io::ModelFileKind::kTrack: break;
  }
  std::cout << "# Resolved (defaults included) " << model_path << "\n" << resolved << "# OK: " << summary << "\n";
  return kExitOk;
}

int RunCheck(const std::string& model_path, const std::vector<std::string>& sets) {
  std::ifstream in(model_path);
  std::stringstream text;
  text << in.rdbuf();
  const ferro::io::ModelFileKind kind = ferro::io::DetectModelFileKind(text.str());
  if (kind != ferro::io::ModelFileKind::kTrack) return CheckOtherKind(kind, model_path, sets);
  const LoadedTrack loaded = LoadTrack(model_path, sets);
  const auto model = BuildTrackModel(loaded.spec);
  std::cout << "# Resolved model (defaults included) of " << model_path << "\n" << loaded.resolved;
  std::cout << fmt::format("# OK: {} nodes, {} DOFs, {} beams, {} springs, {} sleepers, track length {} m\n",
                           model.mesh().num_nodes(), model.mesh().num_dofs(), model.mesh().beams.size(),
                           model.mesh().springs.size(), model.sleepers().size(), model.length());
  return kExitOk;
}

int RunTrackStatic(const std::string& model_path, const std::string& out_dir, const std::vector<std::string>& sets,
                   bool plots) {
  const LoadedTrack loaded = LoadTrack(model_path, sets);
  ferro::analyses::MakeOutputDirectory(out_dir);
  std::cout << "# Resolved model (defaults included)\n" << loaded.resolved << "\n";
  const ferro::analyses::TrackStaticRun run = ferro::analyses::RunTrackStatic(loaded, out_dir);
  const auto& solution = run.solution;
  std::cout << fmt::format("mesh and assembly: {} nodes, {} DOFs, {} beams, {} springs ({:.3f} s)\n", run.num_nodes,
                           run.num_dofs, run.num_beams, run.num_springs, run.build_seconds);
  std::cout << fmt::format("factorisation {:.3f} s, solve {:.3f} s, relative residual {:.2e}\n",
                           solution.timings.analyse + solution.timings.factorise, solution.timings.solve,
                           solution.residual_norm);
  std::cout << fmt::format(
      "largest downward displacement: rail right {:.4f} mm, rail left {:.4f} mm, sleepers {:.4f} mm\n",
      -1e3 * solution.max_down_rail_right.uz, -1e3 * solution.max_down_rail_left.uz,
      -1e3 * solution.max_down_sleepers.uz);
  if (solution.loads_only.has_value()) {
    const auto& lo = *solution.loads_only;
    std::cout << fmt::format(
        "  of which the loads alone (no self-weight): rail right {:.4f} mm, rail left {:.4f} mm, "
        "sleepers {:.4f} mm\n",
        -1e3 * lo.max_down_rail_right.uz, -1e3 * lo.max_down_rail_left.uz, -1e3 * lo.max_down_sleepers.uz);
  }
  for (const auto& p : solution.loaded_points) {
    const auto& d = p.displacement_W;
    std::cout << fmt::format("  load '{}' ({} rail, s = {} m): ux {:.3e} uy {:.3e} uz {:.4e} m\n", p.name,
                             p.rail == ferro::track::RailSide::kLeft ? "left" : "right", p.s, d[0], d[1], d[2]);
  }
  if (plots) {
    ferro::results::RunPlotScript({"plot_track_static.py", {out_dir}, "the CSV, JSON and VTK results are complete"});
  }
  std::cout << fmt::format("results: {}/summary.json, nodes.csv, track_undeformed.vtk, track_deformed.vtk{}\n", out_dir,
                           plots ? ", *.png" : "");
  return kExitOk;
}

int RunExportCcx(const std::string& model_path, const std::string& out_dir, const std::vector<std::string>& sets) {
  const LoadedTrack loaded = LoadTrack(model_path, sets);
  ferro::analyses::MakeOutputDirectory(out_dir);
  const auto model = BuildTrackModel(loaded.spec);
  ferro::VecX loads = ferro::VecX::Zero(model.mesh().num_dofs());
  for (const auto& load : loaded.spec.static_loads)
    model.AddPointLoad(model.LocateOnRail(load.rail, load.s), load.force_T, load.moment_T, &loads);
  std::optional<ferro::Vec3> gravity;
  if (loaded.spec.static_analysis.include_gravity) gravity = ferro::Vec3(0.0, 0.0, -loaded.spec.constants.gravity);
  const std::string deck = (fs::path(out_dir) / "track.inp").string();
  ferro::calculix::WriteCalculixDeck(model.mesh(), loads, gravity, deck);
  std::cout << fmt::format("CalculiX deck written: {} (run: cd {} && ccx track)\n", deck, out_dir);
  return kExitOk;
}

}  // namespace

namespace ferro::cli {

void AddTrackCommands(CLI::App& app, std::vector<Command>* commands) {
  auto options = std::make_shared<TrackOptions>();
  const std::string set_help =
      "Override a model value, e.g. --set rail_types.UIC60.E=210e9 or --set static_loads[0].s=250.3 "
      "(repeatable; the value is read as YAML)";

  auto* check = app.add_subcommand(
      "check",
      "Validate a model file (track model, multibody model, contact case or run file, told apart by their top-level\n"
      "keys) and the files it names, and print the resolved configuration, defaults included");
  check->add_option("MODEL", options->model_path, "Model file (YAML)")->required()->check(CLI::ExistingFile);
  check->add_option("--set", options->sets, set_help);
  commands->push_back({check, [options] { return RunCheck(options->model_path, options->sets); }});

  auto* stat = app.add_subcommand(
      "track-static",
      "Static analysis of the flexible track, K u = f for gravity and the static loads (paper section 7).\n"
      "Writes DIR/summary.json, DIR/nodes.csv, DIR/track_undeformed.vtk, DIR/track_deformed.vtk and PNG plots");
  stat->add_option("MODEL", options->model_path, "Track model file (YAML)")->required()->check(CLI::ExistingFile);
  stat->add_option("--out", options->out_dir, "Output directory (created if missing)")->required();
  stat->add_option("--set", options->sets, set_help);
  stat->add_flag("--no-plots", options->no_plots,
                 "Do not make the PNG plots (they need /usr/bin/python3 with matplotlib)");
  commands->push_back(
      {stat,
       [options] { return RunTrackStatic(options->model_path, options->out_dir, options->sets, !options->no_plots); }});

  auto* ccx = app.add_subcommand("export-ccx",
                                 "Write the CalculiX (ccx) input deck of a track model's static analysis, "
                                 "DIR/track.inp, for an independent check");
  ccx->add_option("MODEL", options->model_path, "Track model file (YAML)")->required()->check(CLI::ExistingFile);
  ccx->add_option("--out", options->out_dir, "Output directory (created if missing)")->required();
  ccx->add_option("--set", options->sets, set_help);
  commands->push_back({ccx, [options] { return RunExportCcx(options->model_path, options->out_dir, options->sets); }});
}

}  // namespace ferro::cli
