// The report commands of `ferro`: report (the plots of a run folder by scripts/plot_run.py and
// its self-contained HTML page, results/run_report.h) and test-zone (the EN 14363 statistical
// evaluation of several runs, results/test_zone.h).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.h"
#include "results/run_report.h"
#include "results/test_zone.h"

namespace {

struct ReportOptions {
  std::string dir;
  bool no_plots = false;
};

int RunReport(const ReportOptions& o) {
  if (!o.no_plots) {
    ferro::results::RunPlotScript({"plot_run.py", {o.dir}, "the report has the tables without them"});
  }
  const ferro::results::RunReportInfo info = ferro::results::WriteRunReport(o.dir);
  std::cout << fmt::format("report: {} ({} track model(s), {} plot(s), {} failed check(s))\n", info.path, info.tracks,
                           info.images, info.failed_checks);
  return ferro::cli::kExitOk;
}

struct TestZoneOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
  std::string track;
};

int RunTestZone(const TestZoneOptions& o) {
  const ferro::results::TestZone zone = ferro::results::AssessTestZone(o.inputs, o.track);
  ferro::results::WriteTestZone(zone, o.out_dir);
  std::cout << fmt::format("test zone: {} sections\n", zone.sections.size());
  std::cout << fmt::format("{:<26} {:>11} {:>11} {:>5} {:>11} {:>11} {:>11}  {}\n", "quantity", "mean", "std dev", "k",
                           "estimate", "largest", "limit", "");
  for (const ferro::results::TestZoneQuantity& q : zone.quantities)
    std::cout << fmt::format("{:<26} {:>11.4g} {:>11.4g} {:>5.1f} {:>11.4g} {:>11.4g} {:>11}  {}\n", q.name,
                             q.estimate.mean, q.estimate.std_dev, q.estimate.k, q.estimate.estimate, q.estimate.largest,
                             q.has_limit ? fmt::format("{:.4g}", q.limit) : std::string("none"),
                             q.has_limit ? (q.pass ? "pass" : "FAIL") : "");
  std::cout << fmt::format("all estimates within their limits: {}\nresults: {}/test_zone.json, {}/test_zone.csv\n",
                           zone.all_pass ? "pass" : "FAIL", o.out_dir, o.out_dir);
  return ferro::cli::kExitOk;
}

}  // namespace

namespace ferro::cli {

void AddReportCommands(CLI::App& app, std::vector<Command>* commands) {
  auto o = std::make_shared<ReportOptions>();
  auto* report = app.add_subcommand(
      "report",
      "One self-contained HTML page of a `ferro run` output folder, DIR/report.html, to open in a browser: per track\n"
      "model the run's outcome, the hunting verdicts, the EN 14363 values (Y/Q, ΣY, Q, ΔQ/Q, ÿ*, z̈*) with their\n"
      "limits and pass/fail, the EN 12299 comfort at the floor points (N_MV, Cc, Wz; short records flagged), the\n"
      "plots (made first by scripts/plot_run.py, embedded in the page) and the resolved run file.");
  report->add_option("DIR", o->dir, "Output folder of `ferro run --out DIR`")
      ->required()
      ->check(CLI::ExistingDirectory);
  report->add_flag("--no-plots", o->no_plots, "Do not (re)make the PNG plots; embed those already in DIR");
  commands->push_back({report, [o] { return RunReport(*o); }});

  auto z = std::make_shared<TestZoneOptions>();
  auto* zone = app.add_subcommand(
      "test-zone",
      "EN 14363 simplified statistical evaluation of a test zone: the runs given are its sections (the same vehicle\n"
      "and speed on track sections of one kind, e.g. several irregularity realisations); per quantity ((Y/Q)_2m,\n"
      "(ΣY)_2m, Q_max, the car body's ÿ*, z̈*) the estimate mean + k·std dev over the sections (k = 3 safety and\n"
      "track loading, 2.2 ride; UNVERIFIED constants) against its limit. Writes DIR/test_zone.json and\n"
      "DIR/test_zone.csv; see docs/assessment.md §5.5.");
  zone->add_option("RUNS", z->inputs, "Run folders of `ferro run --out` (or their summary.json files), at least 2")
      ->required();
  zone->add_option("--out", z->out_dir, "Output directory (created if missing)")->required();
  zone->add_option("--track", z->track, "rigid or flexible: which results of a run folder that has both")
      ->check(CLI::IsMember({"rigid", "flexible"}));
  commands->push_back({zone, [z] { return RunTestZone(*z); }});
}

}  // namespace ferro::cli
