// The realistic-track examples as a user runs them (examples/realistic-track/README.md): the
// quick subset of the scenario matrix (Manchester vehicle 1 on the R = 300 m curve with ERRI high
// irregularities at 80 km/h, the Alfa Pendular car on R = 1000 m with ERRI low at 140 km/h; from
// the straight through the clothoid into the arc, rigid track with its rail bodies) completes, and
// every force stays physically possible, and no wheel's contact chatters. Before the rail bodies, the C² irregularities, the
// zone-sized conformal contact and a saturating creep law, runs like these stopped with
// CV_TOO_MUCH_WORK or reported Q of −6.9 MN and ΣY of 3.1 MN.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include "../common/run_ferro.h"

namespace {

namespace fs = std::filesystem;

TEST(RealisticTrack, QuickScenarioMatrixCompletesWithPhysicallyPossibleForces) {
  const fs::path out = fs::temp_directory_path() / ("ferro-realistic-track-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = "/usr/bin/python3 " + std::string(FERRO_SOURCE_DIR) +
                          "/scripts/run_scenario_matrix.py --subset quick --ferro " + ferro::test::Ferro() + " --out " +
                          out.string() + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  std::printf("%s", output.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;
  EXPECT_NE(output.find("2 passed, 0 failed"), std::string::npos) << output;
  // The table a user reads: one row per run, each completed (the script fails a run that stops
  // or whose wheel load passes 4 Q0 or whose ΣY passes 3 Prud'homme limits).
  std::ifstream csv(out / "matrix.csv");
  ASSERT_TRUE(csv.good());
  std::string header, line;
  std::getline(csv, header);
  const auto fields = [](const std::string& text) {
    std::vector<std::string> split;
    std::stringstream in(text);
    for (std::string f; std::getline(in, f, ',');) split.push_back(f);
    return split;
  };
  const std::vector<std::string> columns = fields(header);
  const auto chatter = std::find(columns.begin(), columns.end(), "chatter_wheels");
  ASSERT_NE(chatter, columns.end()) << header;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_NE(line.find(",True,"), std::string::npos) << "not completed: " << line;
    // No wheel load changes faster than rolling makes (docs/assessment.md §7.2). On R 300 m the
    // leading wheels run on the flange root; with Hertz's point contact there three wheels
    // chattered (up to 1 244 Q0/s, Q 3.8 Q0, ΣY 100 kN); the Kik–Piotrowski patch the matrix
    // takes on that curve keeps them at 132 Q0/s.
    const std::vector<std::string> v = fields(line);
    ASSERT_LT(static_cast<size_t>(chatter - columns.begin()), v.size()) << line;
    EXPECT_EQ(v[static_cast<size_t>(chatter - columns.begin())], "0") << "chattering wheels: " << line;
  }
  EXPECT_EQ(rows, 2);
  fs::remove_all(out);
}

TEST(RealisticTrack, FlexibleTrackWindowRunsOnTheIrregularCurve) {
  // The FE track's travelling window on the curved, canted, irregular track (docs/cosim.md §2a):
  // the shipped realistic-track run with --track flexible, 0.4 s from the straight. Before, the
  // window was refused there (exit 2: "expected a straight, uniform track without
  // irregularities") and the whole 690 m track had to be integrated, 5 times slower.
  const fs::path out = fs::temp_directory_path() / ("ferro-realistic-flexible-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const ferro::test::RunResult r = ferro::test::RunFerro(
      "run " + std::string(FERRO_SOURCE_DIR) + "/examples/realistic-track/manchester-vehicle1.yaml --out " +
      out.string() + " --track flexible --set run.duration=0.4 --set run.skip_time=0.1 --quiet --no-plots");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("flexible: completed at t = 0.400 s"), std::string::npos) << r.output;
  std::ifstream summary(out / "flexible" / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  EXPECT_NE(text.str().find("\"completed\": true"), std::string::npos) << text.str().substr(0, 400);
  fs::remove_all(out);
}

}  // namespace
