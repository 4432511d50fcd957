// The travelling window on a canted curve with irregularities, against the whole FE track built
// on that curve. The window is the track's structure on a straight, level line, and the vehicle
// applies its rail deviations in the curve's track frame (track/track_window.h); the whole track
// has its sleepers and rails on the canted curve with the irregularities in its node positions,
// and its weight acts vertically (the whole curved model is checked against CalculiX in
// tests/validation/calculix_curved_track_test.cpp). The same wheelset runs on both; what differs
// is only what the window leaves out: the plan curvature of the rails, the component of the
// track's weight in the canted plane, the outer rail's extra length, the window's ends.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "cosim_test_models.h"
#include "track/alignment.h"
#include "track/irregularities.h"
#include "track/track_window.h"

namespace ferro::cosim {
namespace {

/* Per output: both wheels' Q and Y, and the left rail's deviation under the wheelset in T, total
   and less the deviation under the track's own weight alone (static). */
class WheelRecorder final : public RunObserver {
 public:
  std::vector<double> t, q_left, q_right, y_left, y_right, rail_y, rail_z, own_weight_y, own_weight_z, wheelset_y;
  double iterations_per_step{0.0};
  bool OnFrame(const RunFrame& f) override {
    if (u_own_weight_.size() == 0) {
      const SparseMat& K = f.track->model().system().K;
      Eigen::SimplicialLDLT<SparseMat, Eigen::Lower> ldlt(K);
      u_own_weight_ = ldlt.solve(f.track->model().gravity_load());
    }
    t.push_back(f.t);
    iterations_per_step = f.step > 0 ? static_cast<double>(f.track_iterations) / static_cast<double>(f.step) : 0.0;
    q_left.push_back((*f.wheels)[0].Q);
    q_right.push_back((*f.wheels)[1].Q);
    y_left.push_back((*f.wheels)[0].Y);
    y_right.push_back((*f.wheels)[1].Y);
    wheelset_y.push_back((*f.wheelsets)[0].y);
    ExchangeBuffers x;
    x.n_wheels = 2;
    x.stations[0] = x.stations[1] = (*f.wheelsets)[0].s;
    f.track->SampleState(&x);
    rail_y.push_back(x.rail[0].d_T.y());
    rail_z.push_back(x.rail[0].d_T.z());
    f.track->Sample(u_own_weight_, VecX::Zero(u_own_weight_.size()), &x);
    own_weight_y.push_back(x.rail[0].d_T.y());
    own_weight_z.push_back(x.rail[0].d_T.z());
    return true;
  }

 private:
  VecX u_own_weight_;
};

/* Largest |a − b| over the samples after t0. */
double LargestDifference(const std::vector<double>& t, const std::vector<double>& a, const std::vector<double>& b,
                         double t0) {
  double m = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (t[i] >= t0) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

double LargestAbs(const std::vector<double>& t, const std::vector<double>& a, double t0) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    if (t[i] >= t0) m = std::max(m, std::abs(a[i]));
  return m;
}

/* A 6 t wheelset with conical wheels (no suspension) at 15 m/s on `length` m of a left-hand
   R = 600 m arc with 150 mm cant about the low rail (balancing speed 24.3 m/s: 0.6 m/s² of cant
   excess) on the paper's validation track with literature damping, with ERRI low irregularities
   in all four components; placed at its pure-rolling offset at s = 30 m. */
CoupledModel CurvedRun(FlexibleTrackExtent extent) {
  const double length = 80.0, V = 15.0, R = 600.0;
  CoupledModel m = test::FlexibleWheelsetModel(test::ConeSetup(), 6000.0, V, 0.8, length, 1.0, 1e-4);
  m.run.start_s = 30.0;
  m.run.extent = extent;
  const double b = m.contact_geometry.tape_offset(contact::Side::kLeft);
  m.run.initial_lateral_offset = -test::kR0 * b / (test::kConeSlope * R);
  track::AlignmentSpec a;
  a.rail_distance = 1.5;
  a.sample_spacing = 2.0;
  track::HorizontalElementSpec arc;
  arc.kind = track::HorizontalElementSpec::Kind::kArc;
  arc.length = length;
  arc.radius = R;
  a.horizontal = {arc};
  track::ProfileRangeSpec cant;
  cant.from = 0.0;
  cant.to = length;
  cant.start_value = cant.end_value = 0.15;
  a.cant = {cant};
  Diagnostics d;
  EXPECT_TRUE(track::MakeAlignmentTrackGeometry(a, &m.track_spec.geometry, &d)) << d.Format();
  m.track_spec.geometry.from_alignment = true;
  m.track_spec.geometry.alignment = a;
  track::IrregularitySetSpec irr;
  irr.present = true;
  irr.taper_length = 10.0;
  track::SyntheticIrregularitySpec erri;
  erri.spectrum = track::IrregularitySpectrum::kDbLow;
  erri.components = {track::IrregularityComponent::kVerticalProfile, track::IrregularityComponent::kAlignment,
                     track::IrregularityComponent::kCrossLevel, track::IrregularityComponent::kGauge};
  erri.wavelength_min = 1.0;
  erri.wavelength_max = 40.0;
  erri.seed = 2026;
  irr.synthetic = {erri};
  m.track_spec.irregularities = irr;
  m.reference.emplace(m.track_spec.geometry, test::kRailAxisDepth);
  m.irregularities = track::IrregularityField::Build(irr, m.reference->s_begin(), m.reference->s_end(), &d);
  // The whole track on the curve (with the irregularities in its node positions), and the window.
  m.track_model = track::TrackModel::Build(m.track_spec, &d);
  EXPECT_TRUE(m.track_model.has_value()) << d.Format();
  std::string why;
  const auto w = track::MakeTravellingWindowSpec(m.track_spec, 60.0, &why);
  EXPECT_TRUE(w.has_value()) << why;
  if (w) m.window_model = track::TrackModel::Build(*w, &d);
  EXPECT_TRUE(m.window_model.has_value()) << d.Format();
  return m;
}

TEST(TravellingWindow, OnACantedIrregularCurveItGivesTheWholeCurvedTracksLoads) {
  WheelRecorder whole, window;
  for (auto [extent, rec] :
       {std::pair{FlexibleTrackExtent::kWholeTrack, &whole}, std::pair{FlexibleTrackExtent::kWindow, &window}}) {
    const CoupledModel m = CurvedRun(extent);
    const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kFlexible, rec);
    ASSERT_TRUE(out.completed) << out.failure;
  }
  ASSERT_EQ(whole.t.size(), window.t.size());
  std::printf("  track iterations per step: whole %.2f, window %.2f\n", whole.iterations_per_step,
              window.iterations_per_step);
  // After the settling onto the rails (0.1 s).
  const double t0 = 0.1;
  double q0 = 0.0;
  int n = 0;
  for (size_t i = 0; i < whole.t.size(); ++i)
    if (whole.t[i] >= t0) q0 += 0.5 * (whole.q_left[i] + whole.q_right[i]), ++n;
  q0 /= n;
  const double dq = std::max(LargestDifference(whole.t, whole.q_left, window.q_left, t0),
                             LargestDifference(whole.t, whole.q_right, window.q_right, t0));
  const double dy = std::max(LargestDifference(whole.t, whole.y_left, window.y_left, t0),
                             LargestDifference(whole.t, whole.y_right, window.y_right, t0));
  const double y_scale = std::max(LargestAbs(whole.t, whole.y_left, t0), LargestAbs(whole.t, whole.y_right, t0));
  // The rail's deviation under the wheel less its sag under the track's own weight: what the
  // wheel's loads do to the rail.
  std::vector<double> whole_z(whole.t.size()), whole_y(whole.t.size()), window_z(whole.t.size()),
      window_y(whole.t.size());
  for (size_t i = 0; i < whole.t.size(); ++i) {
    whole_z[i] = whole.rail_z[i] - whole.own_weight_z[i];
    whole_y[i] = whole.rail_y[i] - whole.own_weight_y[i];
    window_z[i] = window.rail_z[i] - window.own_weight_z[i];
    window_y[i] = window.rail_y[i] - window.own_weight_y[i];
  }
  const double d_z = LargestDifference(whole.t, whole_z, window_z, t0);
  const double d_y = LargestDifference(whole.t, whole_y, window_y, t0);
  const double z_scale = LargestAbs(whole.t, whole_z, t0), y_rail_scale = LargestAbs(whole.t, whole_y, t0);
  const double own_weight_dy = LargestDifference(whole.t, whole.own_weight_y, window.own_weight_y, t0);
  const double dws = LargestDifference(whole.t, whole.wheelset_y, window.wheelset_y, t0);
  std::printf(
      "  mean Q %.2f kN: |ΔQ| ≤ %.1f N (%.2e); |ΔY| ≤ %.2f N of |Y| ≤ %.1f N (%.2e); left rail under the "
      "wheel, from the wheel's loads: |Δd_z| ≤ %.2e m of %.2e m (%.2e), |Δd_y| ≤ %.2e m of %.2e m "
      "(%.2e); lateral sag under the track's own weight (g sin φ, whole track only) %.2e m; wheelset "
      "|Δy| ≤ %.2e m\n",
      1e-3 * q0, dq, dq / q0, dy, y_scale, dy / y_scale, d_z, z_scale, d_z / z_scale, d_y, y_rail_scale,
      d_y / y_rail_scale, own_weight_dy, dws);
  // Measured (2026-12-25, after the window's shift keeps the entering bay's state): |ΔQ| 7.0e-5
  // Q0, |ΔY| 2.8e-4 of |Y|max, the rail's deviation from the wheel's loads 8.5e-4 (vertical) and
  // 9.1e-4 (lateral) of its largest value; the whole track's lateral sag under its own weight in
  // the canted plane, 24 µm, moves the wheelset by as much and is the one difference the window
  // leaves out. Tolerances: 3e-3 on the rail's deviations (the window's ends, 1e-3 in
  // tests/track/track_window_test.cpp, plus the curvature's coupling of order L_c/R = 1.7e-3 at
  // R = 600 m), 3e-4 on Q and 8e-4 on Y (about three times the measured values). With the rail
  // deviation left in the world frame instead of T, the test fails (ΔQ 2.3e-3 Q0, ΔY 1.2e-3,
  // lateral deviation 85 %); with the old shift (the entering bay reset to the undisturbed
  // state), ΔQ was 4.4e-4 Q0.
  EXPECT_LT(dq / q0, 3e-4 * ferro::test::TolScale());
  EXPECT_LT(dy / y_scale, 8e-4 * ferro::test::TolScale());
  EXPECT_LT(d_z / z_scale, 3e-3 * ferro::test::TolScale());
  EXPECT_LT(d_y / y_rail_scale, 3e-3 * ferro::test::TolScale());
}

}  // namespace
}  // namespace ferro::cosim
