/// @file Tests of the vehicle–track exchange records (cosim/exchange.h): the packed layouts that
/// cross the memory-mapped channel read back bit for bit, and a wheel's contact forces reduced to
/// one resultant at their force-weighted position, against statics by hand.

#include "cosim/exchange.h"

#include <array>
#include <vector>

#include <gtest/gtest.h>

namespace ferro::cosim {
namespace {

TEST(Exchange, RailKinematicsPackAndUnpackBitForBit) {
  RailKinematics a;
  a.s = 123.456789;
  a.d_T = Vec3(1e-3, -2.5e-4, 3.1e-7);
  a.theta_T = Vec3(-1e-5, 2e-6, 7e-8);
  a.d_dot_T = Vec3(0.1, -0.2, 0.3);
  a.theta_dot_T = Vec3(4.0, -5.0, 6.0);
  std::array<double, RailKinematics::kSize> packed{};
  a.Pack(packed.data());
  RailKinematics b;
  b.Unpack(packed.data());
  EXPECT_EQ(b.s, a.s);
  EXPECT_EQ(b.d_T, a.d_T);
  EXPECT_EQ(b.theta_T, a.theta_T);
  EXPECT_EQ(b.d_dot_T, a.d_dot_T);
  EXPECT_EQ(b.theta_dot_T, a.theta_dot_T);
}

TEST(Exchange, RailLoadPackAndUnpackKeepsEveryContactBitForBit) {
  RailLoad a;
  a.count = kMaxContactsPerRailLoad;
  for (int k = 0; k < kMaxContactsPerRailLoad; ++k) {
    RailContactLoad& c = a.contacts[static_cast<size_t>(k)];
    c.s = 10.0 + 0.01 * k;
    c.f_T = Vec3(100.0 * k + 1.0, -2e3 - k, -5e4 + 0.5 * k);
    c.m_T = Vec3(3.0 * k, -1.0, 0.25 * k);
  }
  std::vector<double> packed(RailLoad::kSize, -1.0);
  a.Pack(packed.data());
  RailLoad b;
  b.Unpack(packed.data());
  ASSERT_EQ(b.count, a.count);
  for (int k = 0; k < kMaxContactsPerRailLoad; ++k) {
    EXPECT_EQ(b.contacts[static_cast<size_t>(k)].s, a.contacts[static_cast<size_t>(k)].s);
    EXPECT_EQ(b.contacts[static_cast<size_t>(k)].f_T, a.contacts[static_cast<size_t>(k)].f_T);
    EXPECT_EQ(b.contacts[static_cast<size_t>(k)].m_T, a.contacts[static_cast<size_t>(k)].m_T);
  }
}

TEST(Exchange, ParallelContactForcesActAtTheirForceWeightedPositionWithNoMoment) {
  // 100 N at s = 1 m and 300 N at s = 2 m, both vertical: the resultant 400 N acts at
  // s = (100 · 1 + 300 · 2) / 400 = 1.75 m, where their moments about Ty cancel.
  RailLoad load;
  load.count = 2;
  load.contacts[0] = {1.0, Vec3(0.0, 0.0, 100.0), Vec3::Zero()};
  load.contacts[1] = {2.0, Vec3(0.0, 0.0, 300.0), Vec3::Zero()};
  double s_mean = 0.0;
  const Vec6 r = RailLoadResultant(load, 0.0, &s_mean);
  EXPECT_DOUBLE_EQ(s_mean, 1.75);
  EXPECT_DOUBLE_EQ(r(2), 400.0);
  EXPECT_NEAR(r.tail<3>().norm(), 0.0, 1e-12);
}

TEST(Exchange, ResultantMomentCarriesTheOffsetsAndTheContactsOwnMoments) {
  // A lateral 200 N at s = 0 and a vertical 200 N at s = 1 (s_mean = 0.5), plus a spin moment
  // of 7 N m about Tz at the second: M = (−0.5 e_x) × 200 e_y + (0.5 e_x) × 200 e_z + 7 e_z
  //                                    = −100 e_z − 100 e_y + 7 e_z.
  RailLoad load;
  load.count = 2;
  load.contacts[0] = {0.0, Vec3(0.0, 200.0, 0.0), Vec3::Zero()};
  load.contacts[1] = {1.0, Vec3(0.0, 0.0, 200.0), Vec3(0.0, 0.0, 7.0)};
  double s_mean = 0.0;
  const Vec6 r = RailLoadResultant(load, 0.0, &s_mean);
  EXPECT_DOUBLE_EQ(s_mean, 0.5);
  EXPECT_DOUBLE_EQ(r(0), 0.0);
  EXPECT_DOUBLE_EQ(r(1), 200.0);
  EXPECT_DOUBLE_EQ(r(2), 200.0);
  EXPECT_DOUBLE_EQ(r(3), 0.0);
  EXPECT_DOUBLE_EQ(r(4), -100.0);
  EXPECT_DOUBLE_EQ(r(5), -93.0);
}

TEST(Exchange, AWheelWithoutContactHasAZeroResultantAtItsStation) {
  RailLoad load;  // count 0: the wheel is in the air
  double s_mean = -1.0;
  const Vec6 r = RailLoadResultant(load, 42.0, &s_mean);
  EXPECT_EQ(s_mean, 42.0);
  EXPECT_EQ(r, Vec6::Zero());
}

}  // namespace
}  // namespace ferro::cosim
