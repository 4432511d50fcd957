// scripts/plot_run.py and scripts/plot_critical_speed.py on the synthetic run output of
// tests/data/run_output/ (made by make_synthetic_run_output.py from damped sinusoids): every
// PNG is written and is a PNG; a missing column is reported with the file and the column and
// exit code 2; the interpolated critical speeds are the synthetic data's zero crossings; the
// verdicts without a decay rate (null verdict_decay_rate_per_s, not_analysed) are plotted.
// Skipped, with a message, when /usr/bin/python3 lacks numpy or matplotlib (scripts/setup.sh
// installs them; CI has them).

#include <gtest/gtest.h>

#include "../common/run_ferro.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using Result = ferro::test::RunResult;
const auto Shell = ferro::test::RunShell;

bool HaveMatplotlib() { return Shell("/usr/bin/python3 -c 'import numpy, matplotlib'").exit_code == 0; }

const std::string kScripts = std::string(FERRO_SOURCE_DIR) + "/scripts";
const fs::path kData = fs::path(FERRO_TEST_DATA_DIR) / "run_output";

fs::path Scratch(const std::string& name) {
  const fs::path p = fs::path(FERRO_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

bool IsPng(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::array<char, 8> sig{};
  f.read(sig.data(), sig.size());
  return f && std::string(sig.data(), 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(PlotRunScript, WritesEveryFigureForFlexibleAndRigid) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy/matplotlib (run scripts/setup.sh)";
  const fs::path out = Scratch("plot_run");
  const Result r =
      Shell("/usr/bin/python3 '" + kScripts + "/plot_run.py' '" + kData.string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* png : {"fig18_wheelset_lateral.png", "fig18_flexible_vs_rigid.png", "fig19_left_lateral_force.png",
                          "fig20_left_vertical_force.png", "y_over_q.png", "dq_over_q.png", "contact_position.png",
                          "track_shift_force.png", "carbody_acceleration.png", "rail_displacement.png"}) {
    EXPECT_TRUE(IsPng(out / png)) << png << "\n" << r.output;
    // A figure with curves is tens of kB; an empty axes is ~10 kB.
    EXPECT_GT(fs::file_size(out / png), 30000u) << png;
  }
}

TEST(PlotRunScript, MissingColumnIsReportedWithFileAndColumn) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy/matplotlib (run scripts/setup.sh)";
  const fs::path run = Scratch("plot_run_broken");
  fs::copy(kData / "rigid", run / "rigid", fs::copy_options::recursive);
  // Drop wheelset_2.left.Q from wheels.csv (header and every row).
  const fs::path wheels = run / "rigid" / "wheels.csv";
  std::ifstream in(wheels);
  std::ostringstream fixed;
  std::string line;
  int drop = -1;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell, row;
    int k = 0;
    while (std::getline(ss, cell, ',')) {
      if (drop < 0 && cell == "wheelset_2.left.Q") drop = k;
      if (k != drop) row += (row.empty() ? "" : ",") + cell;
      ++k;
    }
    fixed << row << "\n";
  }
  in.close();
  ASSERT_GE(drop, 0);
  std::ofstream(wheels) << fixed.str();
  const Result r = Shell("/usr/bin/python3 '" + kScripts + "/plot_run.py' '" + run.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("rigid/wheels.csv: missing column 'wheelset_2.left.Q'"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
}

// summary.json of `ferro run` quotes the rate each verdict was made from, null when it used none
// (fewer than 3 peaks, settled, not analysed): the legend must take the null (it once formatted
// every rate as a number).
TEST(PlotRunScript, VerdictsWithoutARateAreLabelled) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy/matplotlib (run scripts/setup.sh)";
  const fs::path run = Scratch("plot_run_verdict_rates");
  fs::copy(kData / "rigid", run / "rigid", fs::copy_options::recursive);
  const fs::path summary = run / "rigid" / "summary.json";
  const Result patch = Shell(
      "/usr/bin/python3 -c 'import json, sys\n"
      "p = sys.argv[1]; j = json.load(open(p)); w = j[\"wheelsets\"]\n"
      "w[\"wheelset_1\"].update(verdict=\"not_analysed\", verdict_basis=\"not_analysed\",\n"
      "                       verdict_decay_rate_per_s=None)\n"
      "w[\"wheelset_2\"].update(verdict_basis=\"envelope_rms_ratio\", verdict_decay_rate_per_s=None)\n"
      "w[\"wheelset_3\"].update(verdict_basis=\"late_half_of_peaks\", verdict_decay_rate_per_s=0.5)\n"
      "json.dump(j, open(p, \"w\"))' '" +
      summary.string() + "'");
  ASSERT_EQ(patch.exit_code, 0) << patch.output;
  const Result r = Shell("/usr/bin/python3 '" + kScripts + "/plot_run.py' '" + run.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
  EXPECT_TRUE(IsPng(run / "fig18_wheelset_lateral.png"));
}

TEST(PlotCriticalSpeedScript, NotAnalysedVerdictIsPlotted) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy/matplotlib (run scripts/setup.sh)";
  const fs::path dir = Scratch("plot_critical_speed_not_analysed");
  std::ofstream(dir / "critical_speed.csv") << "speed_kmh,track,decay_rate,verdicts\n"
                                               "100,rigid,0.5,\"decaying not_analysed\"\n"
                                               "200,rigid,-0.1,\"not_analysed growing\"\n";
  const Result r = Shell("/usr/bin/python3 '" + kScripts + "/plot_critical_speed.py' '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(IsPng(dir / "critical_speed.png"));
}

// A run that stopped (flange-contact hunting beyond the integrator) has σ = nan and stable = 0:
// it must count as σ = 0, as `ferro critical-speed` counts it (the Alfa Pendular's rigid-track
// search: stable 337.5, stopped 343.75 km/h). min(nan, 0) is nan in Python, which lost it.
TEST(PlotCriticalSpeedScript, StoppedRunCountsAsUnstable) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy/matplotlib (run scripts/setup.sh)";
  const fs::path dir = Scratch("plot_critical_speed_stopped");
  std::ofstream(dir / "critical_speed.csv")
      << "speed_kmh,track,stable,decay_rate,verdicts,amplitude_end_mm,duration_s\n"
         "300.000,rigid,1,2.29,\"decaying decaying decaying decaying\",0.0136,5.552\n"
         "337.500,rigid,1,2.96,\"decaying decaying decaying decaying\",0.120,4.936\n"
         "343.750,rigid,0,nan,\"stopped:t = 0.375876 s (step 203827): the multibody integration fail\",0,4.846\n";
  const Result r = Shell("/usr/bin/python3 '" + kScripts + "/plot_critical_speed.py' '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("critical speed (rigid): 343.8 km/h"), std::string::npos) << r.output;
}

TEST(PlotCriticalSpeedScript, MarksTheSyntheticCrossings) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy/matplotlib (run scripts/setup.sh)";
  // Called with the output folder, as `ferro critical-speed` does.
  const fs::path out = Scratch("plot_critical_speed");
  fs::copy_file(kData / "critical_speed.csv", out / "critical_speed.csv");
  const Result r = Shell("/usr/bin/python3 '" + kScripts + "/plot_critical_speed.py' '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(IsPng(out / "critical_speed.png"));
  // make_synthetic_run_output.py: σ = 0.01 (V_c − V) with V_c = 235 / 255 km/h, sampled every
  // 20 km/h, linear reference 0.008 (240 − V): linear interpolation is exact for them.
  EXPECT_NE(r.output.find("critical speed (flexible): 235.0 km/h"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("critical speed (rigid): 255.0 km/h"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("critical speed (linear reference): 240.0 km/h"), std::string::npos) << r.output;
}

TEST(PlotCriticalSpeedScript, BadVerdictIsReportedWithLineAndColumn) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy/matplotlib (run scripts/setup.sh)";
  const fs::path dir = Scratch("plot_critical_speed_broken");
  std::ofstream(dir / "critical_speed.csv") << "speed_kmh,track,decay_rate,verdict\n"
                                               "100,rigid,0.5,decaying\n"
                                               "120,rigid,0.1,stable\n";
  const Result r = Shell("/usr/bin/python3 '" + kScripts + "/plot_critical_speed.py' '" +
                         (dir / "critical_speed.csv").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("critical_speed.csv:3:15: verdict: expected one of"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("got 'stable'"), std::string::npos) << r.output;
}

}  // namespace
