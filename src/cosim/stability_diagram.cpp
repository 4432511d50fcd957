#include "cosim/stability_diagram.h"

#include <cmath>
#include <future>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::cosim {

std::vector<double> StabilityDiagramSpeeds(const StabilityDiagramSpec& spec) {
  FERRO_THROW_UNLESS(
      spec.from > 0.0 && spec.to > spec.from,
      fmt::format("stability diagram: expected 0 < from < to, got from {} m/s, to {} m/s", spec.from, spec.to));
  FERRO_THROW_UNLESS(spec.step > 0.0,
                     fmt::format("stability diagram: expected a speed step > 0, got {} m/s", spec.step));
  FERRO_THROW_UNLESS(spec.small_offset > 0.0 && spec.large_offset > spec.small_offset,
                     fmt::format("stability diagram: expected 0 < small offset < large offset, got {} m and {} m",
                                 spec.small_offset, spec.large_offset));
  constexpr double kMaxSpeeds = 200.0;
  const double intervals = std::floor((spec.to - spec.from) / spec.step + 1e-9);
  FERRO_THROW_UNLESS(
      intervals + 1.0 <= kMaxSpeeds,
      fmt::format("stability diagram: {} to {} km/h in steps of {} km/h gives {} speeds; expected at most {}",
                  3.6 * spec.from, 3.6 * spec.to, 3.6 * spec.step, intervals + 1.0, kMaxSpeeds));
  std::vector<double> speeds;
  for (int k = 0; k <= static_cast<int>(intervals); ++k) speeds.push_back(spec.from + k * spec.step);
  if (speeds.size() < 2) speeds.push_back(spec.to);
  return speeds;
}

StabilityDiagram TraceStabilityDiagram(const StabilityDiagramSpec& spec, const StabilityProbe& run_at,
                                       int runs_at_a_time,
                                       const std::function<void(const CriticalSpeedRun&, double)>& on_run) {
  FERRO_THROW_UNLESS(static_cast<bool>(run_at), "stability diagram: no run function");
  FERRO_THROW_UNLESS(runs_at_a_time == 1 || runs_at_a_time == 2,
                     fmt::format("stability diagram: 1 or 2 runs at a time, got {}", runs_at_a_time));
  StabilityDiagram d;
  for (double speed : StabilityDiagramSpeeds(spec)) {
    StabilityDiagramPoint p;
    p.speed = speed;
    if (runs_at_a_time == 2) {
      // The future's destructor waits for the large-offset run if the small one throws.
      std::future<CriticalSpeedRun> large = std::async(std::launch::async, run_at, speed, spec.large_offset);
      p.from_small = run_at(speed, spec.small_offset);
      p.from_large = large.get();
    } else {
      p.from_small = run_at(speed, spec.small_offset);
      if (on_run) on_run(p.from_small, spec.small_offset);
      p.from_large = run_at(speed, spec.large_offset);
    }
    if (runs_at_a_time == 2 && on_run) on_run(p.from_small, spec.small_offset);
    if (on_run) on_run(p.from_large, spec.large_offset);
    if (std::isnan(d.linear_critical_speed) && !p.from_small.stable) d.linear_critical_speed = speed;
    if (std::isnan(d.nonlinear_critical_speed) && !p.from_large.stable) d.nonlinear_critical_speed = speed;
    d.points.push_back(std::move(p));
  }
  return d;
}

StabilityDiagram FindStabilityDiagram(const CoupledModel& model, TrackFlexibility track,
                                      const StabilityDiagramSpec& spec, const StabilityDiagramHooks& hooks) {
  /* The critical-speed search's run length and judgement; its lateral_offset is the settling
     threshold (a tenth of it), the same small one for both branches. */
  CriticalSpeedSpec judge;
  judge.duration = spec.duration;
  judge.lateral_offset = spec.small_offset;
  const StabilityProbe run_at = [&](double speed, double initial_offset) {
    RunParameters p = CriticalSpeedRunParameters(model, judge, speed);
    p.initial_lateral_offset = initial_offset;
    WheelsetLateralRecorder recorder(model, p);
    const RunOutcome outcome = hooks.run ? hooks.run(p, &recorder) : RunInProcess(model, p, track, &recorder);
    const std::vector<HuntingMetrics> hunting = AnalyseRecordedHunting(recorder, p);
    return AssessCriticalSpeedRun(p, outcome, hunting, judge);
  };
  return TraceStabilityDiagram(spec, run_at, hooks.runs_at_a_time, hooks.on_run);
}

}  // namespace ferro::cosim
