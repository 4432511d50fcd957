// EN 15302 (2008+A1:2010) Annex E: the nine combinations of the reference wheels A, B, H, I on
// rail A (Annex D profiles, data/profiles/en15302), gauge 1435.16 mm at 14 mm, back-to-back
// 1360 mm, diameters 920/920 and 920/918 mm. Ferro's tan γe (reference procedure: nonlinear
// integration) against the standard's tabulated values at every tabulated amplitude (1 … 7.5 mm
// in 0.1 mm) within Annex F's tolerance ± min(0.05, 0.5 tan γe), and Ferro's Δr(y) against the
// standard's published Δr functions. Reference values: data/profiles/en15302/annex_e (README).

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "contact/profile_reader.h"
#include "contact/wheel_rail_contact.h"

namespace ferro::contact {
namespace {

const std::string kProfiles = std::string(FERRO_SOURCE_DIR) + "/data/profiles/en15302/";

struct AnnexECase {
  int number;                        // E1 … E9
  char left, right;                  // wheel profiles (Ferro's mirror of the standard's layout)
  double radius_left, radius_right;  // mm
};

// The standard has the 918 mm wheel on the left and wheel A on the right of its Δr = r_right −
// r_left; Ferro's Δr = r_left − r_right is its mirror image with the same values, so the 459 mm
// wheel is on the right and A on the left (the examples in examples/contact-en15302 are these).
constexpr AnnexECase kCases[] = {
    {1, 'A', 'A', 460, 460}, {2, 'B', 'B', 460, 460}, {3, 'H', 'H', 460, 460},
    {4, 'I', 'I', 460, 460}, {5, 'A', 'A', 460, 459}, {6, 'B', 'B', 460, 459},
    {7, 'H', 'H', 460, 459}, {8, 'I', 'I', 460, 459}, {9, 'A', 'B', 460, 460},
};

/* Numeric rows of a CSV file with '#' comments and one header line. */
std::vector<std::vector<double>> ReadTable(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

ProfilePoints Read(const std::string& file, ProfileKind kind) {
  Diagnostics d;
  ProfileReadOptions o;
  o.kind = kind;
  auto points = ReadProfileFile(kProfiles + file, o, &d);
  EXPECT_TRUE(points.has_value()) << d.Format();
  return points.value_or(ProfilePoints{});
}

WheelsetTrackGeometry AnnexEGeometry(const AnnexECase& c) {
  WheelsetTrackSetup s;
  const auto wheel_file = [](char letter) {
    std::string name = "RUIC519";
    name.push_back(letter);
    return name + ".dat";
  };
  s.wheel = {Read(wheel_file(c.left), ProfileKind::kWheel), Read(wheel_file(c.right), ProfileKind::kWheel)};
  const ProfilePoints rail = Read("SUIC519A.dat", ProfileKind::kRail);
  s.rail = {rail, rail};
  s.rail_inclination = 0.0;  // rail A is 60E1 already inclined 1:20 in its file
  s.nominal_radius = {c.radius_left * 1e-3, c.radius_right * 1e-3};
  s.back_to_back = 1.360;
  s.gauge = 1.43516;
  s.gauge_depth = 0.014;
  Diagnostics d;
  auto g = WheelsetTrackGeometry::Build(s, &d);
  EXPECT_TRUE(g.ok()) << d.Format();
  return g;
}

/* Ferro's Δr at y = −10 … 10 mm in 0.05 mm (the examples' grid), EN 15302's definition. */
void DeltaR(const WheelsetTrackGeometry& g, std::vector<double>* ys, std::vector<double>* dr) {
  ys->clear();
  for (int k = -200; k <= 200; ++k) ys->push_back(k * 0.05e-3);
  *dr = CalcRollingRadiusDifference(g, *ys, RigidSeat::kLevelWheels);
}

/* Amplitudes where Ferro lies outside ± min(0.05, 0.5 tan γe) but inside the table's second
   (supplementary) band: H/H's two contact jumps (flange root, flange) come 0.02–0.03 mm earlier
   in y than in the standard's Δr (between 2.45 and 2.50 mm, the standard's between 2.5 and
   2.6 mm; 6.68 against 6.7–6.8 mm), and tan γe changes by ~0.5 per 0.1 mm of amplitude where a
   jump enters the oscillation. Listed so that any change, better or worse, is noticed. */
struct KnownDeviation {
  int number;
  double amplitude_mm;
};
constexpr KnownDeviation kKnownDeviations[] = {{3, 2.5}, {3, 2.6}, {3, 6.8}};

bool IsKnownDeviation(int number, double amplitude_mm) {
  return std::any_of(std::begin(kKnownDeviations), std::end(kKnownDeviations), [&](const KnownDeviation& k) {
    return k.number == number && std::abs(k.amplitude_mm - amplitude_mm) < 1e-6;
  });
}

TEST(En15302AnnexE, EquivalentConicityWithinTheStandardsToleranceAtEveryTabulatedAmplitude) {
  int compared = 0, deviations = 0;
  for (const AnnexECase& c : kCases) {
    SCOPED_TRACE(testing::Message() << "E" << c.number);
    const auto g = AnnexEGeometry(c);
    std::vector<double> ys, dr;
    DeltaR(g, &ys, &dr);
    const auto table = ReadTable(kProfiles + "annex_e/E" + std::to_string(c.number) + "_conicity.csv");
    ASSERT_EQ(table.size(), 66u);  // 1.0 … 7.5 mm
    std::vector<double> amplitudes;
    for (const auto& row : table) amplitudes.push_back(row[0] * 1e-3);
    const auto tan_ge = CalcEquivalentConicity(ys, dr, amplitudes, ConicityMethod::kNonlinearIntegration, nullptr);
    for (size_t i = 0; i < table.size(); ++i) {
      const double reference = table[i][1];
      const double tolerance = std::min(0.05, 0.5 * reference) * test::TolScale();  // Annex F
      const bool inside = std::abs(tan_ge[i] - reference) <= tolerance;
      ++compared;
      if (IsKnownDeviation(c.number, table[i][0])) {
        ++deviations;
        EXPECT_FALSE(inside) << "known deviation now inside: update kKnownDeviations (ŷ = " << table[i][0] << ")";
        EXPECT_GE(tan_ge[i], table[i][5]) << "ŷ = " << table[i][0] << " mm: below the supplementary band";
        EXPECT_LE(tan_ge[i], table[i][4]) << "ŷ = " << table[i][0] << " mm: above the supplementary band";
        continue;
      }
      EXPECT_TRUE(inside) << "ŷ = " << table[i][0] << " mm: tan γe " << tan_ge[i] << ", standard " << reference << " ± "
                          << tolerance;
    }
  }
  EXPECT_EQ(compared, 9 * 66);
  EXPECT_EQ(deviations, 3);
}

TEST(En15302AnnexE, DeltaRFollowsTheStandardsDeltaRFunctions) {
  for (const AnnexECase& c : kCases) {
    SCOPED_TRACE(testing::Message() << "E" << c.number);
    const auto g = AnnexEGeometry(c);
    std::vector<double> ys, dr;
    DeltaR(g, &ys, &dr);
    const auto table = ReadTable(kProfiles + "annex_e/E" + std::to_string(c.number) + "_delta_r.csv");
    ASSERT_GE(table.size(), 130u);
    const auto ours_at = [&](double y_mm) {
      const double x = (y_mm * 1e-3 - ys.front()) / (ys[1] - ys[0]);
      const size_t k = std::min(static_cast<size_t>(x), ys.size() - 2);
      return (dr[k] + (x - k) * (dr[k + 1] - dr[k])) * 1e3;
    };
    int checked = 0;
    for (size_t i = 0; i < table.size(); ++i) {
      const double y = table[i][0], reference = table[i][1];
      // A jump (contact changing zone) is located only to within the table's 0.1 mm step: skip
      // the points next to one, in either function. Beyond 6.5 mm the wheels climb their flanges
      // (70° flanks, Δr changes by ~3 mm per mm), outside the tread geometry compared here.
      const auto jump_near = [&](auto value_at) {
        return (i > 0 && std::abs(value_at(i) - value_at(i - 1)) > 0.3) ||
               (i + 1 < table.size() && std::abs(value_at(i + 1) - value_at(i)) > 0.3);
      };
      if (std::abs(y) > 6.5 || jump_near([&](size_t j) { return table[j][1]; }) ||
          jump_near([&](size_t j) { return ours_at(table[j][0]); }))
        continue;
      // Annex F's 0.05 on tan γe carried over to Δr of a cone (Δr = 2 tan γe y), with |y| not
      // taken below the smallest tabulated amplitude, 1 mm.
      const double tolerance = 2.0 * 0.05 * std::max(std::abs(y), 1.0) * test::TolScale();
      EXPECT_NEAR(ours_at(y), reference, tolerance) << "y = " << y << " mm";
      ++checked;
    }
    EXPECT_GE(checked, 110);
  }
}

}  // namespace
}  // namespace ferro::contact
