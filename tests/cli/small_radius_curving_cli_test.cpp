// Small-radius curving, flange contact and angle of attack consistent with the bogie's geometry:
// Manchester vehicle 1 on the arc of the realistic-track example's R = 300 m curve (150 mm cant,
// irregularities as shipped), 50 km/h, rigid track, the curving table of summary.json. A bogie
// whose primary yaw is stiff runs as a rigid frame: its wheelsets stay nearly parallel to it, so
// with the frame's yaw θ to the chord and semi-wheelbase a, the angles of attack to the local
// tangents are θ − a/R (leading) and θ + a/R (trailing) — their difference is 2a/R whatever the
// bogie's position — and the frame's yaw is that of the line through the two axle centres,
// θ = (y_lead − y_trail)/(2a). In flange contact the leading wheelset runs out to its flange
// clearance with its outer wheel on the flange (contact angle ≥ 45°), the trailing wheelset near
// the centre without it.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_ferro.h"
#include "../common/tolerance.h"

namespace {

namespace fs = std::filesystem;

TEST(SmallRadiusCurving, FlangeContactAndAngleOfAttackFollowTheBogieGeometry) {
  const fs::path dir = fs::temp_directory_path() / ("ferro-small-radius-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string examples = FERRO_EXAMPLES_DIR;
  // Placed on the arc (s 180–430 m) at s = 200 m; 4 s, the first 2 s (the settling onto the
  // curving position) omitted: 27.8 m of arc in the table.
  const auto r =
      ferro::test::RunFerro("run " + examples + "/realistic-track/manchester-vehicle1.yaml --out " + dir.string() +
                            " --track rigid --no-plots --quiet --set track.model=curve-r300.yaml"
                            " --set run.speed_kmh=50 --set run.start_s=200 --set run.duration=4"
                            " --set run.skip_time=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "rigid" / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json c = nlohmann::json::parse(text.str())["curving"];
  ASSERT_TRUE(c["evaluated"].get<bool>()) << c.dump();
  const double R = 300.0, a = 1.28;  // examples/manchester-vehicle1/bogie.yaml: wheelsets at x = ±1.28 m
  for (const std::string bogie : {"bogie_front", "bogie_rear"}) {
    const nlohmann::json& lead = c["wheelsets"][bogie + ".wheelset_front"];
    const nlohmann::json& trail = c["wheelsets"][bogie + ".wheelset_rear"];
    const double psi_l = lead["angle_of_attack_rad"], psi_t = trail["angle_of_attack_rad"];
    const double y_l = lead["lateral_shift_m"], y_t = trail["lateral_shift_m"];
    std::printf(
        "[ small radius ] %s: AoA lead %.2f, trail %.2f mrad (difference %.2f, 2a/R %.2f); y lead %.2f, "
        "trail %.2f mm; θ from y %.2f mrad, lead AoA from it %.2f mrad\n",
        bogie.c_str(), 1e3 * psi_l, 1e3 * psi_t, 1e3 * (psi_t - psi_l), 2e3 * a / R, 1e3 * y_l, 1e3 * y_t,
        1e3 * (y_l - y_t) / (2 * a), 1e3 * ((y_l - y_t) / (2 * a) - a / R));
    // The wheelsets' own yaw in the primary suspension (its yaw stiffness against the creep
    // moments of curving) is what the rigid-frame relations leave out: measured on this run 0.50
    // mrad on the difference (both bogies) and 0.79 / 0.06 mrad on the leading angle (front /
    // rear bogie). Tolerance 1 mrad on each relation (12 % of 2a/R = 8.5 mrad); at 0.3 mrad
    // (FERRO_TOL_SCALE=0.3) the test fails.
    constexpr double kYawInPrimary = 1e-3;
    EXPECT_NEAR(psi_t - psi_l, 2.0 * a / R, kYawInPrimary * ferro::test::TolScale()) << bogie;
    EXPECT_NEAR(psi_l, (y_l - y_t) / (2.0 * a) - a / R, kYawInPrimary * ferro::test::TolScale()) << bogie;
    // Outwards (−y on this left-hand curve) to the flange clearance, the trailing one inwards of it.
    EXPECT_LT(y_l, -5e-3) << bogie;
    EXPECT_GT(y_t, y_l + 5e-3) << bogie;
  }
  // The leading outer (right) wheel is on its flange part of the time, the trailing wheels never.
  const nlohmann::json& wheels = c["wheels"];
  EXPECT_GT(wheels["bogie_front.wheelset_front.right"]["flange_contact_share"].get<double>(), 0.0);
  for (const char* w : {"bogie_front.wheelset_rear.left", "bogie_front.wheelset_rear.right",
                        "bogie_rear.wheelset_rear.left", "bogie_rear.wheelset_rear.right"})
    EXPECT_EQ(wheels[w]["flange_contact_share"].get<double>(), 0.0) << w;
  fs::remove_all(dir);
}

}  // namespace
