/// @file Tests of the input-problem collection (common/diagnostics.h): counting, formatting, and
/// the stage-by-stage reporting that prints each item once.

#include "common/diagnostics.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace ferro {
namespace {

TEST(Diagnostics, FormatsFileLineColumnKeyAndMessage) {
  Diagnostics d;
  d.Error({"run.yaml", 12, 3}, "run.speed_kmh", "expected a number in (0, 600] km/h, got -5");
  d.Warning({"track.yaml", 4, 7}, "sleeper_spacing", "0.9 m is accepted but unusual");
  EXPECT_TRUE(d.has_errors());
  EXPECT_EQ(d.error_count(), 1);
  EXPECT_EQ(d.items()[0].Format(), "run.yaml:12:3: error: run.speed_kmh: expected a number in (0, 600] km/h, got -5");
  EXPECT_NE(d.items()[1].Format().find("track.yaml:4:7: warning: sleeper_spacing"), std::string::npos);
  EXPECT_THROW(d.ThrowIfErrors(), InputError);
}

TEST(Diagnostics, EachStageTakesOnlyWhatWasRecordedSinceTheLastReport) {
  Diagnostics d;
  d.Warning({"run.yaml", 1, 1}, "a", "first stage");
  const std::vector<Diagnostic> read = d.TakeUnreported();
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].key_path, "a");
  EXPECT_TRUE(d.TakeUnreported().empty());  // nothing new: the read stage's warning is not repeated
  d.Warning({"run.yaml", 2, 1}, "b", "second stage");
  d.Error({"run.yaml", 3, 1}, "c", "second stage");
  const std::vector<Diagnostic> build = d.TakeUnreported();
  ASSERT_EQ(build.size(), 2u);
  EXPECT_EQ(build[0].key_path, "b");
  EXPECT_EQ(build[1].key_path, "c");
  EXPECT_EQ(d.items().size(), 3u);  // the collection itself keeps everything
}

}  // namespace
}  // namespace ferro
