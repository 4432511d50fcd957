// `ferro test-zone RUN…` end to end: three short Manchester vehicle 1 runs on three realisations
// of the ERRI low spectrum (the zone's sections) and the zone's estimates, each x̄ + k s recomputed
// here from the section values read back from the runs' own summary.json (k = 3 running safety
// and track loading, 2.2 ride); and bad input (one section, a folder without results, a run folder
// with both track models, a summary that is not JSON) with exit code 2 and the file named.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"
#include "../common/tolerance.h"

namespace {

namespace fs = std::filesystem;
using ferro::test::RunFerro;
using ferro::test::RunResult;
using nlohmann::json;

std::string Out(const std::string& name) {
  const fs::path p = fs::path(FERRO_BINARY_DIR) / "test-output" / name;
  fs::remove_all(p);
  return p.string();
}

json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

/* mean + k × sample standard deviation, by hand. */
double Estimate(const std::vector<double>& x, double k) {
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  double sq = 0.0;
  for (double v : x) sq += (v - mean) * (v - mean);
  return mean + k * std::sqrt(sq / static_cast<double>(x.size() - 1));
}

TEST(TestZoneCli, EstimatesOfThreeSectionsAreTheirMeanPlusKStandardDeviations) {
  const std::string out = Out("test-zone");
  const std::string run = std::string(FERRO_EXAMPLES_DIR) + "/realistic-track/manchester-vehicle1.yaml";
  std::vector<std::string> dirs;
  for (int seed : {11, 12, 13}) {
    const std::string dir = fmt::format("{}/seed{}", out, seed);
    const RunResult r = RunFerro(
        fmt::format("run {} --out {} --track rigid --quiet --set track.model=straight.yaml --set run.speed_kmh=160 "
                    "--set run.duration=3 --set run.start_s=40 --set track.model.irregularities.synthetic[0].seed={}",
                    run, dir, seed));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    dirs.push_back(dir);
  }
  const RunResult z = RunFerro(fmt::format("test-zone {} {} {} --out {}/zone", dirs[0], dirs[1], dirs[2], out));
  ASSERT_EQ(z.exit_code, 0) << z.output;
  EXPECT_NE(z.output.find("test zone: 3 sections"), std::string::npos) << z.output;
  const json zone = ReadJson(fs::path(out) / "zone" / "test_zone.json");
  // The section values, read independently from each run's summary: the largest over the wheels
  // (axles, car-body points) and the smallest limit.
  std::vector<double> y_q, sum_y, q_max, y_star;
  double y_q_limit = 1e300;
  for (const std::string& dir : dirs) {
    const json en = ReadJson(fs::path(dir) / "rigid" / "summary.json")["en14363"];
    double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
    for (const auto& [name, w] : en["wheels"].items()) {
      a = std::max(a, w["Y_over_Q_2m"]["max_abs"].get<double>());
      c = std::max(c, w["Q_max_N"]["value"].get<double>());
      y_q_limit = std::min(y_q_limit, w["Y_over_Q_2m"]["limit"].get<double>());
    }
    for (const auto& [name, x] : en["axles"].items()) b = std::max(b, x["sum_Y_2m_N"]["max_abs"].get<double>());
    for (const auto& [name, p] : en["carbody"].items())
      d = std::max(d, p["lateral_y_star"]["max_abs_m_s2"].get<double>());
    y_q.push_back(a);
    sum_y.push_back(b);
    q_max.push_back(c);
    y_star.push_back(d);
  }
  const json& q = zone["quantities"];
  // The same arithmetic in another order: rounding only.
  constexpr double kTol = 1e-12;
  EXPECT_NEAR(q["Y_over_Q_2m"]["estimate"].get<double>(), Estimate(y_q, 3.0), kTol * ferro::test::TolScale());
  EXPECT_NEAR(q["sum_Y_2m_N"]["estimate"].get<double>() / Estimate(sum_y, 3.0), 1.0, kTol * ferro::test::TolScale());
  EXPECT_NEAR(q["Q_max_N"]["estimate"].get<double>() / Estimate(q_max, 3.0), 1.0, kTol * ferro::test::TolScale());
  EXPECT_NEAR(q["carbody_y_star_max_m_s2"]["estimate"].get<double>(), Estimate(y_star, 2.2),
              kTol * ferro::test::TolScale());
  EXPECT_EQ(q["Y_over_Q_2m"]["limit"].get<double>(), y_q_limit);
  EXPECT_EQ(q["Y_over_Q_2m"]["section_values"].size(), 3u);
  // Three different realisations: the sections differ (a zone of copies would have s = 0).
  EXPECT_GT(q["sum_Y_2m_N"]["std_dev"].get<double>(), 0.0);
  EXPECT_TRUE(zone["all_pass"].get<bool>());
  EXPECT_TRUE(fs::is_regular_file(fs::path(out) / "zone" / "test_zone.csv"));

  // Bad input: exit 2, the input named.
  const RunResult one = RunFerro(fmt::format("test-zone {} --out {}/zone1", dirs[0], out));
  EXPECT_EQ(one.exit_code, 2) << one.output;
  EXPECT_NE(one.output.find("expected at least 2 sections"), std::string::npos) << one.output;
  const std::string empty = out + "/empty";
  fs::create_directories(empty);
  const RunResult none = RunFerro(fmt::format("test-zone {} {} --out {}/zone2", dirs[0], empty, out));
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find(empty + ": error: test-zone: no summary.json"), std::string::npos) << none.output;
  const std::string both = out + "/both";
  for (const char* t : {"rigid", "flexible"}) {
    fs::create_directories(fs::path(both) / t);
    fs::copy_file(fs::path(dirs[0]) / "rigid" / "summary.json", fs::path(both) / t / "summary.json");
  }
  const RunResult ambiguous = RunFerro(fmt::format("test-zone {} {} --out {}/zone3", dirs[0], both, out));
  EXPECT_EQ(ambiguous.exit_code, 2) << ambiguous.output;
  EXPECT_NE(ambiguous.output.find("hint: --track rigid"), std::string::npos) << ambiguous.output;
  EXPECT_EQ(RunFerro(fmt::format("test-zone {} {} --track flexible --out {}/zone4", both, both, out)).exit_code, 0);
  const std::string bad = out + "/bad.json";
  std::ofstream(bad) << "{\n  \"en14363\": nope\n}\n";
  const RunResult broken = RunFerro(fmt::format("test-zone {} {} --out {}/zone5", dirs[0], bad, out));
  EXPECT_EQ(broken.exit_code, 2) << broken.output;
  EXPECT_NE(broken.output.find(bad + ": error: test-zone: not valid JSON"), std::string::npos) << broken.output;
  EXPECT_NE(broken.output.find("line 2"), std::string::npos) << broken.output;
}

}  // namespace
