#include "contact/creep.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ferro::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

/* Kalker 1990, Table E.3 (via CONTACT m_hertz.f90, Apache-2.0; C33 from the second public
   transcription), as in tests/data/reference/kalker_creep_coefficients.csv. Rows: a/b = 0.1 …
   1.0, then b/a = 0.9 … 0.1; columns ν = 0, 0.25, 0.5. */
constexpr int kRows = 19;
constexpr double kAoverB[kRows] = {0.1,       0.2,  0.3,       0.4,       0.5, 0.6, 0.7,       0.8, 0.9, 1.0,
                                   1.0 / 0.9, 1.25, 1.0 / 0.7, 1.0 / 0.6, 2.0, 2.5, 1.0 / 0.3, 5.0, 10.0};
constexpr double kC11[kRows][3] = {{2.51, 3.31, 4.85}, {2.59, 3.37, 4.81}, {2.68, 3.44, 4.8},  {2.78, 3.53, 4.82},
                                   {2.88, 3.62, 4.83}, {2.98, 3.72, 4.91}, {3.09, 3.81, 4.97}, {3.19, 3.91, 5.05},
                                   {3.29, 4.01, 5.12}, {3.4, 4.12, 5.2},   {3.51, 4.22, 5.3},  {3.65, 4.36, 5.42},
                                   {3.82, 4.54, 5.58}, {4.06, 4.78, 5.8},  {4.37, 5.1, 6.11},  {4.84, 5.57, 6.57},
                                   {5.57, 6.34, 7.34}, {6.96, 7.78, 8.82}, {10.7, 11.7, 12.9}};
constexpr double kC22[kRows][3] = {{2.51, 2.52, 2.53}, {2.59, 2.63, 2.66}, {2.68, 2.75, 2.81}, {2.78, 2.88, 2.98},
                                   {2.88, 3.01, 3.14}, {2.98, 3.14, 3.31}, {3.09, 3.28, 3.48}, {3.19, 3.41, 3.65},
                                   {3.29, 3.54, 3.82}, {3.4, 3.67, 3.98},  {3.51, 3.81, 4.16}, {3.65, 3.99, 4.39},
                                   {3.82, 4.21, 4.67}, {4.06, 4.5, 5.04},  {4.37, 4.9, 5.56},  {4.84, 5.48, 6.31},
                                   {5.57, 6.4, 7.51},  {6.96, 8.14, 9.79}, {10.7, 12.8, 16.0}};
constexpr double kC23[kRows][3] = {
    {0.334, 0.473, 0.731}, {0.483, 0.603, 0.809}, {0.607, 0.715, 0.889}, {0.72, 0.823, 0.977}, {0.827, 0.929, 1.07},
    {0.93, 1.03, 1.18},    {1.03, 1.14, 1.29},    {1.13, 1.25, 1.4},     {1.23, 1.36, 1.51},   {1.33, 1.47, 1.63},
    {1.44, 1.57, 1.77},    {1.58, 1.75, 1.94},    {1.76, 1.95, 2.18},    {2.01, 2.23, 2.5},    {2.35, 2.62, 2.96},
    {2.88, 3.24, 3.7},     {3.79, 4.32, 5.01},    {5.72, 6.63, 7.89},    {12.2, 14.6, 18.0}};
constexpr double kC33[kRows][3] = {
    {6.42, 8.28, 11.7},    {3.46, 4.27, 5.66},    {2.49, 2.96, 3.72},    {2.02, 2.32, 2.77},   {1.74, 1.93, 2.22},
    {1.56, 1.68, 1.86},    {1.43, 1.5, 1.6},      {1.34, 1.37, 1.42},    {1.27, 1.27, 1.27},   {1.21, 1.19, 1.16},
    {1.16, 1.11, 1.06},    {1.1, 1.04, 0.954},    {1.05, 0.965, 0.852},  {1.01, 0.892, 0.751}, {0.958, 0.819, 0.65},
    {0.912, 0.747, 0.549}, {0.868, 0.674, 0.446}, {0.828, 0.601, 0.341}, {0.795, 0.526, 0.228}};

/* Interpolates one coefficient table. */
double Interpolate(const double (&table)[kRows][3], double g, double nu) {
  g = std::clamp(g, kAoverB[0], kAoverB[kRows - 1]);
  int i = 0;
  while (i + 2 < kRows && kAoverB[i + 1] < g) ++i;
  // Parameter: a/b up to 1, b/a beyond (the table is uniform in each).
  const auto par = [](double v) { return v <= 1.0 ? v : 2.0 - 1.0 / v; };
  const double t = (par(g) - par(kAoverB[i])) / (par(kAoverB[i + 1]) - par(kAoverB[i]));
  double inv[3];
  for (int k = 0; k < 3; ++k) inv[k] = 1.0 / (table[i][k] + t * (table[i + 1][k] - table[i][k]));
  // Quadratic Lagrange in ν of 1/C through 0, 0.25, 0.5.
  const double l0 = (nu - 0.25) * (nu - 0.5) / 0.125, l1 = nu * (nu - 0.5) / -0.0625, l2 = nu * (nu - 0.25) / 0.125;
  return 1.0 / (l0 * inv[0] + l1 * inv[1] + l2 * inv[2]);
}

void CheckInput(const CreepInput& in) {
  FERRO_THROW_UNLESS(in.a > 0.0 && in.b > 0.0 && in.G > 0.0 && in.N >= 0.0 && in.mu >= 0.0,
                     "creep input: expected a, b, G > 0 and N, mu >= 0");
}

/* Kalker's asymptotes (as used by CONTACT [Vollebregt], docs/references.md): slender ellipses along y
   (a/b = g → 0) and along x (b/a = g → 0). C33 has no asymptote there: 1/g and constant. */
KalkerCoefficients AsymptoteSmallAoverB(double g, double nu) {
  return {kPi * kPi / (4.0 * (1.0 - nu)), kPi * kPi / 4.0,
          kPi * std::sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (std::log(16.0 / g) - 5.0)), 1.0 / g};
}
KalkerCoefficients AsymptoteSmallBoverA(double g, double nu) {
  const double L = std::log(16.0 / (g * g)), c = 3.0 - std::log(4.0);
  return {2.0 * kPi / ((L - 2.0 * nu) * g) * (1.0 + c / (L - 2.0 * nu)),
          2.0 * kPi / g * (1.0 + (1.0 - nu) * c / ((1.0 - nu) * L + 2.0 * nu)) / ((1.0 - nu) * L + 2.0 * nu),
          2.0 * kPi / (3.0 * std::pow(g, 1.5) * ((1.0 - nu) * L - 2.0 + 4.0 * nu)), 1.0};
}

KalkerCoefficients TableValue(double a_over_b, double nu) {
  return {Interpolate(kC11, a_over_b, nu), Interpolate(kC22, a_over_b, nu), Interpolate(kC23, a_over_b, nu),
          Interpolate(kC33, a_over_b, nu)};
}

}  // namespace

KalkerCoefficients CalcKalkerCoefficients(double a_over_b, double nu) {
  FERRO_THROW_UNLESS(a_over_b > 0.0 && nu >= 0.0 && nu <= 0.5, "Kalker coefficients: expected a/b > 0, 0 <= nu <= 0.5");
  const double lo = kAoverB[0], hi = kAoverB[kRows - 1];
  if (a_over_b >= lo && a_over_b <= hi) return TableValue(a_over_b, nu);
  // Beyond the table: the asymptote's shape, scaled to meet the table at its end (continuous).
  const bool small = a_over_b < lo;
  const KalkerCoefficients end = TableValue(small ? lo : hi, nu);
  const KalkerCoefficients a0 = small ? AsymptoteSmallAoverB(lo, nu) : AsymptoteSmallBoverA(1.0 / hi, nu);
  const KalkerCoefficients a1 = small ? AsymptoteSmallAoverB(a_over_b, nu) : AsymptoteSmallBoverA(1.0 / a_over_b, nu);
  return {end.c11 * a1.c11 / a0.c11, end.c22 * a1.c22 / a0.c22, end.c23 * a1.c23 / a0.c23, end.c33 * a1.c33 / a0.c33};
}

CreepForce CalcKalkerLinear(const CreepInput& in) {
  CheckInput(in);
  const KalkerCoefficients k = CalcKalkerCoefficients(in.a / in.b, in.nu);
  const double ab = in.a * in.b, c = std::sqrt(ab);
  CreepForce f;
  f.fx = -in.G * ab * k.c11 * in.xi_x;
  f.fy = -in.G * ab * (k.c22 * in.xi_y + c * k.c23 * in.phi);
  f.mz = -in.G * ab * c * (-k.c23 * in.xi_y + c * k.c33 * in.phi);
  return f;
}

CreepForce CalcShenHedrickElkins(const CreepInput& in) {
  CreepForce f = CalcKalkerLinear(in);
  const double fr = std::hypot(f.fx, f.fy), mun = in.mu * in.N;
  if (fr <= 0.0) return f;
  const double r = mun > 0.0 ? fr / mun : 1e300;
  const double fs = r <= 3.0 ? mun * (r - r * r / 3.0 + r * r * r / 27.0) : mun;
  const double eps = fs / fr;
  f.fx *= eps;
  f.fy *= eps;
  f.mz *= eps;
  return f;
}

CreepForce CalcPolach(const CreepInput& in, const PolachParameters& p) {
  CheckInput(in);
  CreepForce f;
  const KalkerCoefficients k = CalcKalkerCoefficients(in.a / in.b, in.nu);
  const double sx = in.xi_x, sy = in.xi_y, a = in.a, b = in.b, Q = in.N;
  const double s_yc = std::abs(sy + in.phi * a) > std::abs(sy) ? sy + in.phi * a : sy;
  const double s = std::hypot(sx, sy), s_c = std::hypot(sx, s_yc);
  if (Q <= 0.0 || in.mu <= 0.0) return f;
  const double mu = in.mu * ((1.0 - p.A) * std::exp(-p.B * s_c * in.speed) + p.A);
  if (s > 0.0) {
    const double C = 0.375 * (in.G / a) * std::hypot(k.c11 * sx / s, k.c22 * sy / s);
    const double eps = (2.0 / 3.0) * C * kPi * a * a * b * s / (Q * mu);
    const double F = (2.0 * Q * mu / kPi) * (p.k_a * eps / (1.0 + p.k_a * p.k_a * eps * eps) + std::atan(p.k_s * eps));
    f.fx = -F * sx / s;
    f.fy = -F * sy / s;
  }
  if (p.spin && s_c > 0.0 && in.phi != 0.0) {
    // Polach's spin part [Polach 1999] in its usually quoted form (not checked against the paper).
    const double g = 1.0 + 6.3 * (1.0 - std::exp(-a / b));
    const double eps_m = (8.0 / 3.0) * in.G * b * std::sqrt(a * b) / (Q * mu) * k.c23 * s_c / g;
    const double d = (eps_m * eps_m - 1.0) / (eps_m * eps_m + 1.0);
    const double K_m =
        std::abs(eps_m) * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0) - std::sqrt(std::pow(1.0 - d * d, 3)) / 3.0;
    f.fy += -(9.0 / 16.0) * a * mu * Q * K_m * g * in.phi / s_c;
  }
  return f;
}

namespace internal {

FastsimFlexibility CalcFastsimFlexibility(double a, double b, double G, double nu) {
  const KalkerCoefficients k = CalcKalkerCoefficients(a / b, nu);
  FastsimFlexibility f;
  f.L1 = 8.0 * a / (3.0 * k.c11 * G);
  f.L2 = 8.0 * a / (3.0 * k.c22 * G);
  f.L3 = kPi * a * std::sqrt(a / b) / (4.0 * k.c23 * G);
  return f;
}

}  // namespace internal

CreepForce CalcFastsim(const CreepInput& in, const FastsimParameters& p) {
  CheckInput(in);
  FERRO_THROW_UNLESS(p.nx >= 2 && p.ny >= 2, "FASTSIM: expected nx, ny >= 2");
  const double a = in.a, b = in.b;
  const internal::FastsimFlexibility flex = internal::CalcFastsimFlexibility(a, b, in.G, in.nu);
  const double dy = 2.0 * b / p.ny;
  // Parabolic pressure, scaled so that its sum over the grid's cells is exactly N (then the
  // saturated force never exceeds μN).
  double weight = 0.0;
  for (int j = 0; j < p.ny; ++j) {
    const double y = -b + (j + 0.5) * dy;
    const double aj = a * std::sqrt(std::max(0.0, 1.0 - (y / b) * (y / b)));
    const double dx = 2.0 * aj / p.nx;
    for (int i = 0; i < p.nx; ++i) {
      const double x = aj - (i + 0.5) * dx;
      weight += std::max(0.0, 1.0 - (x / a) * (x / a) - (y / b) * (y / b)) * dx * dy;
    }
  }
  const double p0 = weight > 0.0 ? in.N / weight : 0.0;
  CreepForce f;
  for (int j = 0; j < p.ny; ++j) {
    const double y = -b + (j + 0.5) * dy;
    const double aj = a * std::sqrt(std::max(0.0, 1.0 - (y / b) * (y / b)));
    // Cell centres from the leading edge x = aj towards the trailing edge.
    const auto pressure = [&](double x) { return p0 * std::max(0.0, 1.0 - (x / a) * (x / a) - (y / b) * (y / b)); };
    internal::AddFastsimStrip(y, aj, p.nx, dy, flex, in, pressure, &f);
  }
  return f;
}

CreepForce CalcCreepForce(CreepModel model, const CreepInput& in, const PolachParameters& polach,
                          const FastsimParameters& fastsim) {
  switch (model) {
    case CreepModel::kKalkerLinear: return CalcKalkerLinear(in);
    case CreepModel::kShenHedrickElkins: return CalcShenHedrickElkins(in);
    case CreepModel::kPolach: return CalcPolach(in, polach);
    default: return CalcFastsim(in, fastsim);
  }
}

const char* ToString(CreepModel model) {
  switch (model) {
    case CreepModel::kKalkerLinear: return "kalker_linear";
    case CreepModel::kShenHedrickElkins: return "shen_hedrick_elkins";
    case CreepModel::kPolach: return "polach";
    default: return "fastsim";
  }
}

}  // namespace ferro::contact
