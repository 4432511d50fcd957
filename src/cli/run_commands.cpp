// The vehicle–track commands of `ferro`: run, critical-speed, stability-diagram, track-server.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/diagnostics.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "cosim/cosimulation.h"
#include "cosim/critical_speed.h"
#include "cosim/mapped_channel.h"
#include "cosim/mapped_deployment.h"
#include "analyses/analyses.h"
#include "results/critical_speed_results.h"
#include "io/run_file.h"

namespace fs = std::filesystem;

namespace {

struct RunOptions {
  std::string run_path;
  std::string out_dir;
  std::vector<std::string> sets;
  std::string track{"file"};  // file | flexible | rigid | both
  std::string deployment{"file"};
  std::string exchange;
  std::string base_dir;  // track-server: RUN is text whose file names are relative to this folder
  bool no_plots{false};
  bool quiet{false};
  bool force{false};
  bool resume{false};
};

/* Stops the run at its next output frame once SIGINT or SIGTERM has arrived. */
class InterruptObserver final : public ferro::cosim::RunObserver {
 public:
  bool OnFrame(const ferro::cosim::RunFrame&) override { return ferro::InterruptSignal() == 0; }
};

/* Reads the run file and everything it names; every input problem becomes one InputError. */
std::unique_ptr<const ferro::analyses::LoadedRun> Load(const RunOptions& o, bool force_flexible) {
  using ferro::analyses::DeploymentChoice;
  using ferro::analyses::TrackChoice;
  ferro::Diagnostics d;
  const auto overrides = ferro::schema::ParseOverrideArguments(o.sets, &d);
  ferro::cli::ReportDiagnostics(&d);
  TrackChoice track = o.track == "flexible" ? TrackChoice::kFlexible
                      : o.track == "rigid"  ? TrackChoice::kRigid
                      : o.track == "both"   ? TrackChoice::kBoth
                                            : TrackChoice::kFile;
  if (force_flexible) track = TrackChoice::kFlexible;
  const DeploymentChoice deployment = o.deployment == "mapped"       ? DeploymentChoice::kMapped
                                      : o.deployment == "in_process" ? DeploymentChoice::kInProcess
                                                                     : DeploymentChoice::kFile;
  ferro::analyses::ModelSource source = ferro::analyses::ModelSource::File(o.run_path);
  if (!o.base_dir.empty()) {  // a run built from text, handed to the track program (analyses::RunOnTrack, mapped)
    std::ifstream in(o.run_path, std::ios::binary);
    source.text = std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    source.base_dir = o.base_dir;
  }
  auto loaded = ferro::analyses::LoadRunAndModel(source, overrides, track, deployment, &d);
  ferro::cli::ReportDiagnostics(&d);
  return loaded;
}

/* The track program of a mapped run: this program's track-server subcommand. */
ferro::analyses::TrackProgram SelfAsTrackProgram() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return {ec ? std::string("ferro") : p.string()};
}

/* A number of summary.json (NaN, written as null, when undefined). */
double Num(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

/* The decay rate a wheelset's verdict was made from, and which one it is (summary.json
   verdict_basis, cosim/hunting_analysis.h); "n/a (why)" when the verdict used no rate. */
std::string VerdictRate(const nlohmann::json& m) {
  const std::string basis = m.contains("verdict_basis") ? m["verdict_basis"].get<std::string>() : "";
  const double rate = Num(m, "verdict_decay_rate_per_s");
  const int peaks = m.contains("peaks") ? m["peaks"].get<int>() : 0;
  if (basis == "late_half_of_peaks" && std::isfinite(rate))
    return fmt::format("σ_late {:+.3f} 1/s (later half of {} peaks)", rate, peaks);
  if (basis == "all_peaks" && std::isfinite(rate))
    return fmt::format("σ {:+.3f} 1/s (all {} peaks; the last one settled)", rate, peaks);
  if (basis == "envelope_rms_ratio")
    return fmt::format("σ n/a (fewer than 3 peaks; RMS last/first 20 % = {:.3f})", Num(m, "envelope_rms_ratio"));
  if (basis == "settled_amplitude") return "σ n/a (settled: amplitude below 10 µm)";
  return "σ n/a (not analysed)";
}

/* "pass", "FAIL" or "n/a" (null: nothing after skip_time) of summary.json checks.<name>.pass. */
std::string PassText(const nlohmann::json& check) {
  if (!check.contains("pass") || !check["pass"].is_boolean()) return "n/a";
  return check["pass"].get<bool>() ? "pass" : "FAIL";
}

std::string Where(const nlohmann::json& check, const char* key) {
  return check.contains(key) && check[key].is_string() ? " on " + check[key].get<std::string>() : "";
}

void PrintSummary(const std::string& label, const std::string& summary_json) {
  const auto j = nlohmann::json::parse(summary_json);
  std::cout << fmt::format(
      "{}: {} at t = {:.3f} s in {:.1f} s wall ({:.2f} × real time), {:.2f} track iterations/step ({:.2f} solves)\n",
      label, j["completed"].get<bool>() ? "completed" : "STOPPED", Num(j, "t_end"), Num(j, "wall_seconds"),
      Num(j, "real_time_factor"), Num(j, "track_iterations_per_step"), Num(j, "track_solves_per_step"));
  if (j.contains("failure")) std::cout << "  failure: " << j["failure"].get<std::string>() << "\n";
  // A value the run did not reach (no oscillation found, no sample after the skip time): "n/a", not "nan".
  const auto fixed = [](double v, int digits) {
    return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : std::string("n/a");
  };
  for (const auto& [name, m] : j["wheelsets"].items()) {
    std::cout << fmt::format("  {:<28} hunting {:<18} {}  f {} Hz  λ {} m  amplitude {:.3f} → {:.3f} mm\n", name,
                             m["verdict"].get<std::string>(), VerdictRate(m), fixed(Num(m, "frequency_hz"), 2),
                             fixed(Num(m, "wavelength_m"), 1), 1e3 * Num(m, "amplitude_start_m"),
                             1e3 * Num(m, "amplitude_end_m"));
    if (m.contains("curving_offset_removed") && m["curving_offset_removed"].is_boolean() &&
        m["curving_offset_removed"].get<bool>())
      std::cout << fmt::format(
          "    curving offset removed: quasi-static max {:.3f} mm, {:.3f} mm at the end; the verdict "
          "is of the oscillation about it\n",
          1e3 * Num(m, "quasi_static_max_abs_m"), 1e3 * Num(m, "quasi_static_end_m"));
    if (m.contains("note") && m["note"].is_string()) std::cout << "    note: " << m["note"].get<std::string>() << "\n";
  }
  const nlohmann::json checks = j.contains("checks") ? j["checks"] : nlohmann::json::object();
  const auto check = [&](const char* key) { return checks.contains(key) ? checks[key] : nlohmann::json::object(); };
  const nlohmann::json yq = check("Y_over_Q_Nadal"), dq = check("wheel_unloading"),
                       sy = check("track_shift_force_Prudhomme");
  std::cout << fmt::format(
      "  max Y/Q {}{} (Nadal limit 0.8: {}), max |ΣY| {} kN{} "
      "(limit 10 kN + P/3 = {} kN: {}), max ΔQ/Q unloading {}{} (limit 0.6: {})\n",
      fixed(Num(j, "max_Y_over_Q"), 3), Where(yq, "wheel"), PassText(yq), fixed(1e-3 * Num(sy, "max_N"), 1),
      Where(sy, "axle"), fixed(1e-3 * Num(sy, "limit_N"), 1), PassText(sy),
      fixed(Num(j, "max_wheel_unloading_dQ_over_Q"), 3), Where(dq, "wheel"), PassText(dq));
  std::cout << fmt::format("  carbody |a_y| {:.3f} m/s², |a_z| {:.3f} m/s²\n",
                           Num(j, "max_abs_carbody_lateral_acceleration"),
                           Num(j, "max_abs_carbody_vertical_acceleration"));
  // The EN 14363 / EN 12299 assessment (summary.json en14363, en12299): the worst values.
  if (j.contains("en14363") && j["en14363"].is_object() && j["en14363"]["evaluated"] == true) {
    const nlohmann::json& en = j["en14363"];
    double y_q = 0.0, sum_y = 0.0, sum_y_limit = 0.0;
    for (const auto& [name, w] : en["wheels"].items()) y_q = std::max(y_q, Num(w["Y_over_Q_2m"], "max_abs"));
    for (const auto& [name, a] : en["axles"].items()) {
      if (Num(a["sum_Y_2m_N"], "max_abs") >= sum_y) {
        sum_y = Num(a["sum_Y_2m_N"], "max_abs");
        sum_y_limit = Num(a["sum_Y_2m_N"], "limit");
      }
    }
    std::cout << fmt::format(
        "  EN 14363 (20 Hz, 2 m means): max (Y/Q)_2m {:.3f}, max (ΣY)_2m {:.2f} kN (limit {:.1f} kN); "
        "all checks: {}\n",
        y_q, 1e-3 * sum_y, 1e-3 * sum_y_limit, en["all_pass"] == true ? "pass" : "FAIL");
    if (en.contains("stability") && en["stability"]["axles"].is_object()) {
      // The instability criterion: the axle closest to its limit, for ΣY and for ÿ+.
      std::string line;
      const auto worst = [&](const char* key, const char* rms, const char* limit, const char* quantity,
                             const char* unit, double scale) {
        const nlohmann::json* w = nullptr;
        for (const auto& [name, a] : en["stability"]["axles"].items()) {
          const nlohmann::json& v = a[key];
          if (v.is_object() && (w == nullptr || Num(v, rms) / Num(v, limit) > Num(*w, rms) / Num(*w, limit))) w = &v;
        }
        if (w == nullptr) return;
        line += fmt::format("{}max {} {:.2f} {} (limit {:.2f}, f0 {:.2f} Hz)", line.empty() ? "" : ", ", quantity,
                            scale * Num(*w, rms), unit, scale * Num(*w, limit), Num(*w, "f0_hz"));
      };
      worst("sum_Y_rms", "max_rms_N", "limit_N", "(ΣY)_rms", "kN", 1e-3);
      worst("bogie_frame_y_plus_rms", "max_rms_m_s2", "limit_m_s2", "ÿ+_rms", "m/s²", 1.0);
      if (!line.empty()) std::cout << "  EN 14363 stability (f0 ± 2 Hz, 100 m r.m.s.): " << line << "\n";
    }
    if (en.contains("contact_chatter") && !en["contact_chatter"]["wheels"].empty()) {
      std::string list;
      for (const auto& name : en["contact_chatter"]["wheels"])
        list += (list.empty() ? "" : ", ") + name.get<std::string>();
      std::cout << fmt::format(
          "  warning: the contact of {} chatters (wheel load changing faster than {:.0f} Q0/s "
          "r.m.s.): the unfiltered maxima above are not physical there (summary.json "
          "en14363.notes)\n",
          list, Num(en["contact_chatter"], "threshold_Q0_per_s"));
    }
  }
  if (j.contains("track_loading") && j["track_loading"].is_object()) {
    const nlohmann::json& t = j["track_loading"];
    std::string line =
        fmt::format("  track loading: dynamic factor Qmax/Q0 {:.2f}", Num(t, "max_dynamic_factor_Qmax_over_Q0"));
    if (t["max_pad_vertical_N"].is_number())
      line +=
          fmt::format(", rail deflection max {:.2f} mm, rail-seat load max {:.1f} kN, sleeper foundation max {:.1f} kN",
                      1e3 * Num(t, "max_rail_deflection_m"), 1e-3 * Num(t, "max_pad_vertical_N"),
                      1e-3 * Num(t, "max_sleeper_foundation_N"));
    std::cout << line << "\n";
  }
  if (j.contains("curving") && j["curving"]["evaluated"] == true) {
    // The leading wheelset's quasi-static curving and the worst wheel's (summary.json curving).
    const nlohmann::json& c = j["curving"];
    const auto& lead = c["wheelsets"].begin().value();
    double y_max = 0.0, flange = 0.0;
    for (const auto& [name, w] : c["wheels"].items()) {
      y_max = std::max(y_max, std::abs(Num(w, "Y_qst_N")));
      flange = std::max(flange, Num(w, "flange_contact_share"));
    }
    const nlohmann::json& b = c["balance"];
    std::cout << fmt::format(
        "  curving on R = {:.0f} m ({:.1f} m of arc): leading wheelset y {:.2f} mm, angle of attack "
        "{:.2f} mrad; max |Y_qst| {:.2f} kN; flange contact {:.0f} % of the time; ΣY {:.2f} kN "
        "(balance {:.2f} kN)\n",
        Num(c, "radius_m"), Num(c["section"], "length_m"), 1e3 * Num(lead, "lateral_shift_m"),
        1e3 * Num(lead, "angle_of_attack_rad"), 1e-3 * y_max, 100.0 * flange, 1e-3 * Num(b, "sum_Y_qst_N"),
        1e-3 * Num(b, "expected_sum_Y_N"));
  }
  if (j.contains("en12299") && j["en12299"].contains("points")) {
    const nlohmann::json& ride = j["en12299"];
    std::cout << fmt::format(
        "  EN 12299: max N_MV {:.3f} at the floor {}{}\n", Num(ride, "max_n_mv"),
        ride["max_n_mv_point"].get<std::string>(),
        ride["short_record"] == true
            ? fmt::format(" (from {:.0f} s: N_MV needs 5 min; an indication only)", Num(ride, "duration_s"))
            : "");
  }
}

int RunRun(const RunOptions& o) {
  auto loaded = Load(o, false);
  if (!o.quiet)
    std::cout << "# Resolved run (defaults included) of " << o.run_path << "\n"
              << ferro::io::FormatResolvedRun(loaded->spec) << std::flush;
  bool all_ok = true;
  std::string last_label, last_failure;
  ferro::InstallInterruptHandlers();
  InterruptObserver interrupt;
  ferro::analyses::RunOnEveryTrack(
      *loaded, o.out_dir, !o.quiet, SelfAsTrackProgram(), &interrupt,
      [&](const std::string& label, const ferro::cosim::RunOutcome& outcome, const std::string& summary) {
        PrintSummary(label, summary);
        all_ok = all_ok && outcome.completed;
        last_label = label;
        last_failure = outcome.failure;
      },
      o.force, o.resume);
  if (const int signal = ferro::InterruptSignal(); signal != 0) {
    std::cerr << fmt::format("ferro: {}; {}/ holds the results up to then (summary.json: \"completed\": false){}\n",
                             last_failure, (fs::path(o.out_dir) / last_label).string(),
                             loaded->model.run.checkpoint_every > 0.0
                                 ? "; add --resume to the same command to continue from the last checkpoint"
                                 : "");
    return ferro::InterruptExitCode(signal);
  }
  if (!o.no_plots) {
    ferro::results::RunPlotScript({"plot_run.py", {o.out_dir}, "the CSV, JSON and VTK results are complete"});
  }
  std::cout << fmt::format(
      "results: {}/{{flexible,rigid}}/ wheelsets.csv, wheels.csv, axles.csv, carbody.csv, "
      "rails.csv, floor_*.csv, en14363_*.csv, comfort/, summary.json, vehicle/{}; one HTML "
      "page: ferro report {}\n",
      o.out_dir, o.no_plots ? "" : "; plots: " + o.out_dir + "/*.png", o.out_dir);
  return all_ok ? ferro::cli::kExitOk : ferro::cli::kExitRuntime;
}

int RunTrackServer(const RunOptions& o) {
  auto loaded = Load(o, true);
  ferro::cosim::MappedChannelOptions channel_options;
  channel_options.spin_time = 2e-3;  // as the vehicle program's end (analyses::RunOnTrack)
  ferro::cosim::MappedChannel channel = ferro::cosim::MappedChannel::Open(o.exchange, 60.0, channel_options);
  try {
    const long steps = ferro::cosim::RunTrackProgram(loaded->model, loaded->model.run.duration, &channel);
    std::cout << fmt::format("track-server: {} steps done\n", steps);
  } catch (const ferro::Error& e) {
    // The vehicle program stops first when it fails (a derailment): that is not our error.
    std::cout << "track-server: the exchange ended: " << e.what() << "\n";
  }
  channel.Close();
  return ferro::cli::kExitOk;
}

/* The plot of a speed sweep's folder (critical-speed, stability-diagram) by its script; a
   missing plot is a warning, the CSV and JSON are complete. */
void PlotSweep(const char* script, const std::string& out_dir) {
  ferro::results::RunPlotScript({script, {out_dir}, "the CSV and JSON results are complete"});
}

/* The critical-speed search (cosim/critical_speed.h) on each track model, with a result folder
   per run, critical_speed.csv written as it goes and critical_speed.json at the end. */
/* A study stopped by SIGINT/SIGTERM: what it kept, and the exit code (128 + signal). */
int StudyInterrupted(const std::string& failure, const std::string& out_dir, const char* files) {
  std::cerr << fmt::format("ferro: {}; {} holds the runs finished before ({}: \"completed\": false)\n", failure,
                           out_dir, files);
  return ferro::InterruptExitCode(ferro::InterruptSignal());
}

int RunCriticalSpeed(const RunOptions& o) {
  const auto loaded = Load(o, false);
  ferro::InstallInterruptHandlers();
  std::string stopped;
  const auto searches = ferro::analyses::RunCriticalSpeedSearches(
      *loaded, o.out_dir, SelfAsTrackProgram(), nullptr,
      [&](const std::string& label, const ferro::cosim::CriticalSpeedRun& r) {
        if (!o.quiet)
          std::cout << fmt::format("  {:<8} {:6.1f} km/h: {} (slowest decay {:+.3f} 1/s; {})\n", label, 3.6 * r.speed,
                                   r.stable ? "stable" : "HUNTING", r.slowest_decay_rate,
                                   ferro::results::CriticalSpeedVerdicts(r))
                    << std::flush;
      },
      &stopped);
  if (!stopped.empty() && ferro::InterruptSignal() != 0)
    return StudyInterrupted(stopped, o.out_dir, "critical_speed.csv, critical_speed.json");
  for (const auto& [label, s] : searches)
    std::cout << fmt::format(
        "{}: critical speed {}\n", label,
        s.found() ? fmt::format("{:.1f} km/h (stable at {:.1f} km/h)", 3.6 * s.critical_speed(), 3.6 * s.highest_stable)
                  : ferro::results::CriticalSpeedNote(s));
  if (!o.no_plots) PlotSweep("plot_critical_speed.py", o.out_dir);
  return ferro::cli::kExitOk;
}

/* The stability diagram (cosim/stability_diagram.h) on each track model: a result folder per
   run, stability_diagram.csv written as it goes and stability_diagram.json at the end. */
int RunStabilityDiagram(const RunOptions& o) {
  const auto loaded = Load(o, false);
  const ferro::cosim::StabilityDiagramSpec& spec = loaded->spec.stability_diagram;
  ferro::InstallInterruptHandlers();
  std::string stopped;
  const auto diagrams = ferro::analyses::RunStabilityDiagrams(
      *loaded, o.out_dir, SelfAsTrackProgram(), nullptr,
      [&](const std::string& label, const ferro::cosim::CriticalSpeedRun& r, double y0) {
        if (!o.quiet)
          std::cout << fmt::format("  {:<8} {:6.1f} km/h from {:g} mm: {} (end amplitude {:.3f} mm; {})\n", label,
                                   3.6 * r.speed, 1e3 * y0, r.stable ? "stable" : "HUNTING", 1e3 * r.max_amplitude_end,
                                   ferro::results::CriticalSpeedVerdicts(r))
                    << std::flush;
      },
      &stopped);
  if (!stopped.empty() && ferro::InterruptSignal() != 0)
    return StudyInterrupted(stopped, o.out_dir, "stability_diagram.csv, stability_diagram.json");
  const auto speed = [](double v) {
    return std::isnan(v) ? std::string("above the range") : fmt::format("{:.1f} km/h", 3.6 * v);
  };
  for (const auto& [label, d] : diagrams)
    std::cout << fmt::format("{}: linear critical speed (from {:g} mm) {}, nonlinear (from {:g} mm) {}\n", label,
                             1e3 * spec.small_offset, speed(d.linear_critical_speed), 1e3 * spec.large_offset,
                             speed(d.nonlinear_critical_speed));
  if (!o.no_plots) PlotSweep("plot_stability_diagram.py", o.out_dir);
  return ferro::cli::kExitOk;
}

void AddCommonOptions(CLI::App* cmd, RunOptions* o) {
  cmd->add_option("RUN", o->run_path, "Run file (YAML): vehicle, contact and track files and the run settings")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", o->sets,
                  "Override a value of the run file, e.g. --set run.speed_kmh=120 or --set run.duration=5 or "
                  "--set track.run_on=rigid (repeatable; the value is read as YAML)");
}

/* The options of the commands that sweep over speed (critical-speed, stability-diagram). */
void AddSpeedSweepOptions(CLI::App* cmd, RunOptions* o) {
  AddCommonOptions(cmd, o);
  cmd->add_option("--out", o->out_dir, "Output directory (created if missing)")->required();
  cmd->add_option("--track", o->track, "Track models: file, flexible, rigid or both")
      ->check(CLI::IsMember({"file", "flexible", "rigid", "both"}));
  cmd->add_flag("--no-plots", o->no_plots, "Do not make the plot");
  cmd->add_flag("--quiet", o->quiet, "Print only the result");
}

}  // namespace

namespace ferro::cli {

void AddRunCommands(CLI::App& app, std::vector<Command>* commands) {
  auto o = std::make_shared<RunOptions>();
  auto* run = app.add_subcommand(
      "run",
      "Run a railway vehicle on the track (paper §8–9): the multibody vehicle with online wheel–rail contact,\n"
      "co-simulated with the FE flexible track (Newmark, predictor–corrector iterations at every track step)\n"
      "and/or on rigid track, as the run file says (track.run_on). For each track model, DIR/<flexible|rigid>/\n"
      "gets, written as the run goes:\n"
      "  wheelsets.csv  lateral/vertical displacement, yaw and roll of every wheelset\n"
      "  wheels.csv     Y, Q, Y/Q, ΔQ/Q, wear number Tγ, contact count/position/angle per wheel\n"
      "  axles.csv      track shift force ΣY per axle;  carbody.csv  floor accelerations\n"
      "  rails.csv      rail deflection under every wheel;  vehicle/  bodies, forces, energy (+ VTK)\n"
      "  track/         VTK series of the FE track (run.vtk_every > 0);  summary.json  hunting decay, maxima\n"
      "  checkpoint.cbor  the state of the run every run.checkpoint_every s, for --resume (removed at the end)\n"
      "  floor_*.csv, bogie_frames.csv, en14363_*.csv, comfort/  the EN 14363 / EN 12299 assessment (also in\n"
      "                 summary.json; `ferro report DIR` puts it on one HTML page)\n"
      "and DIR/*.png (paper Figures 18–20 and more). A progress bar shows the time left. Exit codes: 0 ok,\n"
      "1 the run stopped (derailment, divergence: the results up to then are kept), 2 invalid input.");
  AddCommonOptions(run, o.get());
  run->add_option("--out", o->out_dir, "Output directory (created if missing)")->required();
  run->add_option("--track", o->track, "Track models to run: file (as track.run_on says), flexible, rigid or both")
      ->check(CLI::IsMember({"file", "flexible", "rigid", "both"}));
  run->add_option("--deployment", o->deployment,
                  "in_process (one program) or mapped (the track code as a second program, `ferro track-server`, "
                  "exchanging through a memory-mapped file in DIR/flexible/); default: run.deployment of the file")
      ->check(CLI::IsMember({"file", "in_process", "mapped"}));
  run->add_flag("--no-plots", o->no_plots, "Do not make the PNG plots (they need /usr/bin/python3 with matplotlib)");
  run->add_flag("--quiet", o->quiet, "Do not print the resolved run and the progress bar");
  run->add_flag("--force", o->force,
                "Remove the results of another track model that an earlier run left in DIR (e.g. flexible/ before a "
                "--track rigid run); without it such a run is refused (exit 2)");
  run->add_flag("--resume", o->resume,
                "Continue the interrupted run in DIR (same run file and --set options) from its last checkpoint "
                "(run.checkpoint_every, default every 1 s of simulated time): the CSV files are cut back to the "
                "checkpoint and continued, with the results of an uninterrupted run; a track model already "
                "completed is kept");
  commands->push_back({run, [o] { return RunRun(*o); }});

  auto oc = std::make_shared<RunOptions>();
  auto* crit = app.add_subcommand(
      "critical-speed",
      "Find the critical speed: the lowest speed at which the hunting motion no longer decays, by bisection over\n"
      "short runs (critical_speed section of the run file: from_kmh, to_kmh, resolution_kmh, duration,\n"
      "lateral_offset_mm) on each track model of track.run_on. Writes DIR/critical_speed.csv (every run),\n"
      "DIR/critical_speed.json, DIR/critical_speed.png and one result folder per run.");
  AddSpeedSweepOptions(crit, oc.get());
  commands->push_back({crit, [oc] { return RunCriticalSpeed(*oc); }});

  auto od = std::make_shared<RunOptions>();
  auto* diagram = app.add_subcommand(
      "stability-diagram",
      "The bifurcation diagram of the hunting motion: at every speed of the stability_diagram section of the run\n"
      "file (from_kmh, to_kmh, step_kmh, duration, small_offset_mm, large_offset_mm) one run from a small and one\n"
      "from a large lateral offset, on each track model of track.run_on; the end amplitudes against speed, the\n"
      "linear critical speed (the small offset no longer decays) and the nonlinear one (the large offset no longer\n"
      "decays). Writes DIR/stability_diagram.csv (every run), DIR/stability_diagram.json,\n"
      "DIR/stability_diagram.png and one result folder per run.");
  AddSpeedSweepOptions(diagram, od.get());
  commands->push_back({diagram, [od] { return RunStabilityDiagram(*od); }});

  auto os = std::make_shared<RunOptions>();
  auto* server = app.add_subcommand(
      "track-server",
      "The track code as its own program (paper §8): integrates the FE track of the run file and exchanges rail\n"
      "kinematics and contact forces with the vehicle program through the memory-mapped file --exchange.\n"
      "Started by `ferro run --deployment mapped`; not normally run by hand.");
  AddCommonOptions(server, os.get());
  server->add_option("--exchange", os->exchange, "The memory-mapped exchange file created by the vehicle program")
      ->required();
  server->add_option("--base-dir", os->base_dir,
                     "The folder the file names in RUN are relative to, when RUN holds the text of a run built "
                     "elsewhere (a Python dict; default: RUN's folder)");
  commands->push_back({server, [os] { return RunTrackServer(*os); }});
}

}  // namespace ferro::cli
