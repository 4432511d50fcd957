/// @file Worn, measured profiles against CONTACT's published results: the North American
/// heavy-haul wheel `worn_high_mileage.prw` on the rail `site_b_hr.prr` (both measured, courtesy
/// of K. Oldknow, shipped from CONTACT's test bank, Apache-2.0), in the pose and load of CONTACT's
/// test case t1_force_cp (first step): the right wheel at y = 14.74 mm towards its rail, roll
/// −1.3 mrad, yaw 5 mrad, 127 kN vertical. CONTACT (ref_out of the test bank,
/// data/contact/contact_t1_force_cp/README.md) finds two patches: the tread at rail y = −3.49 mm,
/// wheel y = 56.67 mm, FN 127.1 kN, p_max 1695 MPa; and the gauge corner at rail y = −34.90 mm,
/// wheel y = 25.18 mm, FN 4.81 kN, p_max 650 MPa. CONTACT's case also brakes (longitudinal creepage
/// 1.4 %, FX 25 kN) with a friction that falls to 0.20 at the gauge corner; Ferro's wheel rolls
/// freely here at μ = 0.35. Only the normal problem is compared, which the tangential one barely
/// changes on steel (equal elastic constants: no coupling of the two in a half-space).

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "contact/profile_reader.h"
#include "contact/wheel_rail_contact.h"

namespace ferro::contact {
namespace {

/* CONTACT's track and wheelset: gauge 1435.1 mm at 15.875 mm below the top of rail, no cant,
   flange-back distance 1347.4 mm with the flange back at y = 0 of the wheel file, r0 = 444 mm,
   the measured rail as laid (no inclination added). Ferro's wheel frame P has its origin at the
   tape circle, which the seating check expects over the rail head: the wheel's y is taken from
   kTapeFromFlangeBack (a datum only: the flange back moves with it, so the wheel's place on the
   axle and every result are unchanged; its y is given back in the file's datum below). */
constexpr double kTapeFromFlangeBack = 0.070;

WheelsetTrackGeometry HeavyHaulGeometry(Diagnostics* d) {
  const std::string dir = std::string(FERRO_SOURCE_DIR) + "/data/profiles/";
  ProfileReadOptions wheel_options, rail_options;
  rail_options.kind = ProfileKind::kRail;
  const auto w = ReadProfileFile(dir + "worn_high_mileage.prw", wheel_options, d);
  const auto r = ReadProfileFile(dir + "site_b_hr.prr", rail_options, d);
  if (!w || !r) return {};
  ProfilePoints wheel = *w;
  for (double& y : wheel.y) y -= kTapeFromFlangeBack;
  WheelsetTrackSetup s;
  s.wheel = {wheel, wheel};
  s.rail = {*r, *r};
  s.nominal_radius = {0.444, 0.444};
  s.flange_back = {-kTapeFromFlangeBack, -kTapeFromFlangeBack};
  s.back_to_back = 1.3474;
  s.gauge = 1.4351;
  s.gauge_depth = 0.015875;
  s.rail_inclination = 0.0;
  return WheelsetTrackGeometry::Build(s, d);
}

/* The right wheel's forces at CONTACT's pose, lowered until it carries `load` vertically. CONTACT's
   frame has y towards the right rail and z down: its y = +14.74 mm, roll −1.3 mrad, yaw +5 mrad
   are Ferro's y = −14.74 mm, roll −1.3 mrad (the same sense about x), yaw −5 mrad. */
WheelForces RightWheelUnderLoad(const WheelsetTrackGeometry& g, NormalModel model, double load) {
  ContactModelParameters p;
  p.wheel_material = p.rail_material = {2.0 * 82e9 * 1.28, 0.28};  // G = 82 GPa, ν = 0.28
  p.friction = 0.35;
  p.normal_model = model;
  ContactSearchWorkspace ws;
  RailState rail;
  rail.X_TR = g.X_TR(Side::kRight);
  WheelsetPose pose;
  pose.y = -14.74e-3;
  pose.roll = -1.3e-3;
  pose.yaw = -5e-3;
  const auto vertical = [&](double z, WheelForces* f) {
    pose.z = z;
    ContactMemory memory;
    CalcWheelForces(g, p, Side::kRight, RollingState(g, pose, 1.0), rail, &ws, &memory, f);
    return f->f_T.z();
  };
  // Bisection on the height z (up): `hi` carries no load, `lo` more than `load`.
  double hi = 5e-3, lo = -5e-3;
  WheelForces f;
  while (vertical(hi, &f) > 0.0) hi += 5e-3;
  while (vertical(lo, &f) < load) lo -= 5e-3;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (hi + lo);
    (vertical(mid, &f) > load ? lo : hi) = mid;
  }
  vertical(0.5 * (hi + lo), &f);
  return f;
}

void Print(const char* name, const WheelForces& f) {
  for (int k = 0; k < f.count; ++k) {
    const ContactForces& c = f.contacts[static_cast<size_t>(k)];
    std::printf("  %-15s patch %d: rail y %7.2f mm  wheel y %6.2f mm  FN %8.0f N  p_max %6.0f MPa  angle %5.1f deg\n",
                name, k + 1, c.point.y_rail * 1e3, (c.point.y_wheel + kTapeFromFlangeBack) * 1e3, c.normal_force,
                c.max_pressure * 1e-6, c.point.contact_angle * 180.0 / 3.14159265358979);
  }
}

TEST(WornProfileContact, HeavyHaulWheelOnItsRailAgainstContactsTestCase) {
  Diagnostics d;
  const WheelsetTrackGeometry g = HeavyHaulGeometry(&d);
  ASSERT_TRUE(g.ok()) << d.Format();
  const WheelForces hertz = RightWheelUnderLoad(g, NormalModel::kHertz, 127e3);
  const WheelForces kp = RightWheelUnderLoad(g, NormalModel::kKikPiotrowski, 127e3);
  std::printf("  CONTACT         patch 1: rail y   -3.49 mm  wheel y  56.67 mm  FN   127100 N  p_max   1695 MPa\n");
  std::printf("  CONTACT         patch 2: rail y  -34.90 mm  wheel y  25.18 mm  FN     4811 N  p_max    650 MPa\n");
  Print("Hertz", hertz);
  Print("Kik-Piotrowski", kp);
  // The gauge-corner patch (contact angle > 60°), found by both normal models: its place on rail
  // and wheel within the 0.5 mm the contact positions are asked to meet. Its share of the load
  // is held to bands around what was measured (Hertz −8.9 %, Kik–Piotrowski −3.2 %): each model's
  // own bias on a small patch on the curved gauge corner, to flag a change, not an agreement.
  constexpr double kPosition = 0.5e-3;
  for (const auto& [f, load_tol] : {std::pair{&hertz, 0.10}, std::pair{&kp, 0.05}}) {
    int corner = -1;
    double tread_load = 0.0, tread_y_rail = 0.0, tread_y_wheel = 0.0;
    for (int k = 0; k < f->count; ++k) {
      const ContactForces& c = f->contacts[static_cast<size_t>(k)];
      if (c.point.contact_angle > 60.0 * 3.14159265358979 / 180.0) {
        corner = k;
      } else {
        tread_load += c.normal_force;
        tread_y_rail += c.normal_force * c.point.y_rail;
        tread_y_wheel += c.normal_force * (c.point.y_wheel + kTapeFromFlangeBack);
      }
    }
    ASSERT_GE(corner, 0) << "no gauge-corner contact";
    const ContactForces& c = f->contacts[static_cast<size_t>(corner)];
    EXPECT_NEAR(c.point.y_rail, -34.90e-3, kPosition * test::TolScale());
    EXPECT_NEAR(c.point.y_wheel + kTapeFromFlangeBack, 25.18e-3, kPosition * test::TolScale());
    EXPECT_NEAR(c.normal_force / 4811.0, 1.0, load_tol * test::TolScale());
    // The tread: CONTACT takes the conformal region from rail y ≈ −26 to +6 mm as one patch
    // (127.1 kN, reference point at rail y = −3.49 mm, wheel 56.67 mm); Ferro finds its two
    // interpenetration minima as two patches. Their load-weighted centre, Hertz: rail −4.26 mm,
    // wheel 55.9 mm; Kik–Piotrowski: −6.0 mm, 55.1 mm. This is the open conformal-contact gap
    // (docs/contact.md §6), not an agreement: the 3 mm below is a band around the measured
    // offsets (0.8 and 2.5 mm) that flags a change, against a patch 32 mm wide.
    // The tread's normal load (the vertical 127 kN is prescribed; its split into normal forces
    // follows the contact angles): 1 % (measured Hertz −0.2 %, Kik–Piotrowski +0.4 %).
    EXPECT_NEAR(tread_load / 127.1e3, 1.0, 1e-2 * test::TolScale());
    EXPECT_NEAR(tread_y_rail / tread_load, -3.49e-3, 3e-3 * test::TolScale());
    EXPECT_NEAR(tread_y_wheel / tread_load, 56.67e-3, 3e-3 * test::TolScale());
  }
}

}  // namespace
}  // namespace ferro::contact
