// summary.json of a vehicle–track run (src/results/run_results.h): the static wheel loads Q0 and axle
// loads P the run was placed with, the numeric Prud'homme limit 10 kN + P/3 per axle, the maxima
// after skip_time against the wheels.csv rows they come from, the checks against the limits, and
// the hunting verdict with the rate it was made from. Guards against: the Prud'homme limit
// written as a formula string; maxima that include the transient before skip_time; a verdict
// quoted with a rate it was not made from; the keys the plots and scripts read disappearing.

#include "results/run_results.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "../common/tolerance.h"
#include "../cosim/cosim_test_models.h"

namespace ferro::results {
namespace {

namespace fs = std::filesystem;
using ferro::test::TolScale;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/* The columns of a CSV file written by RunResultWriter (header row, then numbers). */
std::map<std::string, std::vector<double>> ReadCsv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (size_t c = 0; c < names.size() && std::getline(ls, cell, ','); ++c) cols[names[c]].push_back(std::stod(cell));
  }
  return cols;
}

/* max of col over the rows with t ≥ skip. */
double MaxAfter(const std::vector<double>& t, const std::vector<double>& col, double skip, bool absolute) {
  double m = -1e300;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= skip - 1e-12) m = std::max(m, absolute ? std::abs(col[i]) : col[i]);
  return m;
}

class RunSummary : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The free wheelset (1500 kg) on conical wheels, 2 mm off-centre, on rigid track at 5 m/s:
    // it hunts at Klingel's 16.5 m (3.3 s), so 0.6 s after a 0.2 s skip is too short to tell.
    model_ = new cosim::CoupledModel(cosim::test::FreeWheelsetModel(cosim::test::ConeSetup(), 1500.0, 5.0, 0.8));
    model_->run.skip_time = 0.2;
    // One folder per process: CTest runs each test of this suite as its own process, in
    // parallel, and a shared folder was removed by one while another read it.
    dir_ =
        (fs::path(FERRO_BINARY_DIR) / "test-output" / ("run-results-summary-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    const cosim::RunParameters parameters = cosim::DefaultRunParameters(model_->run);
    RunResultWriter writer(*model_, parameters, dir_, "rigid", false);
    const cosim::RunOutcome out = cosim::RunInProcess(*model_, parameters, cosim::TrackFlexibility::kRigid, &writer);
    ASSERT_TRUE(out.completed) << out.failure;
    text_ = writer.Finish(out);
  }
  static void TearDownTestSuite() {
    delete model_;
    fs::remove_all(dir_);
  }
  static nlohmann::json Summary() { return nlohmann::json::parse(text_); }

  static cosim::CoupledModel* model_;
  static std::string dir_, text_;
};

cosim::CoupledModel* RunSummary::model_ = nullptr;
std::string RunSummary::dir_, RunSummary::text_;

// The file on disk is the text returned, and the keys that plot_run.py, run_cli_test and the
// critical-speed search read are all still there.
TEST_F(RunSummary, KeepsTheExistingKeys) {
  const nlohmann::json j = Summary();
  EXPECT_EQ(nlohmann::json::parse(Read(fs::path(dir_) / "summary.json")), j);
  for (const char* k : {"track", "speed_kmh", "skip_time", "completed", "t_end", "wheelsets", "hunting_decays",
                        "max_Y_over_Q", "t_max_Y_over_Q", "max_abs_track_shift_force_N",
                        "max_wheel_unloading_dQ_over_Q", "max_wheel_overload_dQ_over_Q",
                        "max_abs_carbody_lateral_acceleration", "max_abs_carbody_vertical_acceleration", "limits"})
    EXPECT_TRUE(j.contains(k)) << k;
  const nlohmann::json& m = j["wheelsets"]["ws0"];
  for (const char* k : {"verdict", "decay_rate_per_s", "decay_rate_late_per_s", "frequency_hz", "wavelength_m",
                        "amplitude_start_m", "amplitude_end_m", "peaks"})
    EXPECT_TRUE(m.contains(k)) << k;
  EXPECT_EQ(j["limits"]["Y_over_Q_Nadal_EN14363"].get<double>(), 0.8);
  EXPECT_EQ(j["limits"]["wheel_unloading_EN14363"].get<double>(), 0.6);
}

// Q0 per wheel is the static load the vehicle was placed with: the two wheels carry the
// wheelset's weight m g (the statics converge to far below 1e-6 of it), and the Prud'homme limit
// is the number 10 kN + P/3 with P = Q0_left + Q0_right, in limits and per axle.
TEST_F(RunSummary, PrudhommeLimitIsTheNumberFromTheStaticAxleLoad) {
  const nlohmann::json j = Summary();
  const double q_left = j["wheels"]["ws0.left"]["static_load_Q0_N"].get<double>();
  const double q_right = j["wheels"]["ws0.right"]["static_load_Q0_N"].get<double>();
  const double weight = 1500.0 * 9.81;
  EXPECT_NEAR(q_left + q_right, weight, 1e-6 * weight * TolScale());
  EXPECT_GT(q_left, 0.4 * weight);
  EXPECT_GT(q_right, 0.4 * weight);
  const nlohmann::json& axle = j["axles"]["ws0"];
  const double p = axle["static_axle_load_P_N"].get<double>();
  EXPECT_EQ(p, q_left + q_right);
  const double limit = 10e3 + p / 3.0;
  ASSERT_TRUE(j["limits"]["track_shift_force_Prudhomme_N"]["ws0"].is_number())
      << j["limits"]["track_shift_force_Prudhomme_N"].dump();
  EXPECT_EQ(j["limits"]["track_shift_force_Prudhomme_N"]["ws0"].get<double>(), limit);
  EXPECT_EQ(axle["track_shift_force_limit_N"].get<double>(), limit);
  EXPECT_EQ(j["checks"]["track_shift_force_Prudhomme"]["limit_N"].get<double>(), limit);
}

// The maxima after skip_time equal those of the wheels.csv / axles.csv rows at t ≥ skip_time
// (to the CSV's 7 significant digits), and differ from the whole record's where the transient
// before the skip is larger (the initial offset's first swing).
TEST_F(RunSummary, MaximaAreThoseOfTheRowsAfterTheSkip) {
  constexpr double kCsvRel = 1e-6;  // %.6e in the CSV
  const nlohmann::json j = Summary();
  const auto wheels = ReadCsv(fs::path(dir_) / "wheels.csv");
  const auto axles = ReadCsv(fs::path(dir_) / "axles.csv");
  const std::vector<double>& t = wheels.at("t");
  const double skip = model_->run.skip_time;
  for (const char* side : {"left", "right"}) {
    const std::string w = std::string("ws0.") + side;
    const nlohmann::json& s = j["wheels"][w];
    const auto check = [&](const char* key, const char* column, bool absolute) {
      const double expect = MaxAfter(t, wheels.at(w + "." + column), skip, absolute);
      EXPECT_NEAR(s[key].get<double>(), expect, kCsvRel * std::abs(expect) * TolScale() + 1e-300) << w << " " << key;
    };
    check("max_Q_N", "Q", false);
    check("max_abs_Y_N", "Y", true);
    check("max_Tgamma_N", "Tgamma", false);
    check("max_Y_over_Q", "Y_Q", false);
    EXPECT_GE(s["t_max_Y_over_Q"].get<double>(), skip) << w;
    EXPECT_EQ(s["Y_over_Q_pass"].get<bool>(), s["max_Y_over_Q"].get<double>() <= 0.8);
    EXPECT_EQ(s["unloading_pass"].get<bool>(), s["max_unloading_dQ_over_Q"].get<double>() <= 0.6);
  }
  const double sum_y = MaxAfter(axles.at("t"), axles.at("ws0.sumY"), skip, true);
  EXPECT_NEAR(j["axles"]["ws0"]["max_abs_track_shift_force_N"].get<double>(), sum_y, kCsvRel * sum_y * TolScale());
  // The transient is excluded: the whole record's max |Y| is larger (the released offset).
  const double all_y = MaxAfter(t, wheels.at("ws0.left.Y"), 0.0, true);
  EXPECT_GT(all_y, j["wheels"]["ws0.left"]["max_abs_Y_N"].get<double>() * (1.0 + 10 * kCsvRel));
}

// Each check names its worst wheel or axle, and the overall verdict is the three together.
TEST_F(RunSummary, ChecksComparePerQuantityWithItsLimit) {
  const nlohmann::json j = Summary();
  const nlohmann::json& c = j["checks"];
  EXPECT_EQ(c["Y_over_Q_Nadal"]["limit"].get<double>(), 0.8);
  EXPECT_EQ(c["Y_over_Q_Nadal"]["max"].get<double>(), j["max_Y_over_Q"].get<double>());
  EXPECT_EQ(c["wheel_unloading"]["limit"].get<double>(), 0.6);
  EXPECT_EQ(c["track_shift_force_Prudhomme"]["axle"].get<std::string>(), "ws0");
  EXPECT_EQ(c["track_shift_force_Prudhomme"]["max_N"].get<double>(), j["max_abs_track_shift_force_N"].get<double>());
  EXPECT_NEAR(c["track_shift_force_Prudhomme"]["max_over_limit"].get<double>(),
              c["track_shift_force_Prudhomme"]["max_N"].get<double>() /
                  c["track_shift_force_Prudhomme"]["limit_N"].get<double>(),
              1e-15);
  // A 1.5 t wheelset rolling on cones at 5 m/s is far from every limit.
  for (const char* k : {"Y_over_Q_Nadal", "wheel_unloading", "track_shift_force_Prudhomme"})
    EXPECT_TRUE(c[k]["pass"].get<bool>()) << k << ": " << c[k].dump();
  EXPECT_TRUE(j["limits_pass"].get<bool>());
}

// 0.6 s of a 3.3 s hunting period: no verdict, no rate, and a note that says why; a verdict of
// "decaying" from such a record is what a user trial found.
TEST_F(RunSummary, ShortRecordGetsNoVerdictAndNoRate) {
  const nlohmann::json m = Summary()["wheelsets"]["ws0"];
  EXPECT_EQ(m["verdict"].get<std::string>(), "not_analysed") << m.dump();
  EXPECT_EQ(m["verdict_basis"].get<std::string>(), "not_analysed");
  EXPECT_TRUE(m["verdict_decay_rate_per_s"].is_null());
  EXPECT_TRUE(m["note"].is_string());
  EXPECT_FALSE(Summary()["hunting_decays"].get<bool>());
}

}  // namespace
}  // namespace ferro::results
