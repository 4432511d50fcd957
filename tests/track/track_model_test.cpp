// Tests of the track preprocessor and the static analysis: mesh topology from the tables,
// global equilibrium, symmetry, and the error paths that need the mesh.

#include "track/track_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "fem/spring_element.h"
#include "paper_validation_spec.h"
#include "track/static_analysis.h"

namespace ferro::track {
namespace {

using testing::MakePaperValidationSpec;

TrackModel BuildOrFail(const TrackSpec& spec) {
  Diagnostics diagnostics;
  auto model = TrackModel::Build(spec, &diagnostics);
  EXPECT_TRUE(model.has_value()) << diagnostics.Format();
  return std::move(*model);
}

TEST(TrackPreprocessor, MeshFollowsTheTablesOfThePaper) {
  const TrackModel model = BuildOrFail(MakePaperValidationSpec(60.0, 30.0));
  // 60 m at 0.6 m: 100 whole spacings, centred → sleepers at 0.3 .. 59.7 m (100 sleepers).
  ASSERT_EQ(model.sleepers().size(), 100u);
  EXPECT_NEAR(model.sleepers().front().s, 0.3, 1e-12);
  EXPECT_NEAR(model.sleepers().back().s, 59.7, 1e-9);
  // Rail: 6 elements of 0.1 m per bay (5 nodes between sleepers), 3 in each 0.3 m overhang.
  const auto& s = model.rail_node_s(RailSide::kLeft);
  ASSERT_EQ(s.size(), 601u);
  for (size_t k = 0; k + 1 < s.size(); ++k) EXPECT_NEAR(s[k + 1] - s[k], 0.1, 1e-9);
  // Sleeper: 4 nodes (ends and seats), 3 beams; 2 pads and 4 foundation springs each.
  EXPECT_EQ(model.sleepers().front().nodes.size(), 4u);
  EXPECT_EQ(model.mesh().beams.size(), 2u * 600u + 3u * 100u);
  EXPECT_EQ(model.mesh().springs.size(), 100u * (2u + 4u));
  // Seats under the rails; start 0.378 m outside the right rail, end 0.372 m outside the left.
  const auto& sl = model.sleepers()[50];
  const auto& p = model.mesh().node_p_W;
  EXPECT_NEAR(p[static_cast<size_t>(sl.nodes.front().value)].y(), -0.75 - 0.378, 1e-12);
  EXPECT_NEAR(p[static_cast<size_t>(sl.nodes.back().value)].y(), 0.75 + 0.372, 1e-12);
  EXPECT_NEAR(p[static_cast<size_t>(sl.seat_left.value)].y(), 0.75, 1e-12);
}

TEST(TrackPreprocessor, RefinementLevelSplitsEveryRailElement) {
  TrackSpec spec = MakePaperValidationSpec(6.0, 3.0);
  spec.track_types[0].refinement_level = 3;
  const TrackModel model = BuildOrFail(spec);
  const auto& s = model.rail_node_s(RailSide::kRight);
  for (size_t k = 0; k + 1 < s.size(); ++k) EXPECT_NEAR(s[k + 1] - s[k], 0.1 / 3.0, 1e-9);
}

TEST(TrackPreprocessor, IntermediateSleeperNodesGetFoundationSprings) {
  TrackSpec spec = MakePaperValidationSpec(6.0, 3.0);
  auto& g = spec.sleeper_geometries["A"];
  g.start_intermediate_nodes = 1;
  g.middle_intermediate_nodes = 4;
  g.end_intermediate_nodes = 1;
  const TrackModel model = BuildOrFail(spec);
  EXPECT_EQ(model.sleepers().front().nodes.size(), 4u + 6u);
  EXPECT_EQ(model.mesh().springs.size(), model.sleepers().size() * (2u + 10u));
}

// Global equilibrium: the foundation reactions balance the wheel loads and the self-weight
// (sum of all ground-spring forces = total applied vertical force), to round-off.
TEST(TrackStatic, FoundationReactionsBalanceTheLoadsAndTheWeight) {
  const TrackModel model = BuildOrFail(MakePaperValidationSpec(60.0, 30.0));
  const StaticSolution sol = SolveStatic(model);
  double reaction_z = 0.0;
  for (const auto& sp : model.mesh().springs) {
    if (!sp.n2.is_ground()) continue;
    Mat12 K, D;
    fem::CalcSpringMatrices(sp, &K, &D);
    Vec6 q = sol.u.segment<6>(6 * sp.n1.value);
    reaction_z += -(K.topLeftCorner<6, 6>() * q)[2];
  }
  double applied_z = 0.0;
  for (int n = 0; n < model.mesh().num_nodes(); ++n) applied_z += sol.f[6 * n + 2];
  EXPECT_LT(applied_z, -225e3);       // loads plus weight
  constexpr double kRoundOff = 1e-9;  // relative; the solve's residual is ~1e-14
  EXPECT_NEAR(reaction_z, -applied_z, kRoundOff * std::abs(applied_z));
  EXPECT_LT(sol.residual_norm, 1e-10);
}

// With gravity on, the "loads alone" response must equal a run without gravity (linearity).
TEST(TrackStatic, LoadsOnlyResponseEqualsTheRunWithoutGravity) {
  TrackSpec spec = MakePaperValidationSpec(60.0, 30.0);
  const StaticSolution with_gravity = SolveStatic(BuildOrFail(spec));
  spec.static_analysis.include_gravity = false;
  const StaticSolution without = SolveStatic(BuildOrFail(spec));
  ASSERT_TRUE(with_gravity.loads_only.has_value());
  EXPECT_FALSE(without.loads_only.has_value());
  constexpr double kRoundOff = 1e-10;  // relative; two solves with one factorisation
  const double peak = std::abs(without.max_down_rail_left.uz);
  EXPECT_NEAR(with_gravity.loads_only->max_down_rail_left.uz, without.max_down_rail_left.uz, kRoundOff * peak);
  EXPECT_NEAR(with_gravity.loads_only->loaded_points[1].displacement_W[2], without.loaded_points[1].displacement_W[2],
              kRoundOff * peak);
  EXPECT_LT(with_gravity.max_down_rail_left.uz, without.max_down_rail_left.uz - 1e-4);  // gravity adds ~0.24 mm
}

// Two equal loads on a symmetric grid (B and C differ by 6 mm, so only nearly symmetric):
// deflections of the two rails agree to well under 1 %, and each is largest under its load.
TEST(TrackStatic, DeflectionIsLargestUnderTheLoads) {
  TrackSpec spec = MakePaperValidationSpec(60.0, 30.0);
  spec.static_analysis.include_gravity = false;
  const TrackModel model = BuildOrFail(spec);
  const StaticSolution sol = SolveStatic(model);
  ASSERT_EQ(sol.loaded_points.size(), 2u);
  const double uz_left = sol.loaded_points[0].displacement_W[2];
  const double uz_right = sol.loaded_points[1].displacement_W[2];
  EXPECT_LT(uz_left, 0.0);
  EXPECT_NEAR(uz_left, uz_right, 0.01 * std::abs(uz_left));
  EXPECT_NEAR(sol.max_down_rail_left.uz, uz_left, 1e-12);
  const double s_max = model.rail_node_s(RailSide::kLeft)[static_cast<size_t>(
      sol.max_down_rail_left.node.value - model.rail_nodes(RailSide::kLeft).front().value)];
  EXPECT_NEAR(s_max, 30.0, 1e-9);
}

// A load inside an element (s = 30.05 m, ξ = 0.5) must give the same displacement under the
// load as the same load on a mesh that has a node there (refinement level 2): Euler–Bernoulli
// elements are exact at the nodes, and the loaded-point output adds the clamped-beam field
// inside the element, so both are exact and agree to round-off.
TEST(TrackStatic, LoadInsideAnElementMatchesALoadOnANode) {
  TrackSpec spec = MakePaperValidationSpec(60.0, 30.05);
  spec.static_analysis.include_gravity = false;
  const TrackModel coarse = BuildOrFail(spec);
  const RailPoint p = coarse.LocateOnRail(RailSide::kLeft, 30.05);
  EXPECT_NEAR(p.xi, 0.5, 1e-9);
  spec.track_types[0].refinement_level = 2;
  const TrackModel fine = BuildOrFail(spec);
  EXPECT_NEAR(fine.LocateOnRail(RailSide::kLeft, 30.05).xi, 0.0, 1e-9);  // a node of the fine mesh (xi 0 or 1)
  const StaticSolution a = SolveStatic(coarse);
  const StaticSolution b = SolveStatic(fine);
  constexpr double kRoundOff = 1e-9;  // relative; both solutions are exact Euler–Bernoulli
  for (int k = 0; k < 6; ++k) {
    const double scale = std::abs(b.loaded_points[0].displacement_W[k < 3 ? 2 : 4]);
    EXPECT_NEAR(a.loaded_points[0].displacement_W[k], b.loaded_points[0].displacement_W[k], kRoundOff * scale)
        << "component " << k;
  }
}

TEST(TrackPreprocessorErrors, RailsOutsideTheSleeperAreReportedWithTheGeometryLine) {
  TrackSpec spec = MakePaperValidationSpec(6.0, 3.0);
  spec.sleeper_geometries["A"].where = {"track.yaml", 42, 3};
  spec.sleeper_geometries["A"].length = 2.0;  // shorter than B + d + C = 2.25 m
  Diagnostics diagnostics;
  EXPECT_FALSE(TrackModel::Build(spec, &diagnostics).has_value());
  ASSERT_EQ(diagnostics.error_count(), 1);
  const std::string msg = diagnostics.Format();
  EXPECT_NE(msg.find("track.yaml:42:3: error: sleeper_geometries.A: the rails do not sit on the sleeper"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("B + d + C = 2.2500 m"), std::string::npos) << msg;
}

TEST(TrackPreprocessorErrors, AFloatingRailIsReportedAtThePad) {
  TrackSpec spec = MakePaperValidationSpec(6.0, 3.0);
  spec.sleeper_types["Sleeper1"].pad.where = {"track.yaml", 17, 5};
  spec.sleeper_types["Sleeper1"].pad.stiffness[1] = 0.0;  // no lateral pad stiffness
  Diagnostics diagnostics;
  EXPECT_FALSE(TrackModel::Build(spec, &diagnostics).has_value());
  const std::string msg = diagnostics.Format();
  EXPECT_NE(
      msg.find("track.yaml:17:5: error: sleeper_types.Sleeper1.pad.stiffness: the rails are not held in y (lateral)"),
      std::string::npos)
      << msg;
}

TEST(TrackPreprocessorErrors, AFloatingSleeperIsReportedAtTheFoundation) {
  TrackSpec spec = MakePaperValidationSpec(6.0, 3.0);
  spec.foundation_types["Foundation1"].support.where = {"track.yaml", 30, 5};
  spec.foundation_types["Foundation1"].support.stiffness[0] = 0.0;
  Diagnostics diagnostics;
  EXPECT_FALSE(TrackModel::Build(spec, &diagnostics).has_value());
  const std::string msg = diagnostics.Format();
  EXPECT_NE(
      msg.find("track.yaml:30:5: error: foundation_types.Foundation1.stiffness: the sleepers are not supported in x"),
      std::string::npos)
      << msg;
}

TEST(TrackPreprocessorErrors, UndefinedDataTypesAreEachReported) {
  TrackSpec spec = MakePaperValidationSpec(6.0, 3.0);
  spec.track_types[0].where = {"track.yaml", 9, 5};
  spec.track_types[0].rail = "UIC54";
  spec.track_types[0].foundation = "Ballast";
  Diagnostics diagnostics;
  EXPECT_FALSE(TrackModel::Build(spec, &diagnostics).has_value());
  EXPECT_EQ(diagnostics.error_count(), 2);
  EXPECT_NE(
      diagnostics.Format().find("track.yaml:9:5: error: track_types[0].rail: rail data type 'UIC54' is not defined"),
      std::string::npos);
}

}  // namespace
}  // namespace ferro::track
