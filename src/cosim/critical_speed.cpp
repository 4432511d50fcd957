#include "cosim/critical_speed.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "common/error.h"
#include "multibody/state_layout.h"

namespace ferro::cosim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/* A non-finite value counts as absent (summary.json writes it as null). */
double FiniteOrNaN(double x) { return std::isfinite(x) ? x : kNaN; }

/* The arguments both bisections reject. */
void CheckBisection(const CriticalSpeedSpec& spec, const CriticalSpeedProbe& run_at) {
  FERRO_THROW_UNLESS(spec.from > 0.0 && spec.to > spec.from && spec.resolution > 0.0,
                     fmt::format("critical speed search: expected 0 < from < to and resolution > 0, got from = {} m/s, "
                                 "to = {} m/s, resolution = {} m/s",
                                 spec.from, spec.to, spec.resolution));
  FERRO_THROW_UNLESS(static_cast<bool>(run_at), "critical speed search: no run function");
}

/* Where the straight line through the decay rates of the bracket's ends crosses zero, or NaN
   without two finite rates of opposite sign (the speculative run's guess). */
double DecayRateZero(const CriticalSpeedRun& lo, const CriticalSpeedRun& hi) {
  const double a = lo.slowest_decay_rate, b = hi.slowest_decay_rate;
  if (!std::isfinite(a) || !std::isfinite(b) || !(a > 0.0) || !(b < 0.0)) return kNaN;
  return lo.speed + (hi.speed - lo.speed) * a / (a - b);
}

/* After the run at `from` (stable_from) and, if that was stable, the one at `to`: true when the
   search ends there (unstable at from, or stable up to to), with its outcome in `s`. */
template <class StableAtTo>
bool EndsOutsideTheRange(const CriticalSpeedSpec& spec, bool stable_from, StableAtTo&& stable_at_to,
                         CriticalSpeedSearch* s) {
  if (!stable_from) {
    s->outcome = CriticalSpeedOutcome::kUnstableAtFrom;
    s->lowest_unstable = spec.from;
    return true;
  }
  if (stable_at_to()) {
    s->outcome = CriticalSpeedOutcome::kStableToTo;
    s->highest_stable = spec.to;
    return true;
  }
  return false;
}

/* The bracket found, [lo, hi]. */
CriticalSpeedSearch Found(double lo, double hi, CriticalSpeedSearch* s) {
  s->outcome = CriticalSpeedOutcome::kFound;
  s->highest_stable = lo;
  s->lowest_unstable = hi;
  return std::move(*s);
}

}  // namespace

CriticalSpeedSearch BisectCriticalSpeed(const CriticalSpeedSpec& spec, const CriticalSpeedProbe& run_at) {
  CheckBisection(spec, run_at);
  CriticalSpeedSearch s;
  const auto stable_at = [&](double v) {
    s.runs.push_back(run_at(v));
    return s.runs.back().stable;
  };
  double lo = spec.from, hi = spec.to;
  if (EndsOutsideTheRange(
          spec, stable_at(lo), [&] { return stable_at(hi); }, &s))
    return s;
  while (hi - lo > spec.resolution) {
    const double mid = 0.5 * (lo + hi);
    if (stable_at(mid))
      lo = mid;
    else
      hi = mid;
  }
  return Found(lo, hi, &s);
}

CriticalSpeedSearch BisectCriticalSpeedTwoAtATime(const CriticalSpeedSpec& spec, const CriticalSpeedProbe& run_at,
                                                  const std::function<void(const CriticalSpeedRun&)>& on_run) {
  CheckBisection(spec, run_at);
  CriticalSpeedSearch s;
  const auto accept = [&](CriticalSpeedRun r) {
    if (on_run) on_run(r);
    s.runs.push_back(std::move(r));
    return s.runs.back().stable;
  };
  // Runs `second` on another thread while `first` runs on this one (the other thread is joined
  // before an exception of this one leaves: std::async's future waits in its destructor).
  const auto two_runs = [&](double first, double second) {
    std::future<CriticalSpeedRun> other = std::async(std::launch::async, run_at, second);
    CriticalSpeedRun a = run_at(first);
    return std::make_pair(std::move(a), other.get());
  };
  double lo = spec.from, hi = spec.to;
  // Plain variables, not a structured binding: clang 14 cannot capture those in a lambda.
  std::pair<CriticalSpeedRun, CriticalSpeedRun> ends = two_runs(lo, hi);
  CriticalSpeedRun run_lo = std::move(ends.first), run_hi = std::move(ends.second);
  if (EndsOutsideTheRange(
          spec, accept(run_lo), [&] { return accept(run_hi); }, &s))
    return s;
  // The speculative run of the last round, if any.
  std::optional<CriticalSpeedRun> ahead;
  while (hi - lo > spec.resolution) {
    // The same floating-point operations as BisectCriticalSpeed: the speeds are bit-identical.
    const double mid = 0.5 * (lo + hi);
    CriticalSpeedRun run_mid;
    std::optional<CriticalSpeedRun> guessed = std::exchange(ahead, std::nullopt);
    if (guessed && guessed->speed == mid) {
      run_mid = std::move(*guessed);
    } else if (0.5 * (hi - lo) > spec.resolution) {
      // Another halving follows this one: run its midpoint on the side the decay rates point to.
      const double zero = DecayRateZero(run_lo, run_hi);
      const double guess = std::isnan(zero) || zero > mid ? 0.5 * (mid + hi) : 0.5 * (lo + mid);
      auto [m, g] = two_runs(mid, guess);
      run_mid = std::move(m);
      ahead = std::move(g);
    } else {
      run_mid = run_at(mid);
    }
    if (accept(run_mid)) {
      lo = mid;
      run_lo = s.runs.back();
    } else {
      hi = mid;
      run_hi = s.runs.back();
    }
  }
  return Found(lo, hi, &s);
}

RunParameters CriticalSpeedRunParameters(const CoupledModel& model, const CriticalSpeedSpec& spec, double speed) {
  FERRO_THROW_UNLESS(speed > 0.0, fmt::format("critical speed search: expected a speed > 0, got {} m/s", speed));
  FERRO_THROW_UNLESS(model.reference.has_value(), "critical speed search: the model has no track reference");
  RunParameters p = DefaultRunParameters(model.run);
  p.speed = speed;
  p.initial_lateral_offset = spec.lateral_offset;
  p.vtk_every = 0;
  // The span of the wheelsets along x (the vehicle file places them around the carbody centre).
  double x_min = 1e300, x_max = -1e300;
  for (int b : model.wheelsets) {
    const double x = multibody::Position(model.vehicle_initial.q, multibody::BodyIndex(b)).x();
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
  }
  const double vehicle_span = 2.0 * std::max(std::abs(x_min), std::abs(x_max));
  // The run stays on the track (PrepareVehicle keeps 2 m clear at the end).
  const double room = model.reference->s_end() - 2.0 - (model.run.start_s + 0.5 * vehicle_span);
  p.duration = std::min(spec.duration, std::max(0.5, 0.98 * room / speed));
  p.skip_time = std::min(model.run.skip_time, 0.25 * p.duration);
  return p;
}

WheelsetLateralRecorder::WheelsetLateralRecorder(const CoupledModel& model, const RunParameters& parameters) {
  // One frame at t = 0 and one every output_every exchange steps (cosim/cosimulation.cpp).
  const double frame_step = model.run.track_time_step * std::max(1, model.run.output_every);
  const auto frames = static_cast<size_t>(std::max(0.0, std::ceil(parameters.duration / frame_step))) + 2;
  t_.reserve(frames);
  y_.assign(model.wheelsets.size(), {});
  for (auto& y : y_) y.reserve(frames);
}

bool WheelsetLateralRecorder::OnFrame(const RunFrame& frame) {
  t_.push_back(frame.t);
  const int n = std::min(frame.num_wheelsets, num_wheelsets());
  for (int k = 0; k < n; ++k) y_[static_cast<size_t>(k)].push_back((*frame.wheelsets)[static_cast<size_t>(k)].y);
  return true;
}

std::vector<HuntingMetrics> AnalyseRecordedHunting(const WheelsetLateralRecorder& recorder,
                                                   const RunParameters& parameters) {
  std::vector<HuntingMetrics> out(static_cast<size_t>(recorder.num_wheelsets()));
  HuntingAnalysisOptions options;
  options.skip_time = parameters.skip_time;
  options.speed = parameters.speed;
  for (int k = 0; k < recorder.num_wheelsets(); ++k) {
    HuntingMetrics& h = out[static_cast<size_t>(k)];
    try {
      h = AnalyseHunting(recorder.times(), recorder.lateral(k), options);
    } catch (const Error& e) {
      h = HuntingMetrics{};
      h.verdict = HuntingVerdict::kNotAnalysed;
      h.verdict_basis = HuntingVerdictBasis::kNotAnalysed;
      h.note = e.what();
      h.verdict_decay_rate = h.decay_rate = h.decay_rate_late = kNaN;
      h.amplitude_start = h.amplitude_end = kNaN;
    }
  }
  return out;
}

CriticalSpeedRun AssessCriticalSpeedRun(const RunParameters& parameters, const RunOutcome& outcome,
                                        std::span<const HuntingMetrics> hunting, const CriticalSpeedSpec& spec) {
  // A run stopped by a model outside its validity is no verdict on the vehicle: counting it as
  // unstable would report a critical speed that the model, not the vehicle, set.
  if (outcome.outside_validity)
    throw ModelValidityError(
        fmt::format("the run at {:.1f} km/h stopped with a model outside its validity, so it "
                    "says nothing about hunting: {}",
                    3.6 * parameters.speed, outcome.failure));
  CriticalSpeedRun r;
  r.speed = parameters.speed;
  r.duration = parameters.duration;
  r.completed = outcome.completed;
  if (!outcome.completed) r.failure = outcome.failure;
  r.stable = outcome.completed;
  bool any_rate = false;
  double slowest = 0.0;
  for (const HuntingMetrics& h : hunting) {
    const double end_amplitude = FiniteOrNaN(h.amplitude_end);
    const bool settled = end_amplitude < 0.1 * spec.lateral_offset;  // false for NaN
    r.stable =
        r.stable && (settled || h.verdict == HuntingVerdict::kDecaying || h.verdict == HuntingVerdict::kTooSmallToTell);
    // The rate the verdict was made from (σ_late for a hunting record), else the whole record's.
    double rate = FiniteOrNaN(h.verdict_decay_rate);
    if (std::isnan(rate)) rate = FiniteOrNaN(h.decay_rate);
    if (!std::isnan(rate)) {
      slowest = any_rate ? std::min(slowest, rate) : rate;
      any_rate = true;
    }
    if (end_amplitude > r.max_amplitude_end) r.max_amplitude_end = end_amplitude;  // NaN skipped
    r.verdicts.push_back(h.verdict);
  }
  r.slowest_decay_rate = any_rate ? slowest : kNaN;
  return r;
}

CriticalSpeedSearch FindCriticalSpeed(const CoupledModel& model, TrackFlexibility track, const CriticalSpeedSpec& spec,
                                      const CriticalSpeedHooks& hooks) {
  const CriticalSpeedProbe judge_at = [&](double speed) {
    const RunParameters p = CriticalSpeedRunParameters(model, spec, speed);
    WheelsetLateralRecorder recorder(model, p);
    const RunOutcome outcome = hooks.run ? hooks.run(p, &recorder) : RunInProcess(model, p, track, &recorder);
    const std::vector<HuntingMetrics> hunting = AnalyseRecordedHunting(recorder, p);
    return AssessCriticalSpeedRun(p, outcome, hunting, spec);
  };
  if (hooks.runs_at_a_time >= 2) return BisectCriticalSpeedTwoAtATime(spec, judge_at, hooks.on_run);
  const CriticalSpeedProbe run_at = [&](double speed) {
    CriticalSpeedRun r = judge_at(speed);
    if (hooks.on_run) hooks.on_run(r);
    return r;
  };
  return BisectCriticalSpeed(spec, run_at);
}

}  // namespace ferro::cosim
