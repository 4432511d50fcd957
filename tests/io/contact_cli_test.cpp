// `ferro contact` and `ferro conicity` as a new user meets them: help text, exit code 2 with
// file:line messages for bad input (including a wheelset that cannot be seated), and the
// outputs of the shipped Manchester example. Runs the built program (skipped if it has not
// been built: the lead should add `add_dependencies(io_contact_cli_test ferro)`).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/run_ferro.h"

namespace {

using ferro::test::Ferro;
using ferro::test::RunFerro;
using ferro::test::RunResult;

namespace fs = std::filesystem;

std::string Manchester() { return std::string(FERRO_EXAMPLES_DIR) + "/contact-manchester-a22/case.yaml"; }

class ContactCli : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(fs::exists(Ferro())) << "ferro not built: " << Ferro(); }
};

TEST_F(ContactCli, HelpExplainsEveryOption) {
  for (const char* cmd : {"contact --help", "conicity --help", "profile --help"}) {
    const RunResult r = RunFerro(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    for (const char* word : {"--out", "--no-plots", std::string(cmd).rfind("profile", 0) == 0 ? "--kind" : "--set"}) {
      EXPECT_NE(r.output.find(word), std::string::npos) << cmd << ": " << word << "\n" << r.output;
    }
  }
}

TEST_F(ContactCli, BadInputExitsWithTwoAndCitesTheLine) {
  const fs::path dir = fs::temp_directory_path() / "ferro_contact_cli_test";
  fs::create_directories(dir);
  std::ifstream in(Manchester());
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string base = std::string(FERRO_EXAMPLES_DIR) + "/contact-manchester-a22/";
  for (const char* p : {"../../data/profiles/S1002.csv", "../../data/profiles/60E1.csv"}) {
    size_t pos = 0;
    while ((pos = yaml.find(p, pos)) != std::string::npos) {
      yaml.replace(pos, std::string(p).size(), base + p);
      pos += base.size() + std::string(p).size();
    }
  }
  const std::string bad = yaml.substr(0, yaml.find("  friction: 0.3")) + "  fricton: 0.3\n" +
                          yaml.substr(yaml.find("  friction: 0.3") + 16);
  std::ofstream(dir / "bad.yaml") << bad;
  const RunResult r = RunFerro("contact " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown key 'fricton' (did you mean 'friction'?)"), std::string::npos) << r.output;
  // A gauge that cannot seat the wheelset.
  const RunResult s =
      RunFerro("contact " + Manchester() + " --out " + (dir / "out").string() + " --set track.gauge_mm=1400");
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("the wheelset cannot be seated"), std::string::npos) << s.output;
  EXPECT_EQ(RunFerro("contact " + Manchester()).exit_code, 2);  // --out missing
  // A sweep that throws the wheel off the rail: no contact found, an input problem.
  const RunResult n = RunFerro("contact " + Manchester() + " --out " + (dir / "out").string() +
                               " --no-plots --set sweep.lateral_mm.to=100 --set sweep.lateral_mm.from=100");
  EXPECT_EQ(n.exit_code, 2) << n.output;
  EXPECT_NE(n.output.find("sweep.lateral_mm: sweep step"), std::string::npos) << n.output;
  EXPECT_NE(n.output.find("no contact found on the"), std::string::npos) << n.output;
}

TEST_F(ContactCli, ProfileCommandConvertsAndDescribesAFile) {
  const fs::path out = fs::temp_directory_path() / "ferro_contact_cli_profile";
  const std::string prw = std::string(FERRO_SOURCE_DIR) + "/data/profiles/MBench_S1002_v3.prw";
  const RunResult r = RunFerro("profile " + prw + " --out " + out.string() + " --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("flange height 28.000 mm"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "profile.csv"));
  const fs::path bad = fs::temp_directory_path() / "ferro_contact_cli_bad.csv";
  std::ofstream(bad) << "y_mm,z_mm\n0,0\n1,0\n";
  const RunResult b = RunFerro("profile " + bad.string() + " --out " + out.string() + " --no-plots");
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_NE(b.output.find("too few points; expected at least 5, got 2"), std::string::npos) << b.output;
}

TEST_F(ContactCli, ManchesterSweepWritesEveryStepAndWheel) {
  const fs::path out = fs::temp_directory_path() / "ferro_contact_cli_a22";
  fs::remove_all(out);
  const RunResult r = RunFerro("contact " + Manchester() + " --out " + out.string() + " --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("# Resolved contact case"), std::string::npos);
  std::ifstream csv(out / "contact_sweep.csv");
  std::string line;
  int rows = 0;
  bool left[21] = {}, right[21] = {};
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("step", 0) == 0) continue;
    ++rows;
    const int step = std::stoi(line.substr(0, line.find(',')));
    ASSERT_LT(step, 21);
    (line.find(",left,") != std::string::npos ? left : right)[step] = true;
  }
  for (int k = 0; k < 21; ++k) EXPECT_TRUE(left[k] && right[k]) << "step " << k;
  EXPECT_GE(rows, 42);
  EXPECT_TRUE(fs::exists(out / "rolling_radius_difference.csv"));
  EXPECT_TRUE(fs::exists(out / "profiles.csv"));
  const RunResult c = RunFerro("conicity " + Manchester() + " --out " + out.string() + " --no-plots");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_TRUE(fs::exists(out / "conicity.csv"));
}

// The worn heavy-haul pair, whose wheel file measures y from its flange back: with its tape circle
// put 70 mm from it (tape_circle_y_mm) the sweep and the conicity run; with the file's datum
// taken as the tape circle (both keys 0), it would sit 75.5 mm inside the rail head's centre and
// the seating check refuses the case.
TEST_F(ContactCli, WornHeavyHaulExampleRunsAndNeedsItsTapeCircleDatum) {
  const std::string worn = std::string(FERRO_EXAMPLES_DIR) + "/contact-worn-heavy-haul/case.yaml";
  const fs::path out = fs::temp_directory_path() / "ferro_contact_cli_worn";
  fs::remove_all(out);
  const RunResult r = RunFerro("contact " + worn + " --out " + out.string() + " --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "contact_sweep.csv"));
  const RunResult c = RunFerro("conicity " + worn + " --out " + out.string() + " --no-plots");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  // The hollow-worn tread's Δr falls with y: negative harmonic conicity at 2 mm, and no
  // oscillation for EN 15302's reference procedure (nan, explained under the table).
  std::ifstream csv(out / "conicity.csv");
  std::string line;
  bool seen = false;
  while (std::getline(csv, line)) {
    if (line.rfind("2.0000,", 0) != 0) continue;
    seen = true;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 6u) << line;
    EXPECT_EQ(cells[1], "nan") << line;
    EXPECT_LT(std::stod(cells[3]), -0.01) << line;
  }
  EXPECT_TRUE(seen) << "no 2 mm row in conicity.csv";
  EXPECT_NE(c.output.find("nan: no kinematic oscillation"), std::string::npos) << c.output;
  const RunResult bad =
      RunFerro("contact " + worn + " --out " + out.string() +
               " --no-plots --set wheelset.wheels.left.tape_circle_y_mm=0 --set wheelset.wheels.left.flange_back_mm=0");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("tape circle lies -75.5 mm from the rail profile origin"), std::string::npos) << bad.output;
}

TEST_F(ContactCli, KikPiotrowskiSweepReportsItsPatch) {
  // `--set contact.normal_model=kik_piotrowski` on the SIMPACK case: every row has a patch
  // (area, peak pressure) and the centred step's left peak lies within 15 % of CONTACT's 338.3 MPa
  // (docs/validation.md, Kik–Piotrowski: the method's ε bias); some pressure centres are off the
  // deepest point.
  const fs::path out = fs::temp_directory_path() / "ferro_contact_cli_a22_kp";
  fs::remove_all(out);
  const std::string simpack = std::string(FERRO_EXAMPLES_DIR) + "/contact-manchester-a22/case_simpack.yaml";
  const RunResult r = RunFerro("contact " + simpack + " --out " + out.string() +
                               " --no-plots --set contact.normal_model=kik_piotrowski");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(out / "contact_sweep.csv");
  std::string line;
  std::vector<std::string> header;
  double centred_left_peak = 0.0, largest_offset = 0.0;
  int rows = 0;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    const auto column = [&](const char* name) {
      const auto it = std::find(header.begin(), header.end(), name);
      return it == header.end() ? std::string() : cells[static_cast<size_t>(it - header.begin())];
    };
    ++rows;
    EXPECT_GT(std::stod(column("area_mm2")), 0.0) << line;
    if (column("step") == "0" && column("wheel") == "left")
      centred_left_peak = std::max(centred_left_peak, std::stod(column("p_max_MPa")));
    largest_offset = std::max(largest_offset, std::abs(std::stod(column("pressure_centre_mm"))));
  }
  EXPECT_GE(rows, 42);
  EXPECT_NEAR(centred_left_peak / 338.3, 1.0, 0.15);
  EXPECT_GT(largest_offset, 0.1);
}

}  // namespace
