// Validation of the multibody engine against closed forms (docs/validation.md, multibody):
// pendulum period vs amplitude (elliptic integral), spring–mass–damper, slider–crank
// kinematics, free rigid body (momentum, energy, Dzhanibekov flip), long-run energy and
// constraint drift, static equilibrium on four springs, and external forces.

#include "multibody/mbs_simulator.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "common/error.h"
#include "mbs_test_models.h"

namespace ferro::multibody {
namespace {

using std::numbers::pi;
using test::AxesWithZ;
using test::FrameOn;
using test::SetPose;

/* Angle of the pendulum from the downward vertical, from the cm position (x, z). */
double PendulumAngle(const State& s) {
  const Vec3 p = Position(s.q, BodyIndex{0});
  return std::atan2(p.x(), -p.z());
}

/* Period from the upward zero crossings of the angle (linear interpolation between output
   points: exact to O(Δt³) at θ = 0 where θ̈ = 0). */
double MeasurePeriod(test::Pendulum& p, double dt, double t_end, double rtol) {
  SimulationConfig config;
  config.t_end = t_end;
  config.output_step = dt;
  config.relative_tolerance = rtol;
  config.absolute_tolerance = rtol * 1e-2;
  Simulator sim(p.model, config);
  std::vector<double> crossings;
  double last_theta = 0.0, last_t = 0.0;
  bool first = true;
  sim.Run(p.state, [&](const OutputSample& s) {
    const double th = PendulumAngle(*s.state);
    if (!first && last_theta < 0.0 && th >= 0.0)
      crossings.push_back(last_t + (s.state->t - last_t) * (-last_theta) / (th - last_theta));
    first = false;
    last_theta = th;
    last_t = s.state->t;
    return true;
  });
  if (crossings.size() < 2) return 0.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(PendulumValidation, PeriodVersusAmplitudeMatchesEllipticIntegral) {
  constexpr double kL = 1.0, kM = 2.0, kI = 0.05, kG = 9.81;
  /* CVODE rtol 1e-9 and output every 1 ms: the period error is dominated by the
     integration, ~1e-7 relative; 1e-6 leaves a margin of 10. */
  constexpr double kRelTol = 1e-6;
  for (double theta0_deg : {5.0, 30.0, 60.0, 90.0, 120.0, 150.0}) {
    const double theta0 = theta0_deg * pi / 180.0;
    test::Pendulum p = test::MakePendulum(kL, kM, kI, theta0);
    const double I_O = kI + kM * kL * kL;
    const double k = std::sin(theta0 / 2.0);
    const double exact = 4.0 * std::sqrt(I_O / (kM * kG * kL)) * std::comp_ellint_1(k);
    const double measured = MeasurePeriod(p, 1e-3, 3.2 * exact, 1e-9);
    EXPECT_NEAR(measured / exact - 1.0, 0.0, kRelTol * ferro::test::TolScale())
        << "amplitude " << theta0_deg << " deg: T = " << measured << " s, exact " << exact << " s";
  }
}

/* Runs a 60° pendulum for 1000 s (≈ 460 periods) and returns the largest |Φ| and the largest
   energy change relative to m g L. */
void LongPendulumRun(double alpha, double beta, double* max_phi, double* max_energy_error) {
  test::Pendulum p = test::MakePendulum(1.0, 2.0, 0.05, pi / 3.0);
  p.model.baumgarte_alpha = alpha;
  p.model.baumgarte_beta = beta;
  SimulationConfig config;
  config.t_end = 1000.0;
  config.output_step = 0.5;
  config.relative_tolerance = 1e-9;
  config.absolute_tolerance = 1e-11;
  Simulator sim(p.model, config);
  double e0 = 0.0;
  *max_phi = *max_energy_error = 0.0;
  sim.Run(p.state, [&](const OutputSample& s) {
    if (s.state->t == 0.0) e0 = s.energy.total();
    *max_energy_error = std::max(*max_energy_error, std::abs(s.energy.total() - e0) / (2.0 * 9.81 * 1.0));
    *max_phi = std::max(*max_phi, s.workspace->phi.cwiseAbs().maxCoeff());
    return true;
  });
}

TEST(PendulumValidation, EnergyAndConstraintDriftStayBoundedOverALongRun) {
  double phi = 0.0, energy = 0.0, phi_free = 0.0, energy_free = 0.0;
  LongPendulumRun(10.0, 10.0, &phi, &energy);
  /* Measured (rtol 1e-9, atol 1e-11): |Φ| ≤ 1e-8 m at all times, not growing (6e-9 in the
     first 100 s, 4e-9 in the last 500 s); energy change 5e-7 m g L. Tolerances: ×3 and ×20. */
  constexpr double kDriftTol = 3e-8;   // m
  constexpr double kEnergyTol = 1e-5;  // relative to m g L
  EXPECT_LE(phi, kDriftTol * ferro::test::TolScale());
  EXPECT_LE(energy, kEnergyTol * ferro::test::TolScale());
  /* Without stabilisation the drift grows with time (to ~5e-4 m): Baumgarte is what bounds it. */
  LongPendulumRun(0.0, 0.0, &phi_free, &energy_free);
  EXPECT_GT(phi_free, 100.0 * phi);
  RecordProperty("max_constraint_violation_m", std::to_string(phi));
  RecordProperty("max_constraint_violation_unstabilised_m", std::to_string(phi_free));
  RecordProperty("energy_error_rel", std::to_string(energy));
}

/* Mass on a vertical translational joint, spring k and damper c to the ground, gravity on:
   z(t) = z_eq + e^{−ζω t}(A cos ω_d t + B sin ω_d t). */
TEST(SpringMassDamperValidation, MatchesClosedForm) {
  constexpr double kM = 10.0, kK = 4000.0, kC = 40.0, kG = 9.81, kZ0 = 0.05;
  Model model;
  Body body;
  body.name = "mass";
  body.mass = kM;
  model.bodies.push_back(body);
  Joint slide;
  slide.name = "slide";
  slide.type = JointType::kTranslational;
  slide.body_j = BodyIndex{0};
  slide.frame_i = BodyFrame{Vec3::Zero(), Mat3::Identity()};
  slide.frame_j = BodyFrame{Vec3::Zero(), Mat3::Identity()};
  model.joints.push_back(slide);
  ForceElement spring;
  spring.name = "spring";
  spring.type = ForceType::kSpringDamper;
  spring.body_j = BodyIndex{0};
  spring.frame_i.p_BF = Vec3(0, 0, -1.0);
  spring.stiffness = kK;
  spring.damping = kC;
  spring.free_length = 1.0;
  model.elements.push_back(spring);
  model.gravity_W = Vec3(0, 0, -kG);
  model.Finalize();
  State s = model.MakeState();
  Position(s.q, BodyIndex{0}).z() = kZ0;
  const double wn = std::sqrt(kK / kM), zeta = kC / (2.0 * std::sqrt(kK * kM));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double z_eq = -kM * kG / kK;
  const double A = kZ0 - z_eq, B = zeta * wn * A / wd;
  SimulationConfig config;
  config.t_end = 2.0;
  config.output_step = 0.01;
  config.relative_tolerance = 1e-10;
  config.absolute_tolerance = 1e-12;
  Simulator sim(model, config);
  double max_error = 0.0, balance_error = 0.0, e0 = 0.0;
  sim.Run(s, [&](const OutputSample& o) {
    const double t = o.state->t;
    const double exact = z_eq + std::exp(-zeta * wn * t) * (A * std::cos(wd * t) + B * std::sin(wd * t));
    max_error = std::max(max_error, std::abs(o.state->q[2] - exact));
    const double e = o.energy.total() + o.dissipated - o.external_work;
    if (t == 0.0) e0 = e;
    balance_error = std::max(balance_error, std::abs(e - e0));
    return true;
  });
  constexpr double kTol = 1e-8;  // m: rtol 1e-10 on a 0.075 m amplitude, with a margin
  EXPECT_LE(max_error, kTol * ferro::test::TolScale());
  constexpr double kBalanceTol = 1e-6;  // J (initial energy ≈ 11 J)
  EXPECT_LE(balance_error, kBalanceTol * ferro::test::TolScale());
}

/* Spatial slider–crank (Haug): crank revolute to ground (z), rod spherical to the crank,
   universal to the slider, slider translational along x; the crank driven at ω. Kinematic
   solution: x_s = r cos θ + √(l² − r² sin² θ). */
TEST(SliderCrankValidation, SliderFollowsTheKinematicSolution) {
  constexpr double kR = 0.1, kLRod = 0.3, kOmega = 2.0 * pi;  // 1 rev/s
  Model model;
  auto add_body = [&](const char* name, double m) {
    Body b;
    b.name = name;
    b.mass = m;
    b.I_Bcm_B = Vec3(0.01, 0.01, 0.01).asDiagonal();
    model.bodies.push_back(b);
  };
  add_body("crank", 1.0);
  add_body("rod", 2.0);
  add_body("slider", 3.0);
  const double theta0 = 0.3;
  const Vec3 tip(kR * std::cos(theta0), kR * std::sin(theta0), 0.0);
  const double xs0 = kR * std::cos(theta0) + std::sqrt(kLRod * kLRod - std::pow(kR * std::sin(theta0), 2));
  const Vec3 p_slider(xs0, 0.0, 0.0);
  const Vec3 p_crank = 0.5 * tip, p_rod = 0.5 * (tip + p_slider);
  const Mat3 I3 = Mat3::Identity();
  State s = model.MakeState();
  SetPose(p_crank, I3, 0, &s);
  SetPose(p_rod, I3, 1, &s);
  SetPose(p_slider, I3, 2, &s);
  auto joint = [&](const char* name, JointType type, int bi, int bj, const Vec3& at, const Mat3& R_WF) {
    Joint j;
    j.name = name;
    j.type = type;
    j.body_i = BodyIndex{bi};
    j.body_j = BodyIndex{bj};
    const Vec3 pos[3] = {p_crank, p_rod, p_slider};
    j.frame_i = bi < 0 ? BodyFrame{at, R_WF} : FrameOn(pos[bi], I3, at, R_WF);
    j.frame_j = FrameOn(pos[bj], I3, at, R_WF);
    model.joints.push_back(j);
  };
  joint("crank_pin", JointType::kRevolute, -1, 0, Vec3::Zero(), I3);
  joint("crank_rod", JointType::kSpherical, 0, 1, tip, I3);
  /* Arms: x = world z (on the rod), y = world y (on the slider). The slider arm must not lie
     along the rod (then the rod's spin would be free: a singular universal joint). */
  Mat3 R_u;
  R_u.col(0) = Vec3::UnitZ();
  R_u.col(1) = Vec3::UnitY();
  R_u.col(2) = -Vec3::UnitX();
  joint("rod_slider", JointType::kUniversal, 1, 2, p_slider, R_u);
  joint("guide", JointType::kTranslational, -1, 2, p_slider, AxesWithZ(Vec3::UnitX()));
  Joint drive;
  drive.name = "motor";
  drive.type = JointType::kRotationDriver;
  drive.body_i = kGround;
  drive.body_j = BodyIndex{0};
  drive.frame_i = BodyFrame{Vec3::Zero(), I3};
  drive.frame_j = FrameOn(p_crank, I3, Vec3::Zero(), I3);
  drive.motion.velocity = kOmega;
  model.joints.push_back(drive);
  model.gravity_W = Vec3(0, 0, -9.81);
  model.Finalize();
  Diagnostics d;
  ASSERT_TRUE(CheckConstraintRank(model, s, &d)) << d.Format();
  InitializeDriverValues(&model, s);
  AssembleConfiguration(model, &s);
  SimulationConfig config;
  config.t_end = 2.0;
  config.output_step = 0.005;
  config.relative_tolerance = 1e-9;
  config.absolute_tolerance = 1e-11;
  Simulator sim(model, config);
  double max_error = 0.0, b0 = 0.0, max_balance = 0.0;
  sim.Run(s, [&](const OutputSample& o) {
    /* The driver's work (−λᵀ D v) closes the energy balance. */
    const double balance = o.energy.total() + o.dissipated - o.external_work;
    if (o.state->t == 0.0) b0 = balance;
    max_balance = std::max(max_balance, std::abs(balance - b0));
    const double th = theta0 + kOmega * o.state->t;
    const double exact = kR * std::cos(th) + std::sqrt(kLRod * kLRod - std::pow(kR * std::sin(th), 2));
    max_error = std::max(max_error, std::abs(o.state->q[14] - exact));
    return true;
  });
  constexpr double kTol = 1e-7;  // m: CVODE rtol 1e-9 plus Baumgarte drift, 2 revolutions
  EXPECT_LE(max_error, kTol * ferro::test::TolScale());
  constexpr double kBalanceTol = 1e-6;  // J; kinetic energy ≈ 0.3 J, rtol 1e-9
  EXPECT_LE(max_balance, kBalanceTol * ferro::test::TolScale());
  RecordProperty("slider_error_m", std::to_string(max_error));
}

TEST(SliderCrankValidation, PlanarAllRevoluteModelIsReportedRedundant) {
  /* The planar slider–crank built with parallel revolute joints is over-constrained in 3D. */
  Model model;
  for (const char* name : {"crank", "rod"}) {
    Body b;
    b.name = name;
    model.bodies.push_back(b);
  }
  State s = model.MakeState();
  const Vec3 p_crank(0.05, 0, 0), p_rod(0.25, 0, 0);
  SetPose(p_crank, Mat3::Identity(), 0, &s);
  SetPose(p_rod, Mat3::Identity(), 1, &s);
  auto rev = [&](const char* name, int bi, int bj, const Vec3& at) {
    Joint j;
    j.name = name;
    j.type = JointType::kRevolute;
    j.body_i = BodyIndex{bi};
    j.body_j = BodyIndex{bj};
    const Vec3 pos[2] = {p_crank, p_rod};
    j.frame_i = bi < 0 ? BodyFrame{at, Mat3::Identity()} : BodyFrame{at - pos[bi], Mat3::Identity()};
    j.frame_j = BodyFrame{at - pos[bj], Mat3::Identity()};
    j.where = SourceLocation{"crank.yaml", 20 + bj, 3};
    model.joints.push_back(j);
  };
  rev("pin", -1, 0, Vec3::Zero());
  rev("crank_rod", 0, 1, Vec3(0.1, 0, 0));
  rev("rod_ground", -1, 1, Vec3(0.4, 0, 0));  // a four-bar with a fixed rocker pin: redundant
  model.Finalize();
  Diagnostics d;
  EXPECT_FALSE(CheckConstraintRank(model, s, &d));
  ASSERT_GE(d.error_count(), 1);
  EXPECT_NE(d.Format().find("joints.rod_ground"), std::string::npos) << d.Format();
}

/* Torque-free body, inertia diag(1, 2, 3), spun about the intermediate axis with a small
   perturbation: the Dzhanibekov (tennis-racket) flip, with H_W and T conserved. */
TEST(FreeBodyValidation, DzhanibekovFlipConservesMomentumAndEnergy) {
  Model model;
  Body b;
  b.name = "wing_nut";
  b.mass = 1.0;
  b.I_Bcm_B = Vec3(1.0, 2.0, 3.0).asDiagonal();
  model.bodies.push_back(b);
  model.gravity_W.setZero();
  model.Finalize();
  State s = model.MakeState();
  AngularVelocity(s.v, BodyIndex{0}) = Vec3(1e-3, 5.0, 1e-3);
  SimulationConfig config;
  config.t_end = 20.0;
  config.output_step = 0.01;
  config.relative_tolerance = 1e-10;
  config.absolute_tolerance = 1e-12;
  Simulator sim(model, config);
  Vec3 H0 = Vec3::Zero();
  double T0 = 0.0, max_dH = 0.0, max_dT = 0.0, min_wy = 1e9, max_wy = -1e9;
  int sign_changes = 0;
  double last_wy = 5.0;
  sim.Run(s, [&](const OutputSample& o) {
    const Vec3 w = AngularVelocity(o.state->v, BodyIndex{0});
    const Vec3 H = o.workspace->R_WB[0] * (b.I_Bcm_B * w);
    if (o.state->t == 0.0) {
      H0 = H;
      T0 = o.energy.kinetic;
    }
    max_dH = std::max(max_dH, (H - H0).norm() / H0.norm());
    max_dT = std::max(max_dT, std::abs(o.energy.kinetic - T0) / T0);
    if ((w.y() > 0) != (last_wy > 0)) ++sign_changes;
    last_wy = w.y();
    min_wy = std::min(min_wy, w.y());
    max_wy = std::max(max_wy, w.y());
    return true;
  });
  constexpr double kTol = 1e-7;  // relative, 20 s at rtol 1e-10
  EXPECT_LE(max_dH, kTol * ferro::test::TolScale());
  EXPECT_LE(max_dT, kTol * ferro::test::TolScale());
  EXPECT_GE(sign_changes, 2) << "the intermediate-axis spin must flip";
  EXPECT_LT(min_wy, -4.9);  // it flips fully to about −5 rad/s
}

/* A 1000 kg box on four vertical bushings of different stiffness at the corners (±a, ±b):
   the hand calculation of the linear small-rotation equilibrium
     Σ kᵢ wᵢ = −m g,  Σ kᵢ wᵢ yᵢ = 0,  Σ kᵢ wᵢ xᵢ = 0,  wᵢ = z + φ yᵢ − θ xᵢ. */
TEST(StaticEquilibriumValidation, BoxOnFourSpringsMatchesHandCalculation) {
  constexpr double kM = 1000.0, kG = 9.81, kA = 1.2, kB = 0.8;
  const double k[4] = {1e6, 2e6, 1.5e6, 3e6};
  const double xs[4] = {kA, kA, -kA, -kA}, ys[4] = {kB, -kB, kB, -kB};
  Model model;
  Body body;
  body.name = "box";
  body.mass = kM;
  body.I_Bcm_B = Vec3(200.0, 500.0, 600.0).asDiagonal();
  model.bodies.push_back(body);
  for (int i = 0; i < 4; ++i) {
    ForceElement e;
    e.name = "spring" + std::to_string(i);
    e.type = ForceType::kBushing;
    e.body_j = BodyIndex{0};
    e.frame_i.p_BF = Vec3(xs[i], ys[i], 0.0);  // at cm height: no roll–lateral coupling
    e.frame_j.p_BF = Vec3(xs[i], ys[i], 0.0);
    e.stiffness6 << 1e4, 1e4, k[i], 0.0, 0.0, 0.0;
    model.elements.push_back(e);
  }
  model.gravity_W = Vec3(0, 0, -kG);
  model.Finalize();
  State s = model.MakeState();
  const StaticResult r = SolveStaticEquilibrium(model, nullptr, StaticConfig{}, &s);
  ASSERT_TRUE(r.converged) << "residual " << r.residual;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 4; ++i) {
    const Eigen::RowVector3d row(1.0, ys[i], -xs[i]);
    A.row(0) += k[i] * row;
    A.row(1) += k[i] * ys[i] * row;
    A.row(2) += k[i] * xs[i] * row;
  }
  const Vec3 hand = A.fullPivLu().solve(Vec3(-kM * kG, 0.0, 0.0));  // z, φ, θ
  const Vec3 rpy = RollPitchYawFromRotation(RotationFromEulerParameters(EulerParameters(s.q, BodyIndex{0})));
  /* The hand calculation is linear in the angles (~2e-3 rad): the difference is second
     order, ~1e-6 of the deflection. */
  constexpr double kRelTol = 1e-4;
  EXPECT_NEAR(Position(s.q, BodyIndex{0}).z(), hand[0], kRelTol * std::abs(hand[0]) * ferro::test::TolScale());
  EXPECT_NEAR(rpy[0], hand[1], kRelTol * std::abs(hand[0]) * ferro::test::TolScale());
  EXPECT_NEAR(rpy[1], hand[2], kRelTol * std::abs(hand[0]) * ferro::test::TolScale());
  EXPECT_GT(std::abs(hand[1]), 1e-4) << "the case must tilt";
}

TEST(ExternalForces, ConstantForceOnAFreeBodyGivesUniformAcceleration) {
  Model model;
  Body b;
  b.name = "puck";
  b.mass = 4.0;
  model.bodies.push_back(b);
  model.gravity_W.setZero();
  model.Finalize();
  SimulationConfig config;
  config.t_end = 1.0;
  config.output_step = 0.1;
  Simulator sim(model, config);
  State s = model.MakeState();
  double x_end = 0.0, work = 0.0;
  sim.Run(s, [&](const OutputSample& o) {
    /* The load is switched on at t = 0.5 s, at a communication time. */
    if (std::abs(o.state->t - 0.5) < 1e-12) sim.SetExternalForce(BodyIndex{0}, Vec3(8.0, 0, 0), Vec3::Zero());
    x_end = o.state->q[0];
    work = o.external_work;
    return true;
  });
  constexpr double kTol = 1e-6;  // m; CVODE default tolerances on a quadratic motion
  EXPECT_NEAR(x_end, 0.5 * 2.0 * 0.25, kTol * ferro::test::TolScale());     // a = 2 m/s² for 0.5 s
  EXPECT_NEAR(work, 0.5 * 4.0 * 1.0, 10 * kTol * ferro::test::TolScale());  // ½ m v², v = 1 m/s
}

// A right-hand side that cannot be evaluated at a trial state (RecoverableError: a wheel far off
// its rail in an over-long trial step) makes CVODE retry with a smaller step; the run goes on
// and matches an undisturbed one. If it cannot be evaluated at all, the run stops with its message.
TEST(Simulator, RecoverableRhsFailuresAreRetriedAndPersistentOnesReported) {
  for (SimulationConfig::Method method : {SimulationConfig::Method::kAdams, SimulationConfig::Method::kBdf}) {
    const auto run = [&](int failures, double* theta_end) {
      test::Pendulum p = test::MakePendulum(1.0, 1.0, 0.01, 0.5);
      SimulationConfig config;
      config.method = method;
      config.t_end = 1.0;
      config.output_step = 0.1;
      config.relative_tolerance = 1e-9;
      config.absolute_tolerance = 1e-11;
      Simulator sim(p.model, config);
      int left = failures;
      sim.SetAppliedForce([&left](const State& st, ExternalLoads*) {
        if (st.t > 0.3 && left != 0) {
          if (left > 0) --left;
          throw RecoverableError("trial state rejected (test)");
        }
      });
      sim.Run(p.state, [&](const OutputSample& o) {
        *theta_end = PendulumAngle(*o.state);
        return true;
      });
    };
    double reference = 0.0, retried = 0.0;
    run(0, &reference);
    EXPECT_NO_THROW(run(3, &retried));
    // rad. The retried steps take another path through CVODE's step-size control, so the two
    // runs agree only to the integration error: rtol 1e-9 on an angle below 1 rad, with margin.
    constexpr double kRetriedPathTol = 1e-6;
    EXPECT_NEAR(retried, reference, kRetriedPathTol * ferro::test::TolScale());
    try {
      run(-1, &retried);  // every call after 0.3 s fails
      ADD_FAILURE() << "expected the run to stop";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("trial state rejected (test)"), std::string::npos) << e.what();
    }
  }
}

TEST(Simulator, BdfIntegratesAStiffSpring) {
  test::Pendulum p = test::MakePendulum(1.0, 1.0, 0.01, 0.5);
  SimulationConfig config;
  config.method = SimulationConfig::Method::kBdf;
  config.t_end = 1.0;
  config.output_step = 0.1;
  config.relative_tolerance = 1e-8;
  config.absolute_tolerance = 1e-10;
  Simulator sim(p.model, config);
  double e0 = 0.0, de = 0.0;
  sim.Run(p.state, [&](const OutputSample& o) {
    if (o.state->t == 0.0) e0 = o.energy.total();
    de = std::max(de, std::abs(o.energy.total() - e0));
    return true;
  });
  constexpr double kTol = 1e-5;  // J, BDF at rtol 1e-8 over 1 s
  EXPECT_LE(de, kTol * ferro::test::TolScale());
}

}  // namespace
}  // namespace ferro::multibody
