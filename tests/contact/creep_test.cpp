// Creep laws: Kalker coefficients at the tabulated points [Kalker 1990, Table E.3] (the csv of
// the shared reference) and at ν = 0.30, derived by CONTACT's interpolation rule in ν [Vollebregt];
// Shen–Hedrick–Elkins and Polach against their formulas and limits; FASTSIM against Kalker linear
// at small creepage and against the exact theory's force–creepage points of CONTACT's `tractcurv`
// example (Polach's Eurosprinter case). References in docs/references.md.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/reference_data.h"

#include "../common/tolerance.h"
#include "contact/creep.h"

namespace ferro::contact {
namespace {

TEST(KalkerCoefficients, TabulatedPointsOfTheReferenceCsv) {
  const std::string file = ferro::test::ReferenceDir() + "/kalker_creep_coefficients.csv";
  std::ifstream in(file);
  FERRO_REQUIRE_REFERENCE_FILE(static_cast<bool>(in), file);
  std::string line;
  int rows = 0;
  // Tabulated points are reproduced; the csv prints b/a-rows as a/b to 6 digits (1.11111 for
  // 1/0.9), which moves the coefficient by up to ~1e-6 relative.
  constexpr double kExact = 1e-5;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'a') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 13u);
    const double nus[3] = {0.0, 0.25, 0.5};
    for (int k = 0; k < 3; ++k) {
      const KalkerCoefficients c = CalcKalkerCoefficients(v[0], nus[k]);
      EXPECT_NEAR(c.c11, v[1 + k], kExact * v[1 + k] * test::TolScale()) << v[0];
      EXPECT_NEAR(c.c22, v[4 + k], kExact * v[4 + k] * test::TolScale()) << v[0];
      EXPECT_NEAR(c.c23, v[7 + k], kExact * v[7 + k] * test::TolScale()) << v[0];
      EXPECT_NEAR(c.c33, v[10 + k], kExact * v[10 + k] * test::TolScale()) << v[0];
    }
    ++rows;
  }
  EXPECT_EQ(rows, 19);
}

TEST(KalkerCoefficients, DerivedNu030Values) {
  constexpr double kPrinted = 0.6e-3;  // printed to 3 decimals
  const struct {
    double g, c11, c22, c23;
  } cases[] = {{1.0, 4.300, 3.729, 1.500}, {0.5, 3.813, 3.036, 0.953}, {2.0, 5.275, 5.020, 2.682}};
  for (const auto& c : cases) {
    const KalkerCoefficients k = CalcKalkerCoefficients(c.g, 0.30);
    EXPECT_NEAR(k.c11, c.c11, kPrinted * test::TolScale());
    EXPECT_NEAR(k.c22, c.c22, kPrinted * test::TolScale());
    EXPECT_NEAR(k.c23, c.c23, kPrinted * test::TolScale());
  }
}

TEST(KalkerCoefficients, AsymptotesContinueTheTableContinuously) {
  constexpr double kJoin = 1e-6;  // relative, across the table end
  for (double nu : {0.0, 0.28, 0.5}) {
    for (double end : {0.1, 10.0}) {
      const KalkerCoefficients in = CalcKalkerCoefficients(end, nu),
                               out = CalcKalkerCoefficients(end * (end < 1 ? 1 - 1e-9 : 1 + 1e-9), nu);
      EXPECT_NEAR(out.c11, in.c11, kJoin * in.c11 * test::TolScale());
      EXPECT_NEAR(out.c22, in.c22, kJoin * in.c22 * test::TolScale());
      EXPECT_NEAR(out.c23, in.c23, kJoin * in.c23 * test::TolScale());
    }
  }
  // Slender along x (b/a → 0): C11, C22 grow like 1/(g ln(1/g)); from b/a = 0.1 to 0.05 about ×1.8.
  const KalkerCoefficients a = CalcKalkerCoefficients(10.0, 0.25), b = CalcKalkerCoefficients(20.0, 0.25);
  EXPECT_GT(b.c11 / a.c11, 1.6);
  EXPECT_LT(b.c11 / a.c11, 2.0);
  // Slender along y (a/b → 0): C11 → π²/(4(1 − ν)) (3.29 at ν = 0.25), the table gives 3.31 at 0.1.
  EXPECT_NEAR(CalcKalkerCoefficients(1e-4, 0.25).c11, 3.31, 0.02);
}

TEST(KalkerCoefficients, InterpolationIsMonotoneBetweenPoints) {
  const double lo = CalcKalkerCoefficients(0.5, 0.28).c11, mid = CalcKalkerCoefficients(0.55, 0.28).c11,
               hi = CalcKalkerCoefficients(0.6, 0.28).c11;
  EXPECT_LT(lo, mid);
  EXPECT_LT(mid, hi);
}

/* Polach's Eurosprinter case as in CONTACT's `tractcurv` example [Vollebregt]. */
CreepInput Eurosprinter(double xi) {
  CreepInput in;
  in.a = 6.304e-3;
  in.b = 12.61e-3;
  in.N = 106.7e3;
  in.G = 82e9;
  in.nu = 0.28;
  in.mu = 0.33;
  in.xi_x = xi;
  in.speed = 10.0;
  return in;
}

TEST(KalkerLinear, LongitudinalStiffnessMatchesContactsExactSolution) {
  // G a b C11(0.5, 0.28) = 2.43e7 N [Kalker 1990] vs CONTACT's exact 2.47e7 N (1.6 %, its mesh).
  const CreepForce f = CalcKalkerLinear(Eurosprinter(1e-5));
  EXPECT_NEAR(-f.fx / 1e-5, 2.47e7, 0.02 * 2.47e7 * test::TolScale());
}

TEST(ShenHedrickElkins, LinearAtSmallCreepageAndSaturatesAtMuN) {
  const CreepInput small = Eurosprinter(1e-7);
  const CreepForce lin = CalcKalkerLinear(small), she = CalcShenHedrickElkins(small);
  const double r = std::abs(lin.fx) / (small.mu * small.N);
  EXPECT_NEAR(she.fx, lin.fx, 0.5 * r * std::abs(lin.fx) * test::TolScale());  // relative error r/3
  const CreepInput big = Eurosprinter(0.05);
  EXPECT_NEAR(-CalcShenHedrickElkins(big).fx, big.mu * big.N, 1e-9 * big.N * test::TolScale());
  // At F_R = 1.5 μN: F′ = μN (1.5 − 0.75 + 0.125) = 0.875 μN.
  CreepInput mid = Eurosprinter(0.0);
  mid.xi_x = 1.5 * mid.mu * mid.N / std::abs(CalcKalkerLinear(Eurosprinter(1.0)).fx);
  EXPECT_NEAR(-CalcShenHedrickElkins(mid).fx, 0.875 * mid.mu * mid.N, 1e-9 * mid.N * test::TolScale());
}

TEST(Polach, LinearAtSmallCreepageSaturatesAndFalls) {
  PolachParameters p;
  p.k_a = 1.0;
  p.k_s = 1.0;
  p.B = 0.0;  // constant friction
  const CreepInput small = Eurosprinter(1e-8);
  const CreepForce lin = CalcKalkerLinear(small), pol = CalcPolach(small, p);
  EXPECT_NEAR(pol.fx, lin.fx, 1e-5 * std::abs(lin.fx) * test::TolScale());  // k_A = k_S = 1: Kalker slope
  const CreepInput big = Eurosprinter(10.0);
  EXPECT_NEAR(-CalcPolach(big, p).fx, big.mu * big.N, 2e-3 * big.mu * big.N * test::TolScale());
  // Falling friction: at large slip the force tends to A μ0 N.
  PolachParameters falling;
  falling.A = 0.4;
  falling.B = 0.6;
  const CreepInput slide = Eurosprinter(5.0);  // w = s V = 50 m/s
  EXPECT_NEAR(-CalcPolach(slide, falling).fx, 0.4 * slide.mu * slide.N, 0.01 * slide.mu * slide.N * test::TolScale());
  // Direction follows the creepage.
  CreepInput diag = Eurosprinter(1e-3);
  diag.xi_y = 1e-3;
  falling.spin = false;
  const CreepForce fd = CalcPolach(diag, falling);
  EXPECT_NEAR(fd.fx, fd.fy, 1e-12 * std::abs(fd.fx) * test::TolScale());
}

TEST(Fastsim, ReducesToKalkerLinearAtSmallCreepage) {
  FastsimParameters p;
  p.nx = 40;
  p.ny = 40;
  CreepInput in = Eurosprinter(1e-7);
  in.xi_y = 2e-7;
  in.phi = 1e-5;
  const CreepForce lin = CalcKalkerLinear(in), fs = CalcFastsim(in, p);
  // Midpoint-rule error of the strips, O(1/ny²)... measured 0.1 %; bound 0.5 %.
  constexpr double kGrid = 5e-3;
  EXPECT_NEAR(fs.fx, lin.fx, kGrid * std::abs(lin.fx) * test::TolScale());
  EXPECT_NEAR(fs.fy, lin.fy, kGrid * std::abs(lin.fy) * test::TolScale());
}

TEST(Fastsim, AgainstKalkerExactTheory) {
  // CONTACT's `tractcurv` (exact theory, Coulomb μ = 0.33): FX/(μFN) at five creepages.
  // FASTSIM's known model error in the transition region is several % (Kalker 1982); measured
  // here at most −5.4 % (at ξ = 0.0016), bound 7 %.
  const double xi[] = {0.0004, 0.0008, 0.0016, 0.0024, 0.0032};
  const double exact[] = {0.2588, 0.4742, 0.7831, 0.9467, 0.9976};
  constexpr double kModel = 0.07;
  FastsimParameters p;
  for (int i = 0; i < 5; ++i) {
    const CreepInput in = Eurosprinter(xi[i]);
    const double got = -CalcFastsim(in, p).fx / (in.mu * in.N);
    std::printf("xi = %.4f: FASTSIM %.4f exact %.4f\n", xi[i], got, exact[i]);
    EXPECT_NEAR(got, exact[i], kModel * exact[i] * test::TolScale()) << xi[i];
  }
  const CreepInput sat = Eurosprinter(0.1);
  EXPECT_NEAR(-CalcFastsim(sat, p).fx, sat.mu * sat.N, 0.01 * sat.mu * sat.N * test::TolScale());
}

}  // namespace
}  // namespace ferro::contact
