// The stability diagram (cosim/stability_diagram.h) without long runs: the speed grid and its
// limits, the reading of the two critical speeds from the branches, and the whole diagram over
// synthetic hunting records of a subcritical Hopf bifurcation whose linear critical speed and
// fold are known in closed form, fed through the same recorder, hunting analysis and judgement
// as real runs. Guards against swapped branches, one threshold read for both, a judgement that
// calls a limit cycle stable, and a grid that misses its ends.

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "cosim/stability_diagram.h"
#include "cosim_test_models.h"

namespace ferro::cosim {
namespace {

constexpr double kKmh = 1.0 / 3.6;

StabilityDiagramSpec Spec() {
  StabilityDiagramSpec s;
  s.from = 100 * kKmh;
  s.to = 300 * kKmh;
  s.step = 20 * kKmh;
  s.duration = 6.0;
  s.small_offset = 0.1e-3;
  s.large_offset = 6e-3;
  return s;
}

TEST(StabilityDiagramSpeeds, CoverTheRangeInStepsIncludingBothEnds) {
  const std::vector<double> v = StabilityDiagramSpeeds(Spec());
  ASSERT_EQ(v.size(), 11u);
  EXPECT_DOUBLE_EQ(v.front(), 100 * kKmh);
  EXPECT_NEAR(v.back(), 300 * kKmh, 1e-12);
  StabilityDiagramSpec wide = Spec();
  wide.step = 500 * kKmh;  // wider than the range: the two ends
  ASSERT_EQ(StabilityDiagramSpeeds(wide).size(), 2u);
  EXPECT_DOUBLE_EQ(StabilityDiagramSpeeds(wide).back(), 300 * kKmh);
}

TEST(StabilityDiagramSpeeds, RejectsBadRangesOffsetsAndTooManySpeeds) {
  StabilityDiagramSpec s = Spec();
  s.to = s.from;
  EXPECT_THROW(StabilityDiagramSpeeds(s), Error);
  s = Spec();
  s.step = 0.0;
  EXPECT_THROW(StabilityDiagramSpeeds(s), Error);
  s = Spec();
  s.large_offset = s.small_offset;
  EXPECT_THROW(StabilityDiagramSpeeds(s), Error);
  s = Spec();
  s.step = 1e-12;  // 2e14 speeds: refused before anything is allocated
  EXPECT_THROW(StabilityDiagramSpeeds(s), Error);
}

/* Both critical speeds are the first grid speeds whose branch is unstable, each branch read on
   its own: stable below v_nonlinear; from the large offset unstable from v_nonlinear on, from the
   small one from v_linear on. */
TEST(TraceStabilityDiagram, ReadsEachBranchsFirstUnstableSpeed) {
  const double v_nonlinear = 175 * kKmh, v_linear = 255 * kKmh;
  const StabilityDiagramSpec spec = Spec();
  int calls = 0;
  const StabilityDiagram d = TraceStabilityDiagram(spec, [&](double v, double y0) {
    ++calls;
    CriticalSpeedRun r;
    r.speed = v;
    r.completed = true;
    r.stable = v < (y0 == spec.small_offset ? v_linear : v_nonlinear);
    return r;
  });
  EXPECT_EQ(calls, 22);
  EXPECT_NEAR(d.nonlinear_critical_speed, 180 * kKmh, 1e-12);
  EXPECT_NEAR(d.linear_critical_speed, 260 * kKmh, 1e-12);
  const StabilityDiagram none = TraceStabilityDiagram(spec, [](double v, double) {
    CriticalSpeedRun r;
    r.speed = v;
    r.stable = true;
    return r;
  });
  EXPECT_TRUE(std::isnan(none.linear_critical_speed));
  EXPECT_TRUE(std::isnan(none.nonlinear_critical_speed));
}

/* The subcritical Hopf normal form of hunting (True 1999) in the amplitude a = y/A0:
     da/dt = ω a (μ + a² − a⁴),   μ(V) = (V − V_L) / (4 (V_L − V_N)).
   a = 0 loses stability at μ = 0 (V = V_L, the linear critical speed); the limit cycles
   a² = (1 ± √(1 + 4μ))/2 exist for μ > −1/4, i.e. above the fold V = V_N. Between V_N and V_L a
   small start decays and a large one reaches the stable cycle; below V_N both decay; above V_L
   both grow to it. The wheelset's lateral motion is y = A0 a(t) sin 2πft. */
TEST(FindStabilityDiagram, SubcriticalHopfRecordsGiveTheFoldAndTheLinearCriticalSpeed) {
  const CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, 20.0, 3.0, 1200.0);
  const StabilityDiagramSpec spec = Spec();
  const double v_n = 170 * kKmh, v_l = 245 * kKmh, a0_scale = 5e-3, omega = 100.0, f_hunt = 2.0;
  std::vector<std::array<double, 3>> reported;  // speed, y0, end amplitude
  StabilityDiagramHooks hooks;
  hooks.run = [&](const RunParameters& p, RunObserver* recorder) {
    const double mu = (p.speed - v_l) / (4.0 * (v_l - v_n));
    const auto rate = [&](double a) { return omega * a * (mu + a * a - a * a * a * a); };
    std::array<WheelsetOutput, kMaxWheelsets> ws{};
    RunFrame f;
    f.wheelsets = &ws;
    f.num_wheelsets = 1;
    const double h = m.run.track_time_step;
    const long n = std::lround(p.duration / h);
    double a = p.initial_lateral_offset / a0_scale;
    for (long i = 0; i <= n; ++i) {
      f.t = static_cast<double>(i) * h;
      f.step = i;
      ws[0].y = a0_scale * a * std::sin(2.0 * std::numbers::pi * f_hunt * f.t + 0.5 * std::numbers::pi);
      recorder->OnFrame(f);
      constexpr int kSubsteps = 10;  // RK4 well inside its stability limit at the large start
      const double dt = h / kSubsteps;
      for (int j = 0; j < kSubsteps; ++j) {
        const double k1 = rate(a), k2 = rate(a + 0.5 * dt * k1), k3 = rate(a + 0.5 * dt * k2), k4 = rate(a + dt * k3);
        a += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
    }
    RunOutcome o;
    o.completed = true;
    o.t_end = p.duration;
    return o;
  };
  hooks.on_run = [&](const CriticalSpeedRun& r, double y0) { reported.push_back({r.speed, y0, r.max_amplitude_end}); };
  const StabilityDiagram d = FindStabilityDiagram(m, TrackFlexibility::kRigid, spec, hooks);
  ASSERT_EQ(d.points.size(), 11u);
  EXPECT_EQ(reported.size(), 22u);
  EXPECT_NEAR(d.nonlinear_critical_speed, 180 * kKmh, 1e-12);  // the first grid speed above V_N
  EXPECT_NEAR(d.linear_critical_speed, 260 * kKmh, 1e-12);     // the first grid speed above V_L
  for (const StabilityDiagramPoint& p : d.points) {
    const double mu = (p.speed - v_l) / (4.0 * (v_l - v_n));
    if (mu <= -0.25) continue;
    /* On the large branch the run ends on the stable cycle: its amplitude, A0 √((1 + √(1 + 4μ))/2),
       within 2 % (the end amplitude is read from the last cycles' peaks). */
    const double cycle = a0_scale * std::sqrt(0.5 * (1.0 + std::sqrt(1.0 + 4.0 * mu)));
    EXPECT_NEAR(p.from_large.max_amplitude_end, cycle, 0.02 * cycle) << 3.6 * p.speed << " km/h";
    EXPECT_FALSE(p.from_large.stable) << 3.6 * p.speed << " km/h";
  }
}

}  // namespace
}  // namespace ferro::cosim

namespace ferro::cosim {
namespace {

/* The two runs of each speed at a time (two threads) give the very runs, in the serial order, of
   one at a time: a real free wheelset (cones on rigid track) over three speeds. */
TEST(FindStabilityDiagram, TwoRunsAtATimeGiveTheSerialDiagram) {
  const CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, 20.0, 2.0, 400.0);
  StabilityDiagramSpec spec;
  spec.from = 40 * kKmh;
  spec.to = 80 * kKmh;
  spec.step = 20 * kKmh;
  spec.duration = 2.0;
  spec.small_offset = 0.5e-3;
  spec.large_offset = 3e-3;
  std::vector<std::pair<double, double>> serial_order, parallel_order;  // speed, y0 as on_run saw them
  StabilityDiagramHooks serial_hooks, parallel_hooks;
  serial_hooks.on_run = [&](const CriticalSpeedRun& r, double y0) { serial_order.emplace_back(r.speed, y0); };
  parallel_hooks.on_run = [&](const CriticalSpeedRun& r, double y0) { parallel_order.emplace_back(r.speed, y0); };
  parallel_hooks.runs_at_a_time = 2;
  const StabilityDiagram serial = FindStabilityDiagram(m, TrackFlexibility::kRigid, spec, serial_hooks);
  const StabilityDiagram parallel = FindStabilityDiagram(m, TrackFlexibility::kRigid, spec, parallel_hooks);
  ASSERT_EQ(serial.points.size(), 3u);
  ASSERT_EQ(parallel.points.size(), serial.points.size());
  EXPECT_EQ(parallel_order, serial_order);
  const auto same = [](double x, double y) { return (std::isnan(x) && std::isnan(y)) || x == y; };
  for (size_t i = 0; i < serial.points.size(); ++i) {
    const StabilityDiagramPoint &a = serial.points[i], &b = parallel.points[i];
    for (const auto& [x, y] : {std::pair{&a.from_small, &b.from_small}, std::pair{&a.from_large, &b.from_large}}) {
      ASSERT_TRUE(x->completed) << 3.6 * x->speed << " km/h: " << x->failure;
      EXPECT_GT(x->max_amplitude_end, 0.0);  // analysed runs, not empty ones
      EXPECT_TRUE(same(y->max_amplitude_end, x->max_amplitude_end))
          << y->max_amplitude_end << " " << x->max_amplitude_end;
      EXPECT_TRUE(same(y->slowest_decay_rate, x->slowest_decay_rate));
      EXPECT_EQ(y->stable, x->stable);
    }
  }
  EXPECT_EQ(std::isnan(parallel.linear_critical_speed), std::isnan(serial.linear_critical_speed));
}

}  // namespace
}  // namespace ferro::cosim
