// The result files of the stability diagram (results/stability_diagram_results.h) and their plot
// (scripts/plot_stability_diagram.py): the CSV rows as the runs go, the JSON's critical speeds
// and branches (null where a branch never became unstable or a run stopped), and the plot made
// from them; a malformed CSV is reported with its line and column.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"
#include "results/stability_diagram_results.h"

namespace ferro::results {
namespace {

namespace fs = std::filesystem;
constexpr double kKmh = 1.0 / 3.6;

fs::path Scratch(const std::string& name) {
  const fs::path p = fs::path(FERRO_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/* Stable below 180 km/h from the large offset, below 240 km/h from the small one; the run from
   the large offset at 260 km/h stops (flange contact). End amplitude: 2 mm when unstable. */
cosim::StabilityDiagram SyntheticDiagram(const cosim::StabilityDiagramSpec& spec, StabilityDiagramCsvWriter* csv) {
  return cosim::TraceStabilityDiagram(spec, [&](double v, double y0) {
    cosim::CriticalSpeedRun r;
    r.speed = v;
    r.duration = spec.duration;
    r.completed = !(y0 == spec.large_offset && std::abs(v - 260 * kKmh) < 1e-9);
    if (!r.completed) r.failure = "derailment";
    r.stable = v < (y0 == spec.small_offset ? 240 * kKmh : 180 * kKmh);
    r.max_amplitude_end = r.stable ? 1e-6 : 2e-3;
    r.slowest_decay_rate = r.stable ? 1.0 : 0.0;
    if (r.completed) r.verdicts = {r.stable ? cosim::HuntingVerdict::kDecaying : cosim::HuntingVerdict::kSustained};
    csv->Write("rigid", r, y0, spec);
    return r;
  });
}

TEST(StabilityDiagramResults, CsvAndJsonHoldBothBranchesAndThePlotIsMade) {
  const fs::path dir = Scratch("stability_diagram_results");
  cosim::StabilityDiagramSpec spec;
  spec.from = 140 * kKmh;
  spec.to = 280 * kKmh;
  spec.step = 20 * kKmh;
  StabilityDiagramCsvWriter csv((dir / "stability_diagram.csv").string());
  const cosim::StabilityDiagram d = SyntheticDiagram(spec, &csv);
  cosim::StabilityDiagram never;  // a second track whose branches never became unstable
  never.points = d.points;
  WriteStabilityDiagramJson((dir / "stability_diagram.json").string(), {{"rigid", d}, {"flexible", never}}, spec);

  std::ifstream in(dir / "stability_diagram.csv");
  std::string line;
  int rows = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "speed_kmh,track,branch,initial_offset_mm,stable,decay_rate,verdicts,amplitude_end_mm,duration_s");
  while (std::getline(in, line)) {
    ++rows;
    if (rows == 1) {
      EXPECT_EQ(line, "140.000,rigid,small,0.5,1,1,\"decaying\",0.001,6.000");
    }
  }
  EXPECT_EQ(rows, 16);  // 8 speeds, 2 branches

  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "stability_diagram.json"));
  EXPECT_NEAR(j["rigid"]["linear_critical_speed_kmh"].get<double>(), 240.0, 1e-9);
  EXPECT_NEAR(j["rigid"]["nonlinear_critical_speed_kmh"].get<double>(), 180.0, 1e-9);
  EXPECT_TRUE(j["flexible"]["linear_critical_speed_kmh"].is_null());
  EXPECT_TRUE(j["flexible"].contains("linear_note"));
  ASSERT_EQ(j["rigid"]["speeds_kmh"].size(), 8u);
  EXPECT_TRUE(j["rigid"]["amplitude_end_mm_from_large"][6].is_null());  // 260 km/h stopped
  EXPECT_NEAR(j["rigid"]["amplitude_end_mm_from_large"][7].get<double>(), 2.0, 1e-12);

  const test::RunResult plot = test::RunShell("/usr/bin/python3 '" + std::string(FERRO_SOURCE_DIR) +
                                              "/scripts/plot_stability_diagram.py' '" + dir.string() + "'");
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  EXPECT_TRUE(test::IsPngFile((dir / "stability_diagram.png").string())) << plot.output;
}

TEST(StabilityDiagramResults, PlotReportsAMalformedRowWithLineAndColumn) {
  const fs::path dir = Scratch("stability_diagram_results_broken");
  std::ofstream(dir / "stability_diagram.csv")
      << "speed_kmh,track,branch,initial_offset_mm,stable,decay_rate,verdicts,amplitude_end_mm,duration_s\n"
         "140.000,rigid,small,0.5,1,1,\"decaying\",0.001,6.000\n"
         "160.000,rigid,small,0.5,1,1,\"decaying\",one,6.000\n";
  const test::RunResult plot = test::RunShell("/usr/bin/python3 '" + std::string(FERRO_SOURCE_DIR) +
                                              "/scripts/plot_stability_diagram.py' '" + dir.string() + "'");
  EXPECT_EQ(plot.exit_code, 2) << plot.output;
  EXPECT_NE(plot.output.find("stability_diagram.csv:3:8: amplitude_end_mm: expected a number, got 'one'"),
            std::string::npos)
      << plot.output;
}

}  // namespace
}  // namespace ferro::results
