/// @file Runs that end early and output folders, with the `ferro` program as a user runs it:
/// SIGINT or SIGTERM sent to a running `ferro run`, `ferro track-dynamic` and `ferro mbs` must
/// stop it at the next step with exit code 128 + signal, every CSV ending on a complete line and
/// summary.json saying "completed": false with the time reached ("completed": true after a normal
/// end); and a `--track rigid` run into the folder of an earlier flexible run must not leave the
/// flexible results beside its own (refused without --force, removed with it); and a `ferro run`
/// interrupted and continued with --resume must leave the very files an uninterrupted run writes.
/// Needs the `ferro` target built (FERRO_BINARY_DIR/src/cli/ferro).

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"

namespace {

namespace fs = std::filesystem;
using ferro::test::RunFerro;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ferro_interrupt_cli_test_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string Example(const std::string& path) { return std::string(FERRO_EXAMPLES_DIR) + "/" + path; }

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

long CountLines(const fs::path& p) {
  const std::string text = ReadFile(p);
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

/* Every line of a CSV file ends with a newline and has the header's number of fields. */
void ExpectCompleteCsv(const fs::path& p) {
  const std::string text = ReadFile(p);
  ASSERT_FALSE(text.empty()) << p;
  EXPECT_EQ(text.back(), '\n') << p << " ends inside a line";
  std::istringstream in(text);
  std::string line;
  long fields = -1, lines = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const long n = 1 + static_cast<long>(std::count(line.begin(), line.end(), ','));
    if (fields < 0) fields = n;
    EXPECT_EQ(n, fields) << p << " line " << lines + 1 << ": " << line;
    ++lines;
  }
  EXPECT_GE(lines, 2) << p << ": a header and at least one row";
}

/* Starts `ferro args…`, waits until `progress_file` has more than `lines` lines (the run is under
   way), sends `signal` and returns the exit status. */
int InterruptRun(const std::vector<std::string>& args, const fs::path& progress_file, long lines, int signal) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string ferro = ferro::test::Ferro();
    argv.push_back(const_cast<char*>(ferro.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (std::freopen("/dev/null", "w", stdout) == nullptr) _exit(127);
    execv(ferro.c_str(), argv.data());
    _exit(127);
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  while (std::chrono::steady_clock::now() < give_up) {
    std::error_code ec;
    if (fs::exists(progress_file, ec) && CountLines(progress_file) > lines) break;
    if (waitpid(pid, &status, WNOHANG) == pid) return -1;  // ended before it could be interrupted
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, signal);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (waitpid(pid, &status, WNOHANG) != pid) {
    if (std::chrono::steady_clock::now() > deadline) {  // it did not stop: a failure, not a stuck test
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -3;
}

nlohmann::json Summary(const fs::path& dir) { return nlohmann::json::parse(ReadFile(dir / "summary.json")); }

TEST(Interrupt, TrackDynamicStopsOnSigintWithCompleteFiles) {
  const fs::path out = TempDir("track_dynamic");
  const int code = InterruptRun({"track-dynamic", Example("track-dynamics/track-literature-damping.yaml"), "--out",
                                 out.string(), "--no-plots", "--no-progress"},
                                out / "history.csv", 20, SIGINT);
  EXPECT_EQ(code, 130);
  ExpectCompleteCsv(out / "history.csv");
  const nlohmann::json j = Summary(out);
  EXPECT_EQ(j.at("completed"), false);
  const double t = j.at("t_end");
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 0.4);  // the file's duration
  EXPECT_LT(j.at("steps").get<long>(), 4000);
  EXPECT_NE(j.at("failure").get<std::string>().find("SIGINT"), std::string::npos);
  // The last row is the state reached.
  const std::string text = ReadFile(out / "history.csv");
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), t, 1e-9) << last;
}

TEST(Interrupt, TrackDynamicNormalEndIsCompleted) {
  const fs::path out = TempDir("track_dynamic_full");
  const auto r = RunFerro("track-dynamic " + Example("track-dynamics/track-literature-damping.yaml") + " --out " +
                          out.string() + " --no-plots --no-progress --set dynamic_analysis.duration=0.002");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Summary(out);
  EXPECT_EQ(j.at("completed"), true);
  EXPECT_NEAR(j.at("t_end").get<double>(), 0.002, 1e-12);
  EXPECT_FALSE(j.contains("failure"));
}

TEST(Interrupt, MbsStopsOnSigtermWithCompleteFiles) {
  const fs::path out = TempDir("mbs");
  const int code = InterruptRun({"mbs", Example("mbs-pendulum/pendulum.yaml"), "--out", out.string(), "--no-plots",
                                 "--set", "simulation.t_end=100000"},
                                out / "bodies.csv", 200, SIGTERM);
  EXPECT_EQ(code, 143);
  for (const char* f : {"bodies.csv", "forces.csv", "joints.csv", "energy.csv"}) ExpectCompleteCsv(out / f);
  const nlohmann::json j = Summary(out);
  EXPECT_EQ(j.at("completed"), false);
  EXPECT_GT(j.at("t_end").get<double>(), 0.0);
  EXPECT_LT(j.at("t_end").get<double>(), 100000.0);
  EXPECT_NE(j.at("failure").get<std::string>().find("SIGTERM"), std::string::npos);
}

TEST(Interrupt, MbsNormalEndIsCompleted) {
  const fs::path out = TempDir("mbs_full");
  const auto r = RunFerro("mbs " + Example("mbs-pendulum/pendulum.yaml") + " --out " + out.string() +
                          " --no-plots --set simulation.t_end=0.1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Summary(out);
  EXPECT_EQ(j.at("completed"), true);
  EXPECT_NEAR(j.at("t_end").get<double>(), 0.1, 1e-9);
}

TEST(Interrupt, CoupledRunStopsOnSigintWithCompleteFiles) {
  const fs::path out = TempDir("run");
  const int code = InterruptRun({"run", Example("manchester-vehicle1/run.yaml"), "--out", out.string(), "--track",
                                 "rigid", "--no-plots", "--quiet"},
                                out / "rigid" / "wheelsets.csv", 50, SIGINT);
  EXPECT_EQ(code, 130);
  for (const char* f : {"wheelsets.csv", "wheels.csv", "axles.csv", "carbody.csv", "rails.csv"})
    ExpectCompleteCsv(out / "rigid" / f);
  const nlohmann::json j = Summary(out / "rigid");
  EXPECT_EQ(j.at("completed"), false);
  EXPECT_GT(j.at("t_end").get<double>(), 0.0);
  EXPECT_LT(j.at("t_end").get<double>(), 18.0);
  EXPECT_NE(j.at("failure").get<std::string>().find("interrupted by SIGINT"), std::string::npos);
}

/* A short rigid-track run of the Manchester example into `out`. */
ferro::test::RunResult ShortRigidRun(const fs::path& out, const std::string& more = "") {
  return RunFerro("run " + Example("manchester-vehicle1/run.yaml") + " --out " + out.string() +
                  " --track rigid --no-plots --quiet --set run.duration=0.2 --set run.skip_time=0 " + more);
}

TEST(OutputFolder, RigidRunAfterFlexibleRunIsRefusedWithoutForce) {
  const fs::path out = TempDir("folder");
  fs::create_directories(out / "flexible");
  std::ofstream(out / "flexible" / "summary.json") << "{\"track\": \"flexible\"}\n";
  std::ofstream(out / "fig18_flexible_vs_rigid.png") << "old plot";
  const auto refused = ShortRigidRun(out);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("flexible-track results of an earlier run"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
  EXPECT_TRUE(fs::exists(out / "flexible" / "summary.json"));  // nothing removed
  EXPECT_FALSE(fs::exists(out / "rigid"));

  const auto forced = ShortRigidRun(out, "--force");
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_FALSE(fs::exists(out / "flexible"));                     // nothing stale left to plot
  EXPECT_FALSE(fs::exists(out / "fig18_flexible_vs_rigid.png"));  // nor its old plots
  EXPECT_EQ(Summary(out / "rigid").at("completed"), true);
}

TEST(OutputFolder, RerunIntoItsOwnFolderNeedsNoForceAndKeepsOtherFiles) {
  const fs::path out = TempDir("rerun");
  ASSERT_EQ(ShortRigidRun(out).exit_code, 0);
  std::ofstream(out / "rigid" / "vehicle" / "stale.vtk") << "from the first run";
  std::ofstream(out / "notes.txt") << "the user's";
  const auto again = ShortRigidRun(out);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(fs::exists(out / "rigid" / "vehicle" / "stale.vtk"));  // the run's own folder is rewritten
  EXPECT_TRUE(fs::exists(out / "notes.txt"));                         // what it does not write stays
}

TEST(OutputFolder, AFolderOfTheRunsNameWithoutResultsIsNotTouched) {
  const fs::path out = TempDir("foreign");
  fs::create_directories(out / "rigid");
  std::ofstream(out / "rigid" / "my_data.txt") << "not a run's";
  const auto r = ShortRigidRun(out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds no run results"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "rigid" / "my_data.txt"));
}

/* A study (critical-speed, stability-diagram) interrupted once its CSV file has more than `rows`
   runs: exit 130, every CSV line complete, its JSON "completed": false with the failure, and no
   plot made. */
void ExpectStudyStopsOnSigint(const std::string& command, const std::string& name, long rows) {
  const fs::path out = TempDir(name);
  // Runs of 1.5 s, so that the first rows come soon.
  const int code = InterruptRun({command, Example("manchester-vehicle1/run.yaml"), "--out", out.string(), "--track",
                                 "rigid", "--quiet", "--set", name + ".duration=1.5"},
                                out / (name + ".csv"), rows, SIGINT);
  EXPECT_EQ(code, 130);
  ExpectCompleteCsv(out / (name + ".csv"));
  const nlohmann::json j = nlohmann::json::parse(ReadFile(out / (name + ".json")));
  EXPECT_EQ(j.at("completed"), false);
  EXPECT_NE(j.at("failure").get<std::string>().find("interrupted by SIGINT"), std::string::npos) << j.dump(2);
  EXPECT_FALSE(j.contains("rigid")) << "an interrupted search has no result";
  EXPECT_FALSE(fs::exists(out / (name + ".png")));
}

TEST(Interrupt, CriticalSpeedSearchStopsOnSigintKeepingItsFinishedRuns) {
  ExpectStudyStopsOnSigint("critical-speed", "critical_speed", 2);
}

TEST(Interrupt, StabilityDiagramStopsOnSigintKeepingItsFinishedRuns) {
  ExpectStudyStopsOnSigint("stability-diagram", "stability_diagram", 2);
}

/* Every file under `dir`, relative to it. */
std::vector<std::string> FilesUnder(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir).string());
  std::sort(files.begin(), files.end());
  return files;
}

/* summary.json without what depends on the wall clock. */
nlohmann::json SummaryWithoutWallTime(const fs::path& dir) {
  nlohmann::json j = Summary(dir);
  j.erase("wall_seconds");
  j.erase("real_time_factor");
  return j;
}

/* The run of `args` (into `full`), the same interrupted by SIGINT once `progress` (relative to the
   folder) has more than `lines` lines and then continued with --resume (into `resumed`): the two
   folders must hold the same files with the same bytes, but for summary.json's wall time. */
void ExpectResumedRunEqualsUninterrupted(const std::string& name, const std::vector<std::string>& args,
                                         const std::string& label, const std::string& progress, long lines) {
  const fs::path full = TempDir(name + "_full"), resumed = TempDir(name + "_resumed");
  std::string command = "run";
  for (const std::string& a : args) command += " " + a;
  const auto uninterrupted = RunFerro(command + " --out " + full.string());
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.output;
  EXPECT_FALSE(fs::exists(full / label / "checkpoint.cbor"));  // removed at the end

  std::vector<std::string> interrupted_args = {"run"};
  interrupted_args.insert(interrupted_args.end(), args.begin(), args.end());
  interrupted_args.insert(interrupted_args.end(), {"--out", resumed.string()});
  ASSERT_EQ(InterruptRun(interrupted_args, resumed / label / progress, lines, SIGINT), 130);
  const nlohmann::json stopped = Summary(resumed / label);
  ASSERT_EQ(stopped.at("completed"), false);
  ASSERT_TRUE(fs::exists(resumed / label / "checkpoint.cbor"));
  std::printf("  interrupted at t = %.3f s\n", stopped.at("t_end").get<double>());

  const auto continued = RunFerro(command + " --out " + resumed.string() + " --resume");
  ASSERT_EQ(continued.exit_code, 0) << continued.output;
  EXPECT_NE(continued.output.find("completed at t"), std::string::npos) << continued.output;
  const std::vector<std::string> files = FilesUnder(full);
  EXPECT_EQ(FilesUnder(resumed), files);
  for (const std::string& f : files) {
    if (fs::path(f).filename() == "summary.json") continue;
    EXPECT_TRUE(ReadFile(full / f) == ReadFile(resumed / f)) << f << " differs from the uninterrupted run's";
  }
  EXPECT_EQ(SummaryWithoutWallTime(resumed / label), SummaryWithoutWallTime(full / label));
}

TEST(Resume, RigidRunInterruptedAndResumedWritesTheUninterruptedRunsFiles) {
  // 1 ms rows: interrupted after 2.5 s of the 6 s, past the checkpoints at 1 and 2 s.
  ExpectResumedRunEqualsUninterrupted("rigid",
                                      {Example("manchester-vehicle1/run.yaml"), "--track", "rigid", "--no-plots",
                                       "--quiet", "--set", "run.duration=6", "--set", "run.checkpoint_every=1"},
                                      "rigid", "wheelsets.csv", 2500);
}

TEST(Resume, FlexibleRunWithTrackVtkInterruptedAndResumedWritesTheUninterruptedRunsFiles) {
  // The FE track (travelling window) and its VTK series as well: 1 ms rows, interrupted past the
  // checkpoint at 0.1 s of the 0.25 s.
  ExpectResumedRunEqualsUninterrupted("flexible",
                                      {Example("manchester-vehicle1/run.yaml"), "--track", "flexible", "--no-plots",
                                       "--quiet", "--set", "run.duration=0.25", "--set", "run.skip_time=0", "--set",
                                       "run.checkpoint_every=0.1", "--set", "run.vtk_every=50"},
                                      "flexible", "wheelsets.csv", 150);
}

TEST(Resume, AnotherRunsFolderOrSettingsAreRefused) {
  const fs::path out = TempDir("resume_refused");
  // Nothing to resume.
  const auto empty = ShortRigidRun(out, "--resume");
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
  EXPECT_NE(empty.output.find("holds no run to resume"), std::string::npos) << empty.output;
  // A completed run is kept as it is; other settings are another run.
  ASSERT_EQ(ShortRigidRun(out).exit_code, 0);
  const std::string wheelsets = ReadFile(out / "rigid" / "wheelsets.csv");
  const auto again = ShortRigidRun(out, "--resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadFile(out / "rigid" / "wheelsets.csv"), wheelsets);
  const auto other = ShortRigidRun(out, "--resume --set run.speed_kmh=100");
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("resolved-run.yaml differs"), std::string::npos) << other.output;
}

TEST(Resume, AnInterruptedRunWithADamagedCheckpointIsRefusedNamingTheFile) {
  const fs::path out = TempDir("resume_damaged");
  ASSERT_EQ(InterruptRun({"run", Example("manchester-vehicle1/run.yaml"), "--out", out.string(), "--track", "rigid",
                          "--no-plots", "--quiet", "--set", "run.checkpoint_every=0.5"},
                         out / "rigid" / "wheelsets.csv", 1500, SIGINT),
            130);
  const fs::path checkpoint = out / "rigid" / "checkpoint.cbor";
  ASSERT_TRUE(fs::exists(checkpoint));
  std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << "not cbor";
  const auto r = RunFerro("run " + Example("manchester-vehicle1/run.yaml") + " --out " + out.string() +
                          " --track rigid --no-plots --quiet --set run.checkpoint_every=0.5 --resume");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(checkpoint.string() + ": error: not a readable checkpoint"), std::string::npos) << r.output;
}

}  // namespace
