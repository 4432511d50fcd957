// The critical-speed search (cosim/critical_speed.h) without long runs: the bisection against
// synthetic stability thresholds (the exact final bracket, the number of runs, the two cases
// without a critical speed), the judgement of a run from its hunting metrics, the run
// parameters (on the track, the model untouched), and the whole search over synthetic hunting
// records fed through the recorder. Guards against a bisection that keeps the wrong half, stops
// a step early or late, or reports a bracket it did not test.

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "../common/malloc_counter.h"
#include "../common/tolerance.h"
#include "common/error.h"
#include "cosim/critical_speed.h"
#include "cosim_test_models.h"

namespace ferro::cosim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/* The run file's defaults: 100 … 400 km/h to 5 km/h. */
CriticalSpeedSpec DefaultSpec() { return CriticalSpeedSpec{}; }

/* A probe that is stable strictly below v_star and records nothing else. */
CriticalSpeedProbe Threshold(double v_star) {
  return [v_star](double v) {
    CriticalSpeedRun r;
    r.speed = v;
    r.completed = true;
    r.stable = v < v_star;
    return r;
  };
}

// The bracket after n halvings of [from, to] is the grid cell [from + k w, from + (k+1) w],
// w = (to − from)/2ⁿ, that holds V* (stable strictly below it), with n the fewest halvings that
// bring w to the resolution: 2 + n runs. Checked at thresholds across the range, including one
// on a grid point (the first midpoint: unstable there, so it is the bracket's upper end).
TEST(CriticalSpeedBisection, BracketsASyntheticThresholdExactlyToTheResolution) {
  const CriticalSpeedSpec spec = DefaultSpec();
  const double range = spec.to - spec.from;
  const int n = static_cast<int>(std::ceil(std::log2(range / spec.resolution)));  // 60 → 6 halvings
  const double w = range / std::ldexp(1.0, n);
  // from + k w against the bisection's repeated midpoints: a few roundings of numbers ≤ to.
  constexpr double kGridTol = 8 * kEps;
  const double midpoint = 0.5 * (spec.from + spec.to);
  for (const double v_star : {spec.from + 0.3 * w, 150 / 3.6, midpoint, 187.3 / 3.6, 333.3 / 3.6, spec.to - 0.1 * w}) {
    const CriticalSpeedSearch s = BisectCriticalSpeed(spec, Threshold(v_star));
    ASSERT_TRUE(s.found()) << v_star;
    // On a grid point V* is unstable: the bracket is the cell below it.
    const double x = (v_star - spec.from) / w;
    const double k = std::abs(x - std::round(x)) < 1e-6 ? std::round(x) - 1.0 : std::floor(x);
    EXPECT_NEAR(s.highest_stable, spec.from + k * w, kGridTol * spec.to * ferro::test::TolScale()) << v_star;
    EXPECT_NEAR(s.lowest_unstable, spec.from + (k + 1) * w, kGridTol * spec.to * ferro::test::TolScale()) << v_star;
    EXPECT_LT(s.highest_stable, v_star);
    EXPECT_GE(s.lowest_unstable, v_star);
    EXPECT_LE(s.lowest_unstable - s.highest_stable, spec.resolution);
    EXPECT_GT(2.0 * (s.lowest_unstable - s.highest_stable), spec.resolution) << "one halving too many";
    EXPECT_EQ(s.critical_speed(), s.lowest_unstable);
    ASSERT_EQ(s.runs.size(), static_cast<size_t>(2 + n)) << v_star;
    EXPECT_EQ(s.runs[0].speed, spec.from);
    EXPECT_EQ(s.runs[1].speed, spec.to);
    // The bracket's ends are speeds that were run and judged so.
    bool ran_lo = false, ran_hi = false;
    for (const CriticalSpeedRun& r : s.runs) {
      EXPECT_EQ(r.stable, r.speed < v_star) << r.speed;
      ran_lo = ran_lo || (r.speed == s.highest_stable && r.stable);
      ran_hi = ran_hi || (r.speed == s.lowest_unstable && !r.stable);
    }
    EXPECT_TRUE(ran_lo && ran_hi) << v_star;
  }
  EXPECT_EQ(BisectCriticalSpeed(spec, Threshold(midpoint)).lowest_unstable, midpoint);
}

// A finer resolution costs one run per halving, and the bracket shrinks with it.
TEST(CriticalSpeedBisection, EachHalvingOfTheResolutionCostsOneRun) {
  CriticalSpeedSpec spec = DefaultSpec();
  const double v_star = 211.1 / 3.6;
  spec.resolution = 40 / 3.6;  // 300/40 → 3 halvings (37.5 km/h)
  const CriticalSpeedSearch coarse = BisectCriticalSpeed(spec, Threshold(v_star));
  spec.resolution = 20 / 3.6;
  const CriticalSpeedSearch fine = BisectCriticalSpeed(spec, Threshold(v_star));
  EXPECT_EQ(coarse.runs.size(), 5u);
  EXPECT_EQ(fine.runs.size(), 6u);
  EXPECT_LE(fine.lowest_unstable - fine.highest_stable, 20 / 3.6);
  EXPECT_GE(fine.highest_stable, coarse.highest_stable);
  EXPECT_LE(fine.lowest_unstable, coarse.lowest_unstable);
}

// Two runs at a time give the serial search's runs, in its order, and its bracket, for
// thresholds across the range and at both ends, with and without decay rates to guess from (a
// rate that is 0 at V*, or none); on_run sees exactly the result's runs; the probe really runs
// on two threads (two calls overlap). Guards against a speculative run that leaks into the
// result, a cached run taken for the wrong speed, or a different halving sequence.
TEST(CriticalSpeedBisection, TwoAtATimeMakesTheSerialSearchesRuns) {
  const CriticalSpeedSpec spec = DefaultSpec();
  int overlaps = 0;
  for (const bool with_rates : {true, false}) {
    for (const double v_star : {spec.from, spec.from + 0.7, 150 / 3.6, 0.5 * (spec.from + spec.to), 187.3 / 3.6,
                                333.3 / 3.6, spec.to - 0.1, 2.0 * spec.to}) {
      // Rates of a parabola-like law, off from a straight line so that some guesses miss.
      const auto probe = [&](double v) {
        CriticalSpeedRun r = Threshold(v_star)(v);
        r.slowest_decay_rate = with_rates ? (v_star - v) * (1.0 + 0.02 * v) : kNaN;
        return r;
      };
      std::atomic<int> running{0}, overlapped{0};
      const CriticalSpeedProbe slow_probe = [&](double v) {
        if (++running == 2) ++overlapped;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        CriticalSpeedRun r = probe(v);
        --running;
        return r;
      };
      std::vector<double> reported;
      const CriticalSpeedSearch serial = BisectCriticalSpeed(spec, probe);
      const CriticalSpeedSearch two = BisectCriticalSpeedTwoAtATime(
          spec, slow_probe, [&](const CriticalSpeedRun& r) { reported.push_back(r.speed); });
      ASSERT_EQ(two.runs.size(), serial.runs.size()) << v_star;
      ASSERT_EQ(reported.size(), serial.runs.size()) << v_star;
      for (size_t k = 0; k < serial.runs.size(); ++k) {
        EXPECT_EQ(two.runs[k].speed, serial.runs[k].speed) << v_star << " run " << k;  // bit-identical
        EXPECT_EQ(two.runs[k].stable, serial.runs[k].stable) << v_star << " run " << k;
        EXPECT_EQ(reported[k], serial.runs[k].speed) << v_star << " run " << k;
      }
      EXPECT_EQ(two.outcome, serial.outcome) << v_star;
      const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
      EXPECT_TRUE(same(two.highest_stable, serial.highest_stable)) << v_star;
      EXPECT_TRUE(same(two.lowest_unstable, serial.lowest_unstable)) << v_star;
      overlaps += overlapped.load();
    }
  }
  // Every search starts with two runs at once; a loaded machine may serialise a few of them.
  EXPECT_GE(overlaps, 1) << "no two runs ever overlapped";
}

// A run that throws on one thread: the exception reaches the caller (after the other run).
TEST(CriticalSpeedBisection, TwoAtATimePassesARunsExceptionOn) {
  const CriticalSpeedSpec spec = DefaultSpec();
  const CriticalSpeedProbe failing = [&](double v) -> CriticalSpeedRun {
    if (v == spec.to) throw InputError("the vehicle is not on the track");
    return Threshold(200 / 3.6)(v);
  };
  EXPECT_THROW(BisectCriticalSpeedTwoAtATime(spec, failing), InputError);
}

TEST(CriticalSpeedBisection, StableEverywhereInTheRangeStopsAfterTwoRuns) {
  const CriticalSpeedSpec spec = DefaultSpec();
  const CriticalSpeedSearch s = BisectCriticalSpeed(spec, Threshold(2.0 * spec.to));
  EXPECT_EQ(s.outcome, CriticalSpeedOutcome::kStableToTo);
  EXPECT_FALSE(s.found());
  EXPECT_TRUE(std::isnan(s.critical_speed()));
  EXPECT_EQ(s.highest_stable, spec.to);
  EXPECT_TRUE(std::isnan(s.lowest_unstable));
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.runs[0].speed, spec.from);
  EXPECT_EQ(s.runs[1].speed, spec.to);
}

TEST(CriticalSpeedBisection, UnstableAlreadyAtFromStopsAfterOneRun) {
  const CriticalSpeedSpec spec = DefaultSpec();
  // Unstable at from itself (stable strictly below the threshold).
  const CriticalSpeedSearch s = BisectCriticalSpeed(spec, Threshold(spec.from));
  EXPECT_EQ(s.outcome, CriticalSpeedOutcome::kUnstableAtFrom);
  EXPECT_FALSE(s.found());
  EXPECT_TRUE(std::isnan(s.critical_speed()));
  EXPECT_EQ(s.lowest_unstable, spec.from);
  EXPECT_TRUE(std::isnan(s.highest_stable));
  ASSERT_EQ(s.runs.size(), 1u);
  EXPECT_EQ(s.runs[0].speed, spec.from);
}

TEST(CriticalSpeedBisection, AResolutionWiderThanTheRangeBracketsWithTheEnds) {
  CriticalSpeedSpec spec = DefaultSpec();
  spec.resolution = 2.0 * (spec.to - spec.from);
  const CriticalSpeedSearch s = BisectCriticalSpeed(spec, Threshold(200 / 3.6));
  ASSERT_TRUE(s.found());
  EXPECT_EQ(s.highest_stable, spec.from);
  EXPECT_EQ(s.lowest_unstable, spec.to);
  EXPECT_EQ(s.runs.size(), 2u);
}

TEST(CriticalSpeedBisection, RejectsABadRangeOrNoProbe) {
  CriticalSpeedSpec spec = DefaultSpec();
  spec.to = spec.from;
  EXPECT_THROW(BisectCriticalSpeed(spec, Threshold(1.0)), ferro::Error);
  spec = DefaultSpec();
  spec.from = 0.0;
  EXPECT_THROW(BisectCriticalSpeed(spec, Threshold(1.0)), ferro::Error);
  spec = DefaultSpec();
  spec.resolution = 0.0;
  EXPECT_THROW(BisectCriticalSpeed(spec, Threshold(1.0)), ferro::Error);
  EXPECT_THROW(BisectCriticalSpeed(DefaultSpec(), CriticalSpeedProbe{}), ferro::Error);
}

HuntingMetrics Metrics(HuntingVerdict verdict, double verdict_rate, double rate, double amplitude_end) {
  HuntingMetrics h;
  h.verdict = verdict;
  h.verdict_decay_rate = verdict_rate;
  h.decay_rate = rate;
  h.amplitude_end = amplitude_end;
  return h;
}

RunOutcome Completed(bool completed) {
  RunOutcome o;
  o.completed = completed;
  if (!completed) o.failure = "t = 0.4 s: derailed";
  return o;
}

// Stable: completed, and every wheelset decays, is too small to tell, or has fallen below a tenth
// of the initial offset (5 mm → 0.5 mm); the slowest rate is the verdict's σ, else the whole
// record's; non-finite values count as absent.
TEST(CriticalSpeedAssessment, JudgesARunFromItsWheelsetsHunting) {
  const CriticalSpeedSpec spec = DefaultSpec();  // lateral_offset 5 mm
  RunParameters p;
  p.speed = 50.0;
  p.duration = 3.0;
  using V = HuntingVerdict;
  const std::vector<HuntingMetrics> decaying = {Metrics(V::kDecaying, 1.5, 1.2, 1e-3),
                                                Metrics(V::kTooSmallToTell, kNaN, kNaN, 5e-6),
                                                Metrics(V::kDecaying, kNaN, 0.8, 2e-3)};
  const CriticalSpeedRun a = AssessCriticalSpeedRun(p, Completed(true), decaying, spec);
  EXPECT_TRUE(a.stable);
  EXPECT_EQ(a.slowest_decay_rate, 0.8);  // the third wheelset's whole-record σ (no verdict σ)
  EXPECT_EQ(a.max_amplitude_end, 2e-3);
  EXPECT_EQ(a.speed, 50.0);
  EXPECT_EQ(a.duration, 3.0);
  EXPECT_EQ(a.verdicts, (std::vector<V>{V::kDecaying, V::kTooSmallToTell, V::kDecaying}));
  EXPECT_TRUE(a.failure.empty());

  // The same hunting in a run that stopped is unstable.
  const CriticalSpeedRun stopped = AssessCriticalSpeedRun(p, Completed(false), decaying, spec);
  EXPECT_FALSE(stopped.stable);
  EXPECT_EQ(stopped.failure, "t = 0.4 s: derailed");
  // A run stopped by a model outside its validity is no verdict at all (a library caller of
  // FindCriticalSpeed read it as hunting): the judgement refuses it.
  RunOutcome invalid = Completed(false);
  invalid.outside_validity = true;
  EXPECT_THROW(AssessCriticalSpeedRun(p, invalid, decaying, spec), ModelValidityError);

  // Sustained or growing, but settled below a tenth of the offset: stable; at a tenth: not.
  EXPECT_TRUE(
      AssessCriticalSpeedRun(p, Completed(true), std::vector{Metrics(V::kSustained, 0.0, 0.0, 0.4e-3)}, spec).stable);
  EXPECT_FALSE(
      AssessCriticalSpeedRun(p, Completed(true), std::vector{Metrics(V::kGrowing, -0.3, -0.2, 0.5e-3)}, spec).stable);
  // A limit cycle above it is hunting; "too small to tell" is stable whatever the amplitude says.
  EXPECT_FALSE(
      AssessCriticalSpeedRun(p, Completed(true), std::vector{Metrics(V::kSustained, 0.0, 0.0, 1e-3)}, spec).stable);
  EXPECT_TRUE(
      AssessCriticalSpeedRun(p, Completed(true), std::vector{Metrics(V::kTooSmallToTell, kNaN, kNaN, kNaN)}, spec)
          .stable);
  const CriticalSpeedRun growing = AssessCriticalSpeedRun(
      p, Completed(true), std::vector{Metrics(V::kDecaying, 2.0, 2.0, 1e-3), Metrics(V::kGrowing, -0.3, -0.2, 4e-3)},
      spec);
  EXPECT_FALSE(growing.stable);
  EXPECT_EQ(growing.slowest_decay_rate, -0.3);
  EXPECT_EQ(growing.max_amplitude_end, 4e-3);

  // Not analysed (the record was rejected): unstable, no rate, no amplitude.
  const CriticalSpeedRun none = AssessCriticalSpeedRun(
      p, Completed(true), std::vector{Metrics(V::kNotAnalysed, kNaN, std::numeric_limits<double>::infinity(), kNaN)},
      spec);
  EXPECT_FALSE(none.stable);
  EXPECT_TRUE(std::isnan(none.slowest_decay_rate));
  EXPECT_EQ(none.max_amplitude_end, 0.0);
}

// The run at V starts from the spec's offset without VTK, and is shortened at high speed so that
// the vehicle ends ≥ 2 m before the track's end (PrepareVehicle accepts it); the skip is at most a
// quarter of the run. The model's own run settings stay as built.
TEST(CriticalSpeedRunParameters, RunsStayOnTheTrackAndStartFromTheOffset) {
  CoupledModel built = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, 20.0, 5.0, 100.0);
  built.run.vtk_every = 7;
  const CoupledModel& m = built;
  CriticalSpeedSpec spec = DefaultSpec();
  spec.duration = 4.0;
  const double room = m.reference->s_end() - 2.0 - m.run.start_s;  // one wheelset at the carbody centre
  const RunParameters slow = CriticalSpeedRunParameters(m, spec, 10.0);
  EXPECT_EQ(slow.speed, 10.0);
  EXPECT_EQ(slow.duration, spec.duration);
  EXPECT_EQ(slow.skip_time, m.run.skip_time);  // 1 s < 4 s / 4
  EXPECT_EQ(slow.initial_lateral_offset, spec.lateral_offset);
  EXPECT_EQ(slow.vtk_every, 0);
  const RunParameters fast = CriticalSpeedRunParameters(m, spec, 60.0);
  EXPECT_LT(fast.duration, spec.duration);
  EXPECT_LE(fast.speed * fast.duration, room);
  EXPECT_EQ(fast.skip_time, 0.25 * fast.duration);
  EXPECT_NO_THROW(PrepareVehicle(m, fast));
  // At any speed a run lasts at least 0.5 s.
  EXPECT_EQ(CriticalSpeedRunParameters(m, spec, 1000.0).duration, 0.5);
  EXPECT_EQ(m.run.speed, 20.0);
  EXPECT_EQ(m.run.duration, 5.0);
  EXPECT_EQ(m.run.initial_lateral_offset, 2e-3);
  EXPECT_EQ(m.run.vtk_every, 7);
  EXPECT_THROW(CriticalSpeedRunParameters(m, spec, 0.0), ferro::Error);
}

// Recording a run's frames fills storage sized when the recorder was made: no allocation per frame.
TEST(WheelsetLateralRecorder, RecordingTheRunsFramesDoesNotAllocate) {
  const CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, 20.0, 2.0);
  const RunParameters p = DefaultRunParameters(m.run);
  WheelsetLateralRecorder recorder(m, p);
  std::array<WheelsetOutput, kMaxWheelsets> ws{};
  RunFrame f;
  f.wheelsets = &ws;
  f.num_wheelsets = 1;
  const long frames = std::lround(p.duration / (m.run.track_time_step * m.run.output_every)) + 1;
  const long before = ferro::test::g_allocations;
  for (long i = 0; i < frames; ++i) {
    f.t = static_cast<double>(i) * m.run.track_time_step;
    ws[0].y = 1e-3 * std::sin(f.t);
    recorder.OnFrame(f);
  }
  EXPECT_EQ(ferro::test::g_allocations - before, 0);
  ASSERT_EQ(recorder.times().size(), static_cast<size_t>(frames));
  EXPECT_EQ(recorder.lateral(0).back(), ws[0].y);
}

// The whole search over synthetic hunting records: each "run" feeds the recorder the damped
// sinusoid y = a e^{−σt} sin 2πft of the hunting analysis's model (a = 5 mm, f = 2 Hz), σ = +1 1/s
// below V* and −1 1/s above: the analysis finds decaying/growing, and the search brackets V* as
// the bisection with the threshold does. The model is passed const: nothing in it changes.
TEST(FindCriticalSpeed, SyntheticHuntingRecordsGiveTheThresholdsBracket) {
  const CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, 20.0, 3.0, 600.0);
  CriticalSpeedSpec spec = DefaultSpec();
  spec.duration = 3.0;
  spec.resolution = 20 / 3.6;
  const double v_star = 233.3 / 3.6, f_hunt = 2.0;
  int reported = 0;
  CriticalSpeedHooks hooks;
  hooks.run = [&](const RunParameters& p, RunObserver* recorder) {
    const double sigma = p.speed < v_star ? 1.0 : -1.0;
    std::array<WheelsetOutput, kMaxWheelsets> ws{};
    RunFrame f;
    f.wheelsets = &ws;
    f.num_wheelsets = 1;
    const long n = std::lround(p.duration / m.run.track_time_step);
    for (long i = 0; i <= n; ++i) {
      f.t = static_cast<double>(i) * m.run.track_time_step;
      f.step = i;
      ws[0].y = spec.lateral_offset * std::exp(-sigma * f.t) * std::sin(2.0 * std::numbers::pi * f_hunt * f.t);
      recorder->OnFrame(f);
    }
    RunOutcome o;
    o.completed = true;
    o.t_end = p.duration;
    return o;
  };
  hooks.on_run = [&](const CriticalSpeedRun& r) {
    ++reported;
    ASSERT_EQ(r.verdicts.size(), 1u);
    EXPECT_EQ(r.verdicts[0], r.speed < v_star ? HuntingVerdict::kDecaying : HuntingVerdict::kGrowing) << r.speed;
    // σ of a clean damped sinusoid: the analysis is exact for it, up to the rounding of its fits
    // (measured 2 ε).
    constexpr double kRateTol = 100 * kEps;
    EXPECT_NEAR(r.slowest_decay_rate, r.speed < v_star ? 1.0 : -1.0, kRateTol * ferro::test::TolScale()) << r.speed;
  };
  const CriticalSpeedSearch s = FindCriticalSpeed(m, TrackFlexibility::kRigid, spec, hooks);
  const CriticalSpeedSearch expected = BisectCriticalSpeed(spec, Threshold(v_star));
  ASSERT_TRUE(s.found());
  EXPECT_LT(s.highest_stable, v_star);
  EXPECT_GE(s.lowest_unstable, v_star);
  EXPECT_LE(s.lowest_unstable - s.highest_stable, spec.resolution);
  EXPECT_EQ(s.highest_stable, expected.highest_stable);
  EXPECT_EQ(s.lowest_unstable, expected.lowest_unstable);
  EXPECT_EQ(s.runs.size(), expected.runs.size());
  EXPECT_EQ(reported, static_cast<int>(s.runs.size()));
  for (const CriticalSpeedRun& r : s.runs) EXPECT_EQ(r.stable, r.speed < v_star) << r.speed;
}

}  // namespace
}  // namespace ferro::cosim
