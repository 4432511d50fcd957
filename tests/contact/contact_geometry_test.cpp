// Contact geometry: conical wheels on knife-edge rails against the exact solution; the Newton
// search against an independent brute-force minimum-distance search over the Manchester
// sweep; invariance under a rigid motion of the whole set-up; warm start; seating errors.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "common/error.h"
#include "contact/contact_geometry.h"
#include "contact/standard_profiles.h"
#include "contact/wheel_rail_contact.h"

namespace ferro::contact {
namespace {

constexpr double kGamma = 0.05;    // cone slope tan γ
constexpr double kKnife = 0.2e-3;  // "knife edge": rail cap radius, m

ProfilePoints Cone() {
  ProfilePoints p;
  p.kind = ProfileKind::kWheel;
  p.source = "cone";
  for (int k = 0; k <= 100; ++k) {
    const double y = -0.05 + 1e-3 * k;
    p.y.push_back(y);
    p.z.push_back(kGamma * y);
    p.line.push_back(0);
  }
  return p;
}

ProfilePoints KnifeEdge() {
  ProfilePoints p;
  p.kind = ProfileKind::kRail;
  p.source = "knife";
  for (int k = -200; k <= 200; ++k) {
    const double t = 1.4 * k / 200.0;
    p.y.push_back(kKnife * std::sin(t));
    p.z.push_back(kKnife * (std::cos(t) - 1.0));
    p.line.push_back(0);
  }
  return p;
}

WheelsetTrackSetup ConeSetup() {
  WheelsetTrackSetup s;
  s.wheel = {Cone(), Cone()};
  s.rail = {KnifeEdge(), KnifeEdge()};
  s.back_to_back = 1.4;            // tape circle 0.75 m from the axle centre
  s.flange_back = {-0.05, -0.05};  // the cone has no flange: its first point
  s.gauge_depth = 0.1e-3;
  const Profile r = Profile::Build(KnifeEdge());
  const double y_g = r.Eval(r.FirstCrossingOfHeight(r.z_top() - s.gauge_depth)).y;
  s.gauge = 2.0 * (0.75 + y_g);  // rail cap centres at ±0.75 m
  return s;
}

/* Exact reference: cones of slope γ (radius r0 − γ(|x_a| − 0.75) along the axle coordinate x_a)
   touching circles of radius ρk centred at (±0.75, −ρk) in T. Unknowns: height z and roll φ.
   Returns the rolling radii and the contact angles. */
void ExactCone(double y, double* r_left, double* r_right, double* gamma_left, double* gamma_right) {
  const double r0 = 0.46;
  double z = r0, phi = 0.0;
  const auto residual = [&](double zz, double ph, int side, double* rr, double* ga) {
    const double sg = side == 0 ? 1.0 : -1.0;
    const double cy = sg * 0.75 - y, cz = -kKnife - zz;  // cap centre relative to the axle centre, in T
    // Into the wheelset frame (roll about x by ph).
    const double xa = std::cos(ph) * cy + std::sin(ph) * cz;
    const double rad = std::sqrt(std::pow(-std::sin(ph) * cy + std::cos(ph) * cz, 2));
    const double u = sg * xa;  // axial coordinate towards the field side
    const double rho = r0 - kGamma * (u - 0.75);
    const double c = 1.0 / std::sqrt(1.0 + kGamma * kGamma);
    // Contact point = centre moved by ρk along the cone normal (towards the axle, tilted).
    const double rad_c = rad - kKnife * c, u_c = u + kKnife * kGamma * c * 1.0;
    *rr = r0 - kGamma * (u_c - 0.75);
    *ga = std::atan(kGamma) + sg * ph;
    return (rad - rho) * c - kKnife;  // distance of the centre from the cone minus ρk
    (void)rad_c;
  };
  for (int it = 0; it < 50; ++it) {
    double rr = 0, ga = 0;
    const double f0 = residual(z, phi, 0, &rr, &ga), f1 = residual(z, phi, 1, &rr, &ga);
    const double h = 1e-9;
    const double a00 = (residual(z + h, phi, 0, &rr, &ga) - f0) / h, a01 = (residual(z, phi + h, 0, &rr, &ga) - f0) / h;
    const double a10 = (residual(z + h, phi, 1, &rr, &ga) - f1) / h, a11 = (residual(z, phi + h, 1, &rr, &ga) - f1) / h;
    const double det = a00 * a11 - a01 * a10;
    z -= (a11 * f0 - a01 * f1) / det;
    phi -= (-a10 * f0 + a00 * f1) / det;
  }
  residual(z, phi, 0, r_left, gamma_left);
  residual(z, phi, 1, r_right, gamma_right);
}

// The flange-back warning: a flange back more than 5 mm outside the wheel profile's first point
// (a measured wheel may start a few mm up its back face) or more than 2 mm inside it is reported;
// within those bounds it is not. The cone starts at y = −50 mm.
TEST(WheelsetTrackGeometry, WarnsOfAFlangeBackFarFromTheProfilesFirstPoint) {
  for (const auto& [flange_back, warns] :
       {std::pair{-0.0551, true}, std::pair{-0.0545, false}, std::pair{-0.0485, false}, std::pair{-0.0479, true}}) {
    WheelsetTrackSetup s = ConeSetup();
    s.flange_back = {flange_back, flange_back};
    s.back_to_back = 1.4 + 2.0 * (flange_back + 0.05);  // the tape circle stays 0.75 m out
    Diagnostics d;
    const WheelsetTrackGeometry g = WheelsetTrackGeometry::Build(s, &d);
    EXPECT_TRUE(g.ok()) << d.Format();
    EXPECT_EQ(d.Format().find("flange_back") != std::string::npos, warns) << flange_back << ": " << d.Format();
  }
}

TEST(ConicalWheelsOnKnifeEdgeRails, RollingRadiusDifferenceAndContactAngleAreExact) {
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(ConeSetup(), &d);
  ASSERT_TRUE(g.ok()) << d.Format();
  ContactSearchWorkspace ws;
  std::array<WheelContacts, 2> c;
  // Tolerances: the solver's convergence (1e-11 m) and the spline of the 0.2 mm cap (its
  // curvature is resolved to ~1e-4 relative, giving ~1e-9 m on the contact position).
  constexpr double kRadius = 2e-9, kAngle = 1e-6;
  for (double y : {-0.008, -0.003, 0.0, 0.001, 0.004, 0.009}) {
    SolveRigidContact(g, y, 0.0, &ws, &c);
    double rl = 0, rr = 0, gl = 0, gr = 0;
    ExactCone(y, &rl, &rr, &gl, &gr);
    const double dr = c[0].points[0].rolling_radius - c[1].points[0].rolling_radius;
    EXPECT_NEAR(dr, rl - rr, kRadius * test::TolScale()) << "y = " << y;
    // To first order Δr = 2γy; the roll of the wheelset moves the contacts along the axle by
    // about r0·φ, which adds ~3 % at these amplitudes (the exact value above includes it).
    EXPECT_NEAR(dr, 2.0 * kGamma * y, 0.05 * std::abs(2.0 * kGamma * y) + 1e-12) << "first order: 2 γ y";
    EXPECT_NEAR(c[0].points[0].contact_angle, gl, kAngle * test::TolScale()) << "y = " << y;
    EXPECT_NEAR(c[1].points[0].contact_angle, gr, kAngle * test::TolScale()) << "y = " << y;
  }
}

/* The cause of the EN 15302 conicities being 5-10 % high: Δr must be a function of the wheels'
   displacement over the rails, which for a rolled wheelset is y + r0·φ, not the axle centre's y.
   With the profiles translated (level wheels) a cone on a knife edge has Δr = 2γy exactly; the
   rolled wheelset's Δr(y) is larger by the factor 1 + r0γ/b (3.1 % here), which the old Δr carried. */
TEST(ConicalWheelsOnKnifeEdgeRails, TranslatedProfilesGiveTheConesDeltaRExactly) {
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(ConeSetup(), &d);
  ASSERT_TRUE(g.ok()) << d.Format();
  const std::vector<double> ys = {-0.008, -0.003, 0.001, 0.004, 0.009};
  const auto level = CalcRollingRadiusDifference(g, ys, RigidSeat::kLevelWheels);
  const auto rolled = CalcRollingRadiusDifference(g, ys, RigidSeat::kWheelset);
  constexpr double kRadius = 2e-9;  // m, as above: solver convergence and the cap's spline
  const double roll_gain = 1.0 + 0.46 * kGamma / 0.75;
  for (size_t i = 0; i < ys.size(); ++i) {
    EXPECT_NEAR(level[i], 2.0 * kGamma * ys[i], kRadius * test::TolScale()) << "y = " << ys[i];
    // The rolled wheelset's contacts sit r0·φ further out; to first order Δr·(1 + r0 γ/b).
    EXPECT_NEAR(rolled[i] / level[i], roll_gain, 2e-3) << "y = " << ys[i];
  }
}

WheelsetTrackSetup Manchester() {
  WheelsetTrackSetup s;
  s.wheel = {MakeS1002(), MakeS1002()};
  s.rail = {Make60E1(), Make60E1()};
  s.rail_inclination = std::atan(1.0 / 40.0);
  return s;
}

TEST(ContactSearch, NewtonAndBruteForceAgreeOverTheManchesterSweep) {
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(Manchester(), &d);
  ASSERT_TRUE(g.ok()) << d.Format();
  ContactSearchWorkspace ws;
  std::array<WheelContacts, 2> rigid;
  constexpr double kAgree = 0.01e-3;  // the acceptance criterion: 0.01 mm
  double worst = 0.0;
  int compared = 0, flange = 0;
  for (int k = 0; k <= 20; k += 2) {
    const double y = 0.5e-3 * k, yaw = 1.2e-3 * k;
    WheelsetPose pose = SolveRigidContact(g, y, yaw, &ws, &rigid);
    pose.z -= 0.05e-3;  // 0.05 mm into the rails: every contact zone penetrates
    const auto X_TS = g.PoseToTransform(pose);
    for (Side side : {Side::kLeft, Side::kRight}) {
      WheelContacts newton, brute;
      g.CalcWheelContacts(side, X_TS, g.X_TR(side), &ws, &newton);
      g.CalcWheelContactsBruteForce(side, X_TS, g.X_TR(side), &brute);
      for (int i = 0; i < newton.count; ++i) {
        if (newton.points[i].gap > 0.0) continue;
        double best = 1e9;
        int j_best = -1;
        for (int j = 0; j < brute.count; ++j) {
          const double dd = (newton.points[i].p_TCr - brute.points[j].p_TCr).norm();
          if (dd < best) {
            best = dd;
            j_best = j;
          }
        }
        ASSERT_GE(j_best, 0) << "y = " << y << ": brute force found no contact";
        const double dw = (newton.points[i].p_TCw - brute.points[j_best].p_TCw).norm();
        worst = std::max({worst, best, dw});
        EXPECT_LT(best, kAgree * test::TolScale()) << "y = " << y * 1e3 << " mm, " << ToString(side);
        EXPECT_LT(dw, kAgree * test::TolScale()) << "y = " << y * 1e3 << " mm, " << ToString(side);
        EXPECT_NEAR(newton.points[i].gap, brute.points[j_best].gap, 1e-9 * test::TolScale());
        ++compared;
        if (newton.points[i].contact_angle > 0.5) ++flange;
      }
    }
  }
  EXPECT_GT(compared, 22);
  EXPECT_GT(flange, 0) << "the sweep should reach flange contact";
  RecordProperty("worst_distance_mm", std::to_string(worst * 1e3));
  std::printf("Newton vs brute force: %d contacts (%d flange), worst distance %.3g mm\n", compared, flange,
              worst * 1e3);
}

TEST(ContactSearch, InvariantUnderRigidMotionOfTheWholeSetup) {
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(Manchester(), &d);
  ASSERT_TRUE(g.ok()) << d.Format();
  WheelsetPose pose;
  pose.y = 4e-3;
  pose.yaw = 5e-3;
  pose.roll = 1e-3;
  pose.z = -0.1e-3;
  const Eigen::Isometry3d X_TS = g.PoseToTransform(pose);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.3, Vec3(0.2, -0.5, 0.8).normalized()).toRotationMatrix();
  X.translation() = Vec3(12.0, -3.0, 0.7);
  constexpr double kLength = 1e-10, kAngle = 1e-8;  // round-off of a 12 m transform, Newton tolerance
  for (Side side : {Side::kLeft, Side::kRight}) {
    ContactSearchWorkspace ws1, ws2;
    WheelContacts a, b;
    g.CalcWheelContacts(side, X_TS, g.X_TR(side), &ws1, &a);
    g.CalcWheelContacts(side, X * X_TS, X * g.X_TR(side), &ws2, &b);
    ASSERT_EQ(a.count, b.count);
    for (int i = 0; i < a.count; ++i) {
      EXPECT_NEAR(a.points[i].gap, b.points[i].gap, kLength * test::TolScale());
      EXPECT_LT((X * a.points[i].p_TCr - b.points[i].p_TCr).norm(), kLength * test::TolScale());
      EXPECT_NEAR(a.points[i].rolling_radius, b.points[i].rolling_radius, kLength * test::TolScale());
      EXPECT_LT((X.linear() * a.points[i].R_TC - b.points[i].R_TC).norm(), kAngle * test::TolScale());
    }
  }
}

TEST(ContactSearch, YawedFlangeContactLeadsTheAxle) {
  // Positive yaw turns the front of the left wheel towards the left rail: its flange contact lies
  // ahead of the axle. Tangency n_w·Rx = 0 gives sin θ = tan γ_w tan ψ, i.e. a lead
  // x_S = ρ tan γ tan ψ in the wheelset frame (the track-frame x is smaller by ψ·y_S).
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(Manchester(), &d);
  ASSERT_TRUE(g.ok()) << d.Format();
  ContactSearchWorkspace ws;
  std::array<WheelContacts, 2> c;
  const double yaw = 15e-3;
  const WheelsetPose pose = SolveRigidContact(g, 7e-3, yaw, &ws, &c);
  const ContactPoint f = c[0].points[0];
  ASSERT_GT(f.contact_angle, 1.0);  // flange contact
  const Vec3 p_S = g.PoseToTransform(pose).inverse() * f.p_TCw;
  const double lead = f.rolling_radius * std::tan(f.contact_angle) * std::tan(yaw);
  std::printf("flange lead %.3f mm in S (estimate %.3f mm), %.3f mm in T\n", p_S.x() * 1e3, lead * 1e3,
              f.p_TCr.x() * 1e3);
  EXPECT_GT(p_S.x(), 0.0);
  // The estimate uses the angle of the normal in T (the wheel's own angle differs by the roll,
  // ~6 mrad here): a few %.
  constexpr double kEstimate = 0.03;  // measured 1.2 %
  EXPECT_NEAR(p_S.x(), lead, kEstimate * lead * test::TolScale());
  // Mirror image: y → −y, ψ → −ψ puts the same contact on the right wheel.
  ContactSearchWorkspace ws2;
  SolveRigidContact(g, -7e-3, -yaw, &ws2, &c);
  EXPECT_NEAR(c[1].points[0].p_TCr.x(), f.p_TCr.x(), 1e-9 * test::TolScale());
  EXPECT_NEAR(c[1].points[0].contact_angle, f.contact_angle, 1e-9 * test::TolScale());
}

TEST(ContactSearch, RailDisplacementEqualsTheOppositeWheelsetDisplacement) {
  // A rail moved by (Δy, Δz) and rolled by Δφ about its own origin (a flexible-rail state) gives
  // the same relative geometry as the wheelset moved by the inverse motion.
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(Manchester(), &d);
  ASSERT_TRUE(g.ok()) << d.Format();
  WheelsetPose pose;
  pose.y = 2e-3;
  pose.z = -0.1e-3;
  pose.yaw = 3e-3;
  const Eigen::Isometry3d X_TS = g.PoseToTransform(pose);
  Eigen::Isometry3d D = Eigen::Isometry3d::Identity();  // rail motion in T about the rail origin
  D.linear() = Eigen::AngleAxisd(2e-3, Vec3::UnitX()).toRotationMatrix();
  D.translation() = Vec3(0.0, 0.8e-3, -0.3e-3);
  const Eigen::Isometry3d X_TR = g.X_TR(Side::kLeft);
  const Eigen::Isometry3d X_TR_moved = X_TR * D;
  ContactSearchWorkspace ws1, ws2;
  WheelContacts a, b;
  g.CalcWheelContacts(Side::kLeft, X_TS, X_TR_moved, &ws1, &a);
  g.CalcWheelContacts(Side::kLeft, X_TR * D.inverse() * X_TR.inverse() * X_TS, X_TR, &ws2, &b);
  ASSERT_EQ(a.count, b.count);
  ASSERT_GT(a.count, 0);
  constexpr double kLength = 1e-11;
  EXPECT_NEAR(a.points[0].gap, b.points[0].gap, kLength * test::TolScale());
  EXPECT_NEAR(a.points[0].y_rail, b.points[0].y_rail, 1e-9 * test::TolScale());
  // And the rail moved up by 0.3 mm closes the gap by 0.3 mm × n_z.
  WheelContacts c;
  Eigen::Isometry3d up = X_TR;
  up.translation().z() += 0.3e-3;
  ContactSearchWorkspace ws3;
  g.CalcWheelContacts(Side::kLeft, X_TS, X_TR, &ws3, &a);
  g.CalcWheelContacts(Side::kLeft, X_TS, up, &ws3, &c);
  EXPECT_NEAR(a.points[0].gap - c.points[0].gap, 0.3e-3 * a.points[0].R_TC(2, 2), 2e-8 * test::TolScale());
}

TEST(ContactSearch, WarmStartGivesTheSameContactsInFewerIterations) {
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(Manchester(), &d);
  ASSERT_TRUE(g.ok()) << d.Format();
  ContactSearchWorkspace warm, cold;
  cold.warm_start = false;
  int it_warm = 0, it_cold = 0;
  for (int k = 0; k < 50; ++k) {
    WheelsetPose pose;
    pose.y = 3e-3 + 1e-5 * k;
    pose.z = -0.05e-3;
    const auto X = g.PoseToTransform(pose);
    WheelContacts a, b;
    g.CalcWheelContacts(Side::kLeft, X, g.X_TR(Side::kLeft), &warm, &a);
    g.CalcWheelContacts(Side::kLeft, X, g.X_TR(Side::kLeft), &cold, &b);
    ASSERT_EQ(a.count, b.count);
    EXPECT_LT((a.points[0].p_TCr - b.points[0].p_TCr).norm(), 1e-9 * test::TolScale());
    if (k > 0) {
      it_warm += a.points[0].iterations;
      it_cold += b.points[0].iterations;
    }
  }
  EXPECT_LT(it_warm, it_cold);
}

TEST(WheelsetSeating, GaugeTooNarrowForTheFlangesIsReported) {
  WheelsetTrackSetup s = Manchester();
  s.gauge = 1.400;
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(s, &d);
  EXPECT_FALSE(g.ok());
  EXPECT_NE(d.Format().find("the wheelset cannot be seated"), std::string::npos) << d.Format();
  EXPECT_NE(d.Format().find("expected back_to_back + 2 × flange thickness < gauge"), std::string::npos);
}

TEST(WheelsetSeating, BackToBackInMillimetresIsReported) {
  WheelsetTrackSetup s = Manchester();
  s.back_to_back = 1.0;  // tape circles far inside the rails
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(s, &d);
  EXPECT_FALSE(g.ok());
  EXPECT_NE(d.Format().find("outside the rail head"), std::string::npos) << d.Format();
}

TEST(WheelsetSeating, WheelOffTheRailThrowsANumericalError) {
  Diagnostics d;
  const auto g = WheelsetTrackGeometry::Build(Manchester(), &d);
  ContactSearchWorkspace ws;
  std::array<WheelContacts, 2> c;
  EXPECT_THROW(SolveRigidContact(g, 0.2, 0.0, &ws, &c), NumericalError);
}

}  // namespace
}  // namespace ferro::contact
