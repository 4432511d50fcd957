/// @file Tests of the track-dynamics sections of the model file (dynamic_analysis, modes,
/// receptance; io/track_model_file.h): defaults, the resolved echo round-trip, --set overrides,
/// and every error path with its message text and line (docs/style.md §6, "Bad input").

#include <gtest/gtest.h>

#include "small_track_model.h"

#include <string>
#include <vector>

#include "io/track_model_file.h"
#include "track/track_model.h"

namespace ferro::io {
namespace {

/* The static model of tests/io/track_model_file_test.cpp (lines 1-36), then the dynamic part
   from line 37 on. Keep every line where it is: the error tests cite them. */
constexpr const char* kStatic = testing::kSmallTrackModel;

constexpr const char* kDynamic = R"(dynamic_analysis:
  duration: 0.05
  speed_kmh: 90
  integrator: {scheme: newmark, time_step: 1.0e-4, beta: 0.25, gamma: 0.5}
  moving_loads:
    - {name: wl, rail: left, s0: 3.0, force: [0, 0, -1.0e5]}
    - {name: wr, rail: right, s0: 3.0, force: [0, 0, -1.0e5]}
  outputs:
    vtk_every: 10
    points:
      - {name: p, rail: left, s: 6.0}
    sleepers:
      - {name: s, s: 6.0}
modes: {num_modes: 5}
receptance: {f_min_hz: 10, f_max_hz: 1000, num_frequencies: 50, rail: right, s: 6.0}
)";

std::string Model() { return std::string(kStatic) + kDynamic; }

using testing::Edit;

std::vector<std::string> Errors(const std::string& yaml, const std::vector<schema::Override>& overrides = {}) {
  Diagnostics d;
  ParseTrackModel(yaml, "test.yaml", ".", overrides, &d);
  return testing::Errors(d);
}

std::vector<std::string> Warnings(const std::string& yaml, const std::vector<schema::Override>& overrides = {}) {
  Diagnostics d;
  ParseTrackModel(yaml, "test.yaml", ".", overrides, &d);
  return testing::Warnings(d);
}

void ExpectOnlyError(const std::string& yaml, const std::string& expected,
                     const std::vector<schema::Override>& o = {}) {
  const auto errors = Errors(yaml, o);
  ASSERT_EQ(errors.size(), 1u) << (errors.empty() ? std::string("no error") : errors[0] + "\n" + errors.back());
  EXPECT_EQ(errors[0], expected);
}

int LineOfDynamic(const std::string& prefix) {
  // kStatic's lines, then kDynamic's.
  int n = 0;
  for (char c : std::string(kStatic)) n += c == '\n';
  const std::string d = kDynamic;
  size_t pos = 0;
  int line = n + 1;
  while (pos < d.size()) {
    const size_t e = d.find('\n', pos);
    if (d.compare(pos, prefix.size(), prefix) == 0) return line;
    pos = e + 1;
    ++line;
  }
  return -1;
}

TEST(TrackDynamicsModelFile, ParsesTheDynamicSectionsWithUnitsConverted) {
  Diagnostics d;
  const track::TrackSpec spec = ParseTrackModel(Model(), "test.yaml", ".", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const auto& dyn = spec.dynamic_analysis;
  EXPECT_TRUE(dyn.present);
  EXPECT_EQ(dyn.duration, 0.05);
  EXPECT_DOUBLE_EQ(dyn.speed, 25.0);  // 90 km/h
  EXPECT_EQ(dyn.integrator.scheme, track::IntegrationScheme::kNewmark);
  EXPECT_EQ(dyn.integrator.time_step, 1e-4);
  ASSERT_EQ(dyn.moving_loads.size(), 2u);
  EXPECT_EQ(dyn.moving_loads[1].name, "wr");
  EXPECT_EQ(dyn.moving_loads[1].rail, track::RailSide::kRight);
  EXPECT_EQ(dyn.moving_loads[1].force_T, Vec3(0, 0, -1e5));
  EXPECT_EQ(dyn.moving_loads[0].where.line, LineOfDynamic("    - {name: wl"));
  EXPECT_EQ(dyn.vtk_every, 10);
  EXPECT_EQ(dyn.output_every, 1);
  ASSERT_EQ(dyn.output_points.size(), 1u);
  ASSERT_EQ(dyn.output_sleepers.size(), 1u);
  EXPECT_EQ(dyn.initial_state, track::InitialState::kStaticGravityAndLoads);
  EXPECT_TRUE(spec.modes.present);
  EXPECT_EQ(spec.modes.num_modes, 5);
  EXPECT_TRUE(spec.receptance.present);
  EXPECT_EQ(spec.receptance.rail, track::RailSide::kRight);
  EXPECT_EQ(spec.receptance.s, 6.0);
}

TEST(TrackDynamicsModelFile, MassMatrixDefaultsToConsistentAndLumpedGivesADiagonalM) {
  Diagnostics d;
  const track::TrackSpec a = ParseTrackModel(Model(), "test.yaml", ".", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_EQ(a.dynamic_analysis.mass_matrix, track::MassMatrixChoice::kConsistent);
  const track::TrackSpec b = ParseTrackModel(Edit(Model(), "  speed_kmh: 90", "  speed_kmh: 90\n  mass_matrix: lumped"),
                                             "test.yaml", ".", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  ASSERT_EQ(b.dynamic_analysis.mass_matrix, track::MassMatrixChoice::kLumped);
  EXPECT_NE(FormatResolvedTrackModel(b).find("  mass_matrix: lumped\n"), std::string::npos);
  // The option reaches the assembly: M is diagonal, with the same total translational mass.
  const auto ma = track::TrackModel::Build(a, &d);
  const auto mb = track::TrackModel::Build(b, &d);
  ASSERT_TRUE(ma && mb) << d.Format();
  const SparseMat& Ma = ma->system().M;
  const SparseMat& Mb = mb->system().M;
  double off_diagonal = 0.0, total_a = 0.0, total_b = 0.0;
  for (int j = 0; j < Mb.outerSize(); ++j)
    for (SparseMat::InnerIterator it(Mb, j); it; ++it)
      if (it.row() != it.col()) off_diagonal = std::max(off_diagonal, std::abs(it.value()));
  VecX ones_z = VecX::Zero(Ma.rows());
  for (int k = 2; k < ones_z.size(); k += 6) ones_z[k] = 1.0;
  total_a = ones_z.dot(Ma * ones_z);
  total_b = ones_z.dot(Mb * ones_z);
  EXPECT_EQ(off_diagonal, 0.0);
  EXPECT_GT(total_b, 0.0);
  EXPECT_NEAR(total_b, total_a, 1e-12 * total_a);
  EXPECT_GT((Ma - Mb).norm(), 1e-6 * Ma.norm());
}

TEST(TrackDynamicsModelFileErrors, BadMassMatrixWithHint) {
  const auto errors = Errors(Edit(Model(), "  speed_kmh: 90", "  speed_kmh: 90\n  mass_matrix: lumpd"));
  ASSERT_GE(errors.size(), 1u);
  EXPECT_NE(errors[0].find("error: dynamic_analysis.mass_matrix: expected one of {consistent, lumped}, got 'lumpd'"),
            std::string::npos)
      << errors[0];
}

TEST(TrackDynamicsModelFile, AbsentSectionsAreNotPresentAndNotEchoed) {
  Diagnostics d;
  const track::TrackSpec spec = ParseTrackModel(kStatic, "test.yaml", ".", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_FALSE(spec.dynamic_analysis.present);
  EXPECT_FALSE(spec.modes.present);
  const std::string echo = FormatResolvedTrackModel(spec);
  EXPECT_EQ(echo.find("dynamic_analysis"), std::string::npos);
  EXPECT_EQ(echo.find("receptance"), std::string::npos);
}

TEST(TrackDynamicsModelFile, ResolvedEchoRoundTrips) {
  Diagnostics d;
  const track::TrackSpec a = ParseTrackModel(Model(), "test.yaml", ".", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const std::string echo = FormatResolvedTrackModel(a);
  Diagnostics d2;
  const track::TrackSpec b = ParseTrackModel(echo, "echo.yaml", ".", {}, &d2);
  ASSERT_FALSE(d2.has_errors()) << d2.Format() << "\n" << echo;
  EXPECT_EQ(FormatResolvedTrackModel(b), echo);
  EXPECT_EQ(b.dynamic_analysis.speed, a.dynamic_analysis.speed);
  EXPECT_EQ(b.dynamic_analysis.integrator.tol_displacement, a.dynamic_analysis.integrator.tol_displacement);
}

TEST(TrackDynamicsModelFile, SetSchemeWarnsAboutTheLeftoverNewmarkKeys) {
  // Switching the scheme from the command line while the file sets beta and gamma: no error (the
  // user cannot remove keys with --set), but both are reported as ignored, at their line.
  const std::vector<schema::Override> o{{"dynamic_analysis.integrator.scheme", "generalized_alpha"}};
  EXPECT_TRUE(Errors(Model(), o).empty());
  const auto warnings = Warnings(Model(), o);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "test.yaml:" + std::to_string(LineOfDynamic("  integrator:")) +
                             ":58: warning: dynamic_analysis.integrator.beta: ignored: not used by scheme "
                             "'generalized_alpha' (only by scheme 'newmark'); the scheme sets its own beta and gamma");
}

TEST(TrackDynamicsModelFile, SetOverrideOfSpeedAndTimeStep) {
  Diagnostics d;
  const track::TrackSpec spec =
      ParseTrackModel(Model(), "test.yaml", ".",
                      {{"dynamic_analysis.speed_kmh", "36"}, {"dynamic_analysis.integrator.time_step", "5e-5"}}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_DOUBLE_EQ(spec.dynamic_analysis.speed, 10.0);
  EXPECT_EQ(spec.dynamic_analysis.integrator.time_step, 5e-5);
}

TEST(TrackDynamicsModelFileErrors, UnknownKeyWithHint) {
  const int line = LineOfDynamic("  speed_kmh");
  ExpectOnlyError(Edit(Model(), "  speed_kmh: 90", "  speed_kph: 90"),
                  "test.yaml:" + std::to_string(line) +
                      ":3: error: dynamic_analysis: unknown key 'speed_kph' (did you mean 'speed_kmh'?)");
}

TEST(TrackDynamicsModelFileErrors, BadSchemeWithHint) {
  const int line = LineOfDynamic("  integrator:");
  const auto errors = Errors(Edit(Model(), "scheme: newmark", "scheme: newmrk"));
  ASSERT_GE(errors.size(), 1u);
  EXPECT_EQ(errors[0], "test.yaml:" + std::to_string(line) +
                           ":24: error: dynamic_analysis.integrator.scheme: expected one of {newmark, hht, "
                           "generalized_alpha}, got 'newmrk'; hint: did you mean 'newmark'?");
}

TEST(TrackDynamicsModelFileErrors, BetaOutOfRange) {
  const int line = LineOfDynamic("  integrator:");
  const auto errors = Errors(Edit(Model(), "beta: 0.25", "beta: 0.7"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("test.yaml:" + std::to_string(line) + ":", 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find("dynamic_analysis.integrator.beta: expected a Newmark β within (0, 0.5], got '0.7'"),
            std::string::npos)
      << errors[0];
}

TEST(TrackDynamicsModelFileErrors, KeyOfAnotherSchemeIsAWarning) {
  const std::string m = Edit(Model(), "scheme: newmark, time_step: 1.0e-4, beta: 0.25, gamma: 0.5",
                             "scheme: hht, time_step: 1.0e-4, beta: 0.25");
  EXPECT_TRUE(Errors(m).empty());
  const auto warnings = Warnings(m);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("dynamic_analysis.integrator.beta: ignored: not used by scheme 'hht'"), std::string::npos)
      << warnings[0];
}

TEST(TrackDynamicsModelFileErrors, MovingLoadOffTheTrackCitesItsLine) {
  const int line = LineOfDynamic("    - {name: wr");
  const auto errors = Errors(Edit(Model(), "{name: wr, rail: right, s0: 3.0", "{name: wr, rail: right, s0: 13.0"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "test.yaml:" + std::to_string(line) +
                           ":35: error: dynamic_analysis.moving_loads[1].s0: off the track; expected a number in "
                           "[0, 12] in m (the track length), got 13");
}

TEST(TrackDynamicsModelFileErrors, MissingForceAndDuplicateName) {
  const auto errors = Errors(
      Edit(Model(), "{name: wr, rail: right, s0: 3.0, force: [0, 0, -1.0e5]}", "{name: wl, rail: right, s0: 3.0}"));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("duplicate load name"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("missing required key 'force'"), std::string::npos) << errors[1];
}

TEST(TrackDynamicsModelFileErrors, NegativeDurationAndBadRail) {
  const auto errors =
      Errors(Edit(Edit(Model(), "duration: 0.05", "duration: -1"), "{name: p, rail: left", "{name: p, rail: middle"));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("dynamic_analysis.duration: expected a duration in s > 0, got '-1'"), std::string::npos)
      << errors[0];
  EXPECT_NE(errors[1].find("dynamic_analysis.outputs.points[0].rail: expected one of {left, right}, got 'middle'"),
            std::string::npos)
      << errors[1];
}

TEST(TrackDynamicsModelFileErrors, ReceptanceRangeInverted) {
  const int line = LineOfDynamic("receptance:");
  ExpectOnlyError(Edit(Model(), "f_max_hz: 1000", "f_max_hz: 5"),
                  "test.yaml:" + std::to_string(line) +
                      ":38: error: receptance.f_max_hz: expected a number > f_min_hz = 10 Hz, got 5");
}

TEST(TrackDynamicsModelFileErrors, ModesNeedAPositiveCount) {
  const int line = LineOfDynamic("modes:");
  ExpectOnlyError(Edit(Model(), "num_modes: 5", "num_modes: 0"),
                  "test.yaml:" + std::to_string(line) +
                      ":20: error: modes.num_modes: expected an integer within [1, 1000], got '0'");
}

TEST(TrackDynamicsModelFileErrors, UnknownKeyFromSetIsAnError) {
  const auto errors = Errors(Model(), {{"dynamic_analysis.integrator.time_stpe", "1e-5"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("unknown key 'time_stpe' (did you mean 'time_step'?)"), std::string::npos) << errors[0];
}

}  // namespace
}  // namespace ferro::io
