// The `ferro` program as a new user meets it: help on every command, exit codes (0 ok,
// 2 invalid input or usage), messages that name file, line and key, and the static-analysis
// outputs. Runs the built binary.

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

std::string Example() { return std::string(FERRO_EXAMPLES_DIR) + "/track-validation/track.yaml"; }

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ferro_cli_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/* Writes the example with one line replaced (the first line that contains `from`). */
fs::path WriteBrokenExample(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(Example());
  std::stringstream text;
  std::string line;
  bool replaced = false;
  while (std::getline(in, line)) {
    if (!replaced && line.find(from) != std::string::npos) {
      line.replace(line.find(from), from.size(), to);
      replaced = true;
    }
    text << line << '\n';
  }
  EXPECT_TRUE(replaced) << "the example has no line with '" << from << "'";
  const fs::path path = TempDir(name) / "track.yaml";
  std::ofstream(path) << text.str();
  return path;
}

TEST(FerroCli, EveryCommandHasHelp) {
  for (const char* cmd : {"--help", "check --help", "track-static --help", "export-ccx --help"}) {
    const RunResult r = RunFerro(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << cmd << ": " << r.output;
  }
  EXPECT_NE(RunFerro("track-static --help").output.find("--set"), std::string::npos);
}

TEST(FerroCli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(RunFerro("").exit_code, 2);
  EXPECT_EQ(RunFerro("no-such-command").exit_code, 2);
  EXPECT_EQ(RunFerro("track-static " + Example()).exit_code, 2);  // --out missing
  EXPECT_EQ(RunFerro("check /no/such/model.yaml").exit_code, 2);
  const RunResult r = RunFerro("check " + Example() + " --set no_equals_sign");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("expected key.path=value"), std::string::npos) << r.output;
}

TEST(FerroCli, CheckPrintsTheResolvedModel) {
  const RunResult r = RunFerro("check " + Example());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("# OK: 13334 nodes, 80004 DOFs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("refinement_level: 1"), std::string::npos) << r.output;
}

TEST(FerroCli, BadModelsNameFileLineAndKeyAndExitWithTwo) {
  struct Case {
    const char* name;
    const char* from;
    const char* to;
    const char* expected;
  };
  const Case cases[] = {
      {"negative_stiffness", "traction: 85.0e6,", "traction: -85.0e6,", "pad.stiffness.traction"},
      {"unknown_key", "    E: 200.0e9", "    Emod: 200.0e9", "unknown key 'Emod'"},
      {"undefined_type", "rail: UIC60", "rail: UIC54", "UIC54"},
      {"wrong_type", "spacing: 0.6", "spacing: wide", "spacing"},
      {"sleeper_too_short", "length: 2.250", "length: 2.0", "the rails do not sit on the sleeper"},
      {"floating", "stiffness: {traction: 4783539.0, rotational: 478353900.0, torsional: 478353900.0}",
       "stiffness: {x: 0, y: 4783539.0, z: 4783539.0, rx: 478353900.0, ry: 478353900.0, rz: 478353900.0}",
       "the sleepers are not supported in x (longitudinal)"},
      {"zero_vertical", "traction: 4783539", "traction: 0", "expected a stiffness in N/m > 0"},
  };
  for (const Case& c : cases) {
    const fs::path model = WriteBrokenExample(c.name, c.from, c.to);
    const RunResult r = RunFerro("check " + model.string());
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(model.string() + ":"), std::string::npos) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << c.name;
  }
}

TEST(FerroCli, TrackStaticWritesEveryResult) {
  const fs::path out = TempDir("static");
  const RunResult r = RunFerro("track-static " + Example() + " --out " + out.string() +
                               " --no-plots --set geometry.straight.length=60 --set track_types[0].length=60"
                               " --set static_loads[0].s=30 --set static_loads[1].s=30");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"summary.json", "nodes.csv", "track_undeformed.vtk", "track_deformed.vtk"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream json(out / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"loaded_points\""), std::string::npos);
  EXPECT_NE(text.find("\"max_downward_displacement\""), std::string::npos);
  std::ifstream csv(out / "nodes.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "id,role,s,x,y,z,ux,uy,uz,rx,ry,rz");
}

TEST(FerroCli, AMechanismIsAnInputErrorAtTheFoundation) {
  const fs::path out = TempDir("mechanism");
  const std::string f = "foundation_types.Foundation1.stiffness.";
  const std::string p = "sleeper_types.Sleeper1.pad.stiffness.";
  const RunResult r =
      RunFerro("track-static " + Example() + " --out " + out.string() +
               " --no-plots --set geometry.straight.length=6 --set track_types[0].length=6"
               " --set static_loads[0].s=3 --set static_loads[1].s=3 --set " +
               f + "rotational=0 --set " + f + "torsional=0 --set " + p + "rotational=0 --set " + p + "torsional=0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: foundation_types.Foundation1.stiffness: the track is a mechanism"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("track.yaml:"), std::string::npos) << r.output;
}

}  // namespace
