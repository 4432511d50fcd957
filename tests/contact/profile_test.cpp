// Profiles: the S1002 [EN 13715] and 60E1 [EN 13674-1] generators against spot values of the
// defining formulas and the public
// coordinate files, the readers' conventions (CSV, SIMPACK, EN 15302) and bad input.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "../common/reference_data.h"

#include "common/error.h"
#include "contact/profile.h"
#include "contact/profile_reader.h"
#include "contact/standard_profiles.h"
#include "../common/tolerance.h"

namespace ferro::contact {
namespace {

std::string Reference() { return ferro::test::ReferenceDir(); }
std::string Shipped() { return std::string(FERRO_SOURCE_DIR) + "/data/profiles"; }

/* Largest vertical distance from the points to the profile (by bisection on the spline). */
double MaxDeviation(const Profile& p, const ProfilePoints& pts, double y_lo, double y_hi) {
  double worst = 0.0;
  const int n = 4000;
  for (size_t i = 0; i < pts.y.size(); ++i) {
    if (pts.y[i] < y_lo || pts.y[i] > y_hi) continue;
    // Nearest point on the spline (dense search then local refine).
    double best = 1e9, sb = 0;
    for (int k = 0; k <= n; ++k) {
      const double s = p.length() * k / n;
      const auto q = p.Eval(s);
      const double d = std::hypot(q.y - pts.y[i], q.z - pts.z[i]);
      if (d < best) {
        best = d;
        sb = s;
      }
    }
    for (double h = p.length() / n; h > 1e-12; h *= 0.5) {
      for (double s : {sb - h, sb + h}) {
        const auto q = p.Eval(s);
        const double d = std::hypot(q.y - pts.y[i], q.z - pts.z[i]);
        if (d < best) {
          best = d;
          sb = s;
        }
      }
    }
    worst = std::max(worst, best);
  }
  return worst;
}

/* Shifts `pts` so that its top and its gauge point (14 mm below the top) coincide with p's. */
void AlignLikeGauge(const Profile& p, ProfilePoints* pts) {
  const Profile q = Profile::Build(*pts);
  const double dz = p.z_top() - q.z_top();
  const double dy =
      p.Eval(p.FirstCrossingOfHeight(p.z_top() - 0.014)).y - q.Eval(q.FirstCrossingOfHeight(q.z_top() - 0.014)).y;
  for (double& v : pts->y) v += dy;
  for (double& v : pts->z) v += dz;
}

TEST(S1002, SpotValuesOfTheDefiningFormulas) {
  // F(S) of the EN 13715 defining sections at nine points, evaluated independently and printed to
  // 1e-3 mm.
  constexpr double kPrinted = 0.6e-3;
  const double tol = kPrinted * test::TolScale();
  EXPECT_NEAR(S1002RadiusIncrementMm(-70), 9.519, tol);
  EXPECT_NEAR(S1002RadiusIncrementMm(-55), 28.000, tol);
  EXPECT_NEAR(S1002RadiusIncrementMm(-40), 16.291, tol);
  EXPECT_NEAR(S1002RadiusIncrementMm(-30), 3.922, tol);
  EXPECT_NEAR(S1002RadiusIncrementMm(-10), 0.523, tol);
  EXPECT_NEAR(S1002RadiusIncrementMm(0), 0.0, tol);
  EXPECT_NEAR(S1002RadiusIncrementMm(10), -0.208, tol);
  EXPECT_NEAR(S1002RadiusIncrementMm(30), -0.646, tol);
  EXPECT_NEAR(S1002RadiusIncrementMm(60), -2.636, tol);
}

TEST(S1002, BreakpointsAreContinuous) {
  constexpr double kJump = 1.3e-4;  // the printed coefficients jump by <= 1.2e-4 mm (at S = -35)
  for (double s : {32.15796, -26.0, -35.0, -38.426669071, -39.764473993, -49.662510381, -62.764705882})
    EXPECT_NEAR(S1002RadiusIncrementMm(s - 1e-9), S1002RadiusIncrementMm(s + 1e-9), kJump * test::TolScale()) << s;
}

/* The profile file at `file` read as `kind`; a test failure with the reader's messages if not. */
std::optional<ProfilePoints> ReadAs(const std::string& file, ProfileKind kind) {
  Diagnostics d;
  ProfileReadOptions o;
  o.kind = kind;
  std::optional<ProfilePoints> pts = ReadProfileFile(file, o, &d);
  EXPECT_TRUE(pts) << d.Format();
  return pts;
}

TEST(S1002, GeneratedMatchesManchesterSimpackFile) {
  const std::string file = Reference() + "/profiles/MBench_S1002_v3.prw";
  FERRO_REQUIRE_REFERENCE_FILE(std::filesystem::exists(file), file);
  std::optional<ProfilePoints> pts = ReadAs(file, ProfileKind::kWheel);
  ASSERT_TRUE(pts);
  const Profile p = Profile::Build(MakeS1002());
  // The file points lie on our spline within 1e-3 mm (formula vs file < 1e-4 mm, checked when the
  // data were collected; the rest is our spline's chord error at 0.25 mm sampling).
  constexpr double kTol = 1e-6;
  EXPECT_LT(MaxDeviation(p, *pts, -0.0699, 0.06), kTol * test::TolScale());
}

TEST(Rail60E1, GeneratedMatchesEn15302RailAt1in20) {
  const std::string file = Reference() + "/profiles/en15302/SUIC519A.dat";
  FERRO_REQUIRE_REFERENCE_FILE(std::filesystem::exists(file), file);
  std::optional<ProfilePoints> pts = ReadAs(file, ProfileKind::kRail);
  ASSERT_TRUE(pts);
  const Profile p = Profile::Build(InclineRail(Make60E1(), std::atan(1.0 / 20.0)));
  AlignLikeGauge(p, &*pts);
  // The file fits the arcs at 1:20 with rms 8.3e-3 mm, checked when the data were collected (its
  // origin is elsewhere: aligned here at the top and the gauge point).
  constexpr double kTol = 0.05e-3;
  EXPECT_LT(MaxDeviation(p, *pts, -0.030, 0.030), kTol * test::TolScale());
}

TEST(Rail60E1, ManchesterRailIsInclined1in40) {
  const std::string file = Reference() + "/profiles/MBench_UIC60_v3.prr";
  FERRO_REQUIRE_REFERENCE_FILE(std::filesystem::exists(file), file);
  std::optional<ProfilePoints> pts = ReadAs(file, ProfileKind::kRail);
  ASSERT_TRUE(pts);
  const Profile p40 = Profile::Build(InclineRail(Make60E1(), std::atan(1.0 / 40.0)));
  const Profile p20 = Profile::Build(InclineRail(Make60E1(), std::atan(1.0 / 20.0)));
  ProfilePoints a40 = *pts, a20 = *pts;
  AlignLikeGauge(p40, &a40);
  AlignLikeGauge(p20, &a20);
  constexpr double kTol = 0.05e-3;
  EXPECT_LT(MaxDeviation(p40, a40, -0.030, 0.030), kTol * test::TolScale());
  EXPECT_GT(MaxDeviation(p20, a20, -0.030, 0.030), 0.1e-3);  // the wrong inclination is seen
}

TEST(ShippedProfiles, AreReadableAndAgreeWithTheGenerators) {
  for (const char* name : {"S1002.csv", "60E1.csv"}) {
    const std::string file = Shipped() + "/" + name;
    Diagnostics d;
    ProfileReadOptions o;
    o.kind = std::string(name) == "60E1.csv" ? ProfileKind::kRail : ProfileKind::kWheel;
    auto pts = ReadProfileFile(file, o, &d);
    ASSERT_TRUE(pts) << d.Format();
    const Profile p = Profile::Build(o.kind == ProfileKind::kRail ? Make60E1() : MakeS1002());
    constexpr double kTol = 1e-6;  // written with 1e-6 mm digits
    EXPECT_LT(MaxDeviation(p, *pts, -1, 1), kTol * test::TolScale()) << name;
  }
}

TEST(ProfileSpline, CurvatureOfACircleIsExact) {
  // A rail-like cap of radius 300 mm sampled at 0.5 mm: curvature 1/0.3 to spline accuracy.
  ProfilePoints p;
  p.kind = ProfileKind::kRail;
  for (int k = -40; k <= 40; ++k) {
    const double t = k * 0.5e-3 / 0.3;
    p.y.push_back(0.3 * std::sin(t));
    p.z.push_back(0.3 * std::cos(t) - 0.3);
  }
  const Profile prof = Profile::Build(p);
  constexpr double kRel = 1e-4;  // O(h²) spline error away from the natural ends
  EXPECT_NEAR(prof.ConvexCurvature(0.5 * prof.length()), 1.0 / 0.3, kRel / 0.3 * test::TolScale());
}

TEST(ProfileSpline, SmoothingTamesTheCurvatureOfANoisyProfile) {
  // An R300 cap sampled every 0.2 mm with ±2 µm deterministic noise: the interpolating spline's
  // curvature is dominated by the noise; 2 mm Gaussian smoothing brings it back near 1/0.3.
  ProfilePoints p;
  p.kind = ProfileKind::kRail;
  for (int k = -100; k <= 100; ++k) {
    const double t = k * 0.2e-3 / 0.3, noise = 2e-6 * ((k * 7919) % 13 - 6) / 6.0;
    p.y.push_back(0.3 * std::sin(t));
    p.z.push_back(0.3 * std::cos(t) - 0.3 + noise);
  }
  const Profile raw = Profile::Build(p);
  ProfileOptions o;
  o.smoothing_length = 2e-3;
  const Profile smooth = Profile::Build(p, o);
  double worst_raw = 0, worst_smooth = 0;
  for (int k = 20; k <= 180; ++k) {
    const double f = k / 200.0;
    worst_raw = std::max(worst_raw, std::abs(raw.ConvexCurvature(f * raw.length()) - 1.0 / 0.3));
    worst_smooth = std::max(worst_smooth, std::abs(smooth.ConvexCurvature(f * smooth.length()) - 1.0 / 0.3));
  }
  EXPECT_GT(worst_raw, 10.0 / 0.3);  // noise: curvature errors of more than ten times the true value
  constexpr double kSmoothed = 0.1;  // relative; measured 0.075 (residual noise and the σ²/R bias)
  std::printf("curvature error: raw %.3g 1/m, smoothed %.3g 1/m (true 3.33 1/m)\n", worst_raw, worst_smooth);
  EXPECT_LT(worst_smooth, kSmoothed / 0.3 * test::TolScale());
}

ProfilePoints Points(std::vector<double> y, std::vector<double> z) {
  ProfilePoints p;
  p.source = "bad.csv";
  p.y = y;
  p.z = z;
  for (size_t i = 0; i < y.size(); ++i) p.line.push_back(static_cast<int>(i) + 2);
  return p;
}

TEST(ProfileValidation, TooFewPoints) {
  Diagnostics d;
  EXPECT_FALSE(ValidateProfilePoints(Points({0, 1e-3, 2e-3}, {0, 0, 0}), &d));
  EXPECT_NE(d.Format().find("too few points; expected at least 5, got 3"), std::string::npos) << d.Format();
}

TEST(ProfileValidation, DuplicatedPointCitesItsLine) {
  Diagnostics d;
  EXPECT_FALSE(ValidateProfilePoints(Points({0, 1e-3, 1e-3, 2e-3, 3e-3, 4e-3}, {0, 0, 0, 0, 0, 0}), &d));
  EXPECT_NE(d.Format().find("bad.csv:4: error: wheel profile: point 3 duplicates point 2"), std::string::npos)
      << d.Format();
}

TEST(ProfileValidation, UnsortedPoints) {
  Diagnostics d;
  EXPECT_FALSE(ValidateProfilePoints(Points({0, 1e-3, 3e-3, 1.5e-3, 4e-3, 5e-3}, {0, 0, 0, 0, 0, 0}), &d));
  EXPECT_NE(d.Format().find("bad.csv:5: error: wheel profile: points not sorted"), std::string::npos) << d.Format();
}

TEST(ProfileValidation, LoopIsRejected) {
  // A small loop with no backward step larger than the accepted overhang.
  Diagnostics d;
  EXPECT_FALSE(ValidateProfilePoints(
      Points({0, 1e-3, 2e-3, 1.8e-3, 1.7e-3, 2.2e-3, 3e-3}, {0, 0, 0, 1e-3, -1e-3, -1e-3, 0}), &d));
  EXPECT_NE(d.Format().find("crosses itself (a loop)"), std::string::npos) << d.Format();
}

TEST(ProfileValidation, LoopsAreFoundOnALongProfileAndTheFirstInFileOrderIsReported) {
  // 20 001 points 0.01 mm apart with the small loop above inserted before point k = 15 000
  // and/or k = 18 000 (the points after it shifted 3 mm on): the sweep over segments sorted by y
  // must find each loop and report the first in the file's order. Loop point a (0-based) is the
  // first inserted; segment a–a+1 crosses segment a+2–a+3 (1-based: a+1–a+2 and a+3–a+4).
  const auto profile = [](bool early, bool late) {
    std::vector<double> y, z;
    double shift = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      if ((early && k == 15000) || (late && k == 18000)) {
        const double y0 = 1e-5 * k + shift;
        for (double dy : {1e-3, 2e-3, 1.8e-3, 1.7e-3, 2.2e-3}) y.push_back(y0 + dy);
        for (double dz : {0.0, 0.0, 1e-3, -1e-3, -1e-3}) z.push_back(dz);
        shift += 3e-3;
      }
      y.push_back(1e-5 * k + shift);
      z.push_back(0.0);
    }
    return Points(y, z);
  };
  Diagnostics both;
  EXPECT_FALSE(ValidateProfilePoints(profile(true, true), &both));
  EXPECT_NE(both.Format().find("crosses itself (a loop): segment 15001–15002 crosses segment 15003–15004"),
            std::string::npos)
      << both.Format();
  Diagnostics late_only;
  EXPECT_FALSE(ValidateProfilePoints(profile(false, true), &late_only));
  EXPECT_NE(late_only.Format().find("crosses itself (a loop): segment 18001–18002 crosses segment 18003–18004"),
            std::string::npos)
      << late_only.Format();
  Diagnostics none;
  EXPECT_TRUE(ValidateProfilePoints(profile(false, false), &none)) << none.Format();
}

TEST(ProfileValidation, MillimetresReadAsMetresAreRejected) {
  // A 4 mm wide strip read in metres: 4 m along the points, beyond any cross-section.
  Diagnostics d;
  EXPECT_FALSE(ValidateProfilePoints(Points({0, 1, 2, 3, 4}, {0, 0, 0, 0, 0}), &d));
  EXPECT_NE(d.Format().find("bad.csv:2: error: wheel profile: the points span 4 m along the profile; expected a "
                            "wheel or rail cross-section at most 1 m long"),
            std::string::npos)
      << d.Format();
}

TEST(ProfileValidation, LongPointSetIsRejectedBeforeTheSplineSamplesIt) {
  // Found by fuzz/profile_fuzzer (fuzz/corpus/profile/finding-*): a SIMPACK file with
  // units.len.f = 1e-300 gave points 1e300 m apart, and Profile::Build's sampling count
  // length / 1e-5 overflowed int (undefined behaviour; a length of metres merely hangs it).
  Diagnostics d;
  ProfileReadOptions o;
  o.format = ProfileFormat::kSimpack;
  std::string text = "units.len.f = 1e-300\npoint.begin\n";
  for (int i = 0; i <= 10; ++i) text += std::to_string(i) + " 0." + std::to_string(i) + "\n";
  text += "point.end\n";
  const auto points = ParseProfileText(text, "a.prw", o, &d);
  ASSERT_TRUE(points) << d.Format();
  EXPECT_THROW(Profile::Build(*points), InputError);
  // Zigzag in z inside a small box: a long chord sum without a self-crossing.
  std::vector<double> y, z;
  for (int i = 0; i < 2000; ++i) {
    y.push_back(i * 1e-4);
    z.push_back(i % 2 == 0 ? 0.0 : 0.05);
  }
  EXPECT_THROW(Profile::Build(Points(y, z)), InputError);
}

TEST(ProfileValidation, BuildThrowsWithTheMessage) {
  EXPECT_THROW(Profile::Build(Points({0, 1e-3}, {0, 0})), InputError);
}

TEST(ProfileReader, CsvHeaderGivesTheUnit) {
  Diagnostics d;
  ProfileReadOptions o;
  auto mm = ParseProfileText("y_mm,z_mm\n-1,0\n0,0\n1,0\n2,0\n3,0\n", "a.csv", o, &d);
  ASSERT_TRUE(mm);
  EXPECT_DOUBLE_EQ(mm->y[0], -1e-3);
  auto m = ParseProfileText("y_m,z_m\n-1,0\n0,0\n1,0\n2,0\n3,0\n", "a.csv", o, &d);
  ASSERT_TRUE(m);
  EXPECT_DOUBLE_EQ(m->y[0], -1.0);
  auto bad = ParseProfileText("y_mm,z_mm\n-1,0\n0,zero\n", "a.csv", o, &d);
  EXPECT_FALSE(bad);
  EXPECT_NE(d.Format().find("a.csv:3:1: error: profile: expected two numbers y z, got '0,zero'"), std::string::npos)
      << d.Format();
}

TEST(ProfileReader, AByteOrderMarkIsSkippedInEveryFormat) {
  // Spreadsheets and some exporters start UTF-8 files with EF BB BF: read as without it, as the
  // CSV tables of schema/csv_table.h are.
  const std::string bom = "\xEF\xBB\xBF";
  ProfileReadOptions o;
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"a.csv", "# comment\ny_mm,z_mm\n-1,0\n0,0\n1,0\n2,0\n3,0\n"}, {"a.dat", "-1 0\n0 0\n1 0\n2 0\n3 0\n"}}) {
    Diagnostics plain_d, bom_d;
    const auto plain = ParseProfileText(text, name, o, &plain_d);
    const auto with_bom = ParseProfileText(bom + text, name, o, &bom_d);
    ASSERT_TRUE(plain) << name << ": " << plain_d.Format();
    ASSERT_TRUE(with_bom) << name << ": " << bom_d.Format();
    EXPECT_EQ(with_bom->y, plain->y) << name;
    EXPECT_EQ(with_bom->z, plain->z) << name;
    EXPECT_EQ(with_bom->line, plain->line) << name;  // the lines are still the file's
  }
}

TEST(ProfileReader, FieldSideFirstIsReversedAndMirrorApplies) {
  Diagnostics d;
  ProfileReadOptions o;
  auto p = ParseProfileText("3 0\n2 0\n1 0\n0 0\n-1 0\n", "a.dat", o, &d);
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->y.front(), -1e-3);
  EXPECT_EQ(p->line.front(), 5);
  o.mirror_y = true;
  auto q = ParseProfileText("3 0\n2 0\n1 0\n0 0\n-1 0\n", "a.dat", o, &d);
  ASSERT_TRUE(q);
  EXPECT_DOUBLE_EQ(q->y.front(), -3e-3);
}

TEST(ProfileReader, SimpackConventionsGiveTheEn15302Frame) {
  // The Manchester S1002 (.prw: mirror.y = 1, inversion = 1, z down) and the EN 15302 wheel A
  // (.dat: z up) share the flange: both start at the flange back y = -70 mm, z = -9.519 mm.
  const std::string prw = Reference() + "/profiles/MBench_S1002_v3.prw";
  const std::string dat = Reference() + "/profiles/en15302/RUIC519A.dat";
  FERRO_REQUIRE_REFERENCE_FILE(std::filesystem::exists(prw) && std::filesystem::exists(dat), prw + " or " + dat);
  Diagnostics d;
  ProfileReadOptions o;
  auto a = ReadProfileFile(prw, o, &d);
  auto b = ReadProfileFile(dat, o, &d);
  ASSERT_TRUE(a && b) << d.Format();
  constexpr double kPrinted = 0.01e-3;
  EXPECT_NEAR(b->y.front(), -0.070, kPrinted * test::TolScale());
  EXPECT_NEAR(b->z.front(), -9.519e-3, kPrinted * test::TolScale());
  const Profile pa = Profile::Build(*a);
  EXPECT_NEAR(pa.y_min(), -0.0696, 0.5e-3);  // the file's first point is commented out
  double z_min = 0;
  for (double z : a->z) z_min = std::min(z_min, z);
  EXPECT_NEAR(z_min, -0.028, 0.01e-3 + kPrinted * test::TolScale());  // flange tip 28 mm below
}

TEST(ProfileReader, MissingFileIsReportedAtTheReference) {
  Diagnostics d;
  ProfileReadOptions o;
  o.referenced_from = {"case.yaml", 7, 9};
  EXPECT_FALSE(ReadProfileFile("/no/such/file.csv", o, &d));
  EXPECT_NE(d.Format().find("case.yaml:7:9: error: profile: cannot read the profile file"), std::string::npos);
}

}  // namespace
}  // namespace ferro::contact
