// Kernels of the multibody system: every constraint's Jacobian, Φ̇ and γ against finite
// differences, redundant-constraint detection, force elements (Newton's third law, energy
// and power), and the allocation-free right-hand side.

#include "multibody/mbs_system.h"

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include "common/error.h"
#include "multibody/mbs_simulator.h"
#include "mbs_test_models.h"
#include "../common/tolerance.h"

#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
/* Counting allocator: the no-allocation test asserts the count does not move. */
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace ferro::multibody {
namespace {

using test::FrameOn;

Mat3 RandomRotation(std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(*rng), n(*rng), n(*rng), n(*rng));
  return q.normalized().toRotationMatrix();
}
Vec3 RandomVec(std::mt19937* rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec3(u(*rng), u(*rng), u(*rng));
}

/* Two free bodies in random poses with random velocities and one joint of `type` between
   body 0 (or the ground) and body 1, with random frames. */
struct TwoBodies {
  Model model;
  State state;
};
TwoBodies MakeTwoBodies(JointType type, bool ground_i, unsigned seed) {
  std::mt19937 rng(seed);
  TwoBodies t;
  for (int b = 0; b < 2; ++b) {
    Body body;
    body.name = b == 0 ? "a" : "b";
    body.mass = 2.0 + b;
    body.I_Bcm_B = Vec3(1.0, 2.0, 3.0).asDiagonal();
    t.model.bodies.push_back(body);
  }
  Joint j;
  j.name = "j";
  j.type = type;
  j.body_i = ground_i ? kGround : BodyIndex{0};
  j.body_j = BodyIndex{1};
  j.frame_i = BodyFrame{RandomVec(&rng, 0.5), RandomRotation(&rng)};
  j.frame_j = BodyFrame{RandomVec(&rng, 0.5), RandomRotation(&rng)};
  j.motion = Motion{0.7, 0.3, 0.2, 1.3, 0.4};
  j.initial_value = 0.25;
  t.model.joints.push_back(j);
  t.model.Finalize();
  t.state = t.model.MakeState();
  t.state.t = 0.37;
  for (int b = 0; b < 2; ++b) {
    test::SetPose(RandomVec(&rng, 1.0), RandomRotation(&rng), b, &t.state);
    t.state.v.segment<3>(6 * b) = RandomVec(&rng, 1.0);
    t.state.v.segment<3>(6 * b + 3) = RandomVec(&rng, 2.0);
  }
  return t;
}

/* The state moved by ε along its own velocity (ṙ constant, ω' constant in the body frame),
   with the time moved too if `with_time`. */
State Moved(const Model& model, const State& s, double eps, bool with_time) {
  State out = s;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyIndex b{i};
    Position(out.q, b) += eps * Velocity(s.v, b);
    EulerParameters(out.q, b) = RotateInBodyFrame(EulerParameters(s.q, b), eps * AngularVelocity(s.v, b));
  }
  if (with_time) out.t += eps;
  return out;
}

VecX Phi(const Model& model, const State& s) {
  Workspace ws = model.MakeWorkspace();
  CalcKinematics(model, s, &ws);
  CalcConstraints(model, s, &ws);
  return ws.phi;
}

class JointJacobian : public ::testing::TestWithParam<std::tuple<JointType, bool>> {};

/* Central differences: first derivative error ~ε² Φ''' + u/ε, second ~ε² Φ'''' + u/ε² with
   u = 1e-16 and |Φ| ~ 1; the tolerances below cover them with a factor ~10. */
constexpr double kEpsFirst = 1e-5;
constexpr double kTolFirst = 1e-8;
constexpr double kEpsSecond = 1e-4;
constexpr double kTolSecond = 1e-5;

TEST_P(JointJacobian, MatchesFiniteDifferences) {
  const auto [type, ground_i] = GetParam();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const TwoBodies t = MakeTwoBodies(type, ground_i, seed);
    Workspace ws = t.model.MakeWorkspace();
    CalcKinematics(t.model, t.state, &ws);
    CalcConstraints(t.model, t.state, &ws);
    const MatX D = DenseJacobian(t.model, ws);
    /* D v against the change of Φ along v at fixed time. */
    const VecX fd_Dv = (Phi(t.model, Moved(t.model, t.state, kEpsFirst, false)) -
                        Phi(t.model, Moved(t.model, t.state, -kEpsFirst, false))) /
                       (2 * kEpsFirst);
    /* Φ̇ and γ against the motion with v̇ = 0 (Φ̈ = −γ there). */
    const VecX p_plus = Phi(t.model, Moved(t.model, t.state, kEpsFirst, true));
    const VecX p_minus = Phi(t.model, Moved(t.model, t.state, -kEpsFirst, true));
    const VecX fd_phi_dot = (p_plus - p_minus) / (2 * kEpsFirst);
    const VecX q_plus = Phi(t.model, Moved(t.model, t.state, kEpsSecond, true));
    const VecX q_minus = Phi(t.model, Moved(t.model, t.state, -kEpsSecond, true));
    const VecX fd_phi_ddot = (q_plus - 2 * ws.phi + q_minus) / (kEpsSecond * kEpsSecond);
    const double s = ferro::test::TolScale();
    for (int r = 0; r < t.model.num_constraints(); ++r) {
      EXPECT_NEAR((D * t.state.v)[r], fd_Dv[r], kTolFirst * s) << JointTypeName(type) << " row " << r;
      EXPECT_NEAR(ws.phi_dot[r], fd_phi_dot[r], kTolFirst * s) << JointTypeName(type) << " row " << r;
      EXPECT_NEAR(-ws.gamma[r], fd_phi_ddot[r], kTolSecond * s) << JointTypeName(type) << " row " << r;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllJoints, JointJacobian,
    ::testing::Combine(::testing::Values(JointType::kSpherical, JointType::kRevolute, JointType::kTranslational,
                                         JointType::kCylindrical, JointType::kUniversal, JointType::kFixed,
                                         JointType::kTranslationDriver, JointType::kRotationDriver),
                       ::testing::Bool()),
    [](const auto& p) {
      return std::string(JointTypeName(std::get<0>(p.param))) +
             (std::get<1>(p.param) ? "_to_ground" : "_between_bodies");
    });

TEST(ConstraintRank, SecondRevoluteOnTheSameAxisIsRedundant) {
  test::Pendulum p = test::MakePendulum(1.0, 1.0, 0.01, 0.3);
  Joint extra = p.model.joints[0];
  extra.name = "pivot_again";
  extra.where = SourceLocation{"model.yaml", 12, 5};
  p.model.joints.push_back(extra);
  p.model.Finalize();
  Diagnostics d;
  EXPECT_FALSE(CheckConstraintRank(p.model, p.state, &d));
  ASSERT_EQ(d.error_count(), 1) << d.Format();
  const std::string msg = d.items()[0].Format();
  EXPECT_NE(msg.find("model.yaml:12:5: error: joints.pivot_again"), std::string::npos) << msg;
  EXPECT_NE(msg.find("5 of the 5 equations"), std::string::npos) << msg;
  EXPECT_NE(msg.find("redundant"), std::string::npos) << msg;
}

TEST(ConstraintRank, SingleRevoluteHasFullRank) {
  const test::Pendulum p = test::MakePendulum(1.0, 1.0, 0.01, 0.3);
  Diagnostics d;
  EXPECT_TRUE(CheckConstraintRank(p.model, p.state, &d)) << d.Format();
}

TEST(Assembly, MovesAPerturbedPendulumOntoItsJoint) {
  test::Pendulum p = test::MakePendulum(1.0, 1.0, 0.01, 0.3);
  Position(p.state.q, BodyIndex{0}) += Vec3(0.01, 0.0, -0.02);
  p.state.v.setConstant(0.1);
  AssembleConfiguration(p.model, &p.state);
  Workspace ws = p.model.MakeWorkspace();
  CalcKinematics(p.model, p.state, &ws);
  CalcConstraints(p.model, p.state, &ws);
  constexpr double kAssemblyTol = 1e-12;  // the tolerance passed to AssembleConfiguration
  EXPECT_LE(ws.phi.cwiseAbs().maxCoeff(), kAssemblyTol * ferro::test::TolScale());
  EXPECT_LE(ws.phi_dot.cwiseAbs().maxCoeff(), 1e3 * kAssemblyTol * ferro::test::TolScale());
}

/* One element between two moving bodies, gravity off. */
TwoBodies MakeElementPair(const ForceElement& e_in) {
  TwoBodies t = MakeTwoBodies(JointType::kSpherical, false, 7);
  t.model.joints.clear();
  t.model.gravity_W.setZero();
  ForceElement e = e_in;
  e.body_i = BodyIndex{0};
  e.body_j = BodyIndex{1};
  e.frame_i = BodyFrame{Vec3(0.1, -0.2, 0.3), Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix()};
  e.frame_j = BodyFrame{Vec3(-0.1, 0.2, 0.05), Eigen::AngleAxisd(-0.2, Vec3::UnitZ()).toRotationMatrix()};
  t.model.elements.push_back(e);
  t.model.Finalize();
  return t;
}

double ElementEnergy(const Model& model, const State& s) {
  Workspace ws = model.MakeWorkspace();
  CalcKinematics(model, s, &ws);
  CalcAppliedForces(model, s, nullptr, &ws);
  return ws.forces[0].energy;
}

/* dE/dt of the stored energy equals minus the power of the element's forces on the bodies
   (conservative part), and the damping part's power is minus the reported dissipation. */
void CheckEnergyAndPower(const ForceElement& spring, const ForceElement& damper, const char* what,
                         bool expect_dissipation = true) {
  constexpr double kEps = 1e-6;
  constexpr double kTol = 1e-6;  // relative; central differences ~ε² plus rounding u/ε
  // Relative to the forces: the element's forces on the two bodies are +f and −f of one computed
  // f, and its power and reported dissipation are the same products in another order, so only
  // rounding (a few ulps of the largest term) separates the two sides.
  constexpr double kRoundingRelTol = 1e-12;
  {
    const TwoBodies t = MakeElementPair(spring);
    Workspace ws = t.model.MakeWorkspace();
    CalcKinematics(t.model, t.state, &ws);
    CalcAppliedForces(t.model, t.state, nullptr, &ws);
    const double power = ws.h.dot(t.state.v);  // gyroscopic power ω·(ω × Jω) = 0
    const double dEdt = (ElementEnergy(t.model, Moved(t.model, t.state, kEps, false)) -
                         ElementEnergy(t.model, Moved(t.model, t.state, -kEps, false))) /
                        (2 * kEps);
    EXPECT_NEAR(dEdt, -power, kTol * (1.0 + std::abs(power)) * ferro::test::TolScale()) << what;
    EXPECT_GT(std::abs(power), 1e-3) << what << ": the test case must load the element";
    /* Newton's third law: the element's forces on the two bodies sum to zero. */
    const Vec3 sum = Linear(ws.h, BodyIndex{0}) + Linear(ws.h, BodyIndex{1});
    EXPECT_LE(sum.norm(), kRoundingRelTol * (1.0 + ws.h.norm()) * ferro::test::TolScale()) << what;
  }
  {
    const TwoBodies t = MakeElementPair(damper);
    Workspace ws = t.model.MakeWorkspace();
    CalcKinematics(t.model, t.state, &ws);
    CalcAppliedForces(t.model, t.state, nullptr, &ws);
    const double power = ws.h.dot(t.state.v);
    EXPECT_NEAR(-power, ws.forces[0].dissipated_power,
                kRoundingRelTol * (1.0 + std::abs(power)) * ferro::test::TolScale())
        << what;
    if (expect_dissipation) {
      EXPECT_GT(ws.forces[0].dissipated_power, 0.0) << what;
    }
  }
}

TEST(ForceElements, SpringDamperEnergyAndPower) {
  ForceElement s;
  s.type = ForceType::kSpringDamper;
  s.stiffness = 1e3;
  s.free_length = 0.3;
  ForceElement d = s;
  d.stiffness = 0.0;
  d.damping = 50.0;
  CheckEnergyAndPower(s, d, "linear spring-damper");
  s.stiffness = 0.0;
  s.force_table = Table{{-0.5, 0.0, 0.2, 1.0}, {-800.0, 0.0, 100.0, 2000.0}};
  d.damping = 0.0;
  d.damping_table = Table{{-1.0, 0.0, 0.5}, {-40.0, 0.0, 30.0}};
  CheckEnergyAndPower(s, d, "table spring-damper");
}

TEST(ForceElements, BushingEnergyAndPower) {
  ForceElement s;
  s.type = ForceType::kBushing;
  s.stiffness6 << 1e3, 2e3, 3e3, 500.0, 500.0, 500.0;  // isotropic rotation: exact energy
  s.preload = Vec3(30.0, -20.0, 100.0);
  ForceElement d = s;
  d.preload.setZero();
  d.stiffness6.setZero();
  d.damping6 << 10.0, 20.0, 30.0, 4.0, 5.0, 6.0;
  CheckEnergyAndPower(s, d, "bushing");
}

/* N. The force law k δ recomputed here from the element's own deflection (or from the frames it
   uses): only rounding separates the two. */
constexpr double kForceLawTol = 1e-9;

TEST(ForceElements, SeriesSpringIsTheSeriesStiffness) {
  ForceElement s;
  s.type = ForceType::kSeriesSpring;
  s.series_stiffness = {2e3, 1e3, 2e3};  // k = 500 N/m
  s.free_length = 0.2;
  ForceElement d = s;
  d.series_stiffness = {1e-15};  // a negligible spring: only the damper acts
  d.damping = 30.0;
  CheckEnergyAndPower(s, d, "series spring");
  const TwoBodies t = MakeElementPair(s);
  Workspace ws = t.model.MakeWorkspace();
  CalcKinematics(t.model, t.state, &ws);
  CalcAppliedForces(t.model, t.state, nullptr, &ws);
  const ForceOutput& f = ws.forces[0];
  EXPECT_NEAR(f.force, 500.0 * f.deflection, kForceLawTol * ferro::test::TolScale());
}

TEST(ForceElements, BumpStopActsOnlyBeyondItsClearance) {
  ForceElement e;
  e.type = ForceType::kBumpStop;
  e.stiffness = 1e4;
  e.clearance = 0.05;
  const TwoBodies t = MakeElementPair(e);
  Workspace ws = t.model.MakeWorkspace();
  CalcKinematics(t.model, t.state, &ws);
  CalcAppliedForces(t.model, t.state, nullptr, &ws);
  const ForceOutput& f = ws.forces[0];
  Vec3 p_i, p_j;
  Mat3 R_i, R_j;
  FrameInWorld(t.model, t.state, ws, BodyIndex{0}, t.model.elements[0].frame_i, &p_i, &R_i);
  FrameInWorld(t.model, t.state, ws, BodyIndex{1}, t.model.elements[0].frame_j, &p_j, &R_j);
  const double g = R_i.col(2).dot(p_j - p_i);
  ASSERT_GT(std::abs(g), e.clearance) << "the test case must engage the stop";
  EXPECT_NEAR(f.force, e.stiffness * (std::abs(g) - e.clearance), kForceLawTol * ferro::test::TolScale());
  /* This case separates (ġ < 0 into the stop): the damper must not pull, so no dissipation. */
  CheckEnergyAndPower(
      e,
      [&] {
        ForceElement d = e;
        d.stiffness = 0.0;
        d.damping = 100.0;
        return d;
      }(),
      "bump stop", /*expect_dissipation=*/false);
  ForceElement wide = e;
  wide.clearance = std::abs(g) + 0.01;
  const TwoBodies t2 = MakeElementPair(wide);
  Workspace ws2 = t2.model.MakeWorkspace();
  CalcKinematics(t2.model, t2.state, &ws2);
  CalcAppliedForces(t2.model, t2.state, nullptr, &ws2);
  EXPECT_EQ(ws2.forces[0].force, 0.0);
}

/* Joint reaction of a compound pendulum released from rest at θ0: the pivot force on the bob
   is f = m (a_cm − g) with the closed-form a_cm = α × p (α = −m g L sin θ0 / I_O about y,
   no centripetal part at rest), and the moment about the pivot is zero (a revolute joint
   transmits none about its axis, and the model is planar). */
TEST(JointReactions, PendulumPivotForceAtReleaseMatchesClosedForm) {
  constexpr double kL = 1.0, kM = 2.0, kI = 0.05, kG = 9.81, kTheta = 0.7;
  test::Pendulum p = test::MakePendulum(kL, kM, kI, kTheta);
  Workspace ws = p.model.MakeWorkspace();
  CalcAccelerations(p.model, p.state, nullptr, &ws);
  std::vector<JointReaction> r;
  CalcJointReactions(p.model, p.state, ws, &r);
  const Vec3 p_cm = Position(p.state.q, BodyIndex{0});
  const double I_O = kI + kM * kL * kL;
  /* Torque of gravity about the pivot, about +y: (p × m g)_y. */
  const double alpha_y = p_cm.cross(Vec3(0, 0, -kM * kG)).y() / I_O;
  const Vec3 a_cm = Vec3(0, alpha_y, 0).cross(p_cm);
  const Vec3 expected = kM * (a_cm - Vec3(0, 0, -kG));
  constexpr double kTol = 1e-9;  // N; Baumgarte terms vanish on an assembled state at rest
  EXPECT_NEAR((r[0].f_W - expected).norm(), 0.0, kTol * ferro::test::TolScale())
      << r[0].f_W.transpose() << " vs " << expected.transpose();
  EXPECT_NEAR(r[0].t_W.norm(), 0.0, kTol * ferro::test::TolScale());
  EXPECT_NEAR(ws.vdot[4], alpha_y, kTol * ferro::test::TolScale());  // ω̇' about y (body y = world y)
}

TEST(Table, IntegralOfPiecewiseLinearIsExact) {
  const Table t{{-1.0, 0.0, 2.0}, {-2.0, 0.0, 6.0}};  // y = 2x, then 3x
  constexpr double kTol = 1e-14;
  EXPECT_NEAR(t.Eval(1.0), 3.0, kTol * ferro::test::TolScale());
  EXPECT_NEAR(t.Integral(2.0), 6.0, kTol * ferro::test::TolScale());   // ∫ 3x = 1.5 x²
  EXPECT_NEAR(t.Integral(-1.0), 1.0, kTol * ferro::test::TolScale());  // ∫₀⁻¹ 2x = 1
  EXPECT_NEAR(t.Integral(3.0), 13.5, kTol * ferro::test::TolScale());  // extrapolated 3x
}

TEST(Rhs, DoesNotAllocate) {
  TwoBodies t = MakeTwoBodies(JointType::kRevolute, true, 3);
  ForceElement e;
  e.type = ForceType::kBushing;
  e.body_i = BodyIndex{0};
  e.body_j = BodyIndex{1};
  e.stiffness6.setConstant(100.0);
  e.damping6.setConstant(1.0);
  t.model.elements.push_back(e);
  e.type = ForceType::kSpringDamper;
  e.stiffness = 10.0;
  e.damping = 1.0;
  t.model.elements.push_back(e);
  t.model.Finalize();
  SimulationConfig config;
  Simulator sim(t.model, config);
  std::vector<double> y(sim.state_size(), 0.0), ydot(sim.state_size(), 0.0);
  const int n_q = t.model.num_positions();
  for (int i = 0; i < n_q; ++i) y[i] = t.state.q[i];
  for (int i = 0; i < t.model.num_velocities(); ++i) y[n_q + i] = t.state.v[i];
  sim.EvalRhs(0.0, y.data(), ydot.data());  // warm-up
  const long before = g_allocations.load();
  for (int k = 0; k < 10; ++k) sim.EvalRhs(0.01 * k, y.data(), ydot.data());
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace ferro::multibody
