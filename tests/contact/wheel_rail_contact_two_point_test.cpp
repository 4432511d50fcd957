// Two contacts on one wheel sharing an interpenetration (docs/contact.md §2): the wheel's normal
// force stays continuous where a second contact appears inside the first one's region and where
// the two swap order.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "contact/wheel_rail_contact.h"
#include "contact_test_models.h"

namespace ferro::contact {
namespace {

TEST(WheelForces, NormalForceIsContinuousWhereASecondContactAppearsOrSwaps) {
  // S1002 on 60E1 (1:40), the left wheel swept laterally in 1 µm steps from −2 to 6 mm, held
  // 80 µm (vertically) below touching at every position: through the zone where a tread and a
  // gauge-side minimum share one shallow valley (y ≈ −0.3 … 0.5 mm) and where the flange-root
  // contact appears (≈ 4.6 mm). Counting every minimum's full depth, the load jumps by 30–50 %
  // there (the two minima have Hertz constants a factor 2 apart); with the shared-depth rule the
  // largest step is where the 1 mm scan first resolves a shallow minimum: measured 828 N
  // (1.3 % of the 62 kN there). Tolerance: 3 % of the largest load.
  // The same for the Kik–Piotrowski patches (each point's patch spans its own virtual region).
  const auto g = test::S1002On60E1At1To40();
  for (NormalModel model : {NormalModel::kHertz, NormalModel::kKikPiotrowski}) {
    ContactModelParameters p;
    p.normal.law = NormalDampingLaw::kNone;
    p.normal_model = model;
    double previous = -1.0, worst = 0.0, worst_y = 0.0, n_max = 0.0;
    int two_point = 0, untouched = 0;
    test::SweepPressedLeftWheel(g, p, -2000, 6000, 80e-6, [&](double y, int candidates, const WheelForces& out) {
      if (candidates == 0) ++untouched;
      double n = 0.0;
      for (int c = 0; c < out.count; ++c) n += out.contacts[c].normal_force;
      if (out.count >= 2) ++two_point;
      if (previous > 0.0 && std::abs(n - previous) > worst) {
        worst = std::abs(n - previous);
        worst_y = y;
      }
      previous = n;
      n_max = std::max(n_max, n);
    });
    std::printf("%s: largest step %.0f N at y = %.4f mm, largest load %.0f N, %d two-point positions\n",
                ToString(model), worst, worst_y * 1e3, n_max, two_point);
    EXPECT_EQ(untouched, 0);
    EXPECT_GT(two_point, 1000) << "the sweep must cross the two-point zones";
    EXPECT_LT(worst, 0.03 * n_max * test::TolScale())
        << ToString(model) << ": largest step " << worst << " N at y = " << worst_y << " m, largest load " << n_max
        << " N";
  }
}

}  // namespace
}  // namespace ferro::contact
