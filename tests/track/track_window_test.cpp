/// @file The travelling window (track/track_window.h) against the full track: the validation
/// track with literature damping, a wheel pair at 90 km/h over 0.2 s (5 m, 8 window shifts),
/// 1e-4 s steps. Acceptance criterion: the rail deflection under the loads within 0.1 % of the
/// full-track solution. Guards against a wrong shift map (a bay off, a DOF permutation), a
/// forgotten acceleration or force shift, and window ends too close to the loads.

#include <cmath>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "paper_validation_spec.h"
#include "track/alignment.h"
#include "track/track_window.h"

namespace ferro::track {
namespace {

using test::TolScale;

TrackModel Build(double length, std::optional<double> first_sleeper) {
  TrackSpec spec = testing::MakePaperValidationSpec(length, 0.5 * length);
  testing::SetLiteratureDamping(&spec);
  spec.track_types[0].first_sleeper = first_sleeper;
  Diagnostics diag;
  auto m = TrackModel::Build(spec, &diag);
  EXPECT_TRUE(m.has_value()) << diag.Format();
  return std::move(*m);
}

TEST(TravellingWindow, MatchesTheFullTrackUnderTheLoadsWithin0p1Percent) {
  const TrackModel full = Build(200.0, std::nullopt);  // sleepers at 0.4 + 0.6 k
  const TrackModel window = Build(60.0, 0.3);          // sleepers at 0.3 + 0.6 j (100 bays)
  ASSERT_NEAR(full.sleepers()[0].s, 0.4, 1e-12);
  DynamicAnalysisSpec dyn;
  dyn.speed = 25.0;
  testing::AddMovingWheelPair(&dyn, 90.0);
  TrackDynamics reference(full, dyn);
  TravellingWindow win(window, dyn, 60.1);  // window s = 0 at full-track s = 60.1 (a bay boundary offset)
  double max_w = 0.0, max_err = 0.0;
  for (int i = 0; i < 2000; ++i) {
    reference.Step();
    win.Step();
    for (size_t k = 0; k < 2; ++k) {
      const MovingLoadSpec& l = dyn.moving_loads[k];
      const double s = l.s0 + dyn.speed * reference.state().t;
      const double w_full = SampleRailAt(full, l.rail, s, reference.state().u)[2];
      const double w_win = win.SampleUnderLoad(k)[2];
      max_w = std::max(max_w, std::abs(w_full));
      max_err = std::max(max_err, std::abs(w_win - w_full));
    }
  }
  EXPECT_GE(win.shifts(), 7);
  std::printf("  window 60 m vs full 200 m: max |Δw| under the loads %.3e m of %.3e m (%.4f %%), %d shifts\n", max_err,
              max_w, 100 * max_err / max_w, win.shifts());
  constexpr double kRelTol = 1e-3;  // the acceptance criterion
  EXPECT_LT(max_err, kRelTol * max_w * TolScale());
}

TEST(TravellingWindow, RailsStaySmoothAtTheFrontWhereTheDeflectionBowlReachesIt) {
  // A 30 m window: the paper's soft foundation spreads the deflection bowl over ±15 m, so at the
  // window's front the rails are still 2 % of the peak down. The bay entering at each shift must
  // join the rails ahead without a step: the rail's vertical velocity 3 m behind the front is
  // compared with the full track's at the same point, after the first shift. Measured
  // (2026-12-25): max |Δẇ| 1.1e-3 m/s against 4.1e-3 m/s under the loads (the entering bay carries
  // the field of the bay behind it, and the window's free end is not the full track: errors of
  // the order of the field near the end; before any shift 4e-5). Setting the entering bay to the
  // undisturbed state instead put a 6 µm step into the rails at every shift and gave 6.5e-2 m/s,
  // 16 times the velocity under the loads (ringing in the rails' stiff rotations, which also cost
  // the co-simulation 1.7 more track iterations per step). Tolerance: half the velocity under
  // the loads.
  const TrackModel full = Build(200.0, std::nullopt);
  const TrackModel window = Build(30.0, 0.3);
  DynamicAnalysisSpec dyn;
  dyn.speed = 25.0;
  testing::AddMovingWheelPair(&dyn, 90.0);
  TrackDynamics reference(full, dyn);
  TravellingWindow win(window, dyn, 75.1);
  double max_v = 0.0, max_err = 0.0;
  for (int i = 0; i < 2000; ++i) {
    reference.Step();
    win.Step();
    for (size_t k = 0; k < 2; ++k) {
      const MovingLoadSpec& l = dyn.moving_loads[k];
      const double s = l.s0 + dyn.speed * reference.state().t;
      max_v = std::max(max_v, std::abs(SampleRailAt(full, l.rail, s, reference.state().u_dot)[2]));
    }
    if (win.shifts() == 0) continue;
    const double s_front = win.s_offset() + window.length() - 3.0;
    const double v_win = SampleRailAt(window, RailSide::kLeft, s_front - win.s_offset(), win.state().u_dot)[2];
    const double v_full = SampleRailAt(full, RailSide::kLeft, s_front, reference.state().u_dot)[2];
    max_err = std::max(max_err, std::abs(v_win - v_full));
  }
  EXPECT_GE(win.shifts(), 7);
  std::printf(
      "  window 30 m vs full 200 m, 3 m behind the window's front: max |Δẇ| %.3e m/s of %.3e m/s under "
      "the loads, %d shifts\n",
      max_err, max_v, win.shifts());
  EXPECT_LT(max_err, 0.5 * max_v * TolScale());
}

TEST(TravellingWindowSpec, IsTheTrackTypeOnAStraightWithoutIrregularitiesAndRefusesTwoTypes) {
  TrackSpec spec = testing::MakePaperValidationSpec(100.0, 50.0);
  AlignmentSpec a;
  a.rail_distance = 1.5;
  a.sample_spacing = 2.0;
  HorizontalElementSpec arc;
  arc.kind = HorizontalElementSpec::Kind::kArc;
  arc.length = 100.0;
  arc.radius = 300.0;
  a.horizontal = {arc};
  Diagnostics d;
  ASSERT_TRUE(MakeAlignmentTrackGeometry(a, &spec.geometry, &d)) << d.Format();
  spec.irregularities.present = true;
  spec.irregularities.synthetic.push_back(SyntheticIrregularitySpec{});
  std::string why;
  const std::optional<TrackSpec> w = MakeTravellingWindowSpec(spec, 40.0, &why);
  ASSERT_TRUE(w.has_value()) << why;
  EXPECT_FALSE(w->irregularities.present);
  EXPECT_TRUE(w->static_loads.empty());
  EXPECT_DOUBLE_EQ(w->track_types.front().length, 40.0);
  for (const RailGeometrySpec* r : {&w->geometry.right, &w->geometry.left})
    for (const auto& p : r->samples) EXPECT_LT((p.t_W - Vec3::UnitX()).norm(), 1e-12);
  EXPECT_NEAR((w->geometry.left.samples.front().p_W - w->geometry.right.samples.front().p_W).norm(), 1.5, 1e-12);
  spec.track_types.push_back(spec.track_types.front());
  EXPECT_FALSE(MakeTravellingWindowSpec(spec, 40.0, &why).has_value());
  EXPECT_NE(why.find("2 track types"), std::string::npos) << why;
}

}  // namespace
}  // namespace ferro::track
