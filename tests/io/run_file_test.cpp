// The run file (io/run_file.h): the shipped demonstration's values, the conversions of its
// file units, the problems a user makes, overrides into the files a run names, and problems
// found after reading (a wheelset that is not a body) cited at the line of their key.

#include "io/run_file.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace ferro::io {
namespace {

const std::string kExamples = std::string(FERRO_SOURCE_DIR) + "/examples";

/* A run file beside the Manchester vehicle's files, so that its relative file names resolve. */
RunFileSpec Parse(const std::string& yaml, Diagnostics* d, const std::vector<schema::Override>& overrides = {}) {
  return ParseRunFile(yaml, "test-run.yaml", kExamples + "/manchester-vehicle1", overrides, d);
}

const char* kMinimal =
    "vehicle: {model: vehicle.yaml, wheelsets: [bogie_front.wheelset_front]}\n"
    "contact: contact.yaml\n"
    "track: {model: ../track-validation/track.yaml}\n"
    "run: {speed_kmh: 90, duration: 2, start_s: 30}\n";

TEST(RunFile, ShippedDemonstrationReadsWithItsValuesInSi) {
  Diagnostics d;
  const RunFileSpec spec = LoadRunFile(kExamples + "/alfa-pendular/run.yaml", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_EQ(spec.run.speed, 90.0 / 3.6);
  EXPECT_EQ(spec.run.vehicle.wheelsets.size(), 4u);
  EXPECT_EQ(spec.run.rail_axis_depth, 1e-3 * 91.05);
  EXPECT_EQ(spec.run.initial_lateral_offset, 2e-3);
  EXPECT_TRUE(spec.run.rail_body.enabled);
  EXPECT_EQ(spec.critical_speed.to, 500.0 / 3.6);
  EXPECT_TRUE(std::filesystem::path(spec.run.track_file).is_absolute());
}

TEST(RunFile, MinimalFileTakesTheDocumentedDefaults) {
  Diagnostics d;
  const RunFileSpec spec = Parse(kMinimal, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const cosim::RunSpec defaults;
  EXPECT_EQ(spec.run.tracks, defaults.tracks);
  EXPECT_EQ(spec.run.window_length, defaults.window_length);
  EXPECT_EQ(spec.run.track_time_step, defaults.track_time_step);
  EXPECT_EQ(spec.run.rail_body.mass, defaults.rail_body.mass);
  EXPECT_FALSE(spec.run.vehicle_bdf);
}

TEST(RunFile, RailBodyNoneAndRunOnAsOneWord) {
  Diagnostics d;
  const RunFileSpec spec = Parse(kMinimal, &d, {{"track.rail_body", "none"}, {"track.run_on", "rigid"}});
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_FALSE(spec.run.rail_body.enabled);
  EXPECT_EQ(spec.run.tracks, std::vector<cosim::TrackFlexibility>{cosim::TrackFlexibility::kRigid});
  EXPECT_NE(FormatResolvedRun(spec).find("  rail_body: none\n"), std::string::npos);
}

TEST(RunFile, ProblemsAreAllReportedAtTheirLines) {
  Diagnostics d;
  Parse(
      "vehicle: {model: no-such.yaml, wheelsets: []}\n"
      "contact: contact.yaml\n"
      "track: {model: ../track-validation/track.yaml, extent: partial}\n"
      "run: {speed_kmh: 90, duration: 2, start_s: 30, skip_time: 5, duratoin: 3}\n",
      &d);
  const std::string all = d.Format();
  EXPECT_EQ(d.error_count(), 5) << all;
  EXPECT_NE(all.find("test-run.yaml:1:18: error: vehicle.model: expected an existing file, got 'no-such.yaml'"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("vehicle.wheelsets: expected a list of 1 to"), std::string::npos) << all;
  EXPECT_NE(all.find("test-run.yaml:3:56: error: track.extent: expected one of {window, whole}, got 'partial'"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("run.skip_time: expected a skip time below the duration 2 s, got 5 s"), std::string::npos) << all;
  EXPECT_NE(all.find("unknown key 'duratoin' (did you mean 'duration'?)"), std::string::npos) << all;
}

TEST(RunFile, OverridesIntoTheNamedFilesAreHandedOnToThem) {
  Diagnostics d;
  const RunFileSpec spec = Parse(kMinimal, &d,
                                 {{"contact.contact.friction", "0.2"},
                                  {"track.model.rail_types.UIC60.E", "2e11"},
                                  {"vehicle.model.gravity", "[0, 0, -9.8]"},
                                  {"run.speed_kmh", "120"}});
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_EQ(spec.run.speed, 120.0 / 3.6);
  ASSERT_EQ(spec.contact_overrides.size(), 1u);
  EXPECT_EQ(spec.contact_overrides[0].key_path, "contact.friction");
  ASSERT_EQ(spec.track_overrides.size(), 1u);
  EXPECT_EQ(spec.track_overrides[0].key_path, "rail_types.UIC60.E");
  ASSERT_EQ(spec.vehicle_overrides.size(), 1u);
  EXPECT_EQ(spec.vehicle_overrides[0].key_path, "gravity");
}

TEST(RunFile, AWheelsetThatIsNotABodyIsCitedAtItsLine) {
  Diagnostics d;
  const RunFileSpec spec = Parse(
      "vehicle:\n  model: vehicle.yaml\n  wheelsets: [bogie_front.wheelset_front, nope]\n"
      "contact: contact.yaml\ntrack: {model: ../track-validation/track.yaml, run_on: rigid}\n"
      "run: {speed_kmh: 90, duration: 2, start_s: 30}\n",
      &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  BuildCoupledModel(spec, &d);
  EXPECT_NE(d.Format().find("test-run.yaml:3:43: error: vehicle.wheelsets[1]: expected a body of"), std::string::npos)
      << d.Format();
}

TEST(RunFile, ABogieFrameThatIsNotABodyIsCitedAtItsLine) {
  Diagnostics d;
  const RunFileSpec spec = Parse(
      "vehicle:\n  model: vehicle.yaml\n  wheelsets: [bogie_front.wheelset_front]\n"
      "  bogie_frames: [bogie_front.frame, bogie_rear.fram]\n"
      "contact: contact.yaml\ntrack: {model: ../track-validation/track.yaml, run_on: rigid}\n"
      "run: {speed_kmh: 90, duration: 2, start_s: 30}\n",
      &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  BuildCoupledModel(spec, &d);
  EXPECT_NE(d.Format().find("test-run.yaml:4:37: error: vehicle.bogie_frames[1]: expected a body of"),
            std::string::npos)
      << d.Format();
  EXPECT_NE(d.Format().find("did you mean 'bogie_rear.frame'?"), std::string::npos) << d.Format();
}

TEST(RunFile, AFloorHeightOutOfRangeIsCitedAtItsLine) {
  Diagnostics d;
  Parse(
      "vehicle:\n  model: vehicle.yaml\n  wheelsets: [bogie_front.wheelset_front]\n  floor_height: -1\n"
      "contact: contact.yaml\ntrack: {model: ../track-validation/track.yaml, run_on: rigid}\n"
      "run: {speed_kmh: 90, duration: 2, start_s: 30}\n",
      &d);
  EXPECT_NE(d.Format().find("test-run.yaml:4:17: error: vehicle.floor_height:"), std::string::npos) << d.Format();
}

TEST(RunFile, EchoReadsBackAsTheSameRun) {
  Diagnostics d;
  const RunFileSpec first = LoadRunFile(kExamples + "/manchester-vehicle1/run.yaml", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const std::string echo = FormatResolvedRun(first);
  const RunFileSpec second = ParseRunFile(echo, "echo.yaml", "", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format() << echo;
  EXPECT_EQ(FormatResolvedRun(second), echo);
  EXPECT_EQ(second.run.speed, first.run.speed);
  EXPECT_EQ(second.run.rail_axis_depth, first.run.rail_axis_depth);
}

}  // namespace
}  // namespace ferro::io
