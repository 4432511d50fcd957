#include "fem/beam_element.h"

#include <cmath>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::fem {
namespace {

/* T = diag(R_WLᵀ, R_WLᵀ, R_WLᵀ, R_WLᵀ) maps world element DOFs to local ones. */
Mat12 CalcTransformation(const Mat3& R_WL) {
  Mat12 T = Mat12::Zero();
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R_WL.transpose();
  return T;
}

/* Two-point bending block (deflection, rotation at each node) scaled into K at DOFs d[4]. */
void AddBending(double EI, double L, double sign, const int d[4], Mat12* K) {
  const double k1 = 12.0 * EI / (L * L * L);
  const double k2 = 6.0 * EI / (L * L) * sign;
  const double k3 = 4.0 * EI / L;
  const double k4 = 2.0 * EI / L;
  const double b[4][4] = {{k1, k2, -k1, k2}, {k2, k3, -k2, k4}, {-k1, -k2, k1, -k2}, {k2, k4, -k2, k3}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) (*K)(d[i], d[j]) += b[i][j];
}

void AddBendingMass(double m, double L, double sign, const int d[4], Mat12* M) {
  const double c = m / 420.0;
  const double s = sign;
  const double b[4][4] = {{156.0, 22.0 * L * s, 54.0, -13.0 * L * s},
                          {22.0 * L * s, 4.0 * L * L, 13.0 * L * s, -3.0 * L * L},
                          {54.0, 13.0 * L * s, 156.0, -22.0 * L * s},
                          {-13.0 * L * s, -3.0 * L * L, -22.0 * L * s, 4.0 * L * L}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) (*M)(d[i], d[j]) += c * b[i][j];
}

void AddBar(double k, int i, int j, Mat12* K) {
  (*K)(i, i) += k;
  (*K)(j, j) += k;
  (*K)(i, j) -= k;
  (*K)(j, i) -= k;
}

void AddBarMass(double m, int i, int j, Mat12* M) {
  (*M)(i, i) += m / 3.0;
  (*M)(j, j) += m / 3.0;
  (*M)(i, j) += m / 6.0;
  (*M)(j, i) += m / 6.0;
}

// Bending planes: Lx–Ly uses (v, θz) with θz = +dv/dx; Lx–Lz uses (w, θy) with θy = −dw/dx,
// hence the sign −1 on the coupling terms of the second plane.
constexpr int kPlaneXY[4] = {1, 5, 7, 11};
constexpr int kPlaneXZ[4] = {2, 4, 8, 10};

}  // namespace

Mat3 CalcBeamFrame(const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W) {
  const Vec3 axis = p2_W - p1_W;
  const double L = axis.norm();
  FERRO_THROW_UNLESS(L > 0.0, fmt::format("beam nodes coincide at ({}, {}, {})", p1_W.x(), p1_W.y(), p1_W.z()));
  const Vec3 Lx = axis / L;
  Vec3 Lz = z_ref_W - z_ref_W.dot(Lx) * Lx;
  const double nz = Lz.norm();
  FERRO_THROW_UNLESS(nz > 1e-8 * z_ref_W.norm() && nz > 0.0,
                     "beam orientation vector is parallel to the beam axis; hint: give a z_ref normal to the beam");
  Lz /= nz;
  const Vec3 Ly = Lz.cross(Lx);
  Mat3 R_WL;
  R_WL.col(0) = Lx;
  R_WL.col(1) = Ly;
  R_WL.col(2) = Lz;
  return R_WL;
}

void CalcBeamLocalStiffness(const BeamSection& s, double L, Mat12* K_L) {
  FERRO_THROW_UNLESS(L > 0.0, "beam length must be > 0");
  K_L->setZero();
  AddBar(s.E * s.A / L, 0, 6, K_L);
  AddBar(s.G * s.J / L, 3, 9, K_L);
  AddBending(s.E * s.Iz, L, +1.0, kPlaneXY, K_L);
  AddBending(s.E * s.Iy, L, -1.0, kPlaneXZ, K_L);
}

void CalcBeamLocalMass(const BeamSection& s, double L, Mat12* M_L) {
  FERRO_THROW_UNLESS(L > 0.0, "beam length must be > 0");
  M_L->setZero();
  const double m = s.density * s.A * L;
  AddBarMass(m, 0, 6, M_L);
  // Rotary inertia in torsion uses the polar second moment of the section, Iy + Iz.
  AddBarMass(s.density * (s.Iy + s.Iz) * L, 3, 9, M_L);
  AddBendingMass(m, L, +1.0, kPlaneXY, M_L);
  AddBendingMass(m, L, -1.0, kPlaneXZ, M_L);
}

void CalcBeamMatrices(const BeamSection& section, const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W, Mat12* K_W,
                      Mat12* M_W) {
  const Mat3 R_WL = CalcBeamFrame(p1_W, p2_W, z_ref_W);
  const double L = (p2_W - p1_W).norm();
  const Mat12 T = CalcTransformation(R_WL);
  Mat12 local;
  if (K_W != nullptr) {
    CalcBeamLocalStiffness(section, L, &local);
    K_W->noalias() = T.transpose() * local * T;
  }
  if (M_W != nullptr) {
    CalcBeamLocalMass(section, L, &local);
    M_W->noalias() = T.transpose() * local * T;
  }
}

Eigen::Matrix<double, 6, 12> CalcBeamShapeFunctions(double xi, double L) {
  Eigen::Matrix<double, 6, 12> N = Eigen::Matrix<double, 6, 12>::Zero();
  const double x2 = xi * xi;
  const double x3 = x2 * xi;
  // Cubic Hermite functions and their derivatives d/dx = (1/L) d/dξ.
  const double H1 = 1.0 - 3.0 * x2 + 2.0 * x3;
  const double H2 = L * (xi - 2.0 * x2 + x3);
  const double H3 = 3.0 * x2 - 2.0 * x3;
  const double H4 = L * (x3 - x2);
  const double dH1 = (-6.0 * xi + 6.0 * x2) / L;
  const double dH2 = 1.0 - 4.0 * xi + 3.0 * x2;
  const double dH3 = (6.0 * xi - 6.0 * x2) / L;
  const double dH4 = 3.0 * x2 - 2.0 * xi;
  // Axial and torsion: linear.
  N(0, 0) = 1.0 - xi;
  N(0, 6) = xi;
  N(3, 3) = 1.0 - xi;
  N(3, 9) = xi;
  // Lx–Ly plane: v and θz = dv/dx.
  N(1, 1) = H1;
  N(1, 5) = H2;
  N(1, 7) = H3;
  N(1, 11) = H4;
  N(5, 1) = dH1;
  N(5, 5) = dH2;
  N(5, 7) = dH3;
  N(5, 11) = dH4;
  // Lx–Lz plane: w with dw/dx = −θy, and θy = −dw/dx.
  N(2, 2) = H1;
  N(2, 4) = -H2;
  N(2, 8) = H3;
  N(2, 10) = -H4;
  N(4, 2) = -dH1;
  N(4, 4) = dH2;
  N(4, 8) = -dH3;
  N(4, 10) = dH4;
  return N;
}

Vec12 CalcBeamPointLoad(const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W, double xi, const Vec3& f_W,
                        const Vec3& m_W) {
  const Mat3 R_WL = CalcBeamFrame(p1_W, p2_W, z_ref_W);
  const double L = (p2_W - p1_W).norm();
  Vec6 load_L;
  load_L << R_WL.transpose() * f_W, R_WL.transpose() * m_W;
  const Vec12 F_L = CalcBeamShapeFunctions(xi, L).transpose() * load_L;
  return CalcTransformation(R_WL).transpose() * F_L;
}

Vec12 CalcBeamUniformLoad(const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W, const Vec3& q_W) {
  // Three-point Gauss–Legendre quadrature integrates the cubic shape functions exactly.
  const Mat3 R_WL = CalcBeamFrame(p1_W, p2_W, z_ref_W);
  const double L = (p2_W - p1_W).norm();
  Vec6 load_L;
  load_L << R_WL.transpose() * q_W, Vec3::Zero();
  const double g = std::sqrt(0.6);
  const double points[3] = {0.5 * (1.0 - g), 0.5, 0.5 * (1.0 + g)};
  const double weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  Vec12 F_L = Vec12::Zero();
  for (int i = 0; i < 3; ++i) F_L += weights[i] * L * CalcBeamShapeFunctions(points[i], L).transpose() * load_L;
  return CalcTransformation(R_WL).transpose() * F_L;
}

Vec6 CalcBeamInterpolation(const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W, double xi, const Vec12& q_W) {
  const Mat3 R_WL = CalcBeamFrame(p1_W, p2_W, z_ref_W);
  const double L = (p2_W - p1_W).norm();
  const Vec12 q_L = CalcTransformation(R_WL) * q_W;
  const Vec6 d_L = CalcBeamShapeFunctions(xi, L) * q_L;
  Vec6 d_W;
  d_W << R_WL * d_L.head<3>(), R_WL * d_L.tail<3>();
  return d_W;
}

}  // namespace ferro::fem

namespace ferro::fem {
namespace {

/* Deflection and slope at x of a clamped–clamped beam under a transverse force P at a. */
void ClampedBendingResponse(double P, double EI, double L, double a, double x, double* w, double* slope) {
  bool mirrored = x > a;
  if (mirrored) {  // mirror so that x ≤ a
    x = L - x;
    a = L - a;
  }
  const double b = L - a;
  const double c = P * b * b / (6.0 * EI * L * L * L);
  *w = c * x * x * (3.0 * a * L - (3.0 * a + b) * x);
  *slope = c * (6.0 * a * L * x - 3.0 * (3.0 * a + b) * x * x);
  if (mirrored) *slope = -*slope;
}

/* Axial (or torsional) displacement at x of a bar clamped at both ends under a force P at a. */
double ClampedBarResponse(double P, double EA, double L, double a, double x) {
  return x <= a ? P * (L - a) * x / (EA * L) : P * a * (L - x) / (EA * L);
}

}  // namespace

Vec6 CalcClampedBeamPointForceResponse(const BeamSection& section, const Vec3& p1_W, const Vec3& p2_W,
                                       const Vec3& z_ref_W, double xi_load, const Vec3& f_W, double xi_eval) {
  const Mat3 R_WL = CalcBeamFrame(p1_W, p2_W, z_ref_W);
  const double L = (p2_W - p1_W).norm();
  const Vec3 f_L = R_WL.transpose() * f_W;
  const double a = xi_load * L;
  const double x = xi_eval * L;
  Vec6 d_L = Vec6::Zero();
  d_L[0] = ClampedBarResponse(f_L.x(), section.E * section.A, L, a, x);
  double v, dv, w, dw;
  ClampedBendingResponse(f_L.y(), section.E * section.Iz, L, a, x, &v, &dv);
  ClampedBendingResponse(f_L.z(), section.E * section.Iy, L, a, x, &w, &dw);
  d_L[1] = v;
  d_L[2] = w;
  d_L[4] = -dw;  // θy = −dw/dx
  d_L[5] = dv;   // θz = dv/dx
  Vec6 d_W;
  d_W << R_WL * d_L.head<3>(), R_WL * d_L.tail<3>();
  return d_W;
}

}  // namespace ferro::fem
