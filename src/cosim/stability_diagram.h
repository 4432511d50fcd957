#pragma once
/// @file The stability (bifurcation) diagram of the hunting motion over speed, after Polach's
/// and True's bifurcation analyses (docs/references.md: True 1999, Polach 2006): the limit-cycle
/// amplitude that a wheelset reaches at speed V from a small and from a large lateral offset.
///
/// <pre>
///   for V = from, from + step, … ≤ to:   run from y0 = small_offset, run from y0 = large_offset
///   amplitude(V, branch) = the largest lateral amplitude over the wheelsets at the run's end
///   V_linear    = the lowest V at which the run from the small offset is unstable
///                 (the small-amplitude, linear critical speed: the steady running loses stability)
///   V_nonlinear = the lowest V at which the run from the large offset is unstable
///                 (the fold of the limit-cycle branch; V_nonlinear < V_linear is subcritical hunting)
/// </pre>
/// "Unstable" is the judgement of the critical-speed search (cosim/critical_speed.h: the motion
/// does not decay, or the run stopped) with one threshold for both branches: a run counts as
/// settled when its end amplitude falls below a tenth of the small offset. The speeds found are
/// grid points: the true values lie in (previous grid speed, V]. Each run is independent (no
/// continuation of the state from one speed to the next), so the two branches cannot jump
/// between each other as a speed ramp would.

#include <functional>
#include <limits>
#include <vector>

#include "cosim/cosimulation.h"
#include "cosim/critical_speed.h"
#include "cosim/run_spec.h"

namespace ferro::cosim {

/// The two runs at one speed.
struct StabilityDiagramPoint {
  double speed{0.0};              ///< V, m/s.
  CriticalSpeedRun from_small{};  ///< Started from StabilityDiagramSpec::small_offset.
  CriticalSpeedRun from_large{};  ///< Started from StabilityDiagramSpec::large_offset.
};

/// The diagram and the two critical speeds read from it.
struct StabilityDiagram {
  std::vector<StabilityDiagramPoint> points{};  ///< In increasing speed.
  /// The lowest grid speed whose small-offset run is unstable, m/s; NaN if none is.
  double linear_critical_speed{std::numeric_limits<double>::quiet_NaN()};
  /// The lowest grid speed whose large-offset run is unstable, m/s; NaN if none is.
  double nonlinear_critical_speed{std::numeric_limits<double>::quiet_NaN()};
};

/// One run at speed V (m/s) from the initial lateral offset y0 (m), judged.
using StabilityProbe = std::function<CriticalSpeedRun(double speed, double initial_offset)>;

/// The speeds of the diagram: from, from + step, … up to `to` (within 1e-9 of a step), at least
/// two. @throws ferro::Error unless 0 < from < to, step > 0, at most 200 speeds, and
/// 0 < small_offset < large_offset.
std::vector<double> StabilityDiagramSpeeds(const StabilityDiagramSpec& spec);

/// The diagram of the file comment over `run_at` (called twice per speed: small, then large).
/// With `runs_at_a_time` = 2 the two runs of each speed run together (the large-offset one on a
/// second thread): the same runs and the same diagram, in about half the time on two cores;
/// `run_at` must then be safe to call from two threads at once (RunInProcess is: the models are
/// immutable, each run has its own state). `on_run`, if given, sees each run on the calling
/// thread in the serial order (small, large, speed by speed) as soon as both of a speed are done.
/// @throws what `run_at` throws (after the other run of its speed has finished).
StabilityDiagram TraceStabilityDiagram(
    const StabilityDiagramSpec& spec, const StabilityProbe& run_at, int runs_at_a_time = 1,
    const std::function<void(const CriticalSpeedRun&, double initial_offset)>& on_run = {});

/// What FindStabilityDiagram calls around each run.
struct StabilityDiagramHooks {
  /// Runs the vehicle once (as CriticalSpeedHooks::run); empty: RunInProcess on `track`.
  std::function<RunOutcome(const RunParameters& parameters, RunObserver* recorder)> run{};
  /// After each run, with its speed, initial offset and judgement (progress, a CSV row); on the
  /// caller's thread, in the serial order.
  std::function<void(const CriticalSpeedRun& run, double initial_offset)> on_run{};
  /// 1, or 2: the two runs of each speed together (TraceStabilityDiagram; `run` is then called
  /// from two threads at once and must be safe so).
  int runs_at_a_time{1};
};

/// The diagram of `model` on `track`: TraceStabilityDiagram over runs with the parameters of the
/// critical-speed search (CriticalSpeedRunParameters: duration shortened at high speed) and the
/// branch's initial offset, each judged by AssessCriticalSpeedRun. The model is not modified.
StabilityDiagram FindStabilityDiagram(const CoupledModel& model, TrackFlexibility track,
                                      const StabilityDiagramSpec& spec, const StabilityDiagramHooks& hooks = {});

}  // namespace ferro::cosim
