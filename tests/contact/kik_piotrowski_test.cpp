// The Kik–Piotrowski patch (contact/kik_piotrowski.h): exactly Hertz's circle for two quadratic
// surfaces at ε = 0.5, and Hertz within the method's accuracy for ellipses at ε = 0.55; its
// FASTSIM equals the elliptic FASTSIM on a Hertz patch; the pressure centre of an asymmetric
// gap lies off the deepest point (the no-allocation check is in wheel_rail_contact_test); the centred
// Manchester case and its sweep against CONTACT's published results
// (data/contact/manchester_a22, [Vollebregt, CONTACT]) and the exact solution of [Shackleton &
// Iwnicki 2008].

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "contact_test_models.h"
#include "contact/kik_piotrowski.h"
#include "contact/profile_reader.h"
#include "contact/wheel_rail_contact.h"

namespace ferro::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEStar = 2.0992e11 / (2.0 * (1.0 - 0.28 * 0.28));

/* The gap of two quadratic surfaces, g = −δ + B η² across, A x² along, sampled at `n` points on
 * ±1.2 × the zone of the full penetration δ. */
LateralGap QuadraticGap(double A, double B, double delta, int n) {
  LateralGap gap;
  const double half = 1.2 * std::sqrt(delta / B);
  gap.count = n;
  gap.centre = n / 2;
  for (int k = 0; k < n; ++k) {
    const double eta = half * (k - n / 2) / (n / 2);
    gap.eta[k] = eta;
    gap.gap[k] = -delta + B * eta * eta;
    gap.A[k] = A;
    gap.slope[k] = 2.0 * B * eta;
  }
  return gap;
}

struct HertzReference {
  double N, area, p0;
};
HertzReference Hertz(double A, double B, double delta) {
  const HertzEllipse h = CalcHertzEllipse(A, B, kEStar);
  HertzReference r;
  r.N = h.stiffness * std::pow(delta, 1.5);
  double a = 0.0, b = 0.0;
  h.SemiAxes(r.N, &a, &b);
  r.area = kPi * a * b;
  r.p0 = 1.5 * r.N / r.area;
  return r;
}

TEST(KikPiotrowski, TwoSpheresAtHalfPenetrationGiveHertzsCircle) {
  // ε = 0.5: the virtual patch of two spheres is Hertz's circle (radius² = Rδ), the assumed
  // pressure is Hertz's and the Boussinesq condition at the centre gives Hertz's N exactly; what
  // remains is the strip discretisation, which must fall as the strips are refined.
  const double A = 1.0 / (2 * 0.46), B = A, delta = 50e-6;
  const HertzReference ref = Hertz(A, B, delta);
  KikPiotrowskiParameters p;
  p.epsilon = 0.5;
  double previous_error = 1.0;
  for (int strips : {12, 24, 48, 96}) {
    p.strips = strips;
    KikPiotrowskiPatch patch;
    CalcKikPiotrowskiPatch(QuadraticGap(A, B, delta, 191), delta, kEStar, p, &patch);
    const double err_n = std::abs(patch.normal_force / ref.N - 1.0);
    const double err_area = std::abs(patch.area / ref.area - 1.0);
    const double err_p0 = std::abs(patch.p0 / ref.p0 - 1.0);
    std::printf("circle, %2d strips: N %.6g (Hertz %.6g, %+.3f %%), area %+.3f %%, p0 %+.3f %%\n", strips,
                patch.normal_force, ref.N, 100 * (patch.normal_force / ref.N - 1), 100 * (patch.area / ref.area - 1),
                100 * (patch.p0 / ref.p0 - 1));
    // The area's error is the midpoint strips' over the √ edges: it must fall with refinement.
    EXPECT_LT(err_area, previous_error) << strips;
    previous_error = err_area;
    if (strips >= 24) {
      // N and p0 also carry the quadrature of 1/r along x (16–32 nodes): measured ≤ 0.2 %.
      constexpr double kQuadrature = 5e-3;
      EXPECT_LT(err_n, kQuadrature * test::TolScale()) << strips;
      EXPECT_LT(err_area, kQuadrature * test::TolScale()) << strips;
      EXPECT_LT(err_p0, kQuadrature * test::TolScale()) << strips;
      EXPECT_NEAR(patch.pressure_centre, 0.0, 1e-9 * test::TolScale());
    }
  }
}

TEST(KikPiotrowski, EllipticHertzContactsWithinTheMethodsAccuracy) {
  // ε = 0.55 (Piotrowski & Kik's value) is exact for no ellipse. On the circle the virtual patch
  // is 2ε = 1.1 × Hertz's area and the peak 1/(2ε) = 0.909 × Hertz's, with N(δ) Hertz's by the
  // calibrated constant: closed forms, checked to the strips' 0.5 %. Over B/A = 0.15 … 6
  // (a/b ≈ 0.3 … 3.3) the patch departs further from the ellipse: N within 2.5 % (the
  // calibration holds exactly only for the circle; measured ≤ 1.7 %), the area 2ε … 2ε + 6 %.
  KikPiotrowskiParameters p;
  const double delta = 60e-6;
  constexpr double kStrips = 5e-3;
  for (double ratio : {0.15, 0.4, 1.0, 2.5, 6.0}) {
    const double A = 1.0 / (2 * 0.46), B = A * ratio;
    const HertzReference ref = Hertz(A, B, delta);
    KikPiotrowskiPatch patch;
    CalcKikPiotrowskiPatch(QuadraticGap(A, B, delta, 191), delta, kEStar, p, &patch);
    std::printf("B/A = %.2f: N %+.2f %%, area %+.2f %%, p0 %+.2f %% against Hertz\n", ratio,
                100 * (patch.normal_force / ref.N - 1), 100 * (patch.area / ref.area - 1),
                100 * (patch.p0 / ref.p0 - 1));
    if (ratio == 1.0) {
      EXPECT_NEAR(patch.normal_force / ref.N, 1.0, kStrips * test::TolScale());
      EXPECT_NEAR(patch.area / ref.area, 2.0 * p.epsilon, kStrips * test::TolScale());
      EXPECT_NEAR(patch.p0 / ref.p0, 1.0 / (2.0 * p.epsilon), kStrips * test::TolScale());
    }
    EXPECT_NEAR(patch.normal_force / ref.N, 1.0, 0.025 * test::TolScale()) << ratio;
    EXPECT_GT(patch.area / ref.area, 2.0 * p.epsilon - kStrips * test::TolScale()) << ratio;
    EXPECT_LT(patch.area / ref.area, 2.0 * p.epsilon + 0.06 * test::TolScale()) << ratio;
  }
}

TEST(KikPiotrowski, ElongatedFlangeLikeEllipseShowsTheMethodsAspectBias) {
  // The limit of a fixed ε: the virtual patch has the aspect √(B/A), Hertz's ellipse about
  // (B/A)^0.63, so for B/A = 100 (a flange contact, a/b ≈ 20) the patch is too wide and short:
  // measured area +30 %, p0 −28 %, N −7 % against Hertz. Bands ±5 % around that, to flag a
  // change of the method (the flange contacts show the same bias against CONTACT).
  const double A = 1.0 / (2 * 0.46), B = 100.0 * A, delta = 60e-6;
  const HertzReference ref = Hertz(A, B, delta);
  KikPiotrowskiPatch patch;
  CalcKikPiotrowskiPatch(QuadraticGap(A, B, delta, 191), delta, kEStar, {}, &patch);
  std::printf("B/A = 100: N %+.2f %%, area %+.2f %%, p0 %+.2f %% against Hertz\n",
              100 * (patch.normal_force / ref.N - 1), 100 * (patch.area / ref.area - 1), 100 * (patch.p0 / ref.p0 - 1));
  constexpr double kBand = 0.05;
  EXPECT_NEAR(patch.area / ref.area, 1.30, kBand * test::TolScale());
  EXPECT_NEAR(patch.p0 / ref.p0, 0.72, kBand * test::TolScale());
  EXPECT_NEAR(patch.normal_force / ref.N, 0.93, kBand * test::TolScale());
}

TEST(KikPiotrowski, PressureCentreOfAnAsymmetricGapLiesOnItsFlatterSide) {
  // A gap flatter for η > 0 (B/4) than for η < 0: the patch reaches 2× further to the flat side
  // and the load resultant lies there, not at the deepest point η = 0. Closed form: on each half
  // x_L and the amplitude are both ∝ √(1 − η²/b²), so the load per unit η is ∝ 1 − η²/b², its
  // half's centroid ±3b/8 and its weight ∝ b: η_c = (3/8)(b₊² − b₋²)/(b₊ + b₋) = (3/8)(b₊ − b₋).
  LateralGap gap = QuadraticGap(1.0, 1.0, 50e-6, 191);
  const double B = 8.0, A = 1.0 / 0.92;
  for (int k = 0; k < gap.count; ++k) {
    const double eta = 5e-3 * (k - gap.centre) / gap.centre;
    gap.eta[k] = eta;
    gap.gap[k] = -50e-6 + (eta > 0.0 ? 0.25 * B : B) * eta * eta;
    gap.A[k] = A;
  }
  KikPiotrowskiPatch patch;
  CalcKikPiotrowskiPatch(gap, 50e-6, kEStar, {}, &patch);
  const double b_minus = std::sqrt(0.55 * 50e-6 / B), b_plus = 2.0 * b_minus;
  constexpr double kSampling = 1e-3;  // the edges interpolated linearly between gap samples
  EXPECT_NEAR(patch.eta_min, -b_minus, kSampling * b_minus);
  EXPECT_NEAR(patch.eta_max, b_plus, kSampling * b_plus);
  std::printf("asymmetric gap: edges %.4f, %.4f mm, pressure centre %.4f mm\n", patch.eta_min * 1e3,
              patch.eta_max * 1e3, patch.pressure_centre * 1e3);
  constexpr double kStrips = 5e-3;  // 48 midpoint strips over the two √ edges
  EXPECT_NEAR(patch.pressure_centre, 0.375 * (b_plus - b_minus), kStrips * b_plus * test::TolScale());
}

TEST(KikPiotrowski, FastsimOnAHertzPatchMatchesTheEllipticFastsim) {
  // On Hertz's circle (ε = 0.5) the strips, half-lengths and the parabolic traction bound are
  // FASTSIM's own on the ellipse; only the equivalent semi-axes come from the discrete patch
  // (area and aspect of the strips), which moves Kalker's flexibilities by the strip error.
  const double A = 1.0 / (2 * 0.46), delta = 50e-6;
  KikPiotrowskiParameters p;
  p.epsilon = 0.5;
  p.strips = 20;
  KikPiotrowskiPatch patch;
  CalcKikPiotrowskiPatch(QuadraticGap(A, A, delta, 191), delta, kEStar, p, &patch);
  const HertzReference ref = Hertz(A, A, delta);
  CreepInput in;
  in.a = in.b = std::sqrt(ref.area / kPi);
  in.N = ref.N;
  in.G = 82e9;
  in.nu = 0.28;
  in.mu = 0.3;
  FastsimParameters fp;
  for (const auto& creep : {std::array<double, 3>{1e-4, 0, 0}, {0, 1e-3, 0}, {2e-4, 5e-4, 0.3}, {1e-2, 0, 0}}) {
    in.xi_x = creep[0];
    in.xi_y = creep[1];
    in.phi = creep[2];
    const CreepForce kp = CalcKikPiotrowskiFastsim(patch, ref.N, in, fp.nx);
    const CreepForce el = CalcFastsim(in, fp);
    const double scale = std::max(std::hypot(el.fx, el.fy), 1.0);
    std::printf("creepage (%g, %g, %g): KP (%.2f, %.2f) N, ellipse (%.2f, %.2f) N\n", creep[0], creep[1], creep[2],
                kp.fx, kp.fy, el.fx, el.fy);
    constexpr double kEquivalentEllipse = 2e-2;  // the strips' area error (< 1 %) enters a, b and C_ij
    EXPECT_NEAR(kp.fx, el.fx, kEquivalentEllipse * scale * test::TolScale());
    EXPECT_NEAR(kp.fy, el.fy, kEquivalentEllipse * scale * test::TolScale());
  }
}

TEST(KikPiotrowski, RejectsParametersOutsideTheirRange) {
  KikPiotrowskiPatch patch;
  const LateralGap gap = QuadraticGap(1.0, 1.0, 1e-5, 21);
  KikPiotrowskiParameters p;
  p.epsilon = 0.0;
  EXPECT_THROW(CalcKikPiotrowskiPatch(gap, 1e-5, kEStar, p, &patch), Error);
  p.epsilon = 1.5;
  EXPECT_THROW(CalcKikPiotrowskiPatch(gap, 1e-5, kEStar, p, &patch), Error);
  p = {};
  p.strips = kMaxKikPiotrowskiStrips + 1;
  EXPECT_THROW(CalcKikPiotrowskiPatch(gap, 1e-5, kEStar, p, &patch), Error);
}

/* The Manchester set-up with the benchmark's SIMPACK profiles. */
WheelsetTrackGeometry ManchesterSimpack() {
  Diagnostics d;
  auto g = test::ManchesterSimpackGeometry(&d);
  EXPECT_TRUE(g.ok()) << d.Format();
  return g;
}

ContactModelParameters ManchesterParameters(NormalModel model) {
  ContactModelParameters p;
  p.wheel_material = p.rail_material = {2.0992e11, 0.28};
  p.friction = 0.3;
  p.normal_model = model;
  return p;
}

/* Sum of the normal loads, the largest peak pressure and the total area of one wheel; the
 * load-weighted lateral positions (rail and wheel profile y) of its patches. */
struct WheelSummary {
  double N{0.0}, p_max{0.0}, area{0.0}, y_rail{0.0}, y_wheel{0.0};
  int count{0};
};
WheelSummary Summarise(const WheelForces& f) {
  WheelSummary s;
  s.count = f.count;
  for (int k = 0; k < f.count; ++k) {
    const ContactForces& c = f.contacts[k];
    s.N += c.normal_force;
    s.p_max = std::max(s.p_max, c.max_pressure);
    s.area += c.area;
    s.y_rail += c.normal_force * c.point.y_rail;
    s.y_wheel += c.normal_force * c.point.y_wheel;
  }
  if (s.N > 0.0) {
    s.y_rail /= s.N;
    s.y_wheel /= s.N;
  }
  return s;
}

TEST(KikPiotrowski, CentredManchesterCaseAgainstContactAndTheExactSolution) {
  // CONTACT (data/contact/manchester_a22/contact_a22_left.csv, case 1) and [Shackleton & Iwnicki
  // 2008]: FN 9997 N, p_max 338.3 MPa, 1291 elements of 0.2 × 0.2 mm = 51.64 mm², one patch with
  // its reference point 8.66 mm from the rail profile's origin (|YCP(R)|). Tolerances: the load
  // is prescribed (0.5 %: the 1.7° contact angle and the creep forces' vertical parts); area and
  // peak pressure 15 %, the method's bias on a Hertzian circle at ε = 0.55 (+10 % area, −9 %
  // peak, EllipticHertzContacts…) and the non-elliptic shape's own error on top; the resultant's
  // position 0.5 mm (CONTACT's reference point is its patch's centre, not the load's).
  const auto g = ManchesterSimpack();
  ASSERT_TRUE(g.ok());
  std::array<WheelForces, 2> kp, hz;
  ContactSearchWorkspace ws1, ws2;
  SolveLoadedContact(g, ManchesterParameters(NormalModel::kKikPiotrowski), 0.0, 0.0, 10e3, 2.0, &ws1, &kp);
  SolveLoadedContact(g, ManchesterParameters(NormalModel::kHertz), 0.0, 0.0, 10e3, 2.0, &ws2, &hz);
  const WheelSummary k = Summarise(kp[0]), h = Summarise(hz[0]);
  std::printf("centred A-2.2, left wheel   patches  N [N]   p_max [MPa]  area [mm2]  |y_rail| [mm]  |y_wheel| [mm]\n");
  std::printf("  CONTACT                    1       9997    338.3        51.64       8.66 (ref.)    1.87 (ref.)\n");
  std::printf("  Kik-Piotrowski             %d    %8.1f  %7.1f      %7.2f     %7.3f        %7.3f\n", k.count, k.N,
              k.p_max * 1e-6, k.area * 1e6, std::abs(k.y_rail) * 1e3, std::abs(k.y_wheel) * 1e3);
  std::printf("  Hertz                      %d    %8.1f  %7.1f      %7.2f     %7.3f        %7.3f\n", h.count, h.N,
              h.p_max * 1e-6, h.area * 1e6, std::abs(h.y_rail) * 1e3, std::abs(h.y_wheel) * 1e3);
  EXPECT_NEAR(k.N, 9997.0, 5e-3 * 9997.0 * test::TolScale());
  constexpr double kMethod = 0.15, kPosition = 0.5e-3;
  EXPECT_NEAR(k.p_max / 338.3e6, 1.0, kMethod * test::TolScale());
  EXPECT_NEAR(k.area / 51.64e-6, 1.0, kMethod * test::TolScale());
  EXPECT_NEAR(std::abs(k.y_rail), 8.66e-3, kPosition * test::TolScale());
}

/* CONTACT's rows: y_ws, patch peak pressure, area, FN, rail and wheel y. */
struct ContactRow {
  double y_ws{0.0}, p_max{0.0}, area{0.0}, fn{0.0}, y_rail{0.0}, y_wheel{0.0};
};
std::vector<ContactRow> ReadContactRows(const std::string& path) {
  std::vector<ContactRow> rows;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("case", 0) == 0) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() < 13 || v[3] != 1.0) continue;  // first patch of each case
    rows.push_back({v[1] * 1e-3, v[9] * 1e6, v[11] * 1e-6, v[8], v[4] * 1e-3, v[6] * 1e-3});
  }
  return rows;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(KikPiotrowski, ManchesterSweepAgainstContact) {
  // The 21 steps of for both wheels. CONTACT's y_ws points to the right (its right wheel
  // reaches the flange at 6.5 mm): Ferro's y = −y_ws, yaw = −yaw_ws. Every row prints KP and Hertz
  // beside CONTACT. Asserted, per group, the median relative difference to CONTACT: on the left
  // wheel's 21 tread contacts (nearly Hertzian; Ferro's Hertz is within 0.1 % of CONTACT there)
  // |Δ| within 15 % for p_max and area, KP's ε bias of the centred case; on the right wheel's 8
  // flange contacts (6.5 … 10 mm, a/b ≈ 20) KP misses: its peak is 27 % low and its area 32 %
  // high, the method's aspect bias measured on Hertz's own ellipse of that shape (−28 %, +30 %,
  // ElongatedFlangeLikeEllipse…): asserted as that band, −35 … −20 % and +20 … +40 %, so that
  // a change shows. The resultants' rail positions within 0.5 mm of CONTACT's reference points.
  const std::string dir = std::string(FERRO_SOURCE_DIR) + "/data/contact/manchester_a22/";
  const auto left = ReadContactRows(dir + "contact_a22_left.csv");
  const auto right = ReadContactRows(dir + "contact_a22_right.csv");
  ASSERT_EQ(left.size(), 21u);
  ASSERT_EQ(right.size(), 21u);
  const auto g = ManchesterSimpack();
  ContactSearchWorkspace ws_kp, ws_hz;
  std::vector<double> tread_p, tread_area, tread_y, flange_p, flange_area, flange_y, tread_p_hz, flange_p_hz;
  std::vector<double> flange_p_signed, flange_area_signed;
  std::printf(
      " y_ws  wheel | CONTACT p_max area  |y_rail| | KP p_max  area  |y_rail|   N  (n) | Hertz p_max  area (n)\n");
  for (size_t k = 0; k < left.size(); ++k) {
    const double y = -left[k].y_ws, yaw = -1.2e-3 * static_cast<double>(k);
    std::array<WheelForces, 2> kp, hz;
    SolveLoadedContact(g, ManchesterParameters(NormalModel::kKikPiotrowski), y, yaw, 10e3, 2.0, &ws_kp, &kp);
    SolveLoadedContact(g, ManchesterParameters(NormalModel::kHertz), y, yaw, 10e3, 2.0, &ws_hz, &hz);
    for (int w = 0; w < 2; ++w) {
      const ContactRow& c = w == 0 ? left[k] : right[k];
      const WheelSummary a = Summarise(kp[w]), b = Summarise(hz[w]);
      std::printf("%5.1f %5s | %7.1f %6.2f %7.2f | %7.1f %6.2f %7.2f %6.0f (%d) | %7.1f %6.2f (%d)\n", c.y_ws * 1e3,
                  w == 0 ? "left" : "right", c.p_max * 1e-6, c.area * 1e6, std::abs(c.y_rail) * 1e3, a.p_max * 1e-6,
                  a.area * 1e6, std::abs(a.y_rail) * 1e3, a.N, a.count, b.p_max * 1e-6, b.area * 1e6, b.count);
      const bool tread = w == 0, flange = w == 1 && c.y_ws > 6.25e-3;
      if (!tread && !flange) continue;
      (tread ? tread_p : flange_p).push_back(std::abs(a.p_max / c.p_max - 1.0));
      (tread ? tread_p_hz : flange_p_hz).push_back(std::abs(b.p_max / c.p_max - 1.0));
      (tread ? tread_area : flange_area).push_back(std::abs(a.area / c.area - 1.0));
      (tread ? tread_y : flange_y).push_back(std::abs(std::abs(a.y_rail) - std::abs(c.y_rail)));
      if (flange) {
        flange_p_signed.push_back(a.p_max / c.p_max - 1.0);
        flange_area_signed.push_back(a.area / c.area - 1.0);
      }
    }
  }
  std::printf(
      "median |difference| to CONTACT, tread (left, %zu): KP p_max %.1f %%, area %.1f %%, y_rail %.3f mm; "
      "Hertz p_max %.1f %%\n",
      tread_p.size(), 100 * Median(tread_p), 100 * Median(tread_area), 1e3 * Median(tread_y), 100 * Median(tread_p_hz));
  std::printf(
      "median |difference| to CONTACT, flange (right, %zu): KP p_max %.1f %%, area %.1f %%, y_rail %.3f mm; "
      "Hertz p_max %.1f %%\n",
      flange_p.size(), 100 * Median(flange_p), 100 * Median(flange_area), 1e3 * Median(flange_y),
      100 * Median(flange_p_hz));
  ASSERT_EQ(flange_p.size(), 8u);
  constexpr double kTread = 0.15, kFlangeBand = 0.075, kPosition = 0.5e-3;
  EXPECT_LT(Median(tread_p), kTread * test::TolScale());
  EXPECT_LT(Median(tread_area), kTread * test::TolScale());
  EXPECT_LT(Median(tread_y), kPosition * test::TolScale());
  EXPECT_NEAR(Median(flange_p_signed), -0.275, kFlangeBand * test::TolScale());
  EXPECT_NEAR(Median(flange_area_signed), 0.30, 2.0 * kFlangeBand * test::TolScale());
  EXPECT_LT(Median(flange_y), kPosition * test::TolScale());
}

/* The front right wheel of Manchester vehicle 1 on the FE track (R 300 m curve, 80 km/h,
   examples/realistic-track/manchester-vehicle1.yaml with normal_model kik_piotrowski) at
   t = 0.5512 s, its pose and rail exactly as the coupled run had them: S1002 on 60E1 1:40 near
   y = 1 mm, two tread contacts in one flat valley, the second born inside the first's region
   (0.13 µm of its own depth, 35 µm shared). Its patch's connected part jumped as a saddle of the
   gap a fraction of a micrometre away crossed εδ, which stopped the track's iterations. */
struct FlatValleyState {
  WheelsetTrackGeometry geometry;
  WheelsetState wheelset;
  RailState rail;
};

Eigen::Isometry3d Pose(const std::array<double, 9>& R, const Vec3& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data());
  X.translation() = t;
  return X;
}

FlatValleyState FlatTreadValley() {
  const std::string dir = std::string(FERRO_SOURCE_DIR) + "/data/profiles/";
  Diagnostics d;
  ProfileReadOptions wheel_options, rail_options;
  rail_options.kind = ProfileKind::kRail;
  const auto w = ReadProfileFile(dir + "S1002.csv", wheel_options, &d);
  const auto r = ReadProfileFile(dir + "60E1.csv", rail_options, &d);
  FlatValleyState out;
  if (!w || !r) return out;
  WheelsetTrackSetup s;
  s.wheel = {*w, *w};
  s.rail = {*r, *r};
  s.rail_inclination = std::atan(1.0 / 40.0);
  s.nominal_radius = {0.46, 0.46};
  out.geometry = WheelsetTrackGeometry::Build(s, &d);
  out.wheelset.X_TS =
      Pose({0.99999999459188216, -0.00010400109177359566, -9.2694335309007473e-08, 0.00010400113308199899,
            0.99999959740002586, 0.00089128197030912499, 0.0, -0.00089128197512928294, 0.9999996028081416},
           Vec3(0.0, 0.00098113124897109276, 0.45830312543234403));
  out.wheelset.v_TS = Vec3(22.222255249421284, 0.0062399489953916584, 0.018773334264167371);
  out.wheelset.w_TS = Vec3(-0.013897452424418115, 48.312459226885423, -0.042634505991645054);
  out.rail.X_TR = Pose(
      {0.99999908810313987, 0.00068319691154117475, -0.0011649183958088768, -0.0006832043392122673, 0.9999997665980187,
       -5.9782030557950662e-06, 0.0011649140396247511, 6.7740749071217464e-06, 0.99999932146446591},
      Vec3(-9.9438940164928527e-05, -0.75297820472416632, -0.00087166592070582873));
  out.rail.v_TR = Vec3(0.0015701323140423946, 0.00037321932387963247, 1.0643881190643182e-05);
  out.rail.w_TR = Vec3(0.00072157192178131421, 0.020666798344320204, -0.0057265540135628713);
  return out;
}

TEST(KikPiotrowski, PatchIsContinuousInTheRailWithinACoupledStep) {
  // As the track's iterations do (cosim/vehicle_side.cpp): one search, then the rail moved in
  // 2 nm steps over ±0.4 µm vertically and the forces re-evaluated at the moved points. The
  // wheel load is smooth (its second difference ~1e-2 N, at a slope of 3e9 N/m) where the
  // patch keeps the range sampled at the first evaluation; walking afresh each time (the
  // connected part around the point) jumps by 140 N here. Tolerance 1 N: a hundred times the
  // smooth function's second difference, a hundredth of the jump.
  const FlatValleyState st = FlatTreadValley();
  ASSERT_TRUE(st.geometry.ok());
  ContactModelParameters p;
  p.normal_model = NormalModel::kKikPiotrowski;
  p.wheel_material = p.rail_material = {2.0992e11, 0.28};
  p.creep_model = CreepModel::kPolach;
  p.polach = {1.0, 1.0, 1.0, 0.0, true};
  ContactSearchWorkspace ws;
  ContactMemory memory;
  WheelForces searched;
  CalcWheelForces(st.geometry, p, Side::kRight, st.wheelset, st.rail, &ws, &memory, &searched);
  ASSERT_EQ(searched.count, 2);
  EXPECT_GT(searched.geometry.points[1].ridge_depth, 100.0 * searched.contacts[1].penetration);
  const auto largest_second_difference = [&](bool walk_afresh) {
    std::vector<double> fz;
    for (int i = -200; i <= 200; ++i) {
      RailState moved = st.rail;
      moved.X_TR.translation().z() += 2e-9 * i;
      WheelForces f;
      f.geometry = searched.geometry;
      if (walk_afresh)
        for (ContactPoint& c : f.geometry.points) c.gap_sampling = {};
      MoveContactsWithRail(st.rail.X_TR, moved.X_TR, &f.geometry);
      ContactMemory m = memory;
      CalcForcesAtContacts(st.geometry, p, Side::kRight, st.wheelset, moved, &m, &f);
      fz.push_back(f.f_T.z());
    }
    double worst = 0.0;
    for (size_t i = 1; i + 1 < fz.size(); ++i) worst = std::max(worst, std::abs(fz[i + 1] - 2.0 * fz[i] + fz[i - 1]));
    return worst;
  };
  const double kept = largest_second_difference(false), afresh = largest_second_difference(true);
  std::printf("largest second difference of Fz: kept range %.3g N, walked afresh %.3g N\n", kept, afresh);
  EXPECT_LT(kept, 1.0 * test::TolScale());
  EXPECT_GT(afresh, 50.0);  // the case does cross a saddle (else the test would prove nothing)
}

}  // namespace
}  // namespace ferro::contact
