// A run that fails numerically, as a user meets it: one case per kind of failure (a derailment,
// a multibody integration failure, a track step that does not converge, in a coupled run and in
// `ferro track-dynamic`). Each stops the program with exit code 1 and a message naming the time,
// the place or step, what is involved and a hint; the results up to the failure stay on disk and
// summary.json says "completed": false with the cause (docs/cosim.md §5).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"

namespace {

namespace fs = std::filesystem;
using ferro::test::RunFerro;

std::string Example(const std::string& path) { return std::string(FERRO_EXAMPLES_DIR) + "/" + path; }

/* A result folder of this test process (ctest -j runs the cases at the same time). */
fs::path Out(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ferro-failure-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return in.good() ? nlohmann::json::parse(in) : nlohmann::json{};
}

/* Rows after the header (lines not starting with '#'), and whether every line is complete. */
int DataRows(const fs::path& p, bool* complete) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  *complete = !text.empty() && text.back() == '\n';
  int rows = -1;  // the header
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line[0] != '#') ++rows;
  return rows;
}

TEST(NumericalFailure, ADerailmentStopsTheRunNamingTheWheelsetTimeAndPlace) {
  // Manchester vehicle 1 at 350 km/h started 3 mm off the centre: its front wheelset swings to
  // the other side, past a derailment limit set to 3.1 mm, at 0.072 s. (Before the limits were
  // judged on accepted states only, CVODE shrank its step to nothing at the crossing: 29 s wall,
  // then "too much work" with the wrong hint.)
  const fs::path out = Out("derailment");
  const auto r = RunFerro("run " + Example("manchester-vehicle1/run.yaml") + " --out " + out.string() +
                          " --track rigid --no-plots --quiet --set run.duration=0.5 --set run.skip_time=0.01"
                          " --set run.speed_kmh=350 --set run.initial_lateral_offset_mm=3"
                          " --set run.derailment.lateral_mm=3.1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("derailment: wheelset 'bogie_front.wheelset_front' is -3.1 mm off the track centre "
                          "(limit 3.1 mm"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("failure: t = 0.0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" s, s = "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
  const nlohmann::json summary = ReadJson(out / "rigid" / "summary.json");
  EXPECT_EQ(summary.value("completed", true), false) << summary.dump(2);
  EXPECT_NE(summary.value("failure", std::string()).find("derailment"), std::string::npos) << summary.dump(2);
  bool complete = false;
  EXPECT_GE(DataRows(out / "rigid" / "wheelsets.csv", &complete), 10);  // the rows before the derailment
  EXPECT_TRUE(complete);
  fs::remove_all(out);
}

TEST(NumericalFailure, AMultibodyIntegrationFailureGivesTimeStepAndHint) {
  // One CVODE step allowed per output interval: the integrator gives up at the first output.
  const fs::path out = Out("cvode");
  const auto r = RunFerro("mbs " + Example("mbs-pendulum/pendulum.yaml") + " --out " + out.string() +
                          " --no-plots --set simulation.max_steps_per_output=1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the multibody integration failed: CV_TOO_MUCH_WORK"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(CVODE step "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hint: the model is probably stiff: use method: bdf"), std::string::npos) << r.output;
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary.value("completed", true), false) << summary.dump(2);
  bool complete = false;
  EXPECT_GE(DataRows(out / "bodies.csv", &complete), 1);  // the initial state
  EXPECT_TRUE(complete);
  fs::remove_all(out);
}

TEST(NumericalFailure, ATrackStepThatDoesNotConvergeGivesTimeStepAndDof) {
  // Two predictor–corrector iterations for a tolerance no step can meet (1e-15 m).
  const fs::path out = Out("track");
  const auto r = RunFerro("run " + Example("manchester-vehicle1/run.yaml") + " --out " + out.string() +
                          " --track flexible --no-plots --quiet --set run.duration=0.01 --set run.skip_time=0"
                          " --set track.max_iterations=2 --set track.tol_displacement=1e-15"
                          " --set track.tol_velocity=1e-15");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("did not converge"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("DOF"), std::string::npos) << r.output;
  const nlohmann::json summary = ReadJson(out / "flexible" / "summary.json");
  EXPECT_EQ(summary.value("completed", true), false) << summary.dump(2);
  EXPECT_NE(summary.value("failure", std::string()).find("did not converge"), std::string::npos) << summary.dump(2);
  bool complete = false;
  EXPECT_GE(DataRows(out / "flexible" / "wheelsets.csv", &complete), 1);
  EXPECT_TRUE(complete);
  fs::remove_all(out);
}

TEST(NumericalFailure, ATrackDynamicsStepThatDoesNotConvergeWritesItsSummary) {
  // `ferro track-dynamic` with one predictor–corrector iteration allowed: the first step fails.
  // Before, summary.json was not written at all.
  const fs::path out = Out("track-dynamic");
  const auto r =
      RunFerro("track-dynamic " + Example("track-dynamics/track-literature-damping.yaml") + " --out " + out.string() +
               " --no-plots --set dynamic_analysis.integrator.max_iterations=1"
               " --set dynamic_analysis.duration=0.002");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("t = 0.000100 s (step 1): predictor-corrector iterations did not converge"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("worst DOF node"), std::string::npos) << r.output;
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary.value("completed", true), false) << summary.dump(2);
  EXPECT_NE(summary.value("failure", std::string()).find("worst DOF node"), std::string::npos) << summary.dump(2);
  bool complete = false;
  EXPECT_GE(DataRows(out / "history.csv", &complete), 1);  // the initial state
  EXPECT_TRUE(complete);
  fs::remove_all(out);
}

}  // namespace
