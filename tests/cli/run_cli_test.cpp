// `ferro run` end to end (vehicle–track co-simulation): the two deployments giving the same numbers, the shortened
// demonstration (its hunting decays, its files and plots, the rate each verdict was made from),
// a run too short for a hunting verdict (no verdict, numeric limits and their checks), and bad
// input with exit code 2.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"

namespace {

namespace fs = std::filesystem;
using ferro::test::RunFerro;

std::string Demo() { return std::string(FERRO_EXAMPLES_DIR) + "/alfa-pendular/run.yaml"; }

std::string Out(const std::string& name) {
  const fs::path p = fs::path(FERRO_BINARY_DIR) / "test-output" / name;
  fs::remove_all(p);
  return p.string();
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RunCli, MappedDeploymentGivesTheInProcessNumbers) {
  const std::string a = Out("run-in-process"), b = Out("run-mapped");
  const std::string common = " --track flexible --set run.duration=0.03 --set run.skip_time=0.01 --no-plots --quiet";
  const auto ra = RunFerro("run " + Demo() + " --out " + a + " --deployment in_process" + common);
  ASSERT_EQ(ra.exit_code, 0) << ra.output;
  const auto rb = RunFerro("run " + Demo() + " --out " + b + " --deployment mapped" + common);
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  for (const char* f : {"wheelsets.csv", "wheels.csv", "rails.csv", "axles.csv"}) {
    const std::string fa = Read(a + "/flexible/" + f), fb = Read(b + "/flexible/" + f);
    EXPECT_GT(fa.size(), 1000u) << f;
    EXPECT_EQ(fa, fb) << f << " differs between the deployments";
  }
  EXPECT_NE(Read(b + "/flexible/track-server.log").find("300 steps done"), std::string::npos);
}

TEST(RunCli, ShortenedDemonstrationDecaysAndWritesItsResults) {
  const std::string out = Out("run-demo");
  const auto r = RunFerro("run " + Demo() + " --out " + out + " --set run.duration=3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* track : {"flexible", "rigid"}) {
    const auto j = nlohmann::json::parse(Read(out + "/" + track + "/summary.json"));
    EXPECT_TRUE(j["completed"].get<bool>()) << track;
    // The paper's result: at 90 km/h the hunting started by the 2 mm offset dies out.
    EXPECT_TRUE(j["hunting_decays"].get<bool>()) << track << ": " << j["wheelsets"].dump();
    EXPECT_LT(j["max_Y_over_Q"].get<double>(), 0.8) << track;
    EXPECT_TRUE(j["limits_pass"].get<bool>()) << track << ": " << j["checks"].dump();
    // The console quotes, next to each verdict, the rate it was made from (once it printed the
    // whole record's σ next to a verdict taken from the later half of the peaks).
    for (const auto& [name, m] : j["wheelsets"].items()) {
      const std::string basis = m["verdict_basis"].get<std::string>();
      if (basis == "late_half_of_peaks") {
        EXPECT_EQ(m["verdict_decay_rate_per_s"], m["decay_rate_late_per_s"]) << name;
      }
      if (basis == "all_peaks") {
        EXPECT_EQ(m["verdict_decay_rate_per_s"], m["decay_rate_per_s"]) << name;
      }
      if (!m["verdict_decay_rate_per_s"].is_number()) continue;
      char rate[64];
      std::snprintf(rate, sizeof rate, "%+.3f 1/s", m["verdict_decay_rate_per_s"].get<double>());
      EXPECT_NE(r.output.find(name + "   "), std::string::npos) << name << "\n" << r.output;
      EXPECT_NE(r.output.find(rate), std::string::npos) << name << ": " << rate << "\n" << r.output;
    }
    for (const char* f : {"wheelsets.csv", "wheels.csv", "axles.csv", "carbody.csv", "rails.csv"})
      EXPECT_TRUE(fs::exists(out + "/" + track + "/" + f)) << track << "/" << f;
  }
  for (const char* png : {"fig18_wheelset_lateral.png", "fig19_left_lateral_force.png", "fig20_left_vertical_force.png",
                          "y_over_q.png", "track_shift_force.png", "carbody_acceleration.png"})
    EXPECT_TRUE(fs::exists(out + "/" + png)) << png << "\n" << r.output;
}

// A trial run of 0.1 s (0.09 s after the skip, 2.25 m of travel) once reported its wheelsets'
// first swing as "hunting decaying" and the Prud'homme limit as a formula. Now: no verdict, no
// rate, a note saying why; the limit 10 kN + P/3 as a number per axle from the static axle load P
// (the wheels' Q0), and every check with its pass/fail.
TEST(RunCli, ShortRunGetsNoHuntingVerdictAndNumericLimits) {
  const std::string out = Out("run-short");
  const auto r = RunFerro("run " + Demo() + " --out " + out +
                          " --track rigid --set run.duration=0.1 --set run.skip_time=0.01 --no-plots --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("decaying"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hunting not_analysed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("σ n/a (not analysed)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("note: no full oscillation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(Nadal limit 0.8: pass)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(limit 10 kN + P/3 = "), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(Read(out + "/rigid/summary.json"));
  EXPECT_FALSE(j["hunting_decays"].get<bool>());
  ASSERT_EQ(j["axles"].size(), 4u) << j["axles"].dump();
  for (const auto& [axle, a] : j["axles"].items()) {
    const double p = a["static_axle_load_P_N"].get<double>();
    EXPECT_EQ(p, j["wheels"][axle + ".left"]["static_load_Q0_N"].get<double>() +
                     j["wheels"][axle + ".right"]["static_load_Q0_N"].get<double>())
        << axle;
    EXPECT_GT(p, 50e3) << axle;  // a passenger car's axle: several tonnes
    ASSERT_TRUE(j["limits"]["track_shift_force_Prudhomme_N"][axle].is_number()) << j["limits"].dump();
    EXPECT_EQ(j["limits"]["track_shift_force_Prudhomme_N"][axle].get<double>(), 10e3 + p / 3.0) << axle;
    EXPECT_TRUE(a["track_shift_force_pass"].get<bool>()) << axle;
  }
  for (const char* c : {"Y_over_Q_Nadal", "wheel_unloading", "track_shift_force_Prudhomme"})
    EXPECT_TRUE(j["checks"][c]["pass"].is_boolean()) << c << ": " << j["checks"].dump();
}

// On an irregular track (db_low, examples/track-irregularities) the car starts seated: every
// wheel carries its static load at t = 0 (the irregularities fade in ahead of the front
// wheelset, run.irregularity_run_in), and the loads stay physical as the car meets them. Before
// the run-in and the shared-depth contact rule, the loads at t = 0 were 0 … 956 kN and the
// maxima 1.5 MN.
TEST(RunCli, CarStartsSeatedOnAnIrregularTrack) {
  const std::string out = Out("run-irregular");
  const auto r = RunFerro("run " + Demo() + " --out " + out +
                          " --track rigid --set track.model=../track-irregularities/track.yaml --set run.start_s=40"
                          " --set run.duration=2 --set run.skip_time=0.5 --no-plots --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out + "/rigid/wheels.csv");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  std::vector<double> row;
  std::stringstream fs0(first);
  for (std::string c; std::getline(fs0, c, ',');) row.push_back(std::stod(c));
  int wheels = 0;
  for (size_t c = 0; c < names.size(); ++c) {
    if (names[c].size() > 5 && names[c].substr(names[c].size() - 5) == ".dQ_Q") {
      EXPECT_NEAR(row[c], 0.0, 0.01) << names[c] << " at t = 0";  // seated: within 1 % of Q0
      ++wheels;
    }
  }
  EXPECT_EQ(wheels, 8);
  const auto j = nlohmann::json::parse(Read(out + "/rigid/summary.json"));
  // db_low at 90 km/h on rigid track (measured 0.08 and 0.15): far from the limits.
  EXPECT_LT(j["max_Y_over_Q"].get<double>(), 0.3) << j.dump();
  EXPECT_LT(j["max_wheel_unloading_dQ_over_Q"].get<double>(), 0.4) << j.dump();
}

// `ferro critical-speed` end to end on at most two short runs (100 and 120 km/h, 0.5 s each): the
// table keeps the columns scripts/plot_critical_speed.py reads, with one row and one result
// folder per run; each folder's summary.json was made at that run's speed with the skip cut to a
// quarter of the run (the per-run parameters reach the run and its writer), and
// critical_speed.json keeps its keys.
TEST(RunCli, CriticalSpeedWritesARowAndAResultFolderPerRun) {
  const std::string out = Out("critical-speed");
  const std::string manchester = std::string(FERRO_EXAMPLES_DIR) + "/manchester-vehicle1/run.yaml";
  const auto r = RunFerro("critical-speed " + manchester + " --out " + out +
                          " --track rigid --no-plots --quiet --set critical_speed.duration=0.5"
                          " --set critical_speed.to_kmh=120 --set critical_speed.resolution_kmh=40");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rigid: critical speed "), std::string::npos) << r.output;
  std::istringstream csv(Read(out + "/critical_speed.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "speed_kmh,track,stable,decay_rate,verdicts,amplitude_end_mm,duration_s");
  std::vector<std::string> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(line);
  const auto j = nlohmann::json::parse(Read(out + "/critical_speed.json"));
  ASSERT_TRUE(j.contains("rigid") && j.contains("method")) << j.dump();
  const auto& rigid = j["rigid"];
  ASSERT_TRUE(rigid.contains("critical_speed_kmh") && rigid["runs"].is_number_integer()) << j.dump();
  EXPECT_TRUE(rigid["critical_speed_kmh"].is_null() ? rigid["note"].is_string()
                                                    : rigid["highest_stable_kmh"].is_number())
      << j.dump();
  ASSERT_EQ(rows.size(), rigid["runs"].get<size_t>()) << j.dump();
  ASSERT_GE(rows.size(), 1u);
  const std::vector<double> speeds = {100.0, 120.0};
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].rfind(fmt::format("{:.3f},rigid,", speeds[i]), 0), 0u) << rows[i];
    EXPECT_EQ(rows[i].substr(rows[i].size() - 6), ",0.500") << rows[i];
    const auto summary = nlohmann::json::parse(Read(out + fmt::format("/rigid-{:.0f}kmh/summary.json", speeds[i])));
    EXPECT_NEAR(summary["speed_kmh"].get<double>(), speeds[i], 1e-9) << summary.dump();
    EXPECT_EQ(summary["skip_time"].get<double>(), 0.125);
    EXPECT_TRUE(summary["completed"].get<bool>()) << summary.dump();
  }
}

TEST(RunCli, CriticalSpeedRefusesARunStoppedByALawOutsideItsValidity) {
  // The Alfa Pendular car with its Kalker linear law from a 5 mm offset: the first run stops at
  // once with creep forces beyond μN. That stop says nothing about hunting, so the search must
  // not read it as "unstable" (it did: "hunting already at 100 km/h"); it stops with exit 2.
  const std::string out = Out("critical-speed-validity");
  const std::string alfa = std::string(FERRO_EXAMPLES_DIR) + "/alfa-pendular/run.yaml";
  const auto r = RunFerro("critical-speed " + alfa + " --out " + out +
                          " --track rigid --no-plots --quiet --set critical_speed.duration=0.5"
                          " --set critical_speed.to_kmh=120 --set critical_speed.resolution_kmh=40");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("stopped with a model outside its validity, so it says nothing about hunting"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("hint: use creep_model: polach"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("critical speed hunting already"), std::string::npos) << r.output;
  // The run's own summary says why it stopped, for a script that reads it.
  const auto summary = nlohmann::json::parse(Read(out + "/rigid-100kmh/summary.json"));
  EXPECT_FALSE(summary["completed"].get<bool>()) << summary.dump();
  EXPECT_TRUE(summary["stopped_outside_validity"].get<bool>()) << summary.dump();
}

TEST(RunCli, BadRunInputIsReportedWithExitCode2) {
  const std::string out = Out("run-bad");
  struct Case {
    std::string set, expect;
  };
  for (const Case& c :
       {Case{"run.speed_kmh=0", "run.speed_kmh: expected a speed in km/h within (0, 600]"},
        Case{"run.time_step=0.5", "run.time_step: expected a time step in s within [1e-06, 0.01]"},
        Case{"run.start_s=480", "the vehicle does not stay on the track"}, Case{"run.duratoin=3", "duratoin"},
        Case{"track.extent=partial", "track.extent: expected one of {window, whole}"},
        Case{"vehicle.wheelsets=[nope]", "got 'nope'"}}) {
    const auto r = RunFerro("run " + Demo() + " --out " + out + " --track rigid --no-plots --quiet --set " + c.set);
    EXPECT_EQ(r.exit_code, 2) << c.set << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.set << "\n" << r.output;
  }
}

}  // namespace
