/// @file Regression tests of the track-dynamics commands of the `ferro` program, run as a new
/// user would: track-dynamic on a shortened example (every result file, the progress bar, the
/// echo, --set, exit codes for bad input and for a model without a dynamic section),
/// track-modes and track-receptance. Guards against commands that run but write nothing, or that
/// accept a wrong model silently. Needs the `ferro` target built (FERRO_BINARY_DIR/src/cli/ferro).

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../common/run_ferro.h"

namespace {

using ferro::test::Ferro;
using ferro::test::RunFerro;
using ferro::test::RunResult;

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ferro_dyn_cli_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Example(const std::string& name) { return std::string(FERRO_EXAMPLES_DIR) + "/track-dynamics/" + name; }

int CountLines(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

// A 40 m copy of the example via --set (short and fast), 50 steps.
const std::string kShort =
    " --set geometry.straight.length=40 --set track_types[0].length=40"
    " --set dynamic_analysis.moving_loads[0].s0=15 --set dynamic_analysis.moving_loads[1].s0=15"
    " --set dynamic_analysis.outputs.points[0].s=20.2 --set dynamic_analysis.outputs.points[1].s=20.5"
    " --set dynamic_analysis.outputs.sleepers[0].s=20.2 --set dynamic_analysis.duration=0.005"
    " --set dynamic_analysis.outputs.vtk_every=25 --no-plots";

TEST(FerroCliTrackDynamic, WritesHistoryVtkSeriesAndSummary) {
  const fs::path out = TempDir("dyn");
  const RunResult r =
      RunFerro("track-dynamic " + Example("track-literature-damping.yaml") + " --out " + out.string() + kShort);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("# Resolved model"), std::string::npos);
  EXPECT_NE(r.output.find("speed_kmh: 90"), std::string::npos);
  EXPECT_NE(r.output.find("remaining"), std::string::npos) << "progress bar";
  EXPECT_NE(r.output.find("done: 50 steps"), std::string::npos) << r.output;
  EXPECT_EQ(CountLines(out / "history.csv"), 1 + 51);  // header, t = 0 and 50 steps
  EXPECT_TRUE(fs::exists(out / "track.pvd"));
  EXPECT_TRUE(fs::exists(out / "vtk" / "track_000002.vtk"));  // t = 0, 25, 50 steps
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "resolved_model.yaml"));
}

TEST(FerroCliTrackDynamic, BadInputExitsWithCode2AndTheLine) {
  const fs::path out = TempDir("bad");
  const RunResult r = RunFerro("track-dynamic " + Example("track-literature-damping.yaml") + " --out " + out.string() +
                               kShort + " --set dynamic_analysis.integrator.gamma=0.3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("dynamic_analysis.integrator.gamma: expected a Newmark γ within [0.5, 1], got '0.3'"),
            std::string::npos)
      << r.output;
}

TEST(FerroCliTrackDynamic, ModelWithoutDynamicSectionIsAnInputError) {
  const fs::path out = TempDir("nodyn");
  const RunResult r = RunFerro("track-dynamic " + std::string(FERRO_EXAMPLES_DIR) +
                               "/track-validation/track.yaml --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("dynamic_analysis: missing section"), std::string::npos) << r.output;
}

TEST(FerroCliTrackDynamic, HelpListsTheOptions) {
  const RunResult r = RunFerro("track-dynamic --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("--set"), std::string::npos);
  EXPECT_NE(r.output.find("predictor-corrector"), std::string::npos);
}

TEST(FerroCliTrackModes, ModesAndReceptanceOfAShortTrack) {
  const fs::path out = TempDir("modes");
  const std::string shorter =
      " --set geometry.straight.length=12 --set track_types[0].length=12 --set receptance.s=6 --no-plots";
  RunResult r = RunFerro("track-modes " + Example("receptance-literature-damping.yaml") + " --out " + out.string() +
                         shorter + " --set modes.num_modes=5 --set modes.vtk_modes=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(CountLines(out / "modes.csv"), 6);
  EXPECT_TRUE(fs::exists(out / "vtk" / "mode_002.vtk"));
  r = RunFerro("track-receptance " + Example("receptance-literature-damping.yaml") + " --out " + out.string() +
               shorter + " --set receptance.num_frequencies=20 --no-progress");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(CountLines(out / "receptance.csv"), 21);
  EXPECT_NE(r.output.find("pinned-pinned formula f_pp = 1392.4 Hz"), std::string::npos) << r.output;
}

}  // namespace
