// Rotation helpers of math/rotation.h against their definitions: ã b = a × b, the Euler
// parameters ↔ rotation matrix round trip (and Nikravesh's closed form A(p)), roll–pitch–yaw
// round trip and axis order, and the body-frame rotation update.

#include "math/rotation.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "../common/tolerance.h"

namespace ferro::math {
namespace {

// Algebraic identities on unit-size data, evaluated in a few flops: a small multiple of ε.
constexpr double kEps = 2.220446049250313e-16;
constexpr double kTol = 64 * kEps;

Vec3 RandomVec(std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec3(u(*rng), u(*rng), u(*rng));
}

TEST(Skew, IsTheCrossProductMatrix) {
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) {
    const Vec3 a = RandomVec(&rng), b = RandomVec(&rng);
    EXPECT_NEAR((Skew(a) * b - a.cross(b)).norm(), 0.0, kTol * test::TolScale());
    EXPECT_EQ(Skew(a) + Skew(a).transpose(), Mat3::Zero());  // skew-symmetric exactly
  }
}

TEST(EulerParameters, RoundTripAndNikravesh63) {
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    Vec4 p(1.0 + std::abs(RandomVec(&rng).x()), 0.0, 0.0, 0.0);
    p.tail<3>() = RandomVec(&rng);
    p.normalize();
    const Mat3 R = RotationFromEulerParameters(p);
    EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0.0, kTol * test::TolScale());
    EXPECT_NEAR(R.determinant(), 1.0, kTol * test::TolScale());
    /* A(p) = (2e0² − 1) I + 2 (e eᵀ + e0 ẽ) (Nikravesh 1988, §6.3). */
    const Vec3 e = p.tail<3>();
    const Mat3 A = (2 * p[0] * p[0] - 1) * Mat3::Identity() + 2 * (e * e.transpose() + p[0] * Skew(e));
    EXPECT_NEAR((R - A).norm(), 0.0, kTol * test::TolScale());
    EXPECT_NEAR((EulerParametersFromRotation(R) - p).norm(), 0.0, kTol * test::TolScale());  // e0 > 0 here
    /* A drifting norm does not distort the rotation. */
    EXPECT_NEAR((RotationFromEulerParameters(3.0 * p) - R).norm(), 0.0, kTol * test::TolScale());
  }
  /* The sign is chosen with e0 ≥ 0: −p gives the same rotation and the same parameters back. */
  const Vec4 p = Vec4(-0.5, 0.5, 0.5, 0.5);
  EXPECT_GE(EulerParametersFromRotation(RotationFromEulerParameters(p))[0], 0.0);
}

TEST(RollPitchYaw, AxisOrderAndRoundTrip) {
  const double roll = 0.1, pitch = -0.2, yaw = 0.3;
  const Mat3 R = RotationFromRollPitchYaw(roll, pitch, yaw);
  const Mat3 expected = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix() *
                        Eigen::AngleAxisd(pitch, Vec3::UnitY()).toRotationMatrix() *
                        Eigen::AngleAxisd(roll, Vec3::UnitX()).toRotationMatrix();
  EXPECT_NEAR((R - expected).norm(), 0.0, kTol * test::TolScale());
  EXPECT_NEAR((RollPitchYawFromRotation(R) - Vec3(roll, pitch, yaw)).norm(), 0.0, kTol * test::TolScale());
}

TEST(RotateInBodyFrame, AppliesTheRotationVectorInTheBodyFrame) {
  const Vec4 p = EulerParametersFromRotation(RotationFromRollPitchYaw(0.2, 0.1, -0.4));
  const Vec3 theta_B(0.03, -0.05, 0.02);
  const Mat3 expected =
      RotationFromEulerParameters(p) * Eigen::AngleAxisd(theta_B.norm(), theta_B.normalized()).toRotationMatrix();
  EXPECT_NEAR((RotationFromEulerParameters(RotateInBodyFrame(p, theta_B)) - expected).norm(), 0.0,
              kTol * test::TolScale());
  EXPECT_NEAR((RotateInBodyFrame(p, Vec3::Zero()) - p).norm(), 0.0, kTol * test::TolScale());  // no rotation
}

}  // namespace
}  // namespace ferro::math
