// Google Benchmark of the static analysis of the paper's 500 m validation track (about 10^5
// DOF): mesh + assembly, symbolic analysis, numeric factorisation and solve, each timed
// separately. Run: ./build/benchmarks/track_static_benchmark (docs/performance.md).

#include <benchmark/benchmark.h>

#include <string>

#include "common/diagnostics.h"
#include "fem/sparse_cholesky.h"
#include "io/track_model_file.h"
#include "track/static_analysis.h"
#include "track/track_model.h"

namespace {

const ferro::track::TrackSpec& ValidationSpec() {
  static const ferro::track::TrackSpec spec = [] {
    ferro::Diagnostics diagnostics;
    auto s =
        ferro::io::LoadTrackModel(std::string(FERRO_EXAMPLES_DIR) + "/track-validation/track.yaml", {}, &diagnostics);
    diagnostics.ThrowIfErrors();
    return s;
  }();
  return spec;
}

const ferro::track::TrackModel& ValidationModel() {
  static const ferro::track::TrackModel model = [] {
    ferro::Diagnostics diagnostics;
    return *ferro::track::TrackModel::Build(ValidationSpec(), &diagnostics);
  }();
  return model;
}

void BM_MeshAndAssembly(benchmark::State& state) {
  const auto& spec = ValidationSpec();
  for (auto _ : state) {
    ferro::Diagnostics diagnostics;
    auto model = ferro::track::TrackModel::Build(spec, &diagnostics);
    benchmark::DoNotOptimize(model);
  }
  state.counters["dofs"] = ValidationModel().mesh().num_dofs();
}
BENCHMARK(BM_MeshAndAssembly)->Unit(benchmark::kMillisecond);

void BM_SymbolicAnalysis(benchmark::State& state) {
  const auto& K = ValidationModel().system().K;
  for (auto _ : state) {
    ferro::fem::SparseCholesky llt;
    llt.Analyse(K);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SymbolicAnalysis)->Unit(benchmark::kMillisecond);

void BM_Factorisation(benchmark::State& state) {
  const auto& K = ValidationModel().system().K;
  ferro::fem::SparseCholesky llt;
  llt.Analyse(K);
  for (auto _ : state) benchmark::DoNotOptimize(llt.Factorise(K));
}
BENCHMARK(BM_Factorisation)->Unit(benchmark::kMillisecond);

void BM_Solve(benchmark::State& state) {
  const auto& model = ValidationModel();
  ferro::fem::SparseCholesky llt;
  llt.Analyse(model.system().K);
  llt.Factorise(model.system().K);
  ferro::VecX u;
  for (auto _ : state) {
    llt.Solve(model.gravity_load(), &u);
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK(BM_Solve)->Unit(benchmark::kMillisecond);

void BM_WholeStaticAnalysis(benchmark::State& state) {
  const auto& spec = ValidationSpec();
  for (auto _ : state) {
    ferro::Diagnostics diagnostics;
    auto model = ferro::track::TrackModel::Build(spec, &diagnostics);
    auto solution = ferro::track::SolveStatic(*model);
    benchmark::DoNotOptimize(solution.u.data());
  }
}
BENCHMARK(BM_WholeStaticAnalysis)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
