// Google Benchmark of the track dynamics on the paper's 500 m validation track (80 004 DOF):
// one Newmark step (Δt = 1e-4 s) under a moving wheel pair at 90 km/h, the same with
// generalised-α, and the one-off costs (initial static state and K_eff factorisation).
// Run: ./build/benchmarks/track_dynamics_benchmark (docs/sections/performance_track_dynamics.md).

#include <benchmark/benchmark.h>

#include <string>

#include "common/diagnostics.h"
#include "io/track_model_file.h"
#include "track/track_dynamics.h"
#include "track/track_model.h"
#include "track/track_window.h"

namespace {

const ferro::track::TrackModel& ValidationModel() {
  static const ferro::track::TrackModel model = [] {
    ferro::Diagnostics diagnostics;
    auto spec =
        ferro::io::LoadTrackModel(std::string(FERRO_EXAMPLES_DIR) + "/track-validation/track.yaml", {}, &diagnostics);
    diagnostics.ThrowIfErrors();
    return *ferro::track::TrackModel::Build(spec, &diagnostics);
  }();
  return model;
}

ferro::track::DynamicAnalysisSpec WheelPair(ferro::track::IntegrationScheme scheme) {
  ferro::track::DynamicAnalysisSpec dyn;
  dyn.integrator.scheme = scheme;
  dyn.integrator.time_step = 1e-4;
  dyn.speed = 25.0;  // 90 km/h
  for (auto side : {ferro::track::RailSide::kLeft, ferro::track::RailSide::kRight}) {
    ferro::track::MovingLoadSpec l;
    l.rail = side;
    l.s0 = 200.0;
    l.force_T = ferro::Vec3(0, 0, -112.5e3);
    dyn.moving_loads.push_back(l);
  }
  return dyn;
}

void StepBenchmark(benchmark::State& state, ferro::track::IntegrationScheme scheme) {
  ferro::track::TrackDynamics td(ValidationModel(), WheelPair(scheme));
  int solves = 0;
  for (auto _ : state) {
    solves += td.Step().solves;
    benchmark::DoNotOptimize(td.state().u.data());
  }
  state.counters["dofs"] = ValidationModel().mesh().num_dofs();
  state.counters["solves_per_step"] = benchmark::Counter(solves, benchmark::Counter::kAvgIterations);
}

void BM_StepNewmark(benchmark::State& state) { StepBenchmark(state, ferro::track::IntegrationScheme::kNewmark); }
BENCHMARK(BM_StepNewmark)->Unit(benchmark::kMillisecond);

void BM_StepGeneralizedAlpha(benchmark::State& state) {
  StepBenchmark(state, ferro::track::IntegrationScheme::kGeneralizedAlpha);
}
BENCHMARK(BM_StepGeneralizedAlpha)->Unit(benchmark::kMillisecond);

void BM_InitialiseStaticStateAndFactorise(benchmark::State& state) {
  for (auto _ : state) {
    ferro::track::TrackDynamics td(ValidationModel(), WheelPair(ferro::track::IntegrationScheme::kNewmark));
    benchmark::DoNotOptimize(td.state().u.data());
  }
}
BENCHMARK(BM_InitialiseStaticStateAndFactorise)->Unit(benchmark::kMillisecond);

/* A 60 m window (100 bays) of the same track travelling with the loads: the cost per step no
   longer depends on the track's length. Sleepers at 0.3 + 0.6 j in the window, 0.4 + 0.6 k in
   the full track: the window starts at s = 170.1 m. */
void BM_StepTravellingWindow60m(benchmark::State& state) {
  static const ferro::track::TrackModel window = [] {
    ferro::Diagnostics diagnostics;
    auto spec =
        ferro::io::LoadTrackModel(std::string(FERRO_EXAMPLES_DIR) + "/track-validation/track.yaml", {}, &diagnostics);
    diagnostics.ThrowIfErrors();
    spec.geometry = ferro::track::MakeStraightTrackGeometry(60.0, 1.5, 0.0, 10.0);
    spec.track_types[0].length = 60.0;
    spec.track_types[0].first_sleeper = 0.3;
    spec.static_loads.clear();
    return *ferro::track::TrackModel::Build(spec, &diagnostics);
  }();
  ferro::track::TravellingWindow win(window, WheelPair(ferro::track::IntegrationScheme::kNewmark), 170.1);
  for (auto _ : state) {
    win.Step();
    benchmark::DoNotOptimize(win.state().u.data());
  }
  state.counters["dofs"] = window.mesh().num_dofs();
  state.counters["shifts"] = win.shifts();
}
BENCHMARK(BM_StepTravellingWindow60m)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
