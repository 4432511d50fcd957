#pragma once
/// @file The plots of a result folder, drawn by the Python scripts in scripts/ (matplotlib,
/// for /usr/bin/python3): one place that finds the scripts, starts them without a shell and
/// says what is still complete when a plot fails.

#include <string>
#include <string_view>
#include <vector>

namespace ferro::results {

/// The interpreter of the plotting scripts and the Python module: Debian's, for which the
/// python3-* packages (numpy, matplotlib, pandas, dask) install.
inline constexpr const char* kPythonInterpreter = "/usr/bin/python3";

/// Where the plotting scripts are: $FERRO_SCRIPTS_DIR if set, else scripts/ of the source tree
/// this program was built from.
std::string PlotScriptsDir();

/// What a result folder holds besides its plots, for the warning when a plot is not made
/// (e.g. "the CSV, JSON and VTK results are complete").
struct PlotRequest {
  std::string script;              ///< file name in PlotScriptsDir(), e.g. "plot_run.py"
  std::vector<std::string> args;   ///< its arguments (passed as they are: no shell, no quoting)
  std::string_view complete_note;  ///< the part of the warning that says what is still complete
};

/// Runs the script and waits for it. Returns true if it exited with code 0; otherwise prints one
/// warning to stderr (how it ended, the hint to run scripts/setup.sh, and `complete_note`) and
/// returns false. Never throws: a missing plot never fails a run whose numbers are written.
bool RunPlotScript(const PlotRequest& request);

}  // namespace ferro::results
