/// @file Validation: an Euler–Bernoulli rail (our beam elements, AssembleSystem, SparseCholesky)
/// on elastic supports, against two analytical solutions [Hetényi 1946; Zimmermann 1888]
/// (docs/references.md):
///   (a) WinklerBeam: springs k_f·h at every node → Winkler/Hetényi infinite beam,
///       w(x) = (Qβ/2k) e^{−β|x|}(cos β|x| + sin β|x|), M0 = Q/(4β), β = (k/4EI)^{1/4}.
///       The FE model is a beam on discrete springs at spacing h, i.e. the Winkler foundation
///       lumped by the trapezoidal rule: we check the measured orders (2 for the moment under the
///       load, 4 for the deflection, see below).
///   (b) WinklerBeamDiscreteSupports: springs k_d only at sleepers a = 0.6 m apart → the exact
///       infinite beam on discrete elastic supports, derived and implemented below with the
///       five-moment (Clapeyron with elastic supports) recurrence. Euler–Bernoulli elements with
///       nodes at supports and load are exact, so FE and analysis agree to round-off at any
///       number of elements per span.
/// Also recorded (not pass/fail): how far Zimmermann's smeared model k = k_d/a is from (b).
///
/// Sign conventions: W with z up; the load Q acts downward; w = −uz is the downward deflection;
/// M is the sagging bending moment (positive under the load).

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "fem/assembly.h"
#include "fem/beam_element.h"
#include "fem/sparse_cholesky.h"

namespace ferro::fem {
namespace {

using test::TolScale;
using Complex = std::complex<double>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = 3.14159265358979323846;

// UIC60-like rail: E = 200 GPa, vertical-bending I = 3055 cm⁴ (typical textbook values; the usual
// 60E1 value [EN 13674-1] is 3038 cm⁴, the difference is immaterial here). Bending in the vertical
// Lx–Lz plane uses Iy (z_ref = z).
constexpr double kE = 200e9;
constexpr double kIy = 3.055e-5;
constexpr double kEI = kE * kIy;         // 6.11e6 N·m²
constexpr double kFoundation = 1.43e7;   // Winkler modulus k_f, N/m² (per metre of rail, per m of w)
constexpr double kLoad = 1.0e5;          // Q, N (a 20 t axle: 100 kN per wheel)
constexpr double kSleeperSpacing = 0.6;  // a, m

double Beta(double k, double EI) { return std::pow(k / (4.0 * EI), 0.25); }

/* Winkler / Hetényi infinite beam under a point load Q at x = 0. */
double WinklerDeflection(double x, double k, double EI, double Q) {
  const double b = Beta(k, EI);
  const double bx = b * std::abs(x);
  return Q * b / (2.0 * k) * std::exp(-bx) * (std::cos(bx) + std::sin(bx));
}
double WinklerMoment(double x, double k, double EI, double Q) {
  const double b = Beta(k, EI);
  const double bx = b * std::abs(x);
  return Q / (4.0 * b) * std::exp(-bx) * (std::cos(bx) - std::sin(bx));
}

/* ---------------------------------------------------------------------------------------------
   The infinite Euler–Bernoulli beam on discrete elastic supports (stiffness k each, spacing a)
   under a point load P, either directly above a support or at mid-span. Derivation (sagging M
   positive, w downward, supports n with deflections w_n and bending moments M_n):
   Each span is simply supported between its supports, loaded by its end moments, by the support
   settlements and (the loaded span) by P. For a span with end moments M_A, M_B, EI w'' = −M,
   the end slopes are w'(0) = a(2M_A + M_B)/(6EI), w'(a) = −a(M_A + 2M_B)/(6EI), plus the chord
   (w_B − w_A)/a. Then
     slope continuity at n:  M_{n−1} + 4M_n + M_{n+1} = (6EI/a²)(2w_n − w_{n−1} − w_{n+1}) + L_n,
     equilibrium at n:       k w_n = (M_{n−1} − 2M_n + M_{n+1})/a + P_n,
   with the load terms: P_n the simple-span reaction of P, L_n = (6EI/a)(φ_left − φ_right) with
   φ the simple-span end slopes due to P (for P at mid-span: φ = ∓Pa²/(16EI), so L = −3Pa/8 at
   both supports of the loaded span). Away from the load, M_n = A λⁿ, w_n = B λⁿ; with
   μ = λ + 1/λ and s = μ − 2, equilibrium gives k B = A s/a and continuity (μ + 4)A = −(6EI/a²) s B,
   so (1/k)(μ − 2)²/a² + a(μ + 4)/(6EI) = 0, i.e. s² + γ s + 6γ = 0 with γ = k a³/(6EI): the
   usual form c/a²·(μ − 2)² + a/(6EI)·(μ + 4) = 0 with c the support flexibility 1/k. Each of the
   two roots s gives one λ with |λ| < 1 (complex conjugates for γ < 24). Symmetry about the load
   leaves two complex amplitudes A_j, fixed by the two equations at the loaded support(s).
   --------------------------------------------------------------------------------------------- */
class DiscreteSupportBeam {
 public:
  /// Supports at x_n = n·a (load above support 0) or x_n = (n − ½)·a (load at mid-span between
  /// supports 0 and 1); x is measured from the load.
  DiscreteSupportBeam(double EI, double k, double a, double P, bool load_at_support)
      : EI_(EI), k_(k), a_(a), P_(P), at_support_(load_at_support) {
    const double gamma = k * a * a * a / (6.0 * EI);
    const Complex disc = std::sqrt(Complex(gamma * gamma - 24.0 * gamma, 0.0));
    for (int j = 0; j < 2; ++j) {
      s_[j] = 0.5 * (-gamma + (j == 0 ? 1.0 : -1.0) * disc);
      const Complex mu = s_[j] + 2.0;
      Complex lambda = 0.5 * (mu - std::sqrt(mu * mu - 4.0));
      if (std::abs(lambda) > 1.0) lambda = 1.0 / lambda;
      lambda_[j] = lambda;
      char_residual_ = std::max(char_residual_,
                                std::abs((1.0 / k) * (mu - 2.0) * (mu - 2.0) / (a * a) + a * (mu + 4.0) / (6.0 * EI)) /
                                    (a * std::abs(mu + 4.0) / (6.0 * EI)));
    }
    // Two equations at the loaded support(s), in the amplitudes A_j (B_j = A_j s_j / (a k)).
    Eigen::Matrix2cd G;
    Eigen::Vector2cd rhs;
    const double c6 = 6.0 * EI / (a * a);
    for (int j = 0; j < 2; ++j) {
      const Complex l = lambda_[j], b = s_[j] / (a * k);
      if (at_support_) {
        // n = 0 with M_{−1} = M_1, w_{−1} = w_1:
        //   k w_0 − 2(M_1 − M_0)/a = P,   2M_1 + 4M_0 − (12EI/a²)(w_0 − w_1) = 0.
        G(0, j) = k * b - 2.0 * (l - 1.0) / a;
        G(1, j) = 2.0 * l + 4.0 - 2.0 * c6 * b * (1.0 - l);
      } else {
        // n = 1 with M_0 = M_1, w_0 = w_1 (exponent n − 1):
        //   k w_1 − (M_2 − M_1)/a = P/2,   5M_1 + M_2 − (6EI/a²)(w_1 − w_2) = −3Pa/8.
        G(0, j) = k * b - (l - 1.0) / a;
        G(1, j) = 5.0 + l - c6 * b * (1.0 - l);
      }
    }
    rhs << (at_support_ ? P : 0.5 * P), (at_support_ ? 0.0 : -3.0 * P * a / 8.0);
    const Eigen::Vector2cd A = G.partialPivLu().solve(rhs);
    for (int j = 0; j < 2; ++j) {
      A_[j] = A[j];
      B_[j] = A[j] * s_[j] / (a * k);
    }
  }

  /// Bending moment and deflection of support n.
  double SupportMoment(int n) const { return Sum(A_, Exponent(n)); }
  double SupportDeflection(int n) const { return Sum(B_, Exponent(n)); }
  double SupportPosition(int n) const { return (at_support_ ? n : n - 0.5) * a_; }

  double Deflection(double x) const { return Field(x, true); }
  double Moment(double x) const { return Field(x, false); }

  /// Σ_n k w_n, which equilibrium requires to equal P (summed in closed form, geometric series).
  double TotalReaction() const {
    Complex sum = 0.0;
    for (int j = 0; j < 2; ++j)
      sum += at_support_ ? B_[j] * (1.0 + 2.0 * lambda_[j] / (1.0 - lambda_[j])) : 2.0 * B_[j] / (1.0 - lambda_[j]);
    return k_ * sum.real();
  }
  double decay() const { return std::abs(lambda_[0]); }  ///< |λ| per span.
  /// Relative residual of the characteristic equation (flexibility form) at the two roots used.
  double characteristic_residual() const { return char_residual_; }

 private:
  int Exponent(int n) const {
    if (at_support_) return std::abs(n);
    return n >= 1 ? n - 1 : -n;  // M_n = M_{1−n}
  }
  double Sum(const Complex* c, int m) const {
    // The two roots are complex conjugates (or both real) and so are the amplitudes: real sum.
    Complex sum = 0.0;
    for (int j = 0; j < 2; ++j) sum += c[j] * std::pow(lambda_[j], m);
    return sum.real();
  }
  double Field(double x, bool deflection) const {
    const double t = x / a_ + (at_support_ ? 0.0 : 0.5);
    const int n = static_cast<int>(std::floor(t));
    const double xi = t - n;
    const double Mn = SupportMoment(n), Mn1 = SupportMoment(n + 1);
    const bool loaded_span = !at_support_ && n == 0;
    const double e = std::min(xi, 1.0 - xi);
    if (!deflection) return Mn * (1.0 - xi) + Mn1 * xi + (loaded_span ? 0.5 * P_ * a_ * e : 0.0);
    const double c = a_ * a_ / (6.0 * EI_);
    double w = SupportDeflection(n) * (1.0 - xi) + SupportDeflection(n + 1) * xi +
               c * (Mn * (2.0 * xi - 3.0 * xi * xi + xi * xi * xi) + Mn1 * (xi - xi * xi * xi));
    if (loaded_span) w += P_ * a_ * a_ * a_ * e * (3.0 - 4.0 * e * e) / (48.0 * EI_);
    return w;
  }

  double EI_, k_, a_, P_;
  bool at_support_;
  Complex s_[2], lambda_[2], A_[2], B_[2];
  double char_residual_{0.0};
};

/* ---------------------------------------------------------------------------------------------
   The FE model: a straight rail along W x (z_ref = z, so L = W), nodes x_i = x_first + i·h, and
   six-DOF springs to ground at the support nodes. The vertical spring k_v carries the physics.
   The small springs (1 % of k_v on ux, uy and θx·1 m²) only remove the axial, lateral and
   torsional mechanisms: for a straight beam with z_ref = z and diagonal spring frames those DOFs
   are exactly decoupled from (uz, θy), so their values do not enter the vertical solution.
   --------------------------------------------------------------------------------------------- */
constexpr double kMechanismSpringRatio = 0.01;

struct RailModel {
  Mesh mesh{};
  std::vector<double> x{};  ///< Node positions along the rail, measured from the load.
  int load_element{0};
  double load_xi{0.0};
  double h{0.0};
};

RailModel BuildRail(double x_first, double h, int n_elements, int support_every, double k_vertical, double load_t) {
  RailModel m;
  m.h = h;
  BeamSection s;
  s.E = kE;
  s.G = 81e9;
  s.A = 7.67e-3;
  s.Iy = kIy;
  s.Iz = 5.12e-6;
  s.J = 2.09e-6;
  s.density = 7850.0;
  m.mesh.beam_sections.push_back(s);
  for (int i = 0; i <= n_elements; ++i) {
    m.x.push_back(x_first + i * h);
    m.mesh.node_p_W.push_back(Vec3(m.x.back(), 0.0, 0.0));
    m.mesh.node_role.push_back(NodeRole::kRailRight);
    if (i % support_every == 0) {
      SpringElement sp;
      sp.n1 = NodeIndex{i};
      sp.n2 = kGround;
      const double k_small = kMechanismSpringRatio * k_vertical;
      sp.stiffness << k_small, k_small, k_vertical, k_small * 1.0 /* m² */, 0.0, 0.0;
      m.mesh.springs.push_back(sp);
    }
  }
  for (int e = 0; e < n_elements; ++e) m.mesh.beams.push_back({NodeIndex{e}, NodeIndex{e + 1}, 0, Vec3::UnitZ(), 0});
  m.load_element = static_cast<int>(std::floor(load_t));
  m.load_xi = load_t - m.load_element;
  return m;
}

struct RailSolution {
  VecX q{};                          ///< Global displacements.
  double w_load{0.0};                ///< Downward deflection under the load.
  double M_load{0.0};                ///< Sagging moment under the load, from the loaded element's end forces.
  double M_load_left{std::nan("")};  ///< The same from the element to the left (load at a node).
  double w(int node) const { return -q[6 * node + 2]; }
};

RailSolution SolveRail(const RailModel& m, double Q) {
  const AssembledSystem sys = AssembleSystem(m.mesh, DampingOptions{});
  const int e = m.load_element;
  const BeamElement& b = m.mesh.beams[static_cast<size_t>(e)];
  const Vec3& p1 = m.mesh.node_p_W[static_cast<size_t>(b.n1.value)];
  const Vec3& p2 = m.mesh.node_p_W[static_cast<size_t>(b.n2.value)];
  const Vec12 F_e = CalcBeamPointLoad(p1, p2, b.z_ref_W, m.load_xi, Vec3(0.0, 0.0, -Q), Vec3::Zero());
  VecX F = VecX::Zero(m.mesh.num_dofs());
  F.segment<12>(6 * b.n1.value) += F_e;  // consecutive nodes: the element's DOFs are contiguous

  SparseCholesky chol;
  chol.Analyse(sys.K);
  EXPECT_TRUE(chol.Factorise(sys.K)) << "K not positive definite at " << DofName(chol.failed_column());
  RailSolution r;
  chol.Solve(F, &r.q);

  const BeamSection& s = m.mesh.beam_sections[0];
  const double EI = s.E * s.Iy;
  // Element end forces (actions of the nodes on the element, local frame): K_e q_e − F_e. The
  // sagging moment at distance ξh from node 1 is M = M_y1 + ξh·F_z1 (moment balance of the part
  // left of the section; for a pinned left end M_y1 = 0 and M = R·x, positive for R up).
  auto end_forces = [&](int elem, const Vec12& load) {
    const BeamElement& be = m.mesh.beams[static_cast<size_t>(elem)];
    const Vec3& a1 = m.mesh.node_p_W[static_cast<size_t>(be.n1.value)];
    const Vec3& a2 = m.mesh.node_p_W[static_cast<size_t>(be.n2.value)];
    Mat12 Ke, Me;
    CalcBeamMatrices(s, a1, a2, be.z_ref_W, &Ke, &Me);
    const Vec12 f_W = Ke * r.q.segment<12>(6 * be.n1.value) - load;
    const Mat3 R = CalcBeamFrame(a1, a2, be.z_ref_W);
    Vec12 f_L;
    for (int k = 0; k < 4; ++k) f_L.segment<3>(3 * k) = R.transpose() * f_W.segment<3>(3 * k);
    return f_L;
  };
  const Vec12 f_L = end_forces(e, F_e);
  r.M_load = f_L[4] + m.load_xi * m.h * f_L[2];
  if (m.load_xi == 0.0) {
    r.w_load = r.w(b.n1.value);
    if (e > 0) r.M_load_left = -end_forces(e - 1, Vec12::Zero())[10];
  } else {
    // Inside an element the exact Euler–Bernoulli deflection is the Hermite interpolation of the
    // (exact) nodal values plus the clamped–clamped solution of the load, P a³b³/(3EI L³).
    const double la = m.load_xi * m.h, lb = m.h - la;
    r.w_load = -CalcBeamInterpolation(p1, p2, b.z_ref_W, m.load_xi, r.q.segment<12>(6 * b.n1.value))[2] +
               Q * std::pow(la * lb, 3) / (3.0 * EI * std::pow(m.h, 3));
  }
  return r;
}

/* ============================== (a) continuous Winkler foundation ============================= */

// FE against analysis where both are exact (Euler–Bernoulli between nodes, nodes at springs and
// load): only the round-off of the sparse solve remains. The vertical stiffness spans 12EI/h³
// (up to 4.7e12 N/m at h = 0.025 m) down to the softest mode (≈ k_f·h per node): κ up to ≈ 1e7,
// so the worst-case bound κ·ε is ≈ 2e-9. Measured: ≤ 1.9e-10 of w0 (Winkler, h = 0.025 m, 3201
// nodes), ≤ 4.3e-12 (discrete supports, 8 elements per span). Tolerance 1e-9 relative to w0 and
// M0: 5× the worst measured value, and O(1e-3) below any modelling error it must exclude.
constexpr double kExactRoundoffTol = 1e-9;

// The FE model lumps the foundation into node springs k_f·h (the trapezoidal rule), so its
// error is the lumping error, O((βh)²) in general. Measured (table in docs/validation.md):
//  - moment under the load: order 2.00, e_M → (βh)²/6;
//  - deflection (under the load, where the whole line's error peaks): order 4, e_w → (βh)⁴/144.
//    The h² term vanishes there: the load point is a symmetry point with w′(0) = 0, so the first
//    Euler–Maclaurin correction of the lumped reaction (∝ h² times the jump of the integrand's
//    slope) is zero; the moment's influence line has a kink at the load, so it keeps O(h²).
// Order tolerance: the next term is O((βh)²) relative, ≤ 0.03 at βh = 0.17; |p − p_expected| ≤ 0.1.
constexpr double kOrderTol = 0.1;
// Error bounds, loose multiples of the measured leading constants (1/6 and 1/144).
constexpr double kMomentLumpingConstant = 0.25;      // e_M ≤ 0.25 (βh)²
constexpr double kDeflectionLumpingConstant = 0.02;  // e_w ≤ 0.02 (βh)⁴
// The order is asserted only where the FE error is ≥ 100× the solve round-off, measured at the
// same h as |FE − exact discrete-support solution at a = h| (≈ 2e-10 of w0 at h = 0.025 m).
constexpr double kRoundoffMargin = 100.0;
// Length 80 m: the free-end effect decays as e^{−β·40 m} ≈ 6e-16 by mid-length and the farthest
// nodes see w ≈ e^{−35} w0, so truncation stays below round-off. (With 40 m the ends' ≈ 4e-8 w0
// end effect masked the deflection-line error for h ≤ 0.05 m.)
constexpr double kWinklerLength = 80.0;

TEST(WinklerBeam, PointLoadMomentConvergesAtOrderTwoAndDeflectionAtOrderFour) {
  const double beta = Beta(kFoundation, kEI);
  const double w0 = WinklerDeflection(0.0, kFoundation, kEI, kLoad);
  const double M0 = WinklerMoment(0.0, kFoundation, kEI, kLoad);
  const std::array<double, 4> spacings{0.2, 0.1, 0.05, 0.025};
  std::array<double, 4> e_w0{}, e_line{}, e_M{}, roundoff{};
  std::printf("WinklerBeam: EI = %.4g N m2, k = %.4g N/m2, beta = %.6f 1/m, w0 = %.6f mm, M0 = %.4f kN m\n", kEI,
              kFoundation, beta, 1e3 * w0, 1e-3 * M0);
  std::printf("  h [m]   beta*h   w(0) FE [mm]  err w0      err line    M0 FE [kN m]  err M0      round-off\n");
  for (size_t c = 0; c < spacings.size(); ++c) {
    const double h = spacings[c];
    const int n = static_cast<int>(std::lround(kWinklerLength / h));
    const RailModel model = BuildRail(-0.5 * kWinklerLength, h, n, 1, kFoundation * h, 0.5 * n);
    const RailSolution sol = SolveRail(model, kLoad);
    const DiscreteSupportBeam lumped(kEI, kFoundation * h, h, kLoad, true);  // what the FE solves exactly
    double line = 0.0, ro = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double x = model.x[static_cast<size_t>(i)];
      line = std::max(line, std::abs(sol.w(i) - WinklerDeflection(x, kFoundation, kEI, kLoad)));
      ro = std::max(ro, std::abs(sol.w(i) - lumped.Deflection(x)));
    }
    e_w0[c] = std::abs(sol.w_load - w0) / w0;
    e_line[c] = line / w0;
    e_M[c] = std::abs(sol.M_load - M0) / M0;
    roundoff[c] = ro / w0;
    std::printf("  %.3f   %.4f   %.7f     %.3e   %.3e   %.5f      %.3e   %.1e\n", h, beta * h, 1e3 * sol.w_load,
                e_w0[c], e_line[c], 1e-3 * sol.M_load, e_M[c], roundoff[c]);
    RecordProperty(fmt::format("h{}_err_w0", h), fmt::format("{:.3e}", e_w0[c]));
    RecordProperty(fmt::format("h{}_err_line", h), fmt::format("{:.3e}", e_line[c]));
    RecordProperty(fmt::format("h{}_err_M0", h), fmt::format("{:.3e}", e_M[c]));
    // Nodal moment equilibrium (no rotational spring): the two elements agree on M under Q.
    EXPECT_NEAR(sol.M_load_left, sol.M_load, kExactRoundoffTol * TolScale() * M0) << "h = " << h;
    const double bh = beta * h;
    EXPECT_LT(e_M[c], kMomentLumpingConstant * TolScale() * bh * bh) << "h = " << h;
    EXPECT_LT(e_w0[c], kDeflectionLumpingConstant * TolScale() * bh * bh * bh * bh) << "h = " << h;
    EXPECT_LT(e_line[c], kDeflectionLumpingConstant * TolScale() * bh * bh * bh * bh) << "h = " << h;
  }
  for (size_t c = 0; c + 1 < spacings.size(); ++c) {
    const double p_w0 = std::log2(e_w0[c] / e_w0[c + 1]);
    const double p_line = std::log2(e_line[c] / e_line[c + 1]);
    const double p_M = std::log2(e_M[c] / e_M[c + 1]);
    std::printf("  order %.3f -> %.3f: w0 %.3f, line %.3f, M0 %.3f\n", spacings[c], spacings[c + 1], p_w0, p_line, p_M);
    RecordProperty(fmt::format("order_w0_{}", c), fmt::format("{:.3f}", p_w0));
    RecordProperty(fmt::format("order_M0_{}", c), fmt::format("{:.3f}", p_M));
    EXPECT_NEAR(p_M, 2.0, kOrderTol * TolScale()) << "h = " << spacings[c];
    if (e_w0[c + 1] >= kRoundoffMargin * roundoff[c + 1]) {
      EXPECT_NEAR(p_w0, 4.0, kOrderTol * TolScale()) << "h = " << spacings[c];
      EXPECT_NEAR(p_line, 4.0, kOrderTol * TolScale()) << "h = " << spacings[c];
    }
  }
}

TEST(WinklerBeam, LumpedFoundationIsExactlyTheDiscreteSupportSolutionAtSpacingH) {
  // Cross-check of (a) with (b): the FE Winkler model *is* a beam on supports k_f·h at spacing h,
  // so its whole O(h²) error is the lumping, not the elements.
  const double h = 0.1;
  const int n = static_cast<int>(std::lround(kWinklerLength / h));
  const RailModel model = BuildRail(-0.5 * kWinklerLength, h, n, 1, kFoundation * h, 0.5 * n);
  const RailSolution sol = SolveRail(model, kLoad);
  const DiscreteSupportBeam exact(kEI, kFoundation * h, h, kLoad, true);
  const double w0 = exact.Deflection(0.0);
  double err = 0.0;
  for (int i = 0; i <= n; ++i)
    err = std::max(err, std::abs(sol.w(i) - exact.Deflection(model.x[static_cast<size_t>(i)])));
  EXPECT_LT(err, kExactRoundoffTol * TolScale() * w0);
  EXPECT_NEAR(sol.M_load, exact.Moment(0.0), kExactRoundoffTol * TolScale() * exact.Moment(0.0));
}

/* ============================ (b) discrete supports, a = 0.6 m ================================ */

// Sleeper support stiffness k_d = k_f·a, so that Zimmermann's smeared k_d/a is case (a)'s k_f.
constexpr double kSupportStiffness = kFoundation * kSleeperSpacing;  // 8.58e6 N/m
// The analytical solution's own checks: a 2×2 complex solve and closed-form geometric sums.
constexpr double kAnalyticTol = 1e3 * kEps;
// Continuity across a support, sampled at ±1 pm (so the two neighbouring span formulas are used):
// over that gap w changes by ≤ 2 pm·β·w0 ≈ 2e-12 w0 and M by ≤ 2 pm·Q/2 ≈ 4e-12 M0; a wrong span
// formula is off by O(1). 1e-9 relative.
constexpr double kStraddle = 1e-12;
constexpr double kContinuityTol = 1e-9;

TEST(WinklerBeamDiscreteSupports, FiveMomentSolutionSatisfiesEquilibriumAndContinuity) {
  for (bool at_support : {true, false}) {
    const DiscreteSupportBeam beam(kEI, kSupportStiffness, kSleeperSpacing, kLoad, at_support);
    SCOPED_TRACE(at_support ? "load above a support" : "load at mid-span");
    EXPECT_LT(beam.characteristic_residual(), kAnalyticTol * TolScale());
    EXPECT_LT(beam.decay(), 1.0);
    EXPECT_NEAR(beam.TotalReaction(), kLoad, kAnalyticTol * TolScale() * kLoad);
    // w and M continuous across the supports (the span formulas meet), M linear between them.
    for (int n = -3; n <= 3; ++n) {
      const double xs = beam.SupportPosition(n);
      EXPECT_NEAR(beam.Deflection(xs - kStraddle), beam.Deflection(xs + kStraddle),
                  kContinuityTol * TolScale() * beam.Deflection(0.0));
      EXPECT_NEAR(beam.Moment(xs - kStraddle), beam.Moment(xs + kStraddle),
                  kContinuityTol * TolScale() * beam.Moment(0.0));
      EXPECT_NEAR(beam.Deflection(xs), beam.SupportDeflection(n), kAnalyticTol * TolScale() * beam.Deflection(0.0));
    }
  }
  // With many supports per characteristic length the discrete beam tends to Winkler with k_d/a.
  const double a = 0.01;
  const DiscreteSupportBeam fine(kEI, kFoundation * a, a, kLoad, true);
  const double w0 = WinklerDeflection(0.0, kFoundation, kEI, kLoad);
  const double beta = Beta(kFoundation, kEI);
  EXPECT_NEAR(fine.Deflection(0.0), w0, kDeflectionLumpingConstant * TolScale() * std::pow(beta * a, 4) * w0);
}

TEST(WinklerBeamDiscreteSupports, FeMatchesExactDiscreteSolutionToRoundoffAtEveryRefinement) {
  const double a = kSleeperSpacing;
  std::printf("WinklerBeamDiscreteSupports: k_d = %.4g N/m, a = %.2f m\n", kSupportStiffness, a);
  std::printf("  load        el/span  w(0) exact [mm]  err w0     err line   M0 exact [kN m]  err M0\n");
  for (bool at_support : {true, false}) {
    const DiscreteSupportBeam exact(kEI, kSupportStiffness, a, kLoad, at_support);
    // Spans on each side such that |λ|^n_half < 1e-16: the finite beam's ends are below round-off.
    const int n_half = static_cast<int>(std::ceil(std::log(1e-16) / std::log(exact.decay()))) + 2;
    const double w0 = exact.Deflection(0.0), M0 = exact.Moment(0.0);
    for (int ne : {1, 2, 4, 8}) {
      const double h = a / ne;
      const RailModel model =
          at_support
              ? BuildRail(-n_half * a, h, 2 * n_half * ne, ne, kSupportStiffness, n_half * ne)
              : BuildRail(-(n_half - 0.5) * a, h, (2 * n_half - 1) * ne, ne, kSupportStiffness, (n_half - 0.5) * ne);
      const RailSolution sol = SolveRail(model, kLoad);
      double line = 0.0;
      for (size_t i = 0; i < model.x.size(); ++i)
        line = std::max(line, std::abs(sol.w(static_cast<int>(i)) - exact.Deflection(model.x[i])));
      const double e_w0 = std::abs(sol.w_load - w0) / w0, e_line = line / w0, e_M = std::abs(sol.M_load - M0) / M0;
      std::printf("  %-10s  %d        %.6f         %.2e   %.2e   %.4f          %.2e\n",
                  at_support ? "support" : "mid-span", ne, 1e3 * w0, e_w0, e_line, 1e-3 * M0, e_M);
      const std::string tag = fmt::format("{}_ne{}", at_support ? "support" : "midspan", ne);
      RecordProperty(tag + "_err_w0", fmt::format("{:.2e}", e_w0));
      RecordProperty(tag + "_err_M0", fmt::format("{:.2e}", e_M));
      EXPECT_LT(e_w0, kExactRoundoffTol * TolScale()) << tag;
      EXPECT_LT(e_line, kExactRoundoffTol * TolScale()) << tag;
      EXPECT_LT(e_M, kExactRoundoffTol * TolScale()) << tag;
      if (!std::isnan(sol.M_load_left)) {
        EXPECT_LT(std::abs(sol.M_load_left - M0) / M0, kExactRoundoffTol * TolScale()) << tag;
      }
    }
  }
}

TEST(WinklerBeamDiscreteSupports, ZimmermannSmearedModelDeviationIsRecorded) {
  // Documented numbers, not pass/fail: relative difference (Zimmermann − discrete)/discrete of
  // the deflection and moment under the load and of the largest support reaction (vs k_f·a·w0).
  struct Case {
    const char* name;
    double EI, k_d;
  };
  const Case cases[] = {{"case A (EI 6.11e6, k_d 8.58 MN/m)", kEI, kSupportStiffness},
                        {"case B, worked example (EI 6.38e6, k_d 44.16 MN/m)", 6.380e6, 44.16e6}};
  const double a = kSleeperSpacing;
  std::printf("Zimmermann (k = k_d/a) against the exact discrete-support solution, a = %.2f m:\n", a);
  for (const Case& c : cases) {
    const double k = c.k_d / a;
    const double beta = Beta(k, c.EI);
    const double wz = WinklerDeflection(0.0, k, c.EI, kLoad), Mz = WinklerMoment(0.0, k, c.EI, kLoad);
    for (bool at_support : {true, false}) {
      const DiscreteSupportBeam exact(c.EI, c.k_d, a, kLoad, at_support);
      const double wd = exact.Deflection(0.0), Md = exact.Moment(0.0);
      const double Rd = c.k_d * (at_support ? exact.SupportDeflection(0) : exact.SupportDeflection(1));
      const double Rz = k * a * wz;
      std::printf(
          "  %s, beta*a = %.3f, load %s: w0 %.4f vs %.4f mm (%+.2f %%), M0 %.3f vs %.3f kN m (%+.2f %%), "
          "max seat load %.2f vs %.2f kN (%+.2f %%)\n",
          c.name, beta * a, at_support ? "above support" : "mid-span", 1e3 * wz, 1e3 * wd, 100.0 * (wz / wd - 1.0),
          1e-3 * Mz, 1e-3 * Md, 100.0 * (Mz / Md - 1.0), 1e-3 * Rz, 1e-3 * Rd, 100.0 * (Rz / Rd - 1.0));
      const std::string tag =
          fmt::format("{}_{}", c.k_d == kSupportStiffness ? "caseA" : "caseB", at_support ? "support" : "midspan");
      RecordProperty(tag + "_dw0_percent", fmt::format("{:+.2f}", 100.0 * (wz / wd - 1.0)));
      RecordProperty(tag + "_dM0_percent", fmt::format("{:+.2f}", 100.0 * (Mz / Md - 1.0)));
      EXPECT_TRUE(std::isfinite(wd) && std::isfinite(Md));
    }
  }
}

/* ========== Worked example of the Winkler formulas [Hetényi 1946; Zimmermann 1888] ==========
   EN 13674-1 rail (EI = 6.380e6 N m², 60.21 kg/m) on the pad and ballast of [Zhai, Wang & Lin
   2004] in series (44.16 MN/m per rail seat), sleepers a = 0.6 m apart, Q = 100 kN; the numbers
   below were worked out by hand from those formulas (docs/validation.md). */

// The worked example quotes 3–4 significant digits: tolerance half a unit in the last digit.
TEST(WinklerBeam, WorkedExampleNumbersAreReproduced) {
  const double EI = 6.380e6, m = 60.21, a = 0.6, k_seat = 44.16e6, Q = 1e5;
  const double k = k_seat / a;
  const double beta = Beta(k, EI);
  const double s = TolScale();
  EXPECT_NEAR(k, 73.6e6, 0.05e6 * s);
  EXPECT_NEAR(beta, 1.3032, 0.00005 * s);
  EXPECT_NEAR(1e3 * WinklerDeflection(0.0, k, EI, Q), 0.885, 0.0005 * s);
  EXPECT_NEAR(1e-3 * WinklerMoment(0.0, k, EI, Q), 19.18, 0.005 * s);
  EXPECT_NEAR(1e-3 * k * a * WinklerDeflection(0.0, k, EI, Q), 39.1, 0.05 * s);
  EXPECT_NEAR(3.0 * kPi / 4.0 / beta, 1.808, 0.0005 * s);  // first zero of w: βx = 3π/4
  EXPECT_NEAR(WinklerDeflection(3.0 * kPi / 4.0 / beta, k, EI, Q), 0.0,
              kAnalyticTol * s * WinklerDeflection(0.0, k, EI, Q));
  EXPECT_NEAR(std::pow(4.0 * k * EI / (m * m), 0.25), 848.0, 0.5 * s);    // v_cr, rail mass only
  EXPECT_NEAR(kPi / (2.0 * a * a) * std::sqrt(EI / m), 1420.0, 0.5 * s);  // f_pp
}

}  // namespace
}  // namespace ferro::fem
