#pragma once
/// @file The critical speed of the coupled (nonlinear) model, paper §9, docs/cosim.md §6: the
/// lowest speed V at which the hunting motion started by a lateral offset no longer decays,
/// found by bisection over short runs. The linear model's counterpart is cosim/linear_stability.h.
///
/// <pre>
///   lo = from, hi = to;  stable(lo) and not stable(hi), else there is no V_c in [from, to];
///   while hi − lo > resolution:  mid = (lo + hi)/2;  stable(mid) ? lo = mid : hi = mid;
///   V_c = hi (the lowest speed found unstable), lo the highest found stable.
/// </pre>
/// A run is stable when it completed and every wheelset's oscillation either decays
/// (HuntingVerdict kDecaying or kTooSmallToTell, cosim/hunting_analysis.h) or has fallen below a
/// tenth of the initial offset (a few µm left ringing with the carbody's sway is not hunting).
/// A run that stopped (derailment, divergence) is unstable. Each run lasts up to
/// CriticalSpeedSpec::duration, less at high speed so that the vehicle stays on the track.
///
/// Failure modes: the bisection assumes one stability boundary in [from, to]; with several (a
/// stable band above an unstable one) it finds one of them, not necessarily the lowest. Close to
/// V_c the decay is slow, and a short run's verdict (sustained rather than decaying) can move
/// V_c down by a step of the bisection.

#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "cosim/cosimulation.h"
#include "cosim/hunting_analysis.h"
#include "cosim/run_spec.h"

namespace ferro::cosim {

/// One run of the search, as it was judged.
struct CriticalSpeedRun {
  double speed{0.0};      ///< V, m/s.
  double duration{0.0};   ///< As run (shortened at high speed), s.
  bool completed{false};  ///< false: the run stopped (derailment, divergence); it counts as unstable.
  std::string failure{};  ///< Why it stopped (RunOutcome::failure); empty when completed.
  bool stable{false};     ///< The hunting motion dies out (file comment).
  /// The slowest decay rate over the wheelsets, 1/s (> 0 decays, < 0 grows): each wheelset's
  /// verdict σ (HuntingMetrics::verdict_decay_rate), else its whole record's σ; NaN when no
  /// wheelset has one.
  double slowest_decay_rate{std::numeric_limits<double>::quiet_NaN()};
  double max_amplitude_end{0.0};           ///< Largest HuntingMetrics::amplitude_end over the wheelsets, m.
  std::vector<HuntingVerdict> verdicts{};  ///< Per wheelset, front to back.
};

/// How the search ended.
enum class CriticalSpeedOutcome {
  kFound,           ///< stable at lo, unstable at hi, hi − lo ≤ resolution.
  kUnstableAtFrom,  ///< Already unstable at the lowest speed searched: V_c < from.
  kStableToTo,      ///< Still stable at the highest speed searched: V_c > to.
};

/// Everything the search tried and found.
struct CriticalSpeedSearch {
  CriticalSpeedOutcome outcome{CriticalSpeedOutcome::kFound};
  /// The bracket [highest_stable, lowest_unstable], m/s: lowest_unstable is V_c (kFound), `from`
  /// (kUnstableAtFrom: highest_stable NaN) or NaN (kStableToTo: highest_stable = `to`).
  double highest_stable{std::numeric_limits<double>::quiet_NaN()};
  double lowest_unstable{std::numeric_limits<double>::quiet_NaN()};
  std::vector<CriticalSpeedRun> runs{};  ///< In the order they were made.

  bool found() const { return outcome == CriticalSpeedOutcome::kFound; }
  /// V_c, m/s; NaN when not found.
  double critical_speed() const { return found() ? lowest_unstable : std::numeric_limits<double>::quiet_NaN(); }
};

/// One run at speed V (m/s), judged: what the bisection calls.
using CriticalSpeedProbe = std::function<CriticalSpeedRun(double speed)>;

/// The bisection of the file comment over `run_at`, which decides each speed (its `stable`).
/// Runs at `from`, then at `to`, then at the midpoints; 2 + ⌈log2((to − from)/resolution)⌉
/// runs when V_c is bracketed.
/// @throws ferro::Error unless 0 < from < to and resolution > 0, or if run_at is empty.
CriticalSpeedSearch BisectCriticalSpeed(const CriticalSpeedSpec& spec, const CriticalSpeedProbe& run_at);

/// The same bisection with two runs at a time (two threads): the same runs in the same order, and
/// the same result, as BisectCriticalSpeed. The first two (`from` and `to`) run together; each
/// later midpoint runs beside a speculative run at the midpoint that follows it on the side where
/// the straight line through the decay rates of the bracket's ends puts V_c (the upper one when
/// the rates are absent). A right guess saves a run's time; a wrong one costs nothing but the idle
/// core. Speculative runs the search turns out not to need are left out of the result and never
/// reach `on_run`. `run_at` must be safe to call from two threads at once (RunInProcess is: the
/// models are immutable, every run has its own state and workspaces); `on_run`, if given, is called
/// on the calling thread for each run of the result, in order, as soon as the search knows it.
/// @throws as BisectCriticalSpeed; what `run_at` throws (after the other run has finished).
CriticalSpeedSearch BisectCriticalSpeedTwoAtATime(const CriticalSpeedSpec& spec, const CriticalSpeedProbe& run_at,
                                                  const std::function<void(const CriticalSpeedRun&)>& on_run = {});

/// The parameters of the search's run at speed V (m/s): the run file's, with the spec's initial
/// lateral offset, no VTK, and duration T = min(spec.duration, max(0.5 s, 0.98 L/V)), L the track
/// left ahead of the front wheelset (to 2 m before the end): the hunting frequency grows with V, so
/// a shorter run at high speed still holds as many cycles. skip_time = min(run.skip_time, T/4).
/// @throws ferro::Error if V ≤ 0 or the model has no track reference.
RunParameters CriticalSpeedRunParameters(const CoupledModel& model, const CriticalSpeedSpec& spec, double speed);

/// The lateral displacement y of every wheelset at every frame of a run (for the hunting
/// analysis). Sized for the run when constructed, so recording does not allocate unless the run
/// has more frames than duration / (time step × output_every) + 2.
class WheelsetLateralRecorder final : public RunObserver {
 public:
  WheelsetLateralRecorder(const CoupledModel& model, const RunParameters& parameters);
  bool OnFrame(const RunFrame& frame) override;
  const std::vector<double>& times() const { return t_; }                                 ///< s
  const std::vector<double>& lateral(int k) const { return y_[static_cast<size_t>(k)]; }  ///< m, wheelset k
  int num_wheelsets() const { return static_cast<int>(y_.size()); }

 private:
  std::vector<double> t_{};
  std::vector<std::vector<double>> y_{};  // (n_wheelsets) × (n_frames)
};

/// AnalyseHunting of each recorded wheelset after parameters.skip_time at parameters.speed, as
/// summary.json reports it (results/run_results.h). A record the analysis rejects (too few samples
/// after the skip) gives kNotAnalysed with its message as the note and NaN rates and amplitudes.
std::vector<HuntingMetrics> AnalyseRecordedHunting(const WheelsetLateralRecorder& recorder,
                                                   const RunParameters& parameters);

/// Judges a run (file comment): `hunting` per wheelset, front to back; `spec.lateral_offset` sets
/// the amplitude below which a wheelset counts as settled. Non-finite rates and amplitudes count
/// as absent.
/// @throws ModelValidityError for a run that a model outside its validity stopped (no verdict).
CriticalSpeedRun AssessCriticalSpeedRun(const RunParameters& parameters, const RunOutcome& outcome,
                                        std::span<const HuntingMetrics> hunting, const CriticalSpeedSpec& spec);

/// What FindCriticalSpeed calls around each run.
struct CriticalSpeedHooks {
  /// Runs the vehicle once with `parameters`; `recorder` must receive every frame (alone, or
  /// with the caller's own observers through a RunObserverPair: a result writer into a folder per
  /// run, say). Empty: RunInProcess on the track model given to FindCriticalSpeed.
  std::function<RunOutcome(const RunParameters& parameters, RunObserver* recorder)> run{};
  /// Called after each run with its judgement (progress output, a CSV row as the search goes).
  std::function<void(const CriticalSpeedRun& run)> on_run{};
  /// Runs made at a time: 1 (BisectCriticalSpeed) or 2 (BisectCriticalSpeedTwoAtATime: `run` is
  /// then called from two threads at once and must be safe so; `on_run` stays on the caller's).
  int runs_at_a_time{1};
};

/// The critical speed of `model` on `track`: BisectCriticalSpeed over runs with
/// CriticalSpeedRunParameters, each judged by AssessCriticalSpeedRun from AnalyseRecordedHunting.
/// The model is not modified.
/// @throws as BisectCriticalSpeed and CriticalSpeedRunParameters; what a run throws (an
///   InputError when the vehicle is not on the track).
CriticalSpeedSearch FindCriticalSpeed(const CoupledModel& model, TrackFlexibility track, const CriticalSpeedSpec& spec,
                                      const CriticalSpeedHooks& hooks = {});

}  // namespace ferro::cosim
