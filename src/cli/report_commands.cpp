// The report command of `ferro`: report. Makes the plots of a run folder (scripts/plot_run.py)
// and writes its self-contained HTML page (io/run_report.h).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.h"
#include "io/run_report.h"

namespace {

struct ReportOptions {
  std::string dir;
  bool no_plots = false;
};

int RunReport(const ReportOptions& o) {
  if (!o.no_plots) {
    ferro::io::RunPlotScript({"plot_run.py", {o.dir}, "the report has the tables without them"});
  }
  const ferro::io::RunReportInfo info = ferro::io::WriteRunReport(o.dir);
  std::cout << fmt::format("report: {} ({} track model(s), {} plot(s), {} failed check(s))\n", info.path, info.tracks,
                           info.images, info.failed_checks);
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
  report->add_option("DIR", o->dir, "Output folder of `ferro run --out DIR`")->required()->check(CLI::ExistingDirectory);
  report->add_flag("--no-plots", o->no_plots, "Do not (re)make the PNG plots; embed those already in DIR");
  commands->push_back({report, [o] { return RunReport(*o); }});
}

}  // namespace ferro::cli
