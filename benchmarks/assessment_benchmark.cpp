// Post-processing speed (issue 15): the EN 12299 ride comfort (Wd, Wd, Wb weighting, 5 s blocks,
// P95, N_MV, continuous comfort, Sperling Wz) and the EN 14363 force evaluation (20 Hz low-pass,
// Y/Q and ΣY 2 m sliding means, percentiles) of an 18 s run written at 1 kHz: the Alfa Pendular
// demonstration's output (3 floor points, 8 wheels, 4 axles; docs/performance.md).
//
// Sample run:  build/benchmarks/assessment_benchmark --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "assessment/comfort_weightings.h"
#include "assessment/en14363.h"
#include "assessment/ride_comfort.h"
#include "cosim/run_assessment.h"
#include "results/assessment_results.h"

namespace {

using namespace ferro;
using namespace ferro::assessment;

constexpr double kFs = 1000.0;
constexpr Eigen::Index kSamples = 18001;  // 18 s at 1 kHz, as carbody.csv and wheels.csv
constexpr double kSpeed = 25.0;           // m/s (90 km/h)

/* A deterministic broadband-ish signal: a sum of sines with incommensurate frequencies. */
VecX Signal(double amplitude, double offset, double seed) {
  VecX x(kSamples);
  for (Eigen::Index k = 0; k < kSamples; ++k) {
    const double t = static_cast<double>(k) / kFs;
    double v = 0.0;
    for (int i = 1; i <= 12; ++i) v += std::sin(2.0 * std::numbers::pi * (0.37 * i * i + seed) * t + i * seed);
    x[k] = offset + amplitude * v / 12.0;
  }
  return x;
}

void BM_RideComfortOneFloorPoint(benchmark::State& state) {
  const VecX ax = Signal(0.2, 0.0, 0.1), ay = Signal(0.3, 0.0, 0.2), az = Signal(0.4, 9.81, 0.3);
  for (auto _ : state) {
    const RideComfortResult r = EvaluateRideComfort(kFs, 0.0, ax, ay, az);
    benchmark::DoNotOptimize(r.n_mv);
  }
  state.SetLabel("18 s at 1 kHz, 3 axes: N_MV, Cc, Wz");
}
BENCHMARK(BM_RideComfortOneFloorPoint)->Unit(benchmark::kMillisecond);

void BM_WeightingOneChannel(benchmark::State& state) {
  const IirCascade wb = DesignWeighting(Weighting::kWb, kFs);
  const VecX x = Signal(0.4, 9.81, 0.3);
  VecX y(kSamples);
  for (auto _ : state) {
    wb.Filter(x, y);
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * kSamples);
  state.SetLabel("Wb (4 biquads), 18001 samples");
}
BENCHMARK(BM_WeightingOneChannel)->Unit(benchmark::kMicrosecond);

void BM_En14363OneRun(benchmark::State& state) {
  VecX s(kSamples);
  for (Eigen::Index k = 0; k < kSamples; ++k) s[k] = kSpeed * static_cast<double>(k) / kFs;
  const VecX y = Signal(5e3, 0.0, 0.4), q = Signal(8e3, 80e3, 0.5), sum_y = Signal(8e3, 0.0, 0.6);
  for (auto _ : state) {
    double worst = 0.0;
    for (int wheel = 0; wheel < 8; ++wheel) {
      const WheelAssessment w = AssessWheel(kFs, s, y, q, std::numeric_limits<double>::infinity());
      worst = std::max(worst, w.y_over_q_2m.max_abs);
    }
    for (int axle = 0; axle < 4; ++axle) {
      const AxleAssessment a = AssessAxle(kFs, s, sum_y, 160e3);
      worst = std::max(worst, a.sum_y_2m.max_abs);
    }
    benchmark::DoNotOptimize(worst);
  }
  state.SetLabel("8 wheels (Y/Q, Yqst, Qqst, Qmax) + 4 axles (sum Y), 18 s at 1 kHz");
}
BENCHMARK(BM_En14363OneRun)->Unit(benchmark::kMillisecond);

void BM_WholeRunPostProcessing(benchmark::State& state) {
  // What a run's summary would do: comfort at the 3 floor points (ay, az; no ax in carbody.csv)
  // and EN 14363 for 8 wheels and 4 axles.
  VecX s(kSamples);
  for (Eigen::Index k = 0; k < kSamples; ++k) s[k] = kSpeed * static_cast<double>(k) / kFs;
  const VecX ay = Signal(0.3, 0.0, 0.2), az = Signal(0.4, 0.0, 0.3);
  const VecX y = Signal(5e3, 0.0, 0.4), q = Signal(8e3, 80e3, 0.5), sum_y = Signal(8e3, 0.0, 0.6);
  for (auto _ : state) {
    double worst = 0.0;
    for (int point = 0; point < 3; ++point) worst += EvaluateRideComfort(kFs, 0.0, VecX(), ay, az).n_mv;
    for (int wheel = 0; wheel < 8; ++wheel)
      worst += AssessWheel(kFs, s, y, q, std::numeric_limits<double>::infinity()).y_over_q_2m.max_abs;
    for (int axle = 0; axle < 4; ++axle) worst += AssessAxle(kFs, s, sum_y, 160e3).sum_y_2m.max_abs;
    benchmark::DoNotOptimize(worst);
  }
  state.SetLabel("3 floor points + 8 wheels + 4 axles, 18 s at 1 kHz");
}
BENCHMARK(BM_WholeRunPostProcessing)->Unit(benchmark::kMillisecond);

/* The recorded history of the 18 s demonstration run: 4 wheelsets, 2 bogie frames, the car body. */
cosim::RunHistory DemonstrationHistory() {
  cosim::RunHistory h;
  h.Reserve(kSamples, 4, 2, true);
  h.size = kSamples;
  for (Eigen::Index k = 0; k < kSamples; ++k) h.t_s[k] = static_cast<double>(k) / kFs;
  for (int a = 0; a < 4; ++a) h.s_m.col(a) = VecX::Constant(kSamples, 15.0 - 2.7 * a) + kSpeed * h.t_s;
  for (int w = 0; w < 8; ++w) {
    h.y_n.col(w) = Signal(5e3, 0.0, 0.4 + 0.01 * w);
    h.q_n.col(w) = Signal(8e3, 80e3, 0.5 + 0.01 * w);
  }
  for (int c = 0; c < 9; ++c) h.floor_m_s2.col(c) = Signal(0.3, c % 3 == 2 ? 9.81 : 0.0, 0.2 + 0.01 * c);
  for (int c = 0; c < 4; ++c) h.bogie_m_s2.col(c) = Signal(1.0, c % 2 == 1 ? 9.81 : 0.0, 0.7 + 0.01 * c);
  for (int a = 0; a < 4; ++a) h.bogie_over_axle_m_s2.col(a) = Signal(1.0, 0.0, 0.7 + 0.01 * a);
  return h;
}

cosim::RunAssessmentInput DemonstrationInput() {
  cosim::RunAssessmentInput in;
  in.sampling_rate_hz = kFs;
  in.speed_m_s = kSpeed;
  in.skip_time_s = 1.0;
  in.static_wheel_loads.assign(8, 80e3);
  in.bogie_masses = {3200.0, 3200.0};
  in.axle_bogie = {0, 0, 1, 1};
  in.min_curve_radius_m = std::numeric_limits<double>::infinity();
  return in;
}

void BM_RunAssessment(benchmark::State& state) {
  // What every run does at its end (cosim::AssessRun): EN 14363 for 8 wheels, 4 axles, the car
  // body over 2 bogies and 2 bogie frames; EN 12299 at 3 floor points (3 axes each).
  const cosim::RunHistory h = DemonstrationHistory();
  const cosim::RunAssessmentInput in = DemonstrationInput();
  for (auto _ : state) {
    const cosim::RunAssessment r = cosim::AssessRun(h, in);
    benchmark::DoNotOptimize(r.all_pass);
  }
  state.SetLabel("cosim::AssessRun, 18 s at 1 kHz (17 s section)");
}
BENCHMARK(BM_RunAssessment)->Unit(benchmark::kMillisecond);

void BM_RunAssessmentWithFiles(benchmark::State& state) {
  // The same and its files (floor_*.csv, bogie_frames.csv, en14363_*.csv, comfort/*/) and the
  // summary sections, as RunResultWriter::Finish does.
  const cosim::RunHistory h = DemonstrationHistory();
  const cosim::RunAssessmentInput in = DemonstrationInput();
  results::AssessmentNames names;
  for (int a = 0; a < 4; ++a) {
    names.wheelsets.push_back(fmt::format("ws{}", a));
    names.wheels.push_back(fmt::format("ws{}.left", a));
    names.wheels.push_back(fmt::format("ws{}.right", a));
  }
  names.bogie_frames = {"bogie_front.frame", "bogie_rear.frame"};
  const std::array<Vec3, cosim::kFloorPoints> points{Vec3(9.5, 0, 0), Vec3::Zero(), Vec3(-9.5, 0, 0)};
  const std::string dir = "/tmp/ferro-assessment-benchmark";
  std::filesystem::create_directories(dir);
  for (auto _ : state) {
    const cosim::RunAssessment r = cosim::AssessRun(h, in);
    const auto sections = results::WriteRunAssessment(dir, names, h, points, in, cosim::RunAssessmentOptions{}, r);
    benchmark::DoNotOptimize(sections.size());
  }
  state.SetLabel("AssessRun + every file it writes");
}
BENCHMARK(BM_RunAssessmentWithFiles)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
