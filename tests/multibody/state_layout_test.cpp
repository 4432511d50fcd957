// The typed body index and the state accessors of multibody/state_layout.h: BodyIndex is made
// from an int only explicitly, and each accessor views exactly the documented coordinates of its
// body (q_b = [p_WB, e0..e3], v_b = [v_WB, w_WB_B]) without copying.

#include "multibody/state_layout.h"

#include <cmath>
#include <type_traits>

#include <gtest/gtest.h>

#include "multibody/mbs_system.h"
#include "../common/tolerance.h"

namespace ferro::multibody {
namespace {

static_assert(!std::is_convertible_v<int, BodyIndex>, "BodyIndex must be constructed explicitly");
static_assert(!std::is_convertible_v<BodyIndex, int>, "BodyIndex must not decay to int");
static_assert(std::is_constructible_v<BodyIndex, int>);
static_assert(BodyIndex{} == kGround && kGround.is_ground() && !BodyIndex{0}.is_ground());

TEST(StateLayout, AccessorsViewTheDocumentedCoordinates) {
  const int n = 3;
  VecX q = VecX::LinSpaced(kPositionsPerBody * n, 0.0, kPositionsPerBody * n - 1.0);
  VecX v = VecX::LinSpaced(kVelocitiesPerBody * n, 0.0, kVelocitiesPerBody * n - 1.0);
  const BodyIndex b{2};
  EXPECT_EQ(Position(q, b), Vec3(14, 15, 16));
  EXPECT_EQ(EulerParameters(q, b), Vec4(17, 18, 19, 20));
  EXPECT_EQ(Velocity(v, b), Vec3(12, 13, 14));
  EXPECT_EQ(AngularVelocity(v, b), Vec3(15, 16, 17));
  EXPECT_EQ(Linear(v, b), Velocity(v, b));
  EXPECT_EQ(Angular(v, b), AngularVelocity(v, b));
  EXPECT_EQ(Spatial(v, b), v.segment<6>(12));
  /* Views, not copies: writing through them writes the state; const vectors give read-only views. */
  Position(q, BodyIndex{0}).z() = -1.0;
  AngularVelocity(v, BodyIndex{1}) = Vec3::Constant(-2.0);
  EXPECT_EQ(q[2], -1.0);
  EXPECT_EQ(v.segment<3>(9), Vec3::Constant(-2.0));
  const VecX& cq = q;
  EXPECT_EQ(Position(cq, b).data(), q.data() + 14);
}

TEST(StateLayout, ModelSizesAndInitialState) {
  Model model;
  model.bodies.resize(4);
  model.Finalize();
  EXPECT_EQ(model.num_positions(), 28);
  EXPECT_EQ(model.num_velocities(), 24);
  const State s = model.MakeState();
  for (int i = 0; i < model.num_bodies(); ++i) {
    EXPECT_EQ(EulerParameters(s.q, BodyIndex{i}), Vec4(1, 0, 0, 0)) << i;  // unrotated
    EXPECT_EQ(Position(s.q, BodyIndex{i}), Vec3::Zero()) << i;
  }
}

TEST(StateLayout, PositionIncrementMovesAndRotatesEachBody) {
  Model model;
  model.bodies.resize(2);
  model.Finalize();
  State s = model.MakeState();
  VecX dx = VecX::Zero(model.num_velocities());
  Linear(dx, BodyIndex{1}) = Vec3(1, 2, 3);
  Angular(dx, BodyIndex{1}) = Vec3(0.0, 0.0, 0.5);
  AddPositionIncrement(model, dx, &s.q);
  EXPECT_EQ(Position(s.q, BodyIndex{0}), Vec3::Zero());
  EXPECT_EQ(Position(s.q, BodyIndex{1}), Vec3(1, 2, 3));
  const Vec4 expected(std::cos(0.25), 0.0, 0.0, std::sin(0.25));  // 0.5 rad about z
  constexpr double kTol = 8 * 2.220446049250313e-16;              // one quaternion product, normalised
  EXPECT_NEAR((EulerParameters(s.q, BodyIndex{1}) - expected).norm(), 0.0, kTol * test::TolScale());
}

}  // namespace
}  // namespace ferro::multibody
