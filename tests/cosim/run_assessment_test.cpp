// The EN 14363 / EN 12299 assessment of a run (cosim/run_assessment.h) on synthetic histories
// whose values follow by hand: constant wheel forces (Y/Q, ΣY, the quasi-static values and the
// limits, pass and fail), a lateral force of 4 m wavelength (the 2 m mean's attenuation
// sin(πL/λ)/(πL/λ) times the 20 Hz low-pass gain), car-body sines through the 0.4–10 Hz band-pass
// (peak and r.m.s. against the limits, pass and fail), and the floor's ride comfort: N_MV of a
// 2 Hz lateral sine over 5 min from the tabulated Wd gain, and the short-record flag.
// Guards against: the wrong static load in the ΣY limit, a sum of the axle's forces with the
// wrong sign, the section not starting at skip_time, comfort on the wrong column, a short
// record reported as an EN 12299 value.

#include "cosim/run_assessment.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "assessment/ride_comfort.h"
#include "common/error.h"

namespace ferro::cosim {
namespace {

using test::TolScale;
constexpr double kPi = std::numbers::pi;
constexpr double kFs = 1000.0;   // Hz, the runs' output rate
constexpr double kSpeed = 25.0;  // m/s
constexpr double kG = 9.81;

/* A history of `seconds` at kFs for 2 wheelsets with a car body: every wheel's Y and Q and the
   floor signals from the given functions of t (floor: point i, axis j). */
template <typename Y, typename Q, typename F>
RunHistory MakeHistory(double seconds, Y y_of, Q q_of, F floor_of) {
  RunHistory h;
  const auto n = static_cast<Eigen::Index>(std::llround(seconds * kFs)) + 1;
  h.Reserve(n, 2, 0, true);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / kFs;
    h.t_s[k] = t;
    for (int a = 0; a < 2; ++a) h.s_m(k, a) = 100.0 - 2.5 * a + kSpeed * t;
    for (int w = 0; w < 4; ++w) {
      h.y_n(k, w) = y_of(w, t);
      h.q_n(k, w) = q_of(w, t);
    }
    for (int i = 0; i < kFloorPoints; ++i)
      for (int j = 0; j < 3; ++j) h.floor_m_s2(k, 3 * i + j) = floor_of(i, j, t);
  }
  h.size = n;
  return h;
}

RunAssessmentInput Input(double q0) {
  RunAssessmentInput in;
  in.sampling_rate_hz = kFs;
  in.speed_m_s = kSpeed;
  in.skip_time_s = 1.0;
  in.static_wheel_loads.assign(4, q0);
  in.min_curve_radius_m = std::numeric_limits<double>::infinity();
  return in;
}

double FloorAtRest(int, int j, double) { return j == 2 ? kG : 0.0; }

TEST(RunAssessment, ConstantWheelForcesGiveTheirRatiosAndTheProudhommeLimit) {
  // Left wheels Y = +8 kN, right wheels +6 kN, Q = 60 kN = Q0: a constant passes the low-pass
  // unchanged (it starts in its steady state) and the 2 m mean of a constant is the constant.
  // By hand: (Y/Q)_2m = 8/60 and 6/60; (ΣY)_2m = 14 kN; P = 120 kN, limit 10 + 120/3 = 50 kN;
  // Q_lim = min(90 + 60, 200) kN = 150 kN (90 km/h); ΔQ/Q = 0.
  const RunHistory h = MakeHistory(
      10.0, [](int w, double) { return w % 2 == 0 ? 8e3 : 6e3; }, [](int, double) { return 60e3; }, FloorAtRest);
  const RunAssessment r = AssessRun(h, Input(60e3));
  // A constant through the filters and the trapezoid integral: rounding only (measured: 2e-14
  // in the ratios, 3e-10 N in the forces).
  constexpr double kTol = 1e-12;
  ASSERT_TRUE(r.evaluated);
  EXPECT_DOUBLE_EQ(r.section_t_start_s, 1.0);
  EXPECT_NEAR(r.section_length_m, kSpeed * 9.0, 1e-9);
  ASSERT_EQ(r.wheels.size(), 4u);
  for (int w = 0; w < 4; ++w) {
    const double expected = (w % 2 == 0 ? 8.0 : 6.0) / 60.0;
    const WheelRunAssessment& wr = r.wheels[static_cast<size_t>(w)];
    EXPECT_NEAR(wr.forces.y_over_q_2m.max_abs, expected, kTol * TolScale());
    EXPECT_NEAR(wr.forces.y_qst_n, 1e3 * 60.0 * expected, 1e-8 * TolScale());
    EXPECT_NEAR(wr.forces.q_qst_n, 60e3, 1e-8 * TolScale());
    EXPECT_NEAR(wr.limits.q_max_n, 150e3, 1e-6);
    EXPECT_NEAR(wr.max_unloading, 0.0, kTol * TolScale());
    EXPECT_TRUE(wr.forces.y_over_q_pass && wr.q_max_pass && wr.y_qst_pass && wr.q_qst_pass && wr.unloading_pass);
  }
  ASSERT_EQ(r.axles.size(), 2u);
  for (const auto& a : r.axles) {
    EXPECT_NEAR(a.sum_y_2m.max_abs, 14e3, 1e-7 * TolScale());
    EXPECT_NEAR(a.sum_y_limit_n, 50e3, 1e-9);
    EXPECT_TRUE(a.sum_y_pass);
  }
  // The windows: centres 1 m into the section, every 0.5 m, up to 1 m before its end.
  ASSERT_GT(r.window_distance_m.size(), 0);
  EXPECT_NEAR(r.window_distance_m[0], kSpeed * 1.0 + 1.0, 1e-9);
  EXPECT_NEAR(r.window_distance_m[r.window_distance_m.size() - 1], kSpeed * 10.0 - 1.0, 1e-6);
  EXPECT_TRUE(r.all_pass);
}

TEST(RunAssessment, WheelForcesBeyondTheLimitsFail) {
  // Left wheels Y = +52 kN on Q = 60 kN: Y/Q = 0.867 > 0.8; ΣY = 52 + 6 = 58 kN > 50 kN;
  // right wheels Q = 30 kN (ΔQ/Q = −0.5, passes 0.6), left Q = 160 kN > Q_lim = 150 kN.
  const RunHistory h = MakeHistory(
      10.0, [](int w, double) { return w % 2 == 0 ? 52e3 : 6e3; },
      [](int w, double) { return w % 2 == 0 ? 60e3 : 30e3; }, FloorAtRest);
  RunAssessmentInput in = Input(60e3);
  const RunAssessment r = AssessRun(h, in);
  ASSERT_TRUE(r.evaluated);
  EXPECT_FALSE(r.wheels[0].forces.y_over_q_pass);
  EXPECT_NEAR(r.wheels[0].forces.y_over_q_2m.max_abs, 52.0 / 60.0, 1e-12 * TolScale());
  EXPECT_TRUE(r.wheels[1].forces.y_over_q_pass);  // 6/30 = 0.2
  EXPECT_NEAR(r.wheels[1].max_unloading, 0.5, 1e-12 * TolScale());
  EXPECT_TRUE(r.wheels[1].unloading_pass);
  EXPECT_FALSE(r.axles[0].sum_y_pass);
  EXPECT_NEAR(r.axles[0].sum_y_2m.max_abs, 58e3, 1e-7 * TolScale());
  EXPECT_FALSE(r.all_pass);
  // Unloaded to 20 kN (ΔQ/Q = −0.667): the unloading check fails; Q = 160 kN > 150 kN fails.
  const RunHistory h2 = MakeHistory(
      10.0, [](int, double) { return 0.0; }, [](int w, double) { return w % 2 == 0 ? 160e3 : 20e3; }, FloorAtRest);
  const RunAssessment r2 = AssessRun(h2, in);
  EXPECT_FALSE(r2.wheels[0].q_max_pass);
  EXPECT_FALSE(r2.wheels[0].q_qst_pass);  // 160 kN > 145 kN
  EXPECT_FALSE(r2.wheels[1].unloading_pass);
  EXPECT_NEAR(r2.wheels[1].max_unloading, 2.0 / 3.0, 1e-12 * TolScale());
}

TEST(RunAssessment, TwoMetreMeanOfAFourMetreWaveIsAttenuatedByTheSincAndTheLowPass) {
  // ΣY = A sin(2π s/λ) with λ = 4 m (f = V/λ = 6.25 Hz), on the left wheels only. Its 2 m mean
  // has the amplitude A · sin(πL/λ)/(πL/λ) = A · 2/π, times the 20 Hz Butterworth-4 gain at
  // 6.25 Hz, |H|² = 1/(1 + (tan(πf/fs)/tan(π·20/fs))⁸) (pre-warped). P99.85 of the windows is
  // below that amplitude by the windows' phase sampling: with a 0.5 m step over a 4 m wave the
  // sampled peak is ≥ cos(π·0.25/4) of it; the trapezoid error is (2πh/λ)²/12 = 1.3e-4 (h = 25 mm).
  constexpr double kA = 20e3, kLambda = 4.0;
  const RunHistory h = MakeHistory(
      12.0, [](int w, double t) { return w % 2 == 0 ? kA * std::sin(2 * kPi * kSpeed * t / kLambda) : 0.0; },
      [](int, double) { return 60e3; }, FloorAtRest);
  const RunAssessment r = AssessRun(h, Input(60e3));
  const double f = kSpeed / kLambda;
  const double ratio = std::tan(kPi * f / kFs) / std::tan(kPi * 20.0 / kFs);
  const double gain = 1.0 / std::sqrt(1.0 + std::pow(ratio, 8));
  const double amplitude = kA * (2.0 / kPi) * gain;
  const double sampled_floor = std::cos(kPi * 0.25 / kLambda);
  for (const auto& a : r.axles) {
    EXPECT_LE(a.sum_y_2m.p_high, amplitude * (1.0 + 2e-4 * TolScale()));
    EXPECT_GE(a.sum_y_2m.p_high, amplitude * (sampled_floor - 2e-4 * TolScale()));
    EXPECT_NEAR(a.sum_y_2m.max_abs, amplitude, amplitude * (1.0 - sampled_floor + 2e-4) * TolScale());
  }
}

TEST(RunAssessment, CarbodyAccelerationsThroughTheBandPassAgainstTheRideLimits) {
  // Floor lateral a_y = A sin(2π·2t) at every point, a_z = g + B sin(2π·3t). The band-pass
  // (Butterworth 4 at 0.4 Hz and 10 Hz) passes 2 and 3 Hz with |H| = |H_hp||H_lp|; the r.m.s. of
  // the steady sine is A|H|/√2, its P99.85 ≈ A|H|. A = 0.6: r.m.s. 0.42 ≤ 0.5 passes; A = 0.8:
  // r.m.s. 0.57 > 0.5 fails, the peak 0.8 ≤ 2.5 passes. B = 3: the peak 3 > 2.5 fails.
  const auto gain = [](double f) {
    const double w = std::tan(kPi * f / kFs);
    const double lp = std::pow(w / std::tan(kPi * 10.0 / kFs), 8);
    const double hp = std::pow(std::tan(kPi * 0.4 / kFs) / w, 8);
    return 1.0 / std::sqrt((1.0 + lp) * (1.0 + hp));
  };
  for (const double a_y : {0.6, 0.8}) {
    const double b_z = a_y == 0.6 ? 0.5 : 3.0;
    const RunHistory h = MakeHistory(
        60.0, [](int, double) { return 0.0; }, [](int, double) { return 60e3; },
        [&](int, int j, double t) {
          if (j == 1) return a_y * std::sin(2 * kPi * 2.0 * t);
          if (j == 2) return kG + b_z * std::sin(2 * kPi * 3.0 * t);
          return 0.0;
        });
    RunAssessmentInput in = Input(60e3);
    in.skip_time_s = 0.0;
    const RunAssessment r = AssessRun(h, in);
    ASSERT_EQ(r.carbody.size(), 2u);
    // The band-pass's start transient (0.4 Hz, τ ≈ 0.6 s, from rest) changes the 60 s r.m.s. by
    // < 0.2 % and lifts the top 0.15 % of the samples (the first seconds) by < 1 % (measured:
    // 0.08 % and 0.6 %).
    constexpr double kTransient = 0.002;
    const auto& lateral = r.carbody[0][0];
    EXPECT_NEAR(lateral.rms_m_s2, a_y * gain(2.0) / std::sqrt(2.0), kTransient * a_y * TolScale());
    EXPECT_NEAR(lateral.band.p_high, a_y * gain(2.0), 0.01 * a_y * TolScale());
    EXPECT_EQ(lateral.rms_pass, a_y == 0.6);
    EXPECT_TRUE(lateral.max_pass);
    const auto& vertical = r.carbody[1][1];
    EXPECT_NEAR(vertical.rms_m_s2, b_z * gain(3.0) / std::sqrt(2.0), kTransient * b_z * TolScale());
    EXPECT_EQ(vertical.max_pass, b_z < 2.5);
    EXPECT_EQ(r.all_pass, a_y == 0.6);  // A = 0.6 with B = 0.5 passes everything
  }
}

TEST(RunAssessment, FloorRideComfortOfALateralSineOverFiveMinutes) {
  // a_y = 0.4 sin(2π·2t) on the centre point only, a_z = g, a_x = 0, 305 s from skip_time = 5 s:
  // one complete 5 min period. By hand (docs/assessment.md §3.5, |Wd(2 Hz)| = 0.89024):
  // a_YP95 = 0.4/√2 · 0.89024 = 0.25180 m/s², N_MV = 6 · 0.25180 = 1.5108 at the centre, 0 at
  // the other points. The first block's filter transient is the largest of the 60 and does not
  // reach P95 (between the 57th and 58th values).
  const RunHistory h = MakeHistory(
      310.0, [](int, double) { return 0.0; }, [](int, double) { return 60e3; },
      [](int i, int j, double t) {
        if (j == 2) return kG;
        return i == 1 && j == 1 ? 0.4 * std::sin(2 * kPi * 2.0 * t) : 0.0;
      });
  RunAssessmentInput in = Input(60e3);
  in.skip_time_s = 5.0;
  const RunAssessment r = AssessRun(h, in);
  ASSERT_EQ(r.comfort.size(), 3u);
  EXPECT_FALSE(r.comfort_short);
  const assessment::RideComfortResult& c = r.comfort[1];
  EXPECT_FALSE(c.partial);
  // The hand values have 5 digits (±2e-5 relative); the digital Wd differs from the analogue by
  // ~0.0001 dB (1.2e-5) at 2 Hz at 1 kHz (docs/assessment.md §2.2). Measured: 3e-6, 5e-6.
  constexpr double kWeightingTol = 3.5e-5;
  EXPECT_NEAR(c.periods[0].a_p95_m_s2.y(), 0.4 / std::sqrt(2.0) * 0.89024, 0.25180 * kWeightingTol * TolScale());
  EXPECT_NEAR(c.n_mv, 6 * 0.25180, 1.5108 * kWeightingTol * TolScale());
  EXPECT_NEAR(r.comfort[0].n_mv, 0.0, 1e-9);
  // The same record through the library directly (the code of `ferro comfort`): identical.
  const Eigen::Index first = 5000;
  const Eigen::Index n = h.size - first;
  const assessment::RideComfortResult direct =
      assessment::EvaluateRideComfort(kFs, 5.0, h.floor_m_s2.col(3).segment(first, n),
                                      h.floor_m_s2.col(4).segment(first, n), h.floor_m_s2.col(5).segment(first, n));
  EXPECT_EQ(direct.n_mv, c.n_mv);
  EXPECT_EQ(direct.wz.y(), c.wz.y());
}

TEST(RunAssessment, ShortRecordsFlagTheirComfortAndAreNotSilent) {
  // 18 s from skip_time 1 s: 3 blocks of 5 s, a partial period, flagged with a note.
  const RunHistory h = MakeHistory(
      18.0, [](int, double) { return 0.0; }, [](int, double) { return 60e3; },
      [](int, int j, double t) { return j == 2 ? kG : 0.1 * std::sin(2 * kPi * t); });
  const RunAssessment r = AssessRun(h, Input(60e3));
  ASSERT_EQ(r.comfort.size(), 3u);
  EXPECT_TRUE(r.comfort_short);
  EXPECT_EQ(r.comfort[0].num_blocks, 3);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.back().find("partial period"), std::string::npos);
  // 3 s: shorter than one block: no comfort, and a note says so; shorter than 2 m of travel at
  // 0.5 m/s: no EN 14363 forces either, and no stability (100 m windows).
  const RunHistory tiny = MakeHistory(
      3.0, [](int, double) { return 0.0; }, [](int, double) { return 60e3; }, FloorAtRest);
  RunAssessmentInput slow = Input(60e3);
  slow.speed_m_s = 0.5;
  const RunAssessment t = AssessRun(tiny, slow);
  EXPECT_TRUE(t.comfort.empty());
  EXPECT_FALSE(t.evaluated);
  EXPECT_TRUE(t.axle_stability.empty());
  ASSERT_EQ(t.notes.size(), 3u);
  EXPECT_NE(t.notes[1].find("stability not assessed"), std::string::npos);
}

TEST(RunAssessment, PointAccelerationOfASpinningBodyIsCentripetalPlusTangential) {
  // One body turned 90° about z (R_WB maps x_B to y_W), spinning at ω = 2 rad/s about z and
  // accelerating its spin at α = 3 rad/s², its origin accelerating at 0.5 m/s² along x_W. The
  // point r_B = (1, 0, 0) m: a = a_o + R (α × r + ω × (ω × r)) = (0.5, 0, 0) + R (−4, 3, 0)
  // = (0.5 − 3, −4, 0) m/s² in W (tangential 3 m/s² along y_B = −x_W, centripetal 4 m/s²
  // towards the axis along −x_B = −y_W).
  multibody::State st;
  st.q.resize(7);
  st.q << 0, 0, 0, std::cos(kPi / 4), 0, 0, std::sin(kPi / 4);
  st.v.resize(6);
  st.v << 0, 0, 0, 0, 0, 2;
  VecX vdot(6);
  vdot << 0.5, 0, 0, 0, 0, 3;
  const Vec3 a = CalcPointAcceleration(st, vdot, 0, Vec3(1, 0, 0));
  constexpr double kTol = 10 * 2.220446049250313e-16 * 4;  // a few roundings of unit-size terms
  EXPECT_NEAR(a.x(), -2.5, kTol * TolScale());
  EXPECT_NEAR(a.y(), -4.0, kTol * TolScale());
  EXPECT_NEAR(a.z(), 0.0, kTol * TolScale());
}

TEST(RunAssessment, RejectsAMismatchedInput) {
  const RunHistory h = MakeHistory(
      5.0, [](int, double) { return 0.0; }, [](int, double) { return 60e3; }, FloorAtRest);
  RunAssessmentInput in = Input(60e3);
  in.static_wheel_loads.resize(3);
  EXPECT_THROW(AssessRun(h, in), Error);
  in = Input(60e3);
  in.speed_m_s = 0.0;
  EXPECT_THROW(AssessRun(h, in), Error);
}

TEST(RunAssessment, AWheelLoadOscillatingFasterThanRollingMakesIsReportedAsChatter) {
  // Q = Q0 + A sin(2π f t) sampled at f_s: the frame-to-frame rate (q_k − q_{k−1}) f_s has the
  // r.m.s. √2 A sin(π f/f_s) f_s over whole periods. Wheel 0: A = 0.5 Q0 at 200 Hz, 635 Q0/s
  // (a contact rattling); wheel 1: A = 0.1 Q0 at 20 Hz, 8.9 Q0/s (rolling over a wavy rail);
  // wheel 2: a P2-like burst at a dipped weld, 1.4 Q0 at 60 Hz for 50 ms (373 Q0/s while it
  // lasts, 118 Q0/s over its 0.5 s window: not chatter); wheel 3 constant.
  const double q0 = 60e3;
  const auto q_of = [&](int w, double t) {
    if (w == 0) return q0 + 0.5 * q0 * std::sin(2.0 * kPi * 200.0 * t);
    if (w == 1) return q0 + 0.1 * q0 * std::sin(2.0 * kPi * 20.0 * t);
    if (w == 2 && t >= 5.0 && t < 5.05) return q0 + 1.4 * q0 * std::sin(2.0 * kPi * 60.0 * (t - 5.0));
    return q0;
  };
  const RunHistory h = MakeHistory(
      10.0, [](int, double) { return 0.0; }, q_of, FloorAtRest);
  const RunAssessment r = AssessRun(h, Input(q0));
  ASSERT_EQ(r.wheels.size(), 4u);
  const auto expected = [&](double a, double f) { return std::sqrt(2.0) * a * std::sin(kPi * f / kFs) * kFs; };
  // 9 s of whole periods (the section from t = 1 s): the mean of sin² is 1/2 to rounding, but
  // the first difference starts one frame into the section: 1e-6 relative.
  EXPECT_NEAR(r.wheels[0].q_rate_rms, expected(0.5 * q0, 200.0), 1e-6 * expected(0.5 * q0, 200.0));
  EXPECT_NEAR(r.wheels[1].q_rate_rms, expected(0.1 * q0, 20.0), 1e-6 * expected(0.1 * q0, 20.0));
  EXPECT_TRUE(r.wheels[0].chatter);
  EXPECT_FALSE(r.wheels[1].chatter);
  EXPECT_FALSE(r.wheels[2].chatter);
  EXPECT_NEAR(r.wheels[2].q_rate_rms / q0, 118.0, 4.0);  // the burst's 3 periods in one window
  EXPECT_FALSE(r.wheels[3].chatter);
  EXPECT_DOUBLE_EQ(r.wheels[3].q_rate_rms, 0.0);
}

TEST(RunAssessment, HuntingLikeForcesAndBogieAccelerationsAgainstTheInstabilityCriterion) {
  // 6 Hz sines from t = 0 over 20 s (the section from 1 s: 475 m, 100 m windows = 4 s): axle 0's
  // wheels Y = 20 kN sin, ΣY amplitude 40 kN, r.m.s. 28.3 kN (the band's gain is flat, 1 − 1e-6),
  // against (10 + 120/3)/2 = 25 kN: fails; axle 1's ΣY 30 kN, 21.2 kN: passes. The bogie frame
  // (2615 kg, limit (12 − 2.615/5)/2 = 5.7385 m/s²) accelerates 9 m/s² over axle 0 (6.36 r.m.s.:
  // fails) and 7 m/s² over axle 1 (4.95: passes). The (ΣY)_2m of 40 kN pass their 50 kN limit:
  // only the stability criterion fails the run. The filter's start-up transient adds below 1 %
  // to the first window (measured 0.42 %; the assessment test, with windows half as long, 0.85 %).
  const double f = 6.0;
  const auto y_of = [&](int w, double t) { return (w < 2 ? 20e3 : 15e3) * std::sin(2.0 * kPi * f * t); };
  RunHistory h = MakeHistory(
      20.0, y_of, [](int, double) { return 60e3; }, FloorAtRest);
  RunHistory with_bogie;
  with_bogie.Reserve(h.size, 2, 1, true);
  with_bogie.size = h.size;
  with_bogie.t_s = h.t_s.head(h.size);
  with_bogie.s_m = h.s_m.topRows(h.size);
  with_bogie.y_n = h.y_n.topRows(h.size);
  with_bogie.q_n = h.q_n.topRows(h.size);
  with_bogie.floor_m_s2 = h.floor_m_s2.topRows(h.size);
  with_bogie.bogie_m_s2.setZero();
  for (Eigen::Index k = 0; k < h.size; ++k)
    for (int a = 0; a < 2; ++a)
      with_bogie.bogie_over_axle_m_s2(k, a) = (a == 0 ? 9.0 : 7.0) * std::sin(2.0 * kPi * f * h.t_s[k]);
  RunAssessmentInput in = Input(60e3);
  in.bogie_masses = {2615.0};
  in.axle_bogie = {0, 0};
  const RunAssessment r = AssessRun(with_bogie, in);
  ASSERT_EQ(r.axle_stability.size(), 2u);
  ASSERT_EQ(r.bogie_stability.size(), 2u);
  const double root_half = std::sqrt(0.5);
  constexpr double kTransient = 0.01;
  for (int a = 0; a < 2; ++a) {
    const auto& sum_y = r.axle_stability[static_cast<size_t>(a)];
    const auto& frame = r.bogie_stability[static_cast<size_t>(a)];
    ASSERT_TRUE(sum_y.evaluated && frame.evaluated);
    EXPECT_NEAR(sum_y.f0_hz, f, 0.5);
    EXPECT_NEAR(sum_y.limit, 25e3, 1e-9);
    EXPECT_NEAR(frame.limit, 5.7385, 1e-12);
    EXPECT_NEAR(sum_y.max_rms / ((a == 0 ? 40e3 : 30e3) * root_half), 1.0, kTransient * TolScale());
    EXPECT_NEAR(frame.max_rms / ((a == 0 ? 9.0 : 7.0) * root_half), 1.0, kTransient * TolScale());
    EXPECT_EQ(sum_y.pass, a == 1);
    EXPECT_EQ(frame.pass, a == 1);
    EXPECT_TRUE(r.axles[static_cast<size_t>(a)].sum_y_pass);
  }
  EXPECT_FALSE(r.all_pass);
  // Without a bogie frame for the wheelsets the simplified method is not evaluated.
  in.axle_bogie = {-1, -1};
  EXPECT_FALSE(AssessRun(with_bogie, in).bogie_stability[0].evaluated);
}

TEST(RunAssessment, CurvingTableIsTakenWhereEveryWheelsetIsOnTheArc) {
  // Wheelset 0 at s = 100 + 25 t, wheelset 1 2.5 m behind; the arc is s in [150, 300] m: both
  // wheelsets are on it for t in [2.1, 8.0] s. On the arc wheelset 0 is shifted by −5 mm and
  // yawed by 3 mrad (0 elsewhere, so a part taken too wide shows in the median), its right
  // wheel's largest contact is at 1.2 rad in the first 30 % of the part (flange contact) and at
  // 0.05 rad after; the forces are constants. The balance by hand: M = 1000 kg, κ = 1/500 m
  // towards +y, g down: F = M (V² κ − g) = (0, 1250, 9810) N on the vehicle, so ΣY = −1250 N and
  // ΣQ = 9810 N.
  RunHistory h = MakeHistory(
      10.0, [](int w, double) { return w % 2 == 0 ? 8e3 : 6e3; }, [](int, double) { return 60e3; }, FloorAtRest);
  const double t_in = 2.1, t_out = 8.0;
  for (Eigen::Index k = 0; k < h.size; ++k) {
    const double t = h.t_s[k];
    const bool on = t >= t_in - 1e-9 && t <= t_out + 1e-9;
    for (int a = 0; a < 2; ++a) {
      h.lateral_m(k, a) = on && a == 0 ? -5e-3 : 0.0;
      h.yaw_rad(k, a) = on && a == 0 ? 3e-3 : 0.0;
    }
    for (int w = 0; w < 4; ++w) h.contact_angle_rad(k, w) = 0.05;
    if (on && t < t_in + 0.3 * (t_out - t_in)) h.contact_angle_rad(k, 1) = 1.2;
  }
  RunAssessmentInput in = Input(60e3);
  in.has_arc = true;
  in.arc_s_begin_m = 150.0;
  in.arc_s_end_m = 300.0;
  in.arc_radius_m = 500.0;
  in.arc_curvature_T = Vec3(0.0, 1.0 / 500.0, 0.0);
  in.arc_gravity_T = Vec3(0.0, 0.0, -kG);
  in.vehicle_mass_kg = 1000.0;
  const CurvingAssessment c = AssessRun(h, in).curving;
  ASSERT_TRUE(c.evaluated) << c.note;
  EXPECT_NEAR(c.t_start_s, t_in, 1e-9);
  EXPECT_NEAR(c.t_end_s, t_out, 1e-9);
  EXPECT_NEAR(c.length_m, kSpeed * (t_out - t_in), 1e-9);
  EXPECT_NEAR(c.speed_m_s, kSpeed, 1e-9);
  EXPECT_DOUBLE_EQ(c.lateral_m[0], -5e-3);
  EXPECT_DOUBLE_EQ(c.yaw_rad[0], 3e-3);
  EXPECT_DOUBLE_EQ(c.lateral_m[1], 0.0);
  // 30 % of the part's frames, to one frame (5901 frames).
  EXPECT_NEAR(c.flange_share[1], 0.3, 1.0 / 5901.0);
  EXPECT_DOUBLE_EQ(c.flange_share[0], 0.0);
  EXPECT_DOUBLE_EQ(c.contact_angle_rad[1], 0.05);  // the median: 70 % of the frames at 0.05 rad
  // Constants through the 20 Hz low-pass: rounding only.
  for (int w = 0; w < 4; ++w) {
    EXPECT_NEAR(c.y_qst_n[static_cast<size_t>(w)], w % 2 == 0 ? 8e3 : 6e3, 1e-6);
    EXPECT_NEAR(c.q_qst_n[static_cast<size_t>(w)], 60e3, 1e-6);
  }
  EXPECT_NEAR(c.sum_y_qst_n[0], 14e3, 1e-6);
  EXPECT_NEAR(c.sum_y_n, 28e3, 1e-5);
  EXPECT_NEAR(c.balance_sum_y_n, -1250.0, 1e-9);
  EXPECT_NEAR(c.balance_sum_q_n, 9810.0, 1e-9);
  // On straight track, and with too little arc after skip_time, there is no table, and the note
  // says why.
  in.has_arc = false;
  EXPECT_FALSE(AssessRun(h, in).curving.evaluated);
  in.has_arc = true;
  in.skip_time_s = t_out - 0.05;  // 1.25 m of arc left: less than 2 m
  const CurvingAssessment short_part = AssessRun(h, in).curving;
  EXPECT_FALSE(short_part.evaluated);
  EXPECT_NE(short_part.note.find("needs 2 m"), std::string::npos) << short_part.note;
}

}  // namespace
}  // namespace ferro::cosim
