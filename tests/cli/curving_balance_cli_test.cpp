// Quasi-static curving as a force balance: Manchester vehicle 1 on the constant part of the
// realistic-track example's R = 600 m curve with 150 mm cant (irregularities removed), at
// 100 km/h (cant deficiency 0.30 m/s²), rigid track. On the arc the whole vehicle is in steady
// motion, so the rails carry its weight and its centrifugal force exactly: in the canted track
// plane (φ the cant angle, y towards the curve's centre, z up), for the wheels' forces on the
// rails (Y + towards the centre, Q + down), summed over the eight wheels,
//   ΣY = −M (V²/R cos φ − g sin φ),      ΣQ = M (g cos φ + V²/R sin φ),
// M the vehicle's mass (the sum of its bodies'). An independent check of the whole chain: curve
// geometry and cant, the track frame, placing the car in the clothoid, contact forces and their
// outputs.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"
#include "schema/csv_table.h"
#include "io/mbs_model_file.h"

namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/* The track file without its `irregularities:` section (up to the next top-level key). */
std::string WithoutIrregularities(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string out, line;
  bool skipping = false;
  while (std::getline(in, line)) {
    const bool top_level = !line.empty() && line[0] != ' ' && line[0] != '#';
    if (top_level) skipping = line.rfind("irregularities:", 0) == 0;
    if (!skipping) out += line + "\n";
  }
  return out;
}

TEST(CurvingBalance, RailForcesCarryTheWeightAndTheCentrifugalForceOnTheArc) {
  const fs::path dir = fs::temp_directory_path() / ("ferro-curving-balance-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string examples = FERRO_EXAMPLES_DIR;
  const std::string track = WithoutIrregularities(ReadText(examples + "/realistic-track/curve-r600.yaml"));
  ASSERT_EQ(track.find("irregularities:"), std::string::npos);
  std::ofstream((dir / "curve-r600-smooth.yaml").string()) << track;
  // The car body starts at s = 190 m, all of it in the canted clothoid (before the placement
  // followed the track there, this start was refused: the rigidly placed car's end wheelsets were
  // 80 mm off the rails). All wheelsets are on the arc (s 220–470 m) from t = 1.5 s to 9.7 s; the
  // balance is taken over t in [3, 9] s.
  const double V = 100.0 / 3.6, R = 600.0, cant = 0.150, rail_distance = 1.5;
  const auto r = ferro::test::RunFerro(
      "run " + examples + "/realistic-track/manchester-vehicle1.yaml --out " + (dir / "out").string() +
      " --no-plots --quiet --set track.model=" + (dir / "curve-r600-smooth.yaml").string() +
      " --set run.speed_kmh=100 --set run.duration=9 --set run.start_s=190 --set run.skip_time=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ferro::Diagnostics d;
  ferro::schema::CsvTable wheels;
  ASSERT_TRUE(
      ferro::schema::ReadCsvTable((dir / "out" / "rigid" / "wheels.csv").string(), {}, "wheels.csv", {}, &d, &wheels))
      << d.Format();
  std::vector<int> y_cols, q_cols;
  for (size_t c = 0; c < wheels.columns.size(); ++c) {
    const std::string& n = wheels.columns[c];
    const auto ends = [&](const std::string& s) {
      return n.size() > s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0;
    };
    if (ends(".Y")) y_cols.push_back(static_cast<int>(c));
    if (ends(".Q")) q_cols.push_back(static_cast<int>(c));
  }
  ASSERT_EQ(y_cols.size(), 8u);
  ASSERT_EQ(q_cols.size(), 8u);
  const ferro::io::MbsSpec vehicle = ferro::io::LoadMbsModel(examples + "/manchester-vehicle1/vehicle.yaml", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  double M = 0.0;
  for (const auto& body : vehicle.model.bodies) M += body.mass;
  const double g = vehicle.model.gravity_W.norm();
  double sum_y = 0.0, sum_q = 0.0;
  int n = 0;
  for (const auto& row : wheels.rows) {
    if (row[0] < 3.0 || row[0] > 9.0) continue;
    for (int w = 0; w < 8; ++w) {
      sum_y += row[static_cast<size_t>(y_cols[w])];
      sum_q += row[static_cast<size_t>(q_cols[w])];
    }
    ++n;
  }
  ASSERT_GT(n, 100);
  sum_y /= n;
  sum_q /= n;
  // The car runs freely (no traction): its curving resistance slows it by 0.15 % on the arc,
  // and the balance holds for the speed it has there (from the arc length s of wheelsets.csv).
  ferro::schema::CsvTable stations;
  ASSERT_TRUE(ferro::schema::ReadCsvTable((dir / "out" / "rigid" / "wheelsets.csv").string(), {}, "wheelsets.csv", {},
                                          &d, &stations))
      << d.Format();
  ASSERT_EQ(stations.columns[1], "s");
  double t_a = 0.0, s_a = 0.0, t_b = 0.0, s_b = 0.0;
  for (const auto& row : stations.rows) {
    if (row[0] <= 3.0) t_a = row[0], s_a = row[1];
    if (row[0] <= 9.0) t_b = row[0], s_b = row[1];
  }
  const double V_arc = (s_b - s_a) / (t_b - t_a);
  std::printf("  speed on the arc %.3f km/h (started at %.1f km/h)\n", 3.6 * V_arc, 3.6 * V);
  const double phi = std::asin(cant / rail_distance);
  const double a_c = V_arc * V_arc / R;
  const double y_expected = -M * (a_c * std::cos(phi) - g * std::sin(phi));
  const double q_expected = M * (g * std::cos(phi) + a_c * std::sin(phi));
  std::printf("  M = %.1f kg; ΣY %.3f kN (balance %.3f kN, %+.2f %%), ΣQ %.2f kN (balance %.2f kN, %+.3f %%)\n", M,
              1e-3 * sum_y, 1e-3 * y_expected, 100.0 * (sum_y / y_expected - 1.0), 1e-3 * sum_q, 1e-3 * q_expected,
              100.0 * (sum_q / q_expected - 1.0));
  // Measured (2026-12-24): ΣY −1.36 % of the balance (178 N, 0.31 % of M V²/R), ΣQ +0.001 %.
  // Tolerances: ΣY within 0.5 % of the centrifugal force M V²/R (the wheels' forces are summed in
  // each wheelset's own track frame, whose directions differ by ±10.8 m / R at the end wheelsets,
  // which mixes a little of the longitudinal creep forces into ΣY; the car's sway after entering
  // the arc is not quite settled); ΣQ within 0.05 %.
  EXPECT_NEAR(sum_y, y_expected, 0.005 * M * a_c);
  EXPECT_NEAR(sum_q, q_expected, 5e-4 * q_expected);

  // The run's own curving table (summary.json curving) against the same balance and the files.
  const auto summary = nlohmann::json::parse(ReadText(dir / "out" / "rigid" / "summary.json"));
  const auto& c = summary.at("curving");
  ASSERT_TRUE(c.at("evaluated").get<bool>()) << c.dump(1);
  // The arc is found from the track geometry: R and the cant (this left-hand curve's outer
  // rail is the right one, so the left rail is down: a negative roll of T).
  EXPECT_NEAR(c.at("radius_m").get<double>(), R, 0.005 * R);
  EXPECT_NEAR(c.at("cant_angle_rad").get<double>(), -phi, 1e-3 * phi);
  // Every wheelset is on the arc from t = 1.5 s (the test's own reading of the geometry above).
  EXPECT_NEAR(c.at("section").at("t_start_s").get<double>(), 1.5, 0.05);
  EXPECT_NEAR(c.at("section").at("t_end_s").get<double>(), 9.0, 1e-6);
  EXPECT_NEAR(c.at("section").at("speed_m_s").get<double>(), V_arc, 1e-3 * V_arc);
  const auto& b = c.at("balance");
  std::printf("  curving table: ΣY_qst %.3f kN (its balance %.3f kN), ΣQ_qst %.2f kN (its balance %.2f kN)\n",
              1e-3 * b.at("sum_Y_qst_N").get<double>(), 1e-3 * b.at("expected_sum_Y_N").get<double>(),
              1e-3 * b.at("sum_Q_qst_N").get<double>(), 1e-3 * b.at("expected_sum_Q_N").get<double>());
  // Its balance is this test's (the same law, from the curve's vector geometry instead of R and
  // the cant: 0.1 %, the speed's and the arc's sampling), and its medians of the 20 Hz forces
  // meet the balance as the means above do (smooth track: median and mean of a steady signal).
  EXPECT_NEAR(b.at("expected_sum_Y_N").get<double>(), y_expected, 1e-3 * M * a_c);
  EXPECT_NEAR(b.at("expected_sum_Q_N").get<double>(), q_expected, 1e-4 * q_expected);
  EXPECT_NEAR(b.at("sum_Y_qst_N").get<double>(), y_expected, 0.005 * M * a_c);
  EXPECT_NEAR(b.at("sum_Q_qst_N").get<double>(), q_expected, 5e-4 * q_expected);
  // The leading wheelset is shifted outwards (to the right) and yawed on the arc; each wheelset's
  // value is the median of its wheelsets.csv column over the section.
  std::vector<double> lead_y;
  for (const auto& row : stations.rows)
    if (row[0] >= c.at("section").at("t_start_s").get<double>() - 1e-9 && row[0] <= 9.0 + 1e-9)
      lead_y.push_back(row[2]);
  ASSERT_FALSE(lead_y.empty());
  std::nth_element(lead_y.begin(), lead_y.begin() + static_cast<long>(lead_y.size() / 2), lead_y.end());
  const double lead_median = lead_y[lead_y.size() / 2];
  const auto& lead = c.at("wheelsets").begin().value();
  EXPECT_NEAR(lead.at("lateral_shift_m").get<double>(), lead_median, 2e-6);  // even count: P50 between two rows
  EXPECT_LT(lead.at("lateral_shift_m").get<double>(), -1e-3);
  fs::remove_all(dir);
}

}  // namespace
