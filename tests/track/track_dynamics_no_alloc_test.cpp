/// @file No heap allocation inside the track-dynamics step loop (docs/style.md §7): malloc is replaced
/// in this test program by a counting version, and Step() of the validation track under a
/// moving wheel pair must not call it. Guards against temporaries in
/// the predictor, the fused mat-vec, the triangular solves and the moving-load evaluation.
/// Checked to fail: one `VecX copy = state_.u;` inside Step() makes it report 50 allocations.

#include <atomic>
#include <cstddef>

#include <gtest/gtest.h>

#include "paper_validation_spec.h"
#include "track/track_dynamics.h"
#include "track/track_window.h"

#include "../common/malloc_counter.h"

using ferro::test::g_allocations;

namespace ferro::track {
namespace {

void RunAndCount(const DynamicAnalysisSpec& dyn, long* allocations, long* steps) {
  TrackSpec spec = testing::MakePaperValidationSpec(30.0, 15.0);
  Diagnostics diag;
  auto model = TrackModel::Build(spec, &diag);
  ASSERT_TRUE(model.has_value()) << diag.Format();
  TrackDynamics td(*model, dyn);
  // Contact-like callback that reads the trial state (as the co-simulation will).
  const RailPoint p = model->LocateOnRail(RailSide::kLeft, 15.0);
  ExternalForceFn contact = [&](double, const VecX& u, const VecX&, VecX* f) {
    const Vec6 w = model->SampleRail(p, u);
    model->AddPointLoad(p, Vec3(0, 0, -1e3 * (1.0 + 1e-3 * w[2])), Vec3::Zero(), f);
  };
  td.Step(contact);  // first step outside the guard
  // The guard must see allocations at all (else the test would be vacuous).
  const long probe = g_allocations.load();
  {
    VecX v(1000);
    v.setZero();
  }
  ASSERT_GT(g_allocations.load(), probe);
  const long before = g_allocations.load();
  for (int i = 0; i < 50; ++i) td.Step(contact);
  *allocations = g_allocations.load() - before;
  *steps = td.state().step;
}

TEST(TrackDynamicsNoAlloc, StepLoopDoesNotAllocateNewmark) {
  DynamicAnalysisSpec dyn;
  dyn.speed = 25.0;
  testing::AddMovingWheelPair(&dyn, 10.0);
  long allocations = -1, steps = 0;
  RunAndCount(dyn, &allocations, &steps);
  EXPECT_EQ(steps, 51);
  EXPECT_EQ(allocations, 0);
}

TEST(TrackDynamicsNoAlloc, StepLoopDoesNotAllocateGeneralizedAlpha) {
  DynamicAnalysisSpec dyn;
  dyn.integrator.scheme = IntegrationScheme::kGeneralizedAlpha;
  testing::AddMovingWheelPair(&dyn, 10.0);
  long allocations = -1, steps = 0;
  RunAndCount(dyn, &allocations, &steps);
  EXPECT_EQ(allocations, 0);
}

TEST(TrackDynamicsNoAlloc, TravellingWindowStepsAndShiftsDoNotAllocate) {
  TrackSpec spec = testing::MakePaperValidationSpec(30.0, 15.0);
  spec.track_types[0].first_sleeper = 0.3;
  Diagnostics diag;
  auto window = TrackModel::Build(spec, &diag);
  ASSERT_TRUE(window.has_value()) << diag.Format();
  DynamicAnalysisSpec dyn;
  dyn.speed = 25.0;
  testing::AddMovingWheelPair(&dyn, 114.9);
  TravellingWindow win(*window, dyn, 100.0);  // loads at window s = 14.9 m
  win.Step();
  const long before = g_allocations.load();
  for (int i = 0; i < 400; ++i) win.Step();  // 1 m of travel: at least one shift
  const long allocations = g_allocations.load() - before;
  EXPECT_GE(win.shifts(), 1);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace ferro::track
