// Validation of the alignment generator (track/alignment.h) against closed forms:
//   - circle: the generated points lie on a circle of radius R (centreline and both rails);
//   - clothoid: curvature linear in s (from the table's headings), end heading L/(2R), end
//     position against the Fresnel integrals (series, independent of our quadrature);
//   - every transition law: the end heading L·(κ0 + κ1)/2 and f, f', F consistent;
//   - cant ramp: rail-to-rail height difference along the ramp against D(s);
//   - rail frames: orthonormal, right-handed, t = dp/ds (finite differences), b tilted by φ;
//   - vertical curve: the height against the closed form of a linear gradient change;
//   - bad input: each rejected with its key and "expected".
// Tolerances are stated at each check with the reason; FERRO_TOL_SCALE=0 makes them exact.

#include "track/alignment.h"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "track/rail_curve.h"
#include "track/track_spec.h"

namespace ferro::track {
namespace {

using test::TolScale;
constexpr double kPi = 3.14159265358979323846;

HorizontalElementSpec Straight(double L) {
  HorizontalElementSpec e;
  e.kind = HorizontalElementSpec::Kind::kStraight;
  e.length = L;
  return e;
}
HorizontalElementSpec Arc(double L, double R) {
  HorizontalElementSpec e;
  e.kind = HorizontalElementSpec::Kind::kArc;
  e.length = L;
  e.radius = R;
  return e;
}
HorizontalElementSpec Transition(double L, TransitionShape shape = TransitionShape::kLinear) {
  HorizontalElementSpec e;
  e.kind = HorizontalElementSpec::Kind::kTransition;
  e.length = L;
  e.shape = shape;
  return e;
}
ProfileRangeSpec Constant(double from, double to, double value) {
  ProfileRangeSpec r;
  r.from = from;
  r.to = to;
  r.start_value = value;
  return r;
}
ProfileRangeSpec Ramp(double from, double to, double v0, double v1, TransitionShape shape = TransitionShape::kLinear) {
  ProfileRangeSpec r = Constant(from, to, v0);
  r.ramp = true;
  r.end_value = v1;
  r.shape = shape;
  return r;
}

Alignment InitOrFail(const AlignmentSpec& spec) {
  Diagnostics d;
  Alignment a;
  EXPECT_TRUE(a.Init(spec, &d)) << d.Format();
  return a;
}

/* The first error's "key: message" text, or "" if Init accepted the spec. */
std::string FirstError(const AlignmentSpec& spec) {
  Diagnostics d;
  Alignment a;
  if (a.Init(spec, &d)) return "";
  for (const Diagnostic& item : d.items())
    if (item.severity == Diagnostic::Severity::kError) return item.key_path + ": " + item.message;
  return "?";
}

TEST(AlignmentCircle, PointsLieOnTheCircleOfRadiusR) {
  AlignmentSpec spec;
  const double R = 300.0;
  spec.horizontal = {Arc(400.0, R)};
  spec.sample_spacing = 5.0;
  spec.cant_rotation = CantRotation::kCentreline;
  const Alignment a = InitOrFail(spec);
  // Start at the origin heading +x, turning left: the centre is at (0, R).
  const Vec3 centre(0.0, R, 0.0);
  double max_rel = 0.0, max_rel_rails = 0.0, max_rel_curve = 0.0;
  std::vector<double> s;
  std::vector<AlignmentPoint> pts;
  a.MakeRailTables(&s, &pts);
  for (const AlignmentPoint& p : pts) {
    max_rel = std::max(max_rel, std::abs((p.p_W - centre).norm() - R) / R);
    max_rel_rails = std::max(max_rel_rails, std::abs((p.rail_p_W[0] - centre).norm() - (R + 0.75)) / R);
    max_rel_rails = std::max(max_rel_rails, std::abs((p.rail_p_W[1] - centre).norm() - (R - 0.75)) / R);
  }
  // The tables interpolated by RailCurve between samples (cubic Hermite, chord-scaled slopes).
  TrackGeometrySpec g;
  Diagnostics d;
  ASSERT_TRUE(MakeAlignmentTrackGeometry(spec, &g, &d)) << d.Format();
  const RailCurve right(g.right);
  for (double si = 0.0; si <= 400.0; si += 0.37)
    max_rel_curve = std::max(max_rel_curve, std::abs((right.Evaluate(si).p_W - centre).norm() - (R + 0.75)) / R);
  std::printf(
      "[ alignment ] circle R = %g m: max |r - R|/R centreline %.2e, rails %.2e, RailCurve between 5 m "
      "samples %.2e\n",
      R, max_rel, max_rel_rails, max_rel_curve);
  // Quadrature exact to round-off (8-point Gauss on an analytic integrand, κh = 0.017): 1e-12.
  EXPECT_LE(max_rel, 1e-12 * TolScale());
  EXPECT_LE(max_rel_rails, 1e-12 * TolScale());
  // Cubic Hermite of a circle with exact slopes: error ≈ h⁴κ³/384 = 625/(384·300³) ≈ 6e-8 m →
  // 2e-10 relative; 1e-9 leaves a factor 5 (with the slopes' magnitude h instead of the rail's
  // arc length it is 1e-6: the rail runs 0.25 % faster than s).
  EXPECT_LE(max_rel_curve, 1e-9 * TolScale());
  // The end heading is L/R.
  EXPECT_NEAR(a.Evaluate(400.0).heading, 400.0 / R, 1e-14 * TolScale());
}

/* Fresnel-type integrals of a clothoid from curvature 0: ∫₀^L cos(u²/(2RL)) du and the sine,
   by their power series (converges fast for L/R ≪ 1). */
void ClothoidEnd(double L, double R, double* x, double* y) {
  const double a = 1.0 / (2.0 * R * L);
  *x = 0.0;
  *y = 0.0;
  double fact = 1.0;  // k!
  for (int k = 0; k < 20; ++k) {
    if (k > 0) fact *= k;
    const double term = std::pow(a, k) * std::pow(L, 2 * k + 1) / (fact * (2 * k + 1));
    const int n = k / 2;
    const double sign = (n % 2 == 0) ? 1.0 : -1.0;
    if (k % 2 == 0)
      *x += sign * term;
    else
      *y += sign * term;
  }
}

TEST(AlignmentClothoid, CurvatureLinearEndHeadingAndFresnelPosition) {
  AlignmentSpec spec;
  const double R = 1000.0, L = 100.0, L0 = 50.0;
  spec.horizontal = {Straight(L0), Transition(L), Arc(100.0, R)};
  spec.sample_spacing = 1.0;
  const Alignment a = InitOrFail(spec);
  std::vector<double> s;
  std::vector<AlignmentPoint> pts;
  a.MakeRailTables(&s, &pts);
  // Curvature from the table alone: the heading of consecutive tangents, differenced.
  double max_dev = 0.0;
  for (size_t k = 0; k + 1 < s.size(); ++k) {
    if (s[k] < L0 || s[k + 1] > L0 + L) continue;
    const Vec3 t0 = pts[k].R_WT.col(0), t1 = pts[k + 1].R_WT.col(0);
    const double dtheta = std::atan2(t1.y(), t1.x()) - std::atan2(t0.y(), t0.x());
    const double sm = 0.5 * (s[k] + s[k + 1]);
    // θ is quadratic in s on a clothoid, so the central difference is exact at the midpoint.
    max_dev = std::max(max_dev, std::abs(dtheta / (s[k + 1] - s[k]) - (sm - L0) / (L * R)));
  }
  double x = 0.0, y = 0.0;
  ClothoidEnd(L, R, &x, &y);
  const AlignmentPoint end = a.Evaluate(L0 + L);
  std::printf(
      "[ alignment ] clothoid L = %g m to R = %g m: max |κ - linear| %.2e 1/m; end heading %.17g vs L/(2R) "
      "= %.17g; end position (%.12f, %.12f) vs Fresnel (%.12f, %.12f), error %.2e m\n",
      L, R, max_dev, end.heading, L / (2 * R), end.p_W.x(), end.p_W.y(), L0 + x, y,
      (end.p_W - Vec3(L0 + x, y, 0.0)).norm());
  // Round-off of atan2 differences over 1 m: ≈ 1e-16 rad/m; 1e-13 1/m is 1e-10 of 1/R.
  EXPECT_LE(max_dev, 1e-13 * TolScale());
  EXPECT_NEAR(end.heading, L / (2 * R), 1e-15 * TolScale());
  // Quadrature of the tangent: round-off ≈ 1e-16 per step, 150 steps: 1e-12 m.
  EXPECT_LE((end.p_W - Vec3(L0 + x, y, 0.0)).norm(), 1e-12 * TolScale());
  EXPECT_NEAR(end.curvature, 1.0 / R, 1e-15 * TolScale());
}

TEST(AlignmentTransitions, EveryLawHasConsistentIntegralSlopeAndEndHeading) {
  for (TransitionShape shape :
       {TransitionShape::kLinear, TransitionShape::kBloss, TransitionShape::kCosine, TransitionShape::kSinusoidal}) {
    EXPECT_NEAR(TransitionValue(shape, 0.0), 0.0, 1e-15);
    EXPECT_NEAR(TransitionValue(shape, 1.0), 1.0, 1e-15);
    double max_slope = 0.0;
    for (double xi = 0.05; xi < 1.0; xi += 0.05) {
      const double h = 1e-5;
      // Central differences (truncation h²f'''/6 ≈ 1e-10 for these laws; round-off 1e-11).
      const double df = (TransitionValue(shape, xi + h) - TransitionValue(shape, xi - h)) / (2 * h);
      const double dF = (TransitionIntegral(shape, xi + h) - TransitionIntegral(shape, xi - h)) / (2 * h);
      EXPECT_NEAR(df, TransitionSlope(shape, xi), 1e-8 * TolScale());
      EXPECT_NEAR(dF, TransitionValue(shape, xi), 1e-8 * TolScale());
      max_slope = std::max(max_slope, TransitionSlope(shape, xi));
    }
    EXPECT_LE(max_slope, TransitionMaxSlope(shape) + 1e-12);
    EXPECT_GE(max_slope, TransitionMaxSlope(shape) - 0.05);  // the 0.05 grid misses the peak by < 0.05
    AlignmentSpec spec;
    spec.horizontal = {Arc(20.0, 2000.0), Transition(80.0, shape), Arc(50.0, 500.0)};
    const Alignment a = InitOrFail(spec);
    const double expected = 20.0 / 2000.0 + 80.0 * 0.5 * (1.0 / 2000.0 + 1.0 / 500.0);
    EXPECT_NEAR(a.Evaluate(100.0).heading, expected, 1e-15 * TolScale());
    EXPECT_NEAR(a.Evaluate(60.0).curvature, 1.0 / 2000.0 + (1.0 / 500.0 - 1.0 / 2000.0) * TransitionValue(shape, 0.5),
                1e-16);
  }
}

TEST(AlignmentCant, RampHeightDifferenceAndRailFrames) {
  AlignmentSpec spec;
  const double e = 1.5;
  spec.rail_distance = e;
  spec.horizontal = {Straight(200.0)};
  spec.sample_spacing = 2.0;
  spec.cant = {Ramp(50.0, 110.0, 0.0, 0.1), Constant(110.0, 200.0, 0.1)};
  const Alignment a = InitOrFail(spec);
  double max_err = 0.0, max_frame = 0.0, max_fd = 0.0, max_tilt = 0.0;
  for (double s = 0.0; s <= 200.0; s += 0.25) {
    const AlignmentPoint p = a.Evaluate(s);
    const double D = s < 50.0 ? 0.0 : s < 110.0 ? 0.1 * (s - 50.0) / 60.0 : 0.1;
    // About the low (left) rail: the right rail is higher by e·sin φ = D exactly.
    max_err = std::max(max_err, std::abs(p.rail_p_W[0].z() - p.rail_p_W[1].z() - D));
    for (int side = 0; side < 2; ++side) {
      const Mat3& R = p.rail_R_WT[side];
      max_frame = std::max(max_frame, (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff());
      max_frame = std::max(max_frame, std::abs(R.determinant() - 1.0));
      if (std::abs(s - 50.0) > 0.01 && std::abs(s - 110.0) > 0.01 && s > 0.01 && s < 199.99) {
        // 4th-order central difference of the exact position; h = 1e-3 m: truncation h⁴p⁽⁵⁾ ≈ 0,
        // round-off ε·|p|/h ≈ 2e-11.
        const double h = 1e-3;
        const Vec3 dp = (-a.Evaluate(s + 2 * h).rail_p_W[side] + 8.0 * a.Evaluate(s + h).rail_p_W[side] -
                         8.0 * a.Evaluate(s - h).rail_p_W[side] + a.Evaluate(s - 2 * h).rail_p_W[side]) /
                        (12.0 * h);
        max_fd = std::max(max_fd, (dp.normalized() - R.col(0)).norm());
      }
      if (s >= 110.0) max_tilt = std::max(max_tilt, std::abs(R.col(2).z() - std::cos(std::asin(0.1 / e))));
    }
  }
  std::printf(
      "[ alignment ] cant ramp 0 -> 100 mm over 60 m: max |dz - D(s)| %.2e m; frames: max |RᵀR - I| %.2e; "
      "max |t - (dp/ds)/|dp/ds|| %.2e; max |b·z - cos φ| %.2e\n",
      max_err, max_frame, max_fd, max_tilt);
  EXPECT_LE(max_err, 1e-14 * TolScale());    // e·sin(asin(D/e)): two roundings
  EXPECT_LE(max_frame, 1e-14 * TolScale());  // normalised vectors: a few ε
  EXPECT_LE(max_fd, 1e-9 * TolScale());      // round-off of the difference above, ×50
  EXPECT_LE(max_tilt, 1e-14 * TolScale());
  // On the ramp the high rail climbs D' = 1/600 relative to the low one, and moves inwards by
  // D'·tan φ (it turns about the low rail): its tangent shows both.
  const AlignmentPoint mid = a.Evaluate(80.0);
  const double dD = 0.1 / 60.0, tan_phi = std::tan(std::asin(0.05 / e));
  EXPECT_NEAR(mid.rail_R_WT[0].col(0).z(), dD / std::sqrt(1.0 + dD * dD + std::pow(dD * tan_phi, 2)), 1e-15);
  EXPECT_NEAR(mid.rail_R_WT[1].col(0).z(), 0.0, 1e-15);
}

TEST(AlignmentCant, CantedArcAboutTheLowRailAndAboutTheCentreline) {
  for (CantRotation rot : {CantRotation::kLowRail, CantRotation::kCentreline}) {
    AlignmentSpec spec;
    const double R = 300.0, D = 0.15, e = 1.5;
    spec.horizontal = {Arc(60.0, R)};
    spec.cant = {Constant(0.0, 60.0, D)};
    spec.cant_rotation = rot;
    const Alignment a = InitOrFail(spec);
    const double phi = std::asin(D / e);
    for (double s : {0.0, 13.7, 60.0}) {
      const AlignmentPoint p = a.Evaluate(s);
      const Vec3 c(0.0, R, 0.0);
      const auto radius = [&](const Vec3& q) { return std::hypot(q.x() - c.x(), q.y() - c.y()); };
      // Left (inner, low) rail, right (outer, high) rail: plan radius and height.
      const double low_r = rot == CantRotation::kLowRail ? R - e / 2 : R - e / 2 * std::cos(phi);
      const double low_z = rot == CantRotation::kLowRail ? 0.0 : -D / 2;
      EXPECT_NEAR(radius(p.rail_p_W[1]), low_r, 1e-10);
      EXPECT_NEAR(p.rail_p_W[1].z(), low_z, 1e-13);
      EXPECT_NEAR(radius(p.rail_p_W[0]), low_r + e * std::cos(phi), 1e-10);
      EXPECT_NEAR(p.rail_p_W[0].z(), low_z + D, 1e-13);
      // The track frame's b leans toward the curve centre (left) by φ.
      EXPECT_NEAR(p.R_WT.col(2).z(), std::cos(phi), 1e-15);
      EXPECT_NEAR(p.R_WT.col(2).dot(Vec3(-std::sin(p.heading), std::cos(p.heading), 0.0)), std::sin(phi), 1e-15);
    }
  }
}

TEST(AlignmentVertical, GradeAndVerticalCurveHeights) {
  AlignmentSpec spec;
  spec.horizontal = {Straight(300.0)};
  VerticalElementSpec g0, vc, g1;
  g0.length = 100.0;
  g0.gradient = 0.0;
  vc.kind = VerticalElementSpec::Kind::kCurve;
  vc.length = 100.0;
  g1.length = 100.0;
  g1.gradient = 0.01;
  spec.vertical = {g0, vc, g1};
  const Alignment a = InitOrFail(spec);
  // Closed form along s: dz/ds = sin(atan g) = g/√(1+g²), g = 1e-4·(s − 100) on the curve:
  // z(200) = ∫ g/√(1+g²) ds = 1e4·(√(1+0.01²) − 1); then z grows by 100·0.01/√(1+0.01²).
  const double z200 = 1.0 / (std::sqrt(1.0 + 1e-4) + 1.0);  // = 1e4·(√(1+1e-4) − 1), no cancellation
  const double z300 = z200 + 100.0 * 0.01 / std::sqrt(1.0 + 1e-4);
  EXPECT_NEAR(a.Evaluate(200.0).p_W.z(), z200, 1e-13 * TolScale());
  EXPECT_NEAR(a.Evaluate(300.0).p_W.z(), z300, 1e-13 * TolScale());
  EXPECT_NEAR(a.Evaluate(150.0).gradient, 0.005, 1e-15);
  std::printf("[ alignment ] vertical curve 0 -> 10 permille over 100 m: z(200) = %.15f (closed form %.15f)\n",
              a.Evaluate(200.0).p_W.z(), z200);
}

// Cant that raises the inner rail is accepted (negative cant exists) with a warning naming the
// range; the usual sign (right rail high on a left-hand curve) gets none.
TEST(AlignmentCant, CantOnTheInnerRailIsWarnedAbout) {
  for (double sign : {1.0, -1.0}) {
    AlignmentSpec spec;
    spec.horizontal = {Straight(100.0), Transition(80.0), Arc(200.0, 1000.0), Transition(80.0), Straight(100.0)};
    spec.cant = {Ramp(100.0, 180.0, 0.0, sign * 0.1), Constant(180.0, 380.0, sign * 0.1),
                 Ramp(380.0, 460.0, sign * 0.1, 0.0)};
    Diagnostics d;
    Alignment a;
    ASSERT_TRUE(a.Init(spec, &d)) << d.Format();
    int warnings = 0;
    for (const Diagnostic& item : d.items())
      if (item.severity == Diagnostic::Severity::kWarning &&
          item.message.find("raises the inner rail of the left-hand curve") != std::string::npos)
        ++warnings;
    EXPECT_EQ(warnings, sign > 0 ? 0 : 3) << d.Format();
  }
}

TEST(AlignmentBadInput, EachProblemIsRejectedWithItsKey) {
  const auto base = [] {
    AlignmentSpec spec;
    spec.horizontal = {Straight(100.0), Transition(80.0), Arc(200.0, 1000.0), Transition(80.0), Straight(100.0)};
    spec.cant = {Ramp(100.0, 180.0, 0.0, 0.1), Constant(180.0, 380.0, 0.1), Ramp(380.0, 460.0, 0.1, 0.0)};
    return spec;
  };
  EXPECT_EQ(FirstError(base()), "");
  struct Case {
    const char* what;
    void (*modify)(AlignmentSpec*);
    const char* expect;
  };
  const Case cases[] = {
      {"gap",
       [](AlignmentSpec* s) {
         s->horizontal[2].has_station = true;
         s->horizontal[2].station = 181.0;
       },
       "horizontal[2].station: the element does not start where the previous one ends: a gap"},
      {"overlap",
       [](AlignmentSpec* s) {
         s->horizontal[1].has_station = true;
         s->horizontal[1].station = 99.0;
       },
       "horizontal[1].station: the element does not start where the previous one ends: an overlap"},
      {"zero length", [](AlignmentSpec* s) { s->horizontal[0].length = 0.0; },
       "horizontal[0].length: expected a number > 0"},
      {"negative length", [](AlignmentSpec* s) { s->horizontal[2].length = -5.0; },
       "horizontal[2].length: expected a number > 0"},
      {"zero radius", [](AlignmentSpec* s) { s->horizontal[2].radius = 0.0; },
       "horizontal[2].radius: expected a radius != 0"},
      {"curvature jump at a transition",
       [](AlignmentSpec* s) {
         s->horizontal[1].has_end_radius = true;
         s->horizontal[1].end_radius = 900.0;
       },
       "horizontal[1].end_radius: the transition does not join the next element continuously"},
      {"transition at the end without a radius", [](AlignmentSpec* s) { s->horizontal.pop_back(); },
       "horizontal[3].end_radius: the transition's end curvature is not known"},
      {"cant beyond 200 mm",
       [](AlignmentSpec* s) {
         s->cant = {Ramp(100.0, 190.0, 0.0, 0.21), Constant(190.0, 380.0, 0.21), Ramp(380.0, 470.0, 0.21, 0.0)};
         s->horizontal.back().length = 110.0;
       },
       "cant[0]: cant beyond the physical limit; expected |cant| <= 200 mm"},
      {"ramp too steep",
       [](AlignmentSpec* s) {
         s->cant[0].to = 130.0;
         s->cant[1].from = 130.0;
       },
       "cant[0]: the cant ramp is too steep: its steepest gradient (linear ramp) is 3.333 mm/m; expected <= 2.5 mm/m"},
      // 100 mm over 55 m: 1.82 mm/m if linear (accepted), ×1.5 at the middle of a Bloss ramp.
      {"Bloss ramp too steep",
       [](AlignmentSpec* s) {
         s->cant[0].shape = TransitionShape::kBloss;
         s->cant[0].to = 155.0;
         s->cant[1].from = 155.0;
       },
       "cant[0]: the cant ramp is too steep: its steepest gradient (bloss ramp) is 2.727 mm/m"},
      {"cant jump", [](AlignmentSpec* s) { s->cant[1].start_value = 0.12; },
       "cant[1]: the cant jumps from 100 mm to 120 mm at station 180 m"},
      {"cant range overlap", [](AlignmentSpec* s) { s->cant[1].from = 170.0; },
       "cant[1].from: the range overlaps the previous one by 10 m"},
      {"cant left at the end", [](AlignmentSpec* s) { s->cant.pop_back(); },
       "cant[1]: the cant jumps from 100 mm to 0 at station 380 m (after the last range)"},
      {"negative widening",
       [](AlignmentSpec* s) {
         s->gauge_widening = {Ramp(100.0, 180.0, 0.0, -0.01), Ramp(180.0, 200.0, -0.01, 0.0)};
       },
       "gauge_widening[0]: expected a gauge widening in [0, 30 mm]"},
  };
  for (const Case& c : cases) {
    AlignmentSpec spec = base();
    c.modify(&spec);
    const std::string got = FirstError(spec);
    EXPECT_NE(got.find(c.expect), std::string::npos) << c.what << ": got '" << got << "'";
    EXPECT_NE(got.find("geometry.alignment."), std::string::npos) << c.what;
  }
}

}  // namespace
}  // namespace ferro::track
