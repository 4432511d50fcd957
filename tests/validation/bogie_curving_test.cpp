// Steady curving of a bogie against the linear steady-state curving solution (Wickens 2003,
// ch. 5; Garg & Dukkipati 1984, ch. 7; docs/references.md), solved here independently of the
// multibody code: the Manchester vehicle 1 bogie (examples/manchester-vehicle1/bogie.yaml, its
// primary suspension, a ballast for the car body's share of the load) on conical wheels
// (tan γ = 0.05) over crowned rails, slowly (10 m/s) through a clothoid into a level curve of
// R = 3000 m, on rigid track. On the arc the bogie settles where creep forces and primary
// suspension balance.
//
// Linear quasi-static model (y outward, ψ the heading towards outward, both relative to the
// track at each wheelset; wheelsets i = 1, 2 at x_i = ±a from the bogie centre; frame y_b, ψ_b):
//   wheelset lateral:  2 f22 ψ_i − k_y (y_i − y_b − x_i ψ_b) + m_w V²/R = 0
//   wheelset yaw:     −2 f11 b (λ y_i / r0 − b/R) − k_ψ (ψ_i − x_i/R − ψ_b) = 0
//   frame lateral:     Σ k_y (y_i − y_b − x_i ψ_b) + m_f V²/R = 0
//   frame yaw:         Σ [k_ψ (ψ_i − x_i/R − ψ_b) + x_i k_y (y_i − y_b − x_i ψ_b)] = 0
// (the track's own sag x_i²/2R under the chord, equal at both wheelsets, is absorbed by y_b).
// f11, f22 are Kalker's linear coefficients G a b C11, G a b C22 of each wheel's Hertz patch
// under its static load, k_y, k_ψ the primary's per wheelset; λ the wheelset's own
// rolling-radius gradient on these rails; m_w the wheelset with its axleboxes, m_f the frame
// with the ballast (the centrifugal force is small, 0.8 kN at V²/R = 0.033 m/s², but it is what
// makes the two angles of attack differ: without it the model misses them by 5.7 and 5.2 %).
// Left out: the gravitational stiffness (the cones' contact angle does not change with y), spin
// and the wheel-load transfer.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "../cosim/cosim_test_models.h"
#include "io/mbs_model_file.h"

namespace ferro::cosim {
namespace {

/* The bogie's two wheelsets: lateral position and yaw in T along the run. */
class BogieRecorder final : public RunObserver {
 public:
  std::vector<double> t, y1, psi1, y2, psi2, q1;
  bool OnFrame(const RunFrame& f) override {
    t.push_back(f.t);
    y1.push_back((*f.wheelsets)[0].y);
    psi1.push_back((*f.wheelsets)[0].yaw);
    y2.push_back((*f.wheelsets)[1].y);
    psi2.push_back((*f.wheelsets)[1].yaw);
    q1.push_back((*f.wheels)[0].Q);
    return true;
  }
};

double MeanAfter(const std::vector<double>& t, const std::vector<double>& x, double t0) {
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) {
      sum += x[i];
      ++n;
    }
  return n > 0 ? sum / n : NAN;
}

// Ballast fixed on the frame: the car body's share that the bushings' preloads carry
// (8 × 22 826.64 N / 9.81 m/s²), so that the bogie rests at its design height on its own.
constexpr double kBallast = 8.0 * 22826.64375 / 9.81;

CoupledModel BogieOnCones(double V, double R, double duration) {
  CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, V, duration, 800.0);
  const std::string text = fmt::format(
      "gravity: [0, 0, -9.81]\n"
      "subsystems:\n"
      "  bogie: {{file: bogie.yaml}}\n"
      "instances:\n"
      "  - {{name: bogie, subsystem: bogie, position: [0, 0, 0]}}\n"
      "bodies:\n"
      "  - {{name: ballast, mass: {}, inertia: [10000, 20000, 20000], position: [0, 0, 0.6], box: [2, 2, 0.2]}}\n"
      "joints:\n"
      "  - {{name: ballast_on_frame, type: fixed, body_i: bogie.frame, body_j: ballast, at: [0, 0, 0.6]}}\n",
      kBallast);
  Diagnostics d;
  io::MbsSpec mbs = io::ParseMbsModel(text, "bogie-with-ballast.yaml",
                                      std::string(FERRO_EXAMPLES_DIR) + "/manchester-vehicle1", {}, &d);
  EXPECT_FALSE(d.has_errors()) << d.Format();
  m.vehicle = mbs.model;
  m.vehicle_initial = mbs.initial;
  m.wheelsets = {m.vehicle.BodyByName("bogie.wheelset_front"), m.vehicle.BodyByName("bogie.wheelset_rear")};
  m.carbody = m.vehicle.BodyByName("bogie.frame");
  m.run.initial_lateral_offset = 0.0;
  m.run.start_s = 10.0;
  m.run.track_time_step = 1e-3;
  m.contact_parameters.normal.min_impact_velocity = 1.0;
  // The vehicle examples' integrator (Adams, 1e-6 / 1e-8), not the free wheelset's tight BDF.
  m.run.vehicle_bdf = false;
  m.run.vehicle_rtol = 1e-6;
  m.run.vehicle_atol = 1e-8;
  EXPECT_TRUE(test::PutOnCurve(&m, 20.0, 60.0, R, 700.0, &d)) << d.Format();
  return m;
}

struct LinearCurving {
  double y1, psi1, y2, psi2, y_b, psi_b;  // outward convention
};

struct BogieData {
  double f11, f22;    // Kalker coefficients per wheel, N
  double k_y, k_psi;  // primary per wheelset, N/m and N m/rad
  double lambda, r0, b, a;
  double m_w, m_f;  // wheelset group and frame group masses, kg
};

LinearCurving SolveLinearCurving(const BogieData& q, double V, double R) {
  const double f11 = q.f11, f22 = q.f22, k_y = q.k_y, k_psi = q.k_psi, lambda = q.lambda, r0 = q.r0, b = q.b, a = q.a;
  const double centrifugal = V * V / R;
  // Unknowns [y1, ψ1, y2, ψ2, y_b, ψ_b]; x1 = +a, x2 = −a.
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  const double x[2] = {a, -a};
  for (int i = 0; i < 2; ++i) {
    const int y = 2 * i, p = 2 * i + 1;
    // 2 f22 ψ_i − k_y (y_i − y_b − x_i ψ_b) = 0
    A(y, p) = 2.0 * f22;
    A(y, y) = -k_y;
    A(y, 4) = k_y;
    A(y, 5) = k_y * x[i];
    rhs(y) = -q.m_w * centrifugal;
    // −2 f11 b λ/r0 y_i − k_ψ (ψ_i − ψ_b) = −2 f11 b²/R − k_ψ x_i/R
    A(p, y) = -2.0 * f11 * b * lambda / r0;
    A(p, p) = -k_psi;
    A(p, 5) = k_psi;
    rhs(p) = -2.0 * f11 * b * b / R - k_psi * x[i] / R;
    // frame lateral: Σ k_y (y_i − y_b − x_i ψ_b) = 0
    A(4, y) += k_y;
    A(4, 4) -= k_y;
    A(4, 5) -= k_y * x[i];
    // frame yaw: Σ k_ψ (ψ_i − ψ_b) + x_i k_y (y_i − y_b − x_i ψ_b) = Σ k_ψ x_i/R (= 0)
    A(5, p) += k_psi;
    A(5, 5) -= k_psi;
    A(5, y) += x[i] * k_y;
    A(5, 4) -= x[i] * k_y;
    A(5, 5) -= x[i] * x[i] * k_y;
    rhs(5) += k_psi * x[i] / R;
  }
  rhs(4) = -q.m_f * centrifugal;
  const Eigen::Matrix<double, 6, 1> s = A.fullPivLu().solve(rhs);
  return {s(0), s(1), s(2), s(3), s(4), s(5)};
}

TEST(BogieCurving, SteadyCurvingOnALargeRadiusFollowsTheLinearSolution) {
  const double V = 10.0, R = 3000.0;
  const CoupledModel m = BogieOnCones(V, R, 40.0);
  ASSERT_EQ(m.wheelsets.size(), 2u);
  BogieRecorder rec;
  const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &rec);
  ASSERT_TRUE(out.completed) << out.failure;

  // The linear model's data. Primary per wheelset (bogie.yaml: two axleboxes at ±1 m, each two
  // bushings 0.1 m either side of the axle with kx = 15.6955 MN/m, ky = 1.942 MN/m).
  const double kx_half = 15695500.0, ky_half = 1942000.0, d_box = 1.0, half_gap = 0.1;
  const double k_y = 4.0 * ky_half;
  const double k_psi = 4.0 * kx_half * d_box * d_box + 4.0 * ky_half * half_gap * half_gap;
  const double a = 1.28, r0 = test::kR0;
  const double b = m.contact_geometry.tape_offset(contact::Side::kLeft);
  // λ: the wheelset's own rolling-radius gradient near the offsets (rigid contact).
  const std::vector<double> dr =
      contact::CalcRollingRadiusDifference(m.contact_geometry, {-6e-3, 0.0}, contact::RigidSeat::kWheelset);
  const double lambda = std::abs(dr[1] - dr[0]) / (2.0 * 6e-3);
  // f11, f22: Hertz patch of a cone (transverse curvature 0, rolling radius r0) on a crown of
  // radius 5 mm under the mean static wheel load of the run, Kalker's coefficients.
  const double Q0 = MeanAfter(rec.t, rec.q1, 0.0);
  const test::ConeOnCrownCreep creep = test::CalcConeOnCrownCreep(m.contact_parameters.wheel_material, Q0);
  const double pa = creep.a, pb = creep.b, f11 = creep.f11, f22 = creep.f22;
  const auto mass = [&](const char* body) {
    return m.vehicle.bodies[static_cast<size_t>(m.vehicle.BodyByName(body))].mass;
  };
  const double m_w =
      mass("bogie.wheelset_front") + mass("bogie.axlebox_front_left") + mass("bogie.axlebox_front_right");
  const double m_f = mass("bogie.frame") + mass("ballast");
  const LinearCurving lin = SolveLinearCurving({f11, f22, k_y, k_psi, lambda, r0, b, a, m_w, m_f}, V, R);

  // The run, on the arc after 25 s (the arc starts at 6.9 s; 180 m of settling), in the outward
  // convention (this curve turns left: outward is −y).
  const double t0 = 25.0;
  const double y1 = -MeanAfter(rec.t, rec.y1, t0), y2 = -MeanAfter(rec.t, rec.y2, t0);
  const double psi1 = -MeanAfter(rec.t, rec.psi1, t0), psi2 = -MeanAfter(rec.t, rec.psi2, t0);
  const double pure_rolling = r0 * b / (lambda * R);
  std::printf(
      "  λ = %.5f, Q0 = %.0f N, patch a = %.2f mm, b = %.3f mm, f11 = %.3g N, f22 = %.3g N; k_y = %.3g N/m, "
      "k_ψ = %.3g N m/rad\n",
      lambda, Q0, 1e3 * pa, 1e3 * pb, f11, f22, k_y, k_psi);
  std::printf("  pure-rolling offset r0 b/(λR) = %.3f mm\n", 1e3 * pure_rolling);
  std::printf("  front: y %.4f mm (linear %.4f), ψ %.4f mrad (linear %.4f)\n", 1e3 * y1, 1e3 * lin.y1, 1e3 * psi1,
              1e3 * lin.psi1);
  std::printf("  rear:  y %.4f mm (linear %.4f), ψ %.4f mrad (linear %.4f)\n", 1e3 * y2, 1e3 * lin.y2, 1e3 * psi2,
              1e3 * lin.psi2);
  // Measured (2026-12-24): offsets +0.03 % (front) and +0.14 % (rear) of the linear solution,
  // angles of attack +0.7 % and −1.3 %. Tolerances 1 % of the front offset and 3 % of the front
  // angle: what the linear model leaves out (spin creep, the wheel-load transfer between the
  // wheels, the rolled wheelset's gravitational terms) moves the angles more than the offsets.
  // Without the centrifugal term the angles miss by 5.7 and 5.2 % and the test fails.
  const double y_tol = 0.01 * std::abs(lin.y1) * ferro::test::TolScale();
  const double psi_tol = 0.03 * std::abs(lin.psi1) * ferro::test::TolScale();
  EXPECT_NEAR(y1, lin.y1, y_tol);
  EXPECT_NEAR(y2, lin.y2, y_tol);
  EXPECT_NEAR(psi1, lin.psi1, psi_tol);
  EXPECT_NEAR(psi2, lin.psi2, psi_tol);
}

}  // namespace
}  // namespace ferro::cosim
