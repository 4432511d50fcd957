#include "results/plot_scripts.h"

#include <cstdlib>
#include <exception>
#include <iostream>

#include <fmt/format.h>

#include "cosim/child_process.h"

namespace ferro::results {

std::string PlotScriptsDir() {
  if (const char* env = std::getenv("FERRO_SCRIPTS_DIR"); env != nullptr && *env != '\0') return env;
  return std::string(FERRO_SOURCE_DIR) + "/scripts";
}

bool RunPlotScript(const PlotRequest& request) {
  std::vector<std::string> args;
  args.reserve(request.args.size() + 1);
  args.push_back(PlotScriptsDir() + "/" + request.script);
  args.insert(args.end(), request.args.begin(), request.args.end());
  std::string how;
  try {
    // No time limit: a long run's plots take as long as they take.
    const cosim::ChildExit exit = cosim::ChildProcess::Spawn(kPythonInterpreter, args).Wait();
    if (exit.ok()) return true;
    how = fmt::format("{} {}", request.script, exit.Describe());
  } catch (const std::exception& e) {
    how = e.what();
  }
  std::cerr << fmt::format(
      "warning: the plots were not made ({}; is python3-matplotlib installed? run "
      "scripts/setup.sh); {}\n",
      how, request.complete_note);
  return false;
}

}  // namespace ferro::results
