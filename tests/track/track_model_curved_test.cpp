// The FE preprocessor on real geometry: a canted curve generated from design data,
// gauge widening, several track types in sequence (different rail, sleepers, foundation and
// refinement per segment, each against the beam-on-elastic-foundation value for its own data),
// and irregularities added to the design geometry.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "paper_validation_spec.h"
#include "track/alignment.h"
#include "track/irregularities.h"
#include "track/static_analysis.h"
#include "track/track_model.h"

namespace ferro::track {
namespace {

using test::TolScale;
using testing::MakePaperValidationSpec;

/* 60 m on a left-hand R = 300 m arc with 150 mm cant (about the low rail), samples every 2 m. */
AlignmentSpec CantedCurve(double cant = 0.15, double widening = 0.0) {
  AlignmentSpec a;
  a.rail_distance = 1.5;
  a.sample_spacing = 2.0;
  HorizontalElementSpec arc;
  arc.kind = HorizontalElementSpec::Kind::kArc;
  arc.length = 60.0;
  arc.radius = 300.0;
  a.horizontal = {arc};
  ProfileRangeSpec c;
  c.from = 0.0;
  c.to = 60.0;
  c.start_value = c.end_value = cant;
  a.cant = {c};
  if (widening > 0.0) {
    ProfileRangeSpec w = c;
    w.start_value = w.end_value = widening;
    a.gauge_widening = {w};
  }
  return a;
}

TrackSpec CurvedSpec(const AlignmentSpec& a) {
  TrackSpec spec = MakePaperValidationSpec(60.0, 30.3);
  Diagnostics d;
  EXPECT_TRUE(MakeAlignmentTrackGeometry(a, &spec.geometry, &d)) << d.Format();
  spec.geometry.from_alignment = true;
  spec.geometry.alignment = a;
  return spec;
}

TrackModel BuildOrFail(const TrackSpec& spec) {
  Diagnostics diagnostics;
  auto model = TrackModel::Build(spec, &diagnostics);
  EXPECT_TRUE(model.has_value()) << diagnostics.Format();
  return std::move(*model);
}

TEST(TrackOnCantedCurve, SleepersLieNormalToTheTrackRolledByTheCant) {
  const AlignmentSpec a = CantedCurve();
  const TrackModel model = BuildOrFail(CurvedSpec(a));
  Alignment alignment;
  Diagnostics d;
  ASSERT_TRUE(alignment.Init(a, &d));
  const double phi = std::asin(0.15 / 1.5);
  double max_normal = 0.0, max_roll = 0.0, max_zref = 0.0, max_length = 0.0, max_frame = 0.0;
  const auto& mesh = model.mesh();
  for (const SleeperInfo& sl : model.sleepers()) {
    const AlignmentPoint p = alignment.Evaluate(sl.s);
    const Vec3 start = mesh.node_p_W[static_cast<size_t>(sl.nodes.front().value)];
    const Vec3 end = mesh.node_p_W[static_cast<size_t>(sl.nodes.back().value)];
    const Vec3 axis = (end - start).normalized();
    // Normal to the centreline tangent, along the canted lateral n (it runs right → left,
    // i.e. down from the high rail): axis = n exactly.
    max_normal = std::max(max_normal, std::abs(axis.dot(p.R_WT.col(0))));
    max_roll = std::max(max_roll, (axis - p.R_WT.col(1)).norm());
    max_length = std::max(max_length, std::abs((end - start).norm() - 2.25));
    EXPECT_NEAR(axis.z(), -std::sin(phi), 1e-12);
    // The sleeper section's up axis is the canted b: cos φ from vertical.
    for (const auto& beam : mesh.beams) {
      if (beam.n1 != sl.nodes.front()) continue;
      max_zref = std::max(max_zref, std::abs(beam.z_ref_W.normalized().z() - std::cos(phi)));
    }
  }
  // Pads and foundations act in the local (canted) track frame.
  for (const auto& sp : mesh.springs) {
    max_frame = std::max(max_frame, std::abs(sp.R_WS.col(2).z() - std::cos(phi)));
  }
  std::printf(
      "[ curved track ] R = 300 m, cant 150 mm: max |sleeper·t| %.2e, max |sleeper - n| %.2e, max |A - 2.25| "
      "%.2e m, max |z_ref·z - cos φ| %.2e, max |spring b·z - cos φ| %.2e\n",
      max_normal, max_roll, max_length, max_zref, max_frame);
  // Rail tables every 2 m interpolated by RailCurve: the frames rotate about the vertical
  // between samples, exact on a circle (round-off, 1e-14); the positions' cubic Hermite error
  // (h⁴κ³/384 ≈ 2e-9 m) is radial and the same on both rails at one s, so the seats' line stays
  // normal to t to round-off of the 300 m coordinates (1e-11 leaves a factor 20).
  EXPECT_LE(max_normal, 1e-11 * TolScale());
  EXPECT_LE(max_roll, 1e-11 * TolScale());
  EXPECT_LE(max_length, 1e-10 * TolScale());
  EXPECT_LE(max_zref, 1e-14 * TolScale());
  EXPECT_LE(max_frame, 1e-14 * TolScale());
}

TEST(TrackOnCantedCurve, GaugeWideningMovesTheSeatsOnSleepersOfTheSameLength) {
  const TrackModel model = BuildOrFail(CurvedSpec(CantedCurve(0.15, 0.012)));
  const auto& mesh = model.mesh();
  for (const SleeperInfo& sl : model.sleepers()) {
    const Vec3 start = mesh.node_p_W[static_cast<size_t>(sl.nodes.front().value)];
    const Vec3 end = mesh.node_p_W[static_cast<size_t>(sl.nodes.back().value)];
    const Vec3 sr = mesh.node_p_W[static_cast<size_t>(sl.seat_right.value)];
    const Vec3 slft = mesh.node_p_W[static_cast<size_t>(sl.seat_left.value)];
    EXPECT_NEAR((end - start).norm(), 2.25, 1e-9);
    EXPECT_NEAR((slft - sr).norm(), 1.512, 1e-9);
    EXPECT_NEAR((sr - start).norm(), 0.378 - 0.006, 1e-9);
    EXPECT_NEAR((end - slft).norm(), 0.372 - 0.006, 1e-9);
  }
  // Without the widening declared, a 12 mm misfit is an error (the existing 1 mm check).
  TrackSpec spec = CurvedSpec(CantedCurve(0.15, 0.012));
  spec.geometry.max_gauge_widening = 0.0;
  Diagnostics d;
  EXPECT_FALSE(TrackModel::Build(spec, &d).has_value());
  EXPECT_NE(d.Format().find("the rails do not sit on the sleeper"), std::string::npos) << d.Format();
}

// ---------------------------------------------------------------------------------------------
// Two track types in sequence, each against the Winkler (Zimmermann) beam for its own data.

RailTypeSpec Rail(const std::string& name, double I) {
  RailTypeSpec r = MakePaperValidationSpec().rail_types["UIC60"];
  r.name = name;
  r.section.I_vertical = I;
  return r;
}

TEST(TrackTypesInSequence, EachSegmentHasItsDataAndDeflectsLikeItsWinklerBeam) {
  TrackSpec spec = MakePaperValidationSpec(60.0, 15.3);
  spec.static_analysis.include_gravity = false;
  // Segment 1 (0–30 m): UIC60 (EI = 6.11e6 N·m²), sleepers every 0.6 m, soft foundation,
  // refinement 1. Segment 2 (30–60 m): a lighter rail (I = 2.346e-5 m⁴, EI = 4.69e6), sleepers
  // every 0.5 m with stiffer pads, a 3× stiffer foundation, refinement 2.
  spec.rail_types["R2"] = Rail("R2", 2.346e-5);
  spec.track_types[0].length = 30.0;
  TrackTypeSpec t2 = spec.track_types[0];
  t2.name = "Track2";
  t2.rail = "R2";
  t2.sleepers = "Sleeper2";
  t2.foundation = "Foundation2";
  t2.refinement_level = 2;
  spec.track_types.push_back(t2);
  // Pads and foundations without rotational stiffness (small values hold the torsion
  // mechanisms), so that the rail sees vertical springs only, as the Winkler model assumes;
  // very stiff sleepers (rigid: each rail's share of the support is 2 foundation springs).
  SleeperTypeSpec& s1 = spec.sleeper_types["Sleeper1"];
  s1.pad.stiffness << 85e6, 85e6, 85e6, 1e3, 0.0, 0.0;
  SleeperTypeSpec s2 = s1;
  s2.name = "Sleeper2";
  s2.spacing = 0.5;
  s2.rail_nodes_between_sleepers = 3;
  s2.pad.stiffness << 200e6, 200e6, 200e6, 1e3, 0.0, 0.0;
  spec.sleeper_types["Sleeper2"] = s2;
  for (auto* part :
       {&spec.sleeper_geometries["A"].start, &spec.sleeper_geometries["A"].middle, &spec.sleeper_geometries["A"].end})
    part->E *= 1e3;
  FoundationTypeSpec& f1 = spec.foundation_types["Foundation1"];
  f1.support.stiffness << 4783539.0, 4783539.0, 4783539.0, 1e3, 1e3, 1e3;
  FoundationTypeSpec f2 = f1;
  f2.name = "Foundation2";
  f2.support.stiffness << 3 * 4783539.0, 3 * 4783539.0, 3 * 4783539.0, 1e3, 1e3, 1e3;
  spec.foundation_types["Foundation2"] = f2;
  // Loads over a sleeper in the middle of each segment (sleepers at 0.3 + 0.6i and 30.25 + 0.5i).
  spec.static_loads.clear();
  const double Q = 100e3;
  for (double s : {15.3, 45.25}) {
    for (RailSide side : {RailSide::kLeft, RailSide::kRight}) {
      StaticLoadSpec l;
      l.name = "load";
      l.rail = side;
      l.s = s;
      l.force_T = Vec3(0.0, 0.0, -Q);
      spec.static_loads.push_back(l);
    }
  }
  const TrackModel model = BuildOrFail(spec);

  // Mesh: element lengths per segment, rail sections and sleeper spacing per segment.
  const auto& s = model.rail_node_s(RailSide::kLeft);
  const auto& beams = model.rail_beams(RailSide::kLeft);
  for (size_t k = 0; k + 1 < s.size(); ++k) {
    const double mid = 0.5 * (s[k] + s[k + 1]);
    const bool first = mid < 30.0;
    EXPECT_NEAR(s[k + 1] - s[k], first ? 0.1 : 0.5 / 8.0, 1e-9) << "at s = " << mid;
    const auto& sec =
        model.mesh().beam_sections[static_cast<size_t>(model.mesh().beams[static_cast<size_t>(beams[k])].section)];
    EXPECT_EQ(sec.Iy, first ? 0.03055e-3 : 2.346e-5) << "at s = " << mid;
  }
  size_t n1 = 0, n2 = 0;
  for (const SleeperInfo& sl : model.sleepers()) (sl.s < 30.0 ? n1 : n2)++;
  EXPECT_EQ(n1, 50u);
  EXPECT_EQ(n2, 60u);

  const StaticSolution sol = SolveStatic(model);
  const double E = 200e9;
  const struct {
    double s, I, kp, kf, a;
  } segments[2] = {{15.3, 0.03055e-3, 85e6, 4783539.0, 0.6}, {45.25, 2.346e-5, 200e6, 3 * 4783539.0, 0.5}};
  for (const auto& seg : segments) {
    // Support per rail seat: the pad in series with 2 foundation springs (a rigid sleeper with
    // 4 nodes under two equal seat loads); smeared over the spacing (Zimmermann): k = k_d/a.
    const double kd = 1.0 / (1.0 / seg.kp + 1.0 / (2.0 * seg.kf));
    const double k = kd / seg.a;
    const double beta = std::pow(k / (4.0 * E * seg.I), 0.25);
    const double w_winkler = Q * beta / (2.0 * k);
    const RailPoint p = model.LocateOnRail(RailSide::kLeft, seg.s);
    const double w_fe = -model.SampleRail(p, sol.u)[2];
    const double err = w_fe / w_winkler - 1.0;
    std::printf("[ track types ] load at s = %5.2f m: beta·a = %.3f, FE %.6f mm, Winkler %.6f mm, rel. diff %+.2e\n",
                seg.s, beta * seg.a, w_fe * 1e3, w_winkler * 1e3, err);
    // The smeared model's own error at βa ≈ 0.5–0.65 is 0.06–0.2 % for the deflection above a
    // sleeper (docs/validation.md, Zimmermann vs the exact discrete solution); the sleepers'
    // residual flexibility and the far segment add < 0.01 %. 0.3 % separates the segments
    // (their deflections differ by a factor 2.4) and catches any wrong per-segment data.
    EXPECT_LE(std::abs(err), 3e-3 * TolScale());
  }
}

// ---------------------------------------------------------------------------------------------
// Irregularities on the FE track: nodes offset by the field, the sleepers follow the rails.

TEST(TrackWithIrregularities, RailNodesMoveByTheFieldAndPadsKeepZeroLength) {
  TrackSpec spec = CurvedSpec(CantedCurve());
  spec.irregularities.present = true;
  SyntheticIrregularitySpec syn;
  syn.spectrum = IrregularitySpectrum::kFra;
  syn.fra_class = 5;
  syn.components = {IrregularityComponent::kVerticalProfile, IrregularityComponent::kCrossLevel,
                    IrregularityComponent::kAlignment, IrregularityComponent::kGauge};
  syn.wavelength_min = 2.0;
  syn.wavelength_max = 30.0;
  syn.sample_spacing = 0.25;
  syn.seed = 7;
  spec.irregularities.synthetic = {syn};
  spec.irregularities.taper_length = 5.0;
  const TrackModel model = BuildOrFail(spec);
  TrackSpec plain = spec;
  plain.irregularities = {};
  const TrackModel design = BuildOrFail(plain);
  Diagnostics d;
  const IrregularityField field = IrregularityField::Build(spec.irregularities, 0.0, 60.0, &d);
  ASSERT_FALSE(field.empty()) << d.Format();
  double max_err = 0.0, max_offset = 0.0, max_pad = 0.0, max_bend = 0.0;
  for (int side = 0; side < 2; ++side) {
    const RailSide rs = side == 0 ? RailSide::kRight : RailSide::kLeft;
    const auto& nodes = model.rail_nodes(rs);
    const auto& ss = model.rail_node_s(rs);
    for (size_t k = 0; k < nodes.size(); ++k) {
      const size_t n = static_cast<size_t>(nodes[k].value);
      const Vec3 du = model.mesh().node_p_W[n] - design.mesh().node_p_W[n];
      const Mat3 R = design.LocateOnRail(rs, ss[k]).R_WT;
      const RailOffset o = field.Rail(side, ss[k]);
      max_err = std::max(max_err, (du - (o.lateral * R.col(1) + o.vertical * R.col(2))).norm());
      max_offset = std::max(max_offset, du.norm());
    }
  }
  for (const SleeperInfo& sl : model.sleepers()) {
    // Centroid height 0: the pads have zero length when the seat sits at the rail node.
    max_pad = std::max(max_pad, (model.mesh().node_p_W[static_cast<size_t>(sl.seat_right.value)] -
                                 model.mesh().node_p_W[static_cast<size_t>(sl.rail_right.value)])
                                    .norm());
    max_pad = std::max(max_pad, (model.mesh().node_p_W[static_cast<size_t>(sl.seat_left.value)] -
                                 model.mesh().node_p_W[static_cast<size_t>(sl.rail_left.value)])
                                    .norm());
    // The sleeper stays straight: every node on the line through its two ends.
    const Vec3 a = model.mesh().node_p_W[static_cast<size_t>(sl.nodes.front().value)];
    const Vec3 b = model.mesh().node_p_W[static_cast<size_t>(sl.nodes.back().value)];
    for (const auto& n : sl.nodes) {
      const Vec3 p = model.mesh().node_p_W[static_cast<size_t>(n.value)];
      max_bend = std::max(max_bend, (p - a).cross((b - a).normalized()).norm());
    }
  }
  std::printf(
      "[ irregularities ] FRA 5, 4 components: max rail offset %.3f mm; max |node offset - field| %.2e m; "
      "max pad length %.2e m; max sleeper straightness error %.2e m\n",
      max_offset * 1e3, max_err, max_pad, max_bend);
  EXPECT_GT(max_offset, 1e-4);             // the field is not zero (mm-size for FRA 5)
  EXPECT_LE(max_err, 1e-14 * TolScale());  // the same vectors, added once: round-off of |p| ≈ 300 m
  EXPECT_LE(max_pad, 1e-12 * TolScale());
  EXPECT_LE(max_bend, 1e-12 * TolScale());
  // The static solution still balances the loads on the irregular, canted curve.
  const StaticSolution sol = SolveStatic(model);
  EXPECT_LT(sol.residual_norm, 1e-9);
}

}  // namespace
}  // namespace ferro::track
