/// @file Validation: a constant load Q moving at speed v on a long Euler–Bernoulli beam on closely
/// spaced springs (a discretised Winkler foundation), integrated by the track-dynamics engine,
/// against the steady-state analytical solution of the infinite undamped beam [Frýba, Vibration
/// of Solids and Structures under Moving Loads, 1972, ch. 1]. In the frame ξ = x − vt moving
/// with the load:
/// <pre>
///   EI w'''' + m v² w'' + k w = −Q δ(ξ)
///   w(ξ) = −(Q/2π) ∫ e^{iκξ} / P(κ) dκ,  P(κ) = EI κ⁴ − m v² κ² + k
///        = −Q · i · Σ_{Im κ_j > 0} e^{iκ_j|ξ|} / P'(κ_j)         (residues, v < v_cr)
///   v_cr = (4 k EI / m²)^{1/4};  at v = 0: w(0) = −Qβ/(2k), β = (k/4EI)^{1/4}  (Hetényi)
/// </pre>
/// The residue sum is evaluated here independently of the FE code (complex roots of the
/// biquadratic); its v = 0 limit is checked against Hetényi. The FE run starts at rest with the
/// load's magnitude ramped smoothly from zero, so that little transient is excited; a light
/// stiffness-proportional damping (a_K = 2e-6 s, ζ < 0.1 % below 160 Hz) removes the rest
/// without shifting the steady state by more than the tolerance.

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "fem/assembly.h"
#include "fem/beam_element.h"
#include "track/track_dynamics.h"

namespace ferro::track {
namespace {

using test::TolScale;
using Complex = std::complex<double>;

constexpr double kEI = 200e9 * 3.055e-5;  // N·m²
constexpr double kRhoA = 60.0;            // m, kg/m
constexpr double kFoundation = 2.0e6;     // k, N/m² (soft: v_cr = 341 m/s keeps the run short)
constexpr double kQ = 1.0e5;              // N
constexpr double kH = 0.1;                // element and spring spacing, m
constexpr double kLength = 320.0;         // m
// Stiffness-proportional damping a_K in s: ζ = a_K ω/2 < 0.1 % below 160 Hz. The near-critical
// response is sensitive to damping (a_K = 2e-5 s lowers w(0) at 0.8 v_cr by 3.5 %).
constexpr double kDampingAK = 2e-6;

double CriticalSpeed() { return std::pow(4.0 * kFoundation * kEI / (kRhoA * kRhoA), 0.25); }

/* Steady-state deflection (z up, negative = down) at ξ behind/ahead of the load. */
double SteadyStateDeflection(double v, double xi) {
  const double a = kEI, b = -kRhoA * v * v, c = kFoundation;
  const Complex disc = std::sqrt(Complex(b * b - 4 * a * c, 0.0));
  Complex sum = 0.0;
  for (const Complex k2 : {(-b + disc) / (2 * a), (-b - disc) / (2 * a)}) {
    for (const Complex kap : {std::sqrt(k2), -std::sqrt(k2)}) {
      if (kap.imag() <= 0.0) continue;
      const Complex dP = 4.0 * a * kap * kap * kap + 2.0 * b * kap;
      sum += std::exp(Complex(0, 1) * kap * std::abs(xi)) / dP;
    }
  }
  return (-kQ * Complex(0, 1) * sum).real();
}

struct BeamOnSprings {
  fem::Mesh mesh;
  fem::AssembledSystem sys;
};

BeamOnSprings MakeBeam(double a_K) {
  BeamOnSprings b;
  fem::BeamSection s;
  s.E = 200e9;
  s.G = 80e9;
  s.A = 7.686e-3;
  s.Iy = 3.055e-5;
  s.Iz = 5.13e-6;
  s.J = 4.24e-5;
  s.density = kRhoA / s.A;
  s.rayleigh_stiffness = a_K;
  b.mesh.beam_sections.push_back(s);
  const int n_el = static_cast<int>(std::lround(kLength / kH));
  for (int i = 0; i <= n_el; ++i) {
    b.mesh.node_p_W.emplace_back(i * kH, 0.0, 0.0);
    b.mesh.node_role.push_back(fem::NodeRole::kOther);
    fem::SpringElement sp;
    sp.n1 = fem::NodeIndex{i};
    const double w = (i == 0 || i == n_el) ? 0.5 : 1.0;
    // Vertical: the Winkler foundation k·h; other DOFs restrained (decoupled from vertical
    // bending), except ry, which is the vertical bending slope and must stay free.
    sp.stiffness << 1e7, 1e7, kFoundation * kH * w, 1e6, 0.0, 1e6;
    b.mesh.springs.push_back(sp);
    if (i < n_el) {
      fem::BeamElement e;
      e.n1 = fem::NodeIndex{i};
      e.n2 = fem::NodeIndex{i + 1};
      e.section = 0;
      b.mesh.beams.push_back(e);
    }
  }
  fem::DampingOptions d;
  b.sys = fem::AssembleSystem(b.mesh, d);
  return b;
}

/* Point load and sampling on the beam at x. */
void AddLoad(const fem::Mesh& mesh, double x, double Q, VecX* f) {
  const int e = std::clamp(static_cast<int>(x / kH), 0, static_cast<int>(mesh.beams.size()) - 1);
  const auto& b = mesh.beams[static_cast<size_t>(e)];
  const double xi = x / kH - e;
  const Vec12 fe = fem::CalcBeamPointLoad(mesh.node_p_W[static_cast<size_t>(b.n1.value)],
                                          mesh.node_p_W[static_cast<size_t>(b.n2.value)], b.z_ref_W, xi, Vec3(0, 0, -Q),
                                          Vec3::Zero());
  const auto d = fem::ElementDofs(b.n1, b.n2);
  for (int k = 0; k < 12; ++k) (*f)[d[static_cast<size_t>(k)]] += fe[k];
}
double SampleUz(const fem::Mesh& mesh, double x, const VecX& u) {
  const int e = std::clamp(static_cast<int>(x / kH), 0, static_cast<int>(mesh.beams.size()) - 1);
  const auto& b = mesh.beams[static_cast<size_t>(e)];
  const auto d = fem::ElementDofs(b.n1, b.n2);
  Vec12 q;
  for (int k = 0; k < 12; ++k) q[k] = u[d[static_cast<size_t>(k)]];
  return fem::CalcBeamInterpolation(mesh.node_p_W[static_cast<size_t>(b.n1.value)],
                                    mesh.node_p_W[static_cast<size_t>(b.n2.value)], b.z_ref_W, x / kH - e, q)[2];
}

/* Runs the load from s0 = 20 m at speed v over `travel` m, its magnitude ramped smoothly from 0
   to Q (cosine ramp over the first 60 m) so that little transient is excited; returns the mean
   deflection under the load over the last 10 m and (optionally) the deflection profile around
   the load at the end. */
double RunMovingLoad(double v, double travel, std::vector<double>* profile = nullptr) {
  static const BeamOnSprings beam = MakeBeam(kDampingAK);
  const double s0 = 20.0;
  const double t_ramp = 60.0 / v;
  IntegratorSpec spec;
  spec.time_step = std::min(2e-4, 0.25 * kH / v);
  spec.max_iterations = 3;
  NewmarkIntegrator I;
  I.Initialize(beam.sys.M, beam.sys.D, beam.sys.K, VecX::Zero(beam.mesh.num_dofs()), spec);
  ExternalForceFn load = [&](double t, const VecX&, const VecX&, VecX* f) {
    const double ramp = t < t_ramp ? 0.5 * (1.0 - std::cos(std::numbers::pi * t / t_ramp)) : 1.0;
    AddLoad(beam.mesh, s0 + v * t, ramp * kQ, f);
  };
  const long n = std::lround(travel / v / spec.time_step);
  const long n_avg = std::lround(10.0 / v / spec.time_step);
  double sum = 0.0;
  for (long i = 1; i <= n; ++i) {
    I.Step(load);
    if (i > n - n_avg) sum += SampleUz(beam.mesh, s0 + v * I.state().t, I.state().u);
  }
  if (profile != nullptr) {
    profile->clear();
    const double x_load = s0 + v * I.state().t;
    for (double xi = -10.0; xi <= 10.0 + 1e-9; xi += 1.0)
      profile->push_back(SampleUz(beam.mesh, x_load + xi, I.state().u));
  }
  return sum / static_cast<double>(n_avg);
}

TEST(MovingLoadWinkler, AnalyticalSteadyStateReducesToHetenyiAtRest) {
  const double beta = std::pow(kFoundation / (4 * kEI), 0.25);
  EXPECT_NEAR(SteadyStateDeflection(1e-6, 0.0), -kQ * beta / (2 * kFoundation), 1e-10 * kQ * beta / kFoundation);
  const double x = 1.7;
  const double hetenyi =
      -kQ * beta / (2 * kFoundation) * std::exp(-beta * x) * (std::cos(beta * x) + std::sin(beta * x));
  EXPECT_NEAR(SteadyStateDeflection(1e-6, x), hetenyi, 1e-10 * kQ * beta / kFoundation);
}

TEST(MovingLoadWinkler, DeflectionUnderTheLoadMatchesSteadyStateUpToNearCriticalSpeed) {
  const double v_cr = CriticalSpeed();
  const double w_static = SteadyStateDeflection(1e-6, 0.0);
  // Tolerance: 1 % of the deflection (observed ≤ 0.25 %). Sources: the light damping (a_K ω at the load's
  // dominant frequencies, < 0.5 %), the finite averaging window over the transient's remnant,
  // time discretisation (Δt ≤ h/4v: period error < 0.1 %), spatial lumping (βh = 0.05: 1e-4).
  constexpr double kRelTol = 0.01;
  for (double alpha : {0.1, 0.5, 0.7, 0.8}) {
    const double v = alpha * v_cr;
    // Near v_cr the response approaches its steady state slowly (energy travels with the load):
    // 0.8 v_cr needs about 270 m of travel for 0.3 %; 160 m gave −3.8 %.
    const double travel = alpha < 0.75 ? 130.0 : 270.0;
    const double fe = RunMovingLoad(v, travel);
    const double exact = SteadyStateDeflection(v, 0.0);
    std::printf(
        "  v/v_cr = %.2f (v = %.0f m/s): w(0) FE %.4f mm, analytical %.4f mm, DAF %.3f (analytical %.3f), "
        "error %.2f %%\n",
        alpha, v, -fe * 1e3, -exact * 1e3, fe / w_static, exact / w_static, 100 * (fe / exact - 1));
    EXPECT_NEAR(fe / exact, 1.0, kRelTol * TolScale()) << "v/v_cr = " << alpha;
  }
}

TEST(MovingLoadWinkler, ProfileAroundTheLoadAtHalfCriticalSpeed) {
  const double v = 0.5 * CriticalSpeed();
  std::vector<double> profile;
  RunMovingLoad(v, 130.0, &profile);
  const double w0 = std::abs(SteadyStateDeflection(v, 0.0));
  constexpr double kAbsTol = 0.02;  // 2 % of w(0) anywhere within ±10 m (same sources as above)
  for (size_t i = 0; i < profile.size(); ++i) {
    const double xi = -10.0 + static_cast<double>(i);
    EXPECT_NEAR(profile[i], SteadyStateDeflection(v, xi), kAbsTol * w0 * TolScale()) << "ξ = " << xi;
  }
}

}  // namespace
}  // namespace ferro::track
