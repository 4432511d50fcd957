// The study command of `ferro`: `ferro study STUDY --out DIR [--scheduler ADDRESS]`, handed to
// the Python module (python/ferro/study.py), which runs the study's runs on dask.distributed
// through the same library. Its options and --help are the Python program's.

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

namespace {

/* Replaces this process by Python (results::kPythonInterpreter) -m ferro.study with `args`. The package of the
   build tree comes first on PYTHONPATH, so that the module matches this program. */
int RunStudy(const std::vector<std::string>& args) {
  const std::string build_python = FERRO_PYTHON_DIR;
  if (std::filesystem::exists(build_python + "/ferro/__init__.py")) {
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = old && *old ? build_python + ":" + old : build_python;
    setenv("PYTHONPATH", path.c_str(), 1);
  }
  std::vector<std::string> argv_strings = {ferro::results::kPythonInterpreter, "-m", "ferro.study"};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::cout << std::flush;
  execv(argv[0], argv.data());
  std::cerr << "ferro: error: cannot start " << ferro::results::kPythonInterpreter << " -m ferro.study ("
            << std::strerror(errno) << "); run scripts/setup.sh, which installs the Python module\n";
  return ferro::cli::kExitRuntime;
}

}  // namespace

namespace ferro::cli {

void AddStudyCommands(CLI::App& app, std::vector<Command>* commands) {
  auto* study = app.add_subcommand(
      "study",
      "Run a study: many runs of a base model (run file, track model, ...) with values varied over lists, grids or\n"
      "random draws, on dask.distributed (a LocalCluster here, or --scheduler ADDRESS). Writes DIR/results.csv and\n"
      "DIR/results.h5 (every run's inputs and summary values) and DIR/runs/<id>/; a restart skips the runs already\n"
      "done. Usage: ferro study STUDY --out DIR [--scheduler ADDRESS] [--workers N] [--processes];\n"
      "`ferro study --help` for the options (docs/python.md, the study file format).");
  // Every argument, --help included, goes to the Python program.
  study->set_help_flag();
  study->allow_extras();
  study->prefix_command();
  commands->push_back({study, [study] { return RunStudy(study->remaining()); }});
}

}  // namespace ferro::cli
