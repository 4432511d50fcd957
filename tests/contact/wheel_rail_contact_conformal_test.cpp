// Conformal contact at the flange root (hertz.h, EffectiveLateralCurvature): where the wheel's
// flange-root radius is smaller than the rail's gauge-corner radius, the local relative
// curvature across the contact is concave, Hertz's ellipse does not exist and a clamped
// curvature made it hundreds of millimetres wide (810 kN at 71 µm was measured in a run). The
// patch must fit the interpenetration zone the profiles leave, and the force must stay
// continuous as the wheel moves through the flange root.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "contact/wheel_rail_contact.h"
#include "contact_test_models.h"

namespace ferro::contact {
namespace {

TEST(WheelForces, FlangeRootPatchFitsItsInterpenetrationZoneAndTheLoadIsContinuous) {
  // S1002 on 60E1 (1:40), the left wheel swept from 6 to 11 mm towards its flange in 1 µm steps,
  // held 71 µm (vertically) below touching: through flange-root contact (contact angle 20–60°)
  // into the flange. For Hertz the patch's lateral semi-axis b is the zone's half-width u0 over
  // √2 (a² = Rδ against u0² = 2Rδ); where the relative curvature is concave (non-Hertzian) b is
  // sized by the zone (B = δ/(u0 + h/4)², so b ≈ (u0 + h/4)/√2). Tolerances: b ≤ u0 + h/4 (the
  // √2 as margin for the scan's interpolation of the zone's edges); the largest step of the
  // wheel's normal force between 1 µm positions below 5 % of the largest force. Where S1002's
  // flange-root radius equals 60E1's gauge-corner radius (13 mm, B = 0 over an arc) the contact
  // point lands anywhere on that arc (33° or 62°): the load is continuous, the place is not —
  // the non-Hertzian patch is the answer to that (docs/contact.md).
  const auto g = test::S1002On60E1At1To40();
  ContactModelParameters p;
  p.normal.law = NormalDampingLaw::kNone;
  double previous = -1.0, worst_step = 0.0, worst_y = 0.0, n_max = 0.0, worst_ratio = 0.0;
  int conformal = 0, unzoned = 0, untouched = 0;
  double n_conformal_max = 0.0;  // largest N/δ^1.5 of a conformal contact, N/m^1.5
  test::SweepPressedLeftWheel(g, p, 6000, 11000, 71e-6, [&](double y, int candidates, const WheelForces& out) {
    if (candidates == 0) ++untouched;
    double n = 0.0;
    for (int c = 0; c < out.count; ++c) {
      const ContactForces& cf = out.contacts[c];
      n += cf.normal_force;
      const double B_local = 0.5 * (cf.point.kappa_wy + cf.point.kappa_ry);
      if (B_local <= kMinRelativeCurvature) {
        ++conformal;
        if (!(cf.point.zone_half_width > 0.0)) ++unzoned;
        n_conformal_max = std::max(n_conformal_max, cf.normal_force / std::pow(-cf.point.gap, 1.5));
      }
      if (cf.point.zone_half_width > 0.0)
        worst_ratio = std::max(worst_ratio, cf.b / (cf.point.zone_half_width + 0.25 * cf.point.zone_resolution));
    }
    if (previous > 0.0 && std::abs(n - previous) > worst_step) {
      worst_step = std::abs(n - previous);
      worst_y = y;
    }
    previous = n;
    n_max = std::max(n_max, n);
  });
  EXPECT_EQ(untouched, 0);
  EXPECT_EQ(unzoned, 0) << "every conformal contact must have its zone measured";
  std::printf(
      "  flange root: %d conformal evaluations, largest b/(u0 + h/4) %.3f, largest load %.0f N, largest step "
      "%.0f N at y = %.3f mm, largest conformal N/δ^1.5 %.3g N/m^1.5\n",
      conformal, worst_ratio, n_max, worst_step, 1e3 * worst_y, n_conformal_max);
  EXPECT_GT(conformal, 50) << "the sweep must cross the conformal flange root";
  EXPECT_LE(worst_ratio, 1.0);
  // N/δ^1.5 of a conformal contact: 1.26e11 N/m^1.5 measured (the tread's Hertz constant is of
  // the same order); with the curvature clamped instead (the old law) 1.34e12, b/(u0 + h/4) 43 and a
  // 1.48 MN step at y = 6.72 mm.
  EXPECT_LT(n_conformal_max, 5e11);
  EXPECT_LT(worst_step, 0.05 * n_max * test::TolScale()) << "largest step " << worst_step << " N at y = " << worst_y;
}

}  // namespace
}  // namespace ferro::contact
