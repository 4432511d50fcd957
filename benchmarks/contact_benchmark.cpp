// Wheel–rail contact speed: one wheel's complete contact evaluation (search with warm
// start, Hertz or Kik–Piotrowski normal force, FASTSIM / Kalker creep forces) on the Manchester set-up, and a
// sweep of 1000 wheelset positions (rigid contact of both wheels); the nine EN 15302 Annex E
// conicity cases of examples/contact-en15302 as `ferro conicity` computes them.
//
// Sample run:  build/benchmarks/contact_benchmark --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "contact/profile.h"
#include "contact/standard_profiles.h"
#include "contact/wheel_rail_contact.h"
#include "io/contact_case_file.h"

namespace {

using namespace ferro::contact;

const WheelsetTrackGeometry& Geometry() {
  static const WheelsetTrackGeometry g = [] {
    WheelsetTrackSetup s;
    s.wheel = {MakeS1002(), MakeS1002()};
    s.rail = {Make60E1(), Make60E1()};
    s.rail_inclination = std::atan(1.0 / 40.0);
    ferro::Diagnostics d;
    return WheelsetTrackGeometry::Build(s, &d);
  }();
  return g;
}

/* A slowly moving wheelset (dynamics-like: the pose changes a little per step). */
void RunOneWheel(benchmark::State& state, const ContactModelParameters& p) {
  const auto& g = Geometry();
  ContactSearchWorkspace ws;
  ContactMemory memory;
  WheelForces out;
  RailState rail;
  rail.X_TR = g.X_TR(Side::kLeft);
  int k = 0;
  for (auto _ : state) {
    WheelsetPose pose;
    pose.y = 3e-3 + 1e-3 * std::sin(1e-3 * k);
    pose.yaw = 2e-3 * std::cos(1e-3 * k);
    pose.z = -0.2e-3;
    const WheelsetState s = RollingState(g, pose, 30.0);
    CalcWheelForces(g, p, Side::kLeft, s, rail, &ws, &memory, &out);
    benchmark::DoNotOptimize(out.f_T);
    ++k;
  }
  state.SetLabel(ToString(p.creep_model));
}

void BM_OneWheelCompleteContact(benchmark::State& state) {
  ContactModelParameters p;
  p.creep_model = static_cast<CreepModel>(state.range(0));
  RunOneWheel(state, p);
}
BENCHMARK(BM_OneWheelCompleteContact)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

/* The same wheel with the Kik–Piotrowski normal model (gap sampling, patch, pressure centre) and
 * strip-wise FASTSIM on its patch (Arg 3) or Polach on the equivalent ellipse (Arg 2). */
void BM_OneWheelCompleteContactKikPiotrowski(benchmark::State& state) {
  ContactModelParameters p;
  p.normal_model = NormalModel::kKikPiotrowski;
  p.creep_model = static_cast<CreepModel>(state.range(0));
  RunOneWheel(state, p);
}
BENCHMARK(BM_OneWheelCompleteContactKikPiotrowski)->Arg(3)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_OneWheelContactSearchOnly(benchmark::State& state) {
  const auto& g = Geometry();
  ContactSearchWorkspace ws;
  WheelContacts out;
  int k = 0;
  for (auto _ : state) {
    WheelsetPose pose;
    pose.y = 3e-3 + 1e-3 * std::sin(1e-3 * k);
    pose.z = -0.2e-3;
    g.CalcWheelContacts(Side::kLeft, g.PoseToTransform(pose), g.X_TR(Side::kLeft), &ws, &out);
    benchmark::DoNotOptimize(out.points[0].gap);
    ++k;
  }
}
BENCHMARK(BM_OneWheelContactSearchOnly)->Unit(benchmark::kMicrosecond);

/* 1000 wheelset positions from −8 to +8 mm: rigid contact (z, roll) of both wheels. */
void BM_Sweep1000Positions(benchmark::State& state) {
  const auto& g = Geometry();
  for (auto _ : state) {
    ContactSearchWorkspace ws;
    std::array<WheelContacts, 2> c;
    double sum = 0.0;
    for (int k = 0; k < 1000; ++k) {
      SolveRigidContact(g, -8e-3 + 16e-3 * k / 999.0, 0.0, &ws, &c);
      sum += c[0].points[0].rolling_radius - c[1].points[0].rolling_radius;
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_Sweep1000Positions)->Unit(benchmark::kMillisecond);

}  // namespace

/* The nine EN 15302 combinations: case file read, geometry built, Δr(y) of the translated profiles
   (±10 mm in 0.05 mm, 401 rigid seats) and tan γe at 1 … 7.5 mm in 0.1 mm by all three methods,
   as `ferro conicity` does (without writing files). Target: all nine under 5 s. */
void BM_En15302NineConicityCases(benchmark::State& state) {
  const char* cases[] = {"a_a_a_920_920", "b_b_a",         "h_h_a",         "i_i_a", "a_a_a_920_918",
                         "b_b_a_920_918", "h_h_a_920_918", "i_i_a_920_918", "a_b_a"};
  for (auto _ : state) {
    for (const char* name : cases) {
      ferro::Diagnostics d;
      const auto spec =
          ferro::io::LoadContactCase(std::string(FERRO_EXAMPLES_DIR) + "/contact-en15302/" + name + ".yaml", {}, &d);
      const auto g = WheelsetTrackGeometry::Build(spec.setup, &d);
      std::vector<double> ys, amplitudes;
      const auto& c = spec.conicity;
      const int n = static_cast<int>(std::lround(c.lateral_range / c.lateral_step));
      for (int k = -n; k <= n; ++k) ys.push_back(k * c.lateral_step);
      for (double a = c.amplitude_from; a <= c.amplitude_to + 1e-12; a += c.amplitude_step) amplitudes.push_back(a);
      const auto dr = CalcRollingRadiusDifference(g, ys, RigidSeat::kLevelWheels);
      for (ConicityMethod m : {ConicityMethod::kNonlinearIntegration, ConicityMethod::kHarmonicLinearisation,
                               ConicityMethod::kLinearRegression})
        benchmark::DoNotOptimize(CalcEquivalentConicity(ys, dr, amplitudes, m, nullptr));
    }
  }
}
BENCHMARK(BM_En15302NineConicityCases)->Unit(benchmark::kMillisecond);

/* Reading a profile of n points (validation: duplicates, order, loops; spline build): near
   linear in n (the loop test sweeps segments sorted by y instead of testing all pairs; a
   100 000-point file took 28 s before, quadratic). */
void BM_ProfileValidateAndBuild(benchmark::State& state) {
  const auto n = static_cast<size_t>(state.range(0));
  ProfilePoints points;
  points.kind = ProfileKind::kWheel;
  for (size_t i = 0; i < n; ++i) {
    const double y = -0.07 + 0.13 * static_cast<double>(i) / static_cast<double>(n - 1);
    points.y.push_back(y);
    points.z.push_back(-y * y);
  }
  for (auto _ : state) {
    ferro::Diagnostics d;
    benchmark::DoNotOptimize(ValidateProfilePoints(points, &d));
    benchmark::DoNotOptimize(Profile::Build(points));
  }
  state.SetComplexityN(static_cast<int64_t>(n));
}
BENCHMARK(BM_ProfileValidateAndBuild)
    ->RangeMultiplier(4)
    ->Range(1 << 10, 1 << 16)
    ->Complexity()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
