/// @file Regression tests of `ferro track-geometry`, run as a user would: the files it writes,
/// the rails in geometry.csv against the documented combination of the irregularity components,
/// the curvature and heading of a circular curve against 1/R and s/R, and exit code 2 with
/// file:line messages for bad irregularity files. Needs the `ferro` target built.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"

namespace {

using ferro::test::RunFerro;
using ferro::test::RunResult;
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ferro_geometry_cli_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Example(const std::string& path) { return std::string(FERRO_EXAMPLES_DIR) + "/" + path; }

/* geometry.csv as columns by name. */
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  double at(size_t row, const std::string& name) const {
    for (size_t c = 0; c < names.size(); ++c)
      if (names[c] == name) return rows[row][c];
    ADD_FAILURE() << "no column " << name;
    return NAN;
  }
};

Table ReadCsv(const fs::path& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) t.names.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    t.rows.push_back(row);
  }
  return t;
}

TEST(TrackGeometryCli, WritesEveryFileAndRailsCombineTheComponents) {
  const fs::path out = TempDir("example");
  const RunResult r = RunFerro("track-geometry '" + Example("track-irregularities/track.yaml") + "' --out '" +
                               out.string() + "' --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"geometry.csv", "psd.csv", "track_mesh.vtk", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const Table g = ReadCsv(out / "geometry.csv");
  ASSERT_EQ(g.rows.size(), 801u);  // 200 m every 0.25 m
  // Straight level track, rails at y = ±0.75 with n = +y and b = +z: the rails' positions must be
  // the documented combination (irregularity_spec.h) of the components, to the 1e-9 m printed.
  double worst = 0.0, peak = 0.0;
  for (size_t i = 0; i < g.rows.size(); ++i) {
    const double zl = g.at(i, "left_z"), zr = g.at(i, "right_z"), yl = g.at(i, "left_y"), yr = g.at(i, "right_y");
    worst = std::max({worst, std::abs(0.5 * (zl + zr) - g.at(i, "vertical_profile")),
                      std::abs(zl - zr - g.at(i, "cross_level")), std::abs(0.5 * (yl + yr) - g.at(i, "alignment")),
                      std::abs(yl - yr - 1.5 - g.at(i, "gauge")), std::abs(g.at(i, "left_x") - g.at(i, "s")),
                      std::abs(g.at(i, "right_x") - g.at(i, "s"))});
    peak = std::max(peak, std::abs(g.at(i, "vertical_profile")));
  }
  EXPECT_LT(worst, 2e-9);
  EXPECT_GT(peak, 1e-3);  // the irregularities are there (mm scale), not all zero
  // Taper: the design geometry at both ends.
  EXPECT_EQ(g.at(0, "vertical_profile"), 0.0);
  EXPECT_EQ(g.at(800, "alignment"), 0.0);

  std::ifstream js(out / "summary.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_TRUE(j["irregularities"]["present"].get<bool>());
  ASSERT_EQ(j["irregularities"]["synthetic"].size(), 1u);
  EXPECT_EQ(j["irregularities"]["synthetic"][0]["components"].size(), 4u);
  // EN 13848 band statistics (mm): spectral and realised per synthetic component, realised on the track.
  for (const auto& c : j["irregularities"]["synthetic"][0]["components"]) {
    EXPECT_GT(c["sigma_D1_mm"]["spectral"].get<double>(), 0.0) << c.dump();
    EXPECT_GT(c["sigma_D1_mm"]["realised"].get<double>(), 0.0) << c.dump();
    EXPECT_TRUE(c["sigma_D2_mm"].contains("spectral")) << c.dump();
  }
  EXPECT_GT(j["irregularities"]["components_on_track"]["vertical_profile"]["sigma_D1_mm"].get<double>(), 0.0);
  EXPECT_NE(r.output.find("σ_D1"), std::string::npos) << r.output;
  // psd.csv: a header and, per component, every Welch bin (segment ≥ 128 samples → ≥ 64 bins).
  std::ifstream psd(out / "psd.csv");
  std::string line;
  std::getline(psd, line);
  EXPECT_EQ(line, "source,component,omega,psd_estimate,psd_target,in_band");
  int rows = 0;
  while (std::getline(psd, line)) ++rows;
  EXPECT_GE(rows, 4 * 64);
}

TEST(TrackGeometryCli, CurvatureAndHeadingOfACircularCurve) {
  const fs::path out = TempDir("curve");
  const RunResult r = RunFerro("track-geometry '" + Example("track-validation/curved-csv/track.yaml") + "' --out '" +
                               out.string() + "' --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Table g = ReadCsv(out / "geometry.csv");
  ASSERT_GT(g.rows.size(), 10u);
  // R = 300 m to the left (make_rails.py). The rail tables are cubic Hermite in s and the
  // derivatives second-order differences over h = 0.5 m: curvature within 1e-5 relative, heading
  // (one difference) within 1e-8 rad.
  for (size_t i = 0; i < g.rows.size(); ++i) {
    EXPECT_NEAR(g.at(i, "curvature"), 1.0 / 300.0, 1e-5 / 300.0) << "s = " << g.at(i, "s");
    EXPECT_NEAR(g.at(i, "heading"), g.at(i, "s") / 300.0, 1e-8) << "s = " << g.at(i, "s");
    EXPECT_NEAR(g.at(i, "rail_distance"), 1.5, 1e-9);
    EXPECT_NEAR(g.at(i, "cant"), 0.0, 1e-12);
  }
}

TEST(TrackGeometryCli, CantHasTheModelFilesSignAndCurvatureIsTheDesignOne) {
  // examples/track-curve: a left-hand curve, clothoids 100–180 m and 380–460 m to R = 1000 m,
  // cant 0 → 100 mm (cant_mm, right rail over left) along them, low-rail rotation.
  const fs::path out = TempDir("cant");
  const RunResult r = RunFerro("track-geometry '" + Example("track-curve/track.yaml") + "' --out '" + out.string() +
                               "' --no-plots --spacing 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Table g = ReadCsv(out / "geometry.csv");
  int checked = 0;
  for (size_t i = 0; i < g.rows.size(); ++i) {
    const double s = g.at(i, "s");
    // On the arc, one table interval (2 m) clear of the ramp ends, where the C¹ Hermite of the
    // rail tables overshoots the kink of a linear ramp (geometry.md §2; 58 µm at 1 m from it).
    // Cant from the rails to 2 µm: the cant rolls the section about the inclined tangent, so on
    // the 5 ‰ grade the height difference is D cos γ = D − 1.25 µm, plus 0.3 µm of Hermite error.
    if (s > 183.0 && s < 377.0) {
      EXPECT_NEAR(g.at(i, "cant"), 0.100, 2e-6) << "s = " << s;
      EXPECT_NEAR(g.at(i, "curvature"), 1e-3, 1e-12) << "s = " << s;
      ++checked;
    }
    if (std::abs(s - 140.0) < 1e-9) {  // mid-clothoid: half the cant and half the curvature
      EXPECT_NEAR(g.at(i, "cant"), 0.050, 1e-6);
      EXPECT_NEAR(g.at(i, "curvature"), 0.5e-3, 1e-12);
    }
    // At the clothoid-arc joints (s = 180, 380) the design curvature has no spike.
    EXPECT_LE(g.at(i, "curvature"), 1e-3 + 1e-12) << "s = " << s;
  }
  EXPECT_GT(checked, 350);
}

TEST(TrackGeometryCli, TwistOnA3mBaseIsTheCantGradientOnALinearRamp) {
  // examples/track-curve with its irregularities scaled to 0: the entry ramp 0 → 100 mm over 100–180 m
  // has the twist 100 mm / 80 m = 1.25 mm/m one base length clear of its ends, 0 on the arc.
  const fs::path out = TempDir("twist");
  const RunResult r = RunFerro("track-geometry '" + Example("track-curve/track.yaml") + "' --out '" + out.string() +
                               "' --no-plots --spacing 0.5 --set 'irregularities.synthetic[0].scale=0'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Table g = ReadCsv(out / "geometry.csv");
  int ramp = 0, arc = 0;
  for (size_t i = 0; i < g.rows.size(); ++i) {
    const double s = g.at(i, "s");
    if (s > 106.0 && s < 178.0) {  // the base [s − 3, s] inside the ramp, 2 m clear of the kinks
      EXPECT_NEAR(g.at(i, "twist_3m"), 1.25e-3, 1e-7) << "s = " << s;  // cos γ and Hermite: < 1e-7
      ++ramp;
    }
    if (s > 186.0 && s < 376.0) {
      EXPECT_NEAR(g.at(i, "twist_3m"), 0.0, 1e-6) << "s = " << s;  // the 5 ‰ grade's D cos γ drift
      ++arc;
    }
  }
  EXPECT_GT(ramp, 100);
  EXPECT_GT(arc, 300);
}

/* Runs the example with its measured record replaced by `text`; returns the result. */
RunResult RunWithRecord(const std::string& name, const std::string& text, fs::path* record) {
  const fs::path dir = TempDir(name);
  *record = dir / "record.csv";
  std::ofstream(*record) << text;
  return RunFerro("track-geometry '" + Example("track-irregularities/track.yaml") + "' --out '" +
                  (dir / "out").string() + "' --no-plots --set 'irregularities.measured[0].file=" + record->string() +
                  "'");
}

TEST(TrackGeometryCli, RejectsANonIncreasingDistanceWithExitCode2) {
  fs::path record;
  const RunResult r = RunWithRecord("decreasing", "distance_m,value_mm\n0,0\n1,0.5\n0.5,0.2\n2,0\n", &record);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(record.string() + ":4:1: error:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("increase strictly"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected more than 1 (line 3), got 0.5"), std::string::npos) << r.output;
}

TEST(TrackGeometryCli, RejectsAFileWithoutUnitsWithExitCode2) {
  fs::path record;
  const RunResult r = RunWithRecord("no_units", "distance,value\n0,0\n1,0.5\n", &record);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(record.string() + ":1:1: error:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("states no unit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("distance_<unit>,value_<unit>"), std::string::npos) << r.output;
}

TEST(TrackGeometryCli, RejectsARecordOutsideTheTrack) {
  fs::path record;
  const RunResult r = RunWithRecord("outside", "distance_km,value_mm\n1,0\n1.1,0.5\n", &record);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("outside the track"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("check s_offset and the distance unit"), std::string::npos) << r.output;
}

}  // namespace
