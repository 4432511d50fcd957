// Track on real geometry: the static FE track on a canted curve (60 m on R = 300 m with 150 mm cant, generated
// from design data by track/alignment.h) solved by Ferro (track::SolveStatic) and by CalculiX on
// the same mesh and loads, compared at EVERY node and DOF, as the straight paper case
// (calculix_track_test.cpp, whose tolerance argument holds unchanged: both codes are exact
// Euler–Bernoulli at the nodes with the same springs, so only round-off and ccx's Φ ≈ 1e-15
// shear flexibility differ). On the curve every beam and spring has a general orientation: the
// deck writer's element axes (*BEAM SECTION direction, *ORIENTATION of the springs, the rigid
// pad offsets) are exercised in all three directions, which the straight case does not do.
// Variants: wheel loads over a sleeper and at mid-span (vertical + lateral, in the track frame),
// gravity, rail inclination and centroid height, the cant about the centreline, gauge widening,
// two track types in sequence across the curve, and irregularities on every node.
// FERRO_TOL_SCALE multiplies the tolerance (0 prints the true differences and fails).

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../common/calculix_required.h"
#include "../common/tolerance.h"

#include "../track/paper_validation_spec.h"
#include "ferro_and_calculix_static.h"
#include "calculix/calculix_deck.h"
#include "track/alignment.h"
#include "track/static_analysis.h"
#include "track/track_model.h"

namespace ferro::calculix {
namespace {

namespace fs = std::filesystem;

using test::TolScale;
constexpr double kTrackTol = 1e-9;  // relative to the largest |translation| / |rotation|

struct Agreement {
  double max_rel_translation{0.0};
  double max_rel_rotation{0.0};
  double max_translation{0.0};
  int n_nodes{0};
};

track::AlignmentSpec Curve(double cant, track::CantRotation rotation, double widening) {
  track::AlignmentSpec a;
  a.rail_distance = 1.5;
  a.sample_spacing = 1.0;
  a.cant_rotation = rotation;
  track::HorizontalElementSpec arc;
  arc.kind = track::HorizontalElementSpec::Kind::kArc;
  arc.length = 60.0;
  arc.radius = 300.0;
  a.horizontal = {arc};
  track::ProfileRangeSpec c;
  c.from = 0.0;
  c.to = 60.0;
  c.start_value = c.end_value = cant;
  a.cant = {c};
  if (widening > 0.0) {
    track::ProfileRangeSpec w = c;
    w.start_value = w.end_value = widening;
    a.gauge_widening = {w};
  }
  return a;
}

track::TrackSpec CurvedSpec(double load_s, track::CantRotation rotation = track::CantRotation::kLowRail,
                            double widening = 0.0) {
  track::TrackSpec spec = track::testing::MakePaperValidationSpec(60.0, load_s);
  spec.static_analysis.include_gravity = false;
  spec.geometry.alignment = Curve(0.15, rotation, widening);
  Diagnostics d;
  EXPECT_TRUE(track::MakeAlignmentTrackGeometry(spec.geometry.alignment, &spec.geometry, &d)) << d.Format();
  spec.geometry.from_alignment = true;
  // Wheel loads with a lateral part (flange-like, outwards on the high rail) in the track frame.
  for (auto& load : spec.static_loads)
    load.force_T = Vec3(0.0, load.rail == track::RailSide::kRight ? -30e3 : 20e3, -112.5e3);
  return spec;
}

Agreement SolveBothAndCompare(const track::TrackSpec& spec, const std::string& name) {
  const std::optional<testing::StaticPair> both =
      testing::SolveWithFerroAndCalculix(spec, "curved_track", name, kTrackTol);
  if (!both) return {};
  const track::StaticSolution& sol = both->ferro;
  const VecX& u = both->ccx;
  const CalculixRunReport& report = both->report;
  Agreement a;
  const int n = static_cast<int>(sol.u.size() / 6);
  a.n_nodes = n;
  double max_rot = 0.0;
  for (int i = 0; i < n; ++i) {
    a.max_translation = std::max(a.max_translation, sol.u.segment<3>(6 * i).cwiseAbs().maxCoeff());
    max_rot = std::max(max_rot, sol.u.segment<3>(6 * i + 3).cwiseAbs().maxCoeff());
  }
  double dt = 0.0, dr = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec6 d = u.segment<6>(6 * i) - sol.u.segment<6>(6 * i);
    dt = std::max(dt, d.head<3>().cwiseAbs().maxCoeff());
    dr = std::max(dr, d.tail<3>().cwiseAbs().maxCoeff());
  }
  a.max_rel_translation = dt / a.max_translation;
  a.max_rel_rotation = dr / max_rot;
  std::cout << fmt::format(
      "[ ccx curved ] {:<22} nodes {:>5}  max|u| {:.6e} m  max rel err: transl {:.2e}, rot {:.2e};  "
      "ccx {:.2f} s + {:.2f} s\n",
      name, n, a.max_translation, a.max_rel_translation, a.max_rel_rotation, report.seconds_first_pass,
      report.seconds_second_pass);
  ::testing::Test::RecordProperty("max_rel_translation", fmt::format("{:.3e}", a.max_rel_translation));
  return a;
}

struct Variant {
  std::string name;
  std::function<track::TrackSpec()> make;
};

const Variant kVariants[] = {
    {"LoadOverSleeper", [] { return CurvedSpec(30.3); }},
    {"LoadAtMidSpan", [] { return CurvedSpec(30.0); }},
    {"GravityOn",
     [] {
       auto s = CurvedSpec(30.3);
       s.static_analysis.include_gravity = true;
       return s;
     }},
    {"InclinationAndCentroid",
     [] {
       auto s = CurvedSpec(30.0);
       s.rail_types["UIC60"].inclination = 1.0 / 20.0;
       s.rail_types["UIC60"].centroid_height_above_pad = 0.08;
       auto& g = s.sleeper_geometries["A"];
       g.start_intermediate_nodes = 1;
       g.middle_intermediate_nodes = 4;
       g.end_intermediate_nodes = 1;
       return s;
     }},
    {"CantAboutCentreline", [] { return CurvedSpec(30.3, track::CantRotation::kCentreline); }},
    {"GaugeWidening12mm", [] { return CurvedSpec(30.3, track::CantRotation::kLowRail, 0.012); }},
    {"TwoTrackTypes",
     [] {
       auto s = CurvedSpec(30.3);
       s.track_types[0].length = 30.0;
       auto t2 = s.track_types[0];
       t2.name = "Track2";
       t2.foundation = "Foundation2";
       t2.refinement_level = 2;
       s.track_types.push_back(t2);
       auto f2 = s.foundation_types["Foundation1"];
       f2.name = "Foundation2";
       f2.support.stiffness *= 3.0;
       s.foundation_types["Foundation2"] = f2;
       return s;
     }},
    {"Irregularities",
     [] {
       // FRA class 5, all four components: every node off the design curve by up to ≈ 1 cm.
       auto s = CurvedSpec(30.3);
       s.irregularities.present = true;
       track::SyntheticIrregularitySpec syn;
       syn.spectrum = track::IrregularitySpectrum::kFra;
       syn.fra_class = 5;
       syn.components = {track::IrregularityComponent::kVerticalProfile, track::IrregularityComponent::kAlignment,
                         track::IrregularityComponent::kCrossLevel, track::IrregularityComponent::kGauge};
       syn.wavelength_min = 2.0;
       syn.wavelength_max = 30.0;
       syn.seed = 11;
       s.irregularities.synthetic = {syn};
       s.irregularities.taper_length = 5.0;
       return s;
     }},
};

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

class CalculixCurvedTrackTest : public ::testing::TestWithParam<Variant> {};

TEST_P(CalculixCurvedTrackTest, FerroAndCalculixAgreeAtEveryNodeToRoundOff) {
  FERRO_REQUIRE_CALCULIX();
  const Agreement a = SolveBothAndCompare(GetParam().make(), GetParam().name);
  ASSERT_GT(a.n_nodes, 0);
  EXPECT_LE(a.max_rel_translation, kTrackTol * TolScale());
  EXPECT_LE(a.max_rel_rotation, kTrackTol * TolScale());
}

INSTANTIATE_TEST_SUITE_P(CantedCurveR300, CalculixCurvedTrackTest, ::testing::ValuesIn(kVariants),
                         [](const ::testing::TestParamInfo<Variant>& p) { return p.param.name; });

}  // namespace
}  // namespace ferro::calculix
