/// @file Tests of the six-DOF spring–damper element (src/fem/spring_element.h): symmetry and
/// semi-definiteness, Newton's third law, rigid-body invariance (translation always; rotation
/// when the attachment points coincide), the spring frame R_WS, springs to ground, and D.

#include "fem/spring_element.h"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "../common/tolerance.h"

namespace ferro::fem {
namespace {

using test::TolScale;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// K = Bᵀ diag(k) B: each entry a sum of ≤ 6 products of entries of size ≤ max(1, |r|) with k;
// 100 ε relative to the largest entry (or to ‖K‖‖q‖ for products) covers the round-off.
constexpr double kIdentityTol = 100 * kEps;

template <int N>
Eigen::Matrix<double, N, 1> RandomVector(std::mt19937* gen) {
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = dist(*gen);
  return v;
}

Mat3 SkewFrame() { return Eigen::AngleAxisd(0.7, Vec3(0.3, -1.0, 0.5).normalized()).toRotationMatrix(); }

/* A pad-like spring with distinct stiffnesses on all six axes, a rotated frame and offsets. */
SpringElement MakeSpring(const Vec3& offset1, const Vec3& offset2) {
  SpringElement s;
  s.n1 = NodeIndex{0};
  s.n2 = NodeIndex{1};
  s.R_WS = SkewFrame();
  s.stiffness << 3.0e8, 5.0e7, 1.2e8, 2.0e5, 7.0e5, 4.0e4;
  s.damping << 3.0e4, 5.0e3, 7.5e4, 20.0, 70.0, 4.0;
  s.offset1_W = offset1;
  s.offset2_W = offset2;
  return s;
}

/* World DOFs of the two nodes at x1, x2 for the rigid motion u(p) = u0 + θ × p, rotation θ. */
Vec12 RigidMotion(const Vec3& x1, const Vec3& x2, const Vec3& u0, const Vec3& theta) {
  Vec12 q;
  q << u0 + theta.cross(x1), theta, u0 + theta.cross(x2), theta;
  return q;
}

TEST(SpringElement, StiffnessIsSymmetricPositiveSemiDefiniteOfRankSix) {
  const SpringElement s = MakeSpring(Vec3(0.1, -0.2, 0.05), Vec3(-0.3, 0.0, 0.15));
  Mat12 K, D;
  CalcSpringMatrices(s, &K, &D);
  const double kmax = K.cwiseAbs().maxCoeff();
  EXPECT_LE((K - K.transpose()).cwiseAbs().maxCoeff(), kIdentityTol * TolScale() * kmax);
  EXPECT_LE((D - D.transpose()).cwiseAbs().maxCoeff(), kIdentityTol * TolScale() * D.cwiseAbs().maxCoeff());
  const Eigen::SelfAdjointEigenSolver<Mat12> eig(K);
  const auto& lambda = eig.eigenvalues();
  // Six zero eigenvalues (the relative motion Δ has six components), six positive ones.
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(lambda[i], 0.0, kIdentityTol * TolScale() * kmax) << lambda.transpose();
  for (int i = 6; i < 12; ++i) EXPECT_GT(lambda[i], 0.0) << lambda.transpose();
}

TEST(SpringElement, ZeroOffsetsGiveEqualAndOppositeNodalForces) {
  const SpringElement s = MakeSpring(Vec3::Zero(), Vec3::Zero());
  Mat12 K;
  CalcSpringMatrices(s, &K, nullptr);
  std::mt19937 gen(11);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec12 q = RandomVector<12>(&gen);
    const Vec12 f = K * q;
    const double scale = kIdentityTol * TolScale() * K.cwiseAbs().maxCoeff() * q.norm();
    EXPECT_LT((f.head<6>() + f.tail<6>()).norm(), scale) << "trial " << trial;
    EXPECT_GT(f.norm(), 1e3 * scale);  // not vacuous
  }
}

TEST(SpringElement, OffsetsMeetingAtOnePointConserveMomentum) {
  // Nodes at x1, x2 joined at P = x1 + r1 = x2 + r2: forces equal and opposite, and the moments
  // balance about any point (no spurious couple).
  const Vec3 x1(0.0, 0.0, 0.0), x2(0.4, -0.3, 0.2), P(0.1, 0.25, -0.15);
  const SpringElement s = MakeSpring(P - x1, P - x2);
  Mat12 K;
  CalcSpringMatrices(s, &K, nullptr);
  std::mt19937 gen(12);
  const Vec12 q = RandomVector<12>(&gen);
  const Vec12 f = K * q;
  const double scale = kIdentityTol * TolScale() * K.cwiseAbs().maxCoeff() * q.norm();
  EXPECT_LT((f.head<3>() + f.segment<3>(6)).norm(), scale);
  const Vec3 moment = f.segment<3>(3) + f.tail<3>() + x1.cross(f.head<3>()) + x2.cross(f.segment<3>(6));
  EXPECT_LT(moment.norm(), scale);
}

TEST(SpringElement, RigidTranslationGivesZeroForceForAnyOffsets) {
  const SpringElement s = MakeSpring(Vec3(0.1, -0.2, 0.05), Vec3(-0.3, 0.0, 0.15));
  Mat12 K;
  CalcSpringMatrices(s, &K, nullptr);
  for (int k = 0; k < 3; ++k) {
    const Vec12 q = RigidMotion(Vec3::Zero(), Vec3(1, 0, 0), Vec3::Unit(k), Vec3::Zero());
    EXPECT_LT((K * q).norm(), kIdentityTol * TolScale() * K.cwiseAbs().maxCoeff()) << "axis " << k;
  }
}

TEST(SpringElement, RigidRotationGivesZeroForceWhenOffsetsMeetAtOnePoint) {
  const Vec3 x1(1.0, 2.0, 0.5), x2(1.3, 1.6, 0.2), P(1.2, 1.9, 0.3);
  const SpringElement s = MakeSpring(P - x1, P - x2);
  Mat12 K;
  CalcSpringMatrices(s, &K, nullptr);
  const double kmax = K.cwiseAbs().maxCoeff();
  for (int k = 0; k < 3; ++k) {
    const Vec12 q = RigidMotion(x1, x2, Vec3::Zero(), Vec3::Unit(k));
    EXPECT_LT((K * q).norm(), kIdentityTol * TolScale() * kmax * q.norm()) << "axis " << k;
  }
  // Control: with the attachment points apart, a rigid rotation does stretch the spring.
  const SpringElement apart = MakeSpring(P - x1, P - x2 + Vec3(0.0, 0.0, 0.1));
  CalcSpringMatrices(apart, &K, nullptr);
  const Vec12 q = RigidMotion(x1, x2, Vec3::Zero(), Vec3::UnitX());
  EXPECT_GT((K * q).norm(), 1e-3 * kmax * q.norm());
}

TEST(SpringElement, StiffnessAlongEachSpringFrameAxisIsItsOwnK) {
  // Zero offsets: moving node 2 along column j of R_WS (translation, then rotation) meets the
  // force k_j times that column on node 2 and the opposite on node 1, nothing else.
  const SpringElement s = MakeSpring(Vec3::Zero(), Vec3::Zero());
  Mat12 K;
  CalcSpringMatrices(s, &K, nullptr);
  for (int j = 0; j < 6; ++j) {
    Vec12 q = Vec12::Zero();
    q.segment<3>(6 + 3 * (j / 3)) = s.R_WS.col(j % 3);
    Vec12 expected = Vec12::Zero();
    expected.segment<3>(6 + 3 * (j / 3)) = s.stiffness[j] * s.R_WS.col(j % 3);
    expected.segment<3>(3 * (j / 3)) = -s.stiffness[j] * s.R_WS.col(j % 3);
    EXPECT_LT((K * q - expected).norm(), kIdentityTol * TolScale() * s.stiffness.maxCoeff()) << "axis " << j;
    EXPECT_NEAR(q.dot(K * q), s.stiffness[j], kIdentityTol * TolScale() * s.stiffness.maxCoeff()) << "axis " << j;
  }
}

TEST(SpringElement, GroundSpringActsOnlyOnFirstNodeBlock) {
  SpringElement s = MakeSpring(Vec3(0.05, 0.0, -0.2), Vec3(0.7, 0.7, 0.7));
  s.n2 = kGround;
  Mat12 K;
  CalcSpringMatrices(s, &K, nullptr);
  const Mat6 K11 = K.topLeftCorner<6, 6>();
  // The node block alone: holding the node displaced by a unit step along R_WS column j takes
  // the force k_j·column, applied at P1, hence also the moment r1 × f about the node; the
  // ground offset plays no role.
  for (int j = 0; j < 3; ++j) {
    Vec6 q = Vec6::Zero();
    q.head<3>() = s.R_WS.col(j);
    Vec6 expected = Vec6::Zero();
    expected.head<3>() = s.stiffness[j] * s.R_WS.col(j);
    expected.tail<3>() = s.offset1_W.cross(expected.head<3>());  // the force acts at P1
    EXPECT_LT((K11 * q - expected).norm(), kIdentityTol * TolScale() * s.stiffness.maxCoeff()) << "axis " << j;
  }
  SpringElement other_ground_offset = s;
  other_ground_offset.offset2_W = Vec3(-3.0, 1.0, 2.0);
  Mat12 K2;
  CalcSpringMatrices(other_ground_offset, &K2, nullptr);
  EXPECT_EQ(Mat6(K2.topLeftCorner<6, 6>()), K11);
  // K11 alone is positive definite: the ground spring removes all six node motions.
  EXPECT_EQ(Eigen::LLT<Mat6>(K11).info(), Eigen::Success);
}

TEST(SpringElement, DampingMatrixIsStiffnessFormulaWithDampingCoefficients) {
  const SpringElement s = MakeSpring(Vec3(0.1, -0.2, 0.05), Vec3(-0.3, 0.0, 0.15));
  Mat12 K, D;
  CalcSpringMatrices(s, &K, &D);
  SpringElement as_stiffness = s;
  as_stiffness.stiffness = s.damping;
  Mat12 K_of_c;
  CalcSpringMatrices(as_stiffness, &K_of_c, nullptr);
  EXPECT_LE((D - K_of_c).cwiseAbs().maxCoeff(), kIdentityTol * TolScale() * D.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace ferro::fem
