// `ferro mbs` as a new user meets it: help text for every option, exit code 2 with file:line
// messages for bad input, and the result files of a short run (written as the run goes).
// Runs the built program (FERRO_BINARY_DIR/src/cli/ferro); skipped if it is not built.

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

std::string Pendulum() { return std::string(FERRO_EXAMPLES_DIR) + "/mbs-pendulum/pendulum.yaml"; }

class MbsCli : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(fs::exists(Ferro())) << "ferro is not built: " << Ferro(); }
};

TEST_F(MbsCli, HelpExplainsEveryOption) {
  const RunResult r = RunFerro("mbs --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word :
       {"MODEL", "--out", "--set", "--no-plots", "--quiet", "bodies.csv", "joints.csv", "energy.csv", "mbs.pvd"})
    EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
}

TEST_F(MbsCli, BadInputExitsWithTwoAndNamesTheLine) {
  const fs::path dir = fs::temp_directory_path() / "ferro_mbs_cli_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(Pendulum());
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "body_j: bob";
  const size_t pos = yaml.find(from);
  ASSERT_NE(pos, std::string::npos);
  yaml.replace(pos, from.size(), "body_j: bobb");
  const int line = 1 + static_cast<int>(std::count(yaml.begin(), yaml.begin() + static_cast<long>(pos), '\n'));
  std::ofstream(dir / "pendulum.yaml") << yaml;
  const RunResult r = RunFerro("mbs " + (dir / "pendulum.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pendulum.yaml:" + std::to_string(line) + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("joints[0].body_j: body 'bobb' is not defined; hint: did you mean 'bob'?"), std::string::npos)
      << r.output;
  EXPECT_EQ(RunFerro("mbs " + Pendulum()).exit_code, 2);  // --out missing
  EXPECT_EQ(RunFerro("mbs " + Pendulum() + " --out " + (dir / "o").string() + " --set simulation.t_end=-1").exit_code,
            2);
}

TEST_F(MbsCli, ShortRunWritesEveryResult) {
  const fs::path out = fs::temp_directory_path() / "ferro_mbs_cli_run";
  fs::remove_all(out);
  const RunResult r =
      RunFerro("mbs " + Pendulum() + " --out " + out.string() + " --no-plots --set simulation.t_end=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("t_end: 0.5"), std::string::npos) << "the resolved echo\n" << r.output;
  EXPECT_NE(r.output.find("100.0 %"), std::string::npos) << "the progress\n" << r.output;
  for (const char* f :
       {"bodies.csv", "forces.csv", "joints.csv", "energy.csv", "summary.json", "mbs.pvd", "vtk/mbs_00000.vtk"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream energy(out / "energy.csv");
  int lines = 0;
  for (std::string l; std::getline(energy, l);) ++lines;
  EXPECT_EQ(lines, 1 + 51);  // header + t = 0, 0.01, ..., 0.5
}

}  // namespace
