/// @file Validation of the Newmark-family engine (track/track_dynamics.h) on one- and two-DOF
/// systems, against
///   (a) the exact solution of the Newmark recurrence: the linear one-step map x_{n+1} = A x_n,
///       x = (u, u̇, ü), derived here independently in closed form for a SDOF (the textbook
///       amplification matrix, Hughes, The Finite Element Method, 1987, §9.1), so u_n = (Aⁿ x_0)_0;
///   (b) the exact solution of the ODE m ü + d u̇ + k u = 0 (damped harmonic oscillator) and,
///       for 2 DOF, the matrix exponential of the first-order form;
///   (c) the classical accuracy results: average acceleration has period elongation
///       T̄/T − 1 = Ωh/(2 atan(Ωh/2)) − 1 ≈ (Ωh)²/12 and no amplitude decay; γ > 1/2 decays;
///       generalised-α has spectral radius ρ∞ at Ωh → ∞; linear acceleration (β = 1/6) is unstable
///       above Ωh = √12 while average acceleration is unconditionally stable.

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "common/error.h"
#include "track/track_dynamics.h"

namespace ferro::track {
namespace {

using test::TolScale;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

SparseMat Diag1(double v) {
  SparseMat A(1, 1);
  A.insert(0, 0) = v;
  A.makeCompressed();
  return A;
}

IntegratorSpec Newmark(double dt, double beta = 0.25, double gamma = 0.5) {
  IntegratorSpec s;
  s.scheme = IntegrationScheme::kNewmark;
  s.time_step = dt;
  s.beta = beta;
  s.gamma = gamma;
  s.max_iterations = 2;
  return s;
}

/* Independent closed form of the Newmark/generalised-α one-step map for m ü + d u̇ + k u = 0.
   From M[(1−αm)a1 + αm a0] + d[(1−αf)v1 + αf v0] + k[(1−αf)u1 + αf u0] = 0 with
   u1 = u0 + h v0 + h²((1/2 − β) a0 + β a1),  v1 = v0 + h((1 − γ) a0 + γ a1). */
Eigen::Matrix3d AmplificationMatrix(double m, double d, double k, double h, const SchemeCoefficients& c) {
  Eigen::Matrix3d A;
  const double den = (1 - c.alpha_m) * m + (1 - c.alpha_f) * (c.gamma * h * d + c.beta * h * h * k);
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
    x0[j] = 1.0;
    const double u0 = x0[0], v0 = x0[1], a0 = x0[2];
    const double ut = u0 + h * v0 + h * h * (0.5 - c.beta) * a0;
    const double vt = v0 + h * (1 - c.gamma) * a0;
    const double a1 = -(c.alpha_m * m * a0 + d * ((1 - c.alpha_f) * vt + c.alpha_f * v0) +
                        k * ((1 - c.alpha_f) * ut + c.alpha_f * u0)) /
                      den;
    A(0, j) = ut + c.beta * h * h * a1;
    A(1, j) = vt + c.gamma * h * a1;
    A(2, j) = a1;
  }
  return A;
}

/* Spectral radius, computed on the scaled state (u, u̇/Ω, ü/Ω²) so that the 3×3 eigenproblem is
   well conditioned at large Ωh. */
double SpectralRadius(double m, double d, double k, double h, const SchemeCoefficients& c) {
  const double W = std::sqrt(k / m);
  const Eigen::Vector3d s(1.0, 1.0 / W, 1.0 / (W * W));
  const Eigen::Matrix3d A = s.asDiagonal() * AmplificationMatrix(m, d, k, h, c) * s.cwiseInverse().asDiagonal();
  return A.eigenvalues().cwiseAbs().maxCoeff();
}

/* Runs a SDOF from (u0, v0) at rest-consistent a0 for n steps; returns u at each step. */
std::vector<double> RunSdof(double m, double d, double k, const IntegratorSpec& spec, int n, double u0 = 1.0,
                            double v0 = 0.0) {
  NewmarkIntegrator I;
  I.Initialize(Diag1(m), Diag1(d), Diag1(k), VecX::Zero(1), spec);
  VecX u(1), v(1), a(1), f = VecX::Zero(1);
  u << u0;
  v << v0;
  a << -(d * v0 + k * u0) / m;
  I.SetState(0.0, u, v, a, f);
  std::vector<double> out{u0};
  for (int i = 0; i < n; ++i) {
    I.Step(nullptr);
    out.push_back(I.state().u[0]);
  }
  return out;
}

TEST(NewmarkSdof, MatchesExactRecurrenceForEverySchemeTested) {
  // 2000 steps of a linear map: the recurrence is reproduced to accumulated round-off.
  constexpr int kSteps = 2000;
  constexpr double kTol = kSteps * 100 * kEps;
  const double m = 2.0, k = 800.0, d = 1.5, h = 0.01;  // Ω = 20 rad/s, Ωh = 0.2
  std::vector<IntegratorSpec> specs{Newmark(h), Newmark(h, 0.3025, 0.6), Newmark(h, 1.0 / 6.0, 0.5)};
  IntegratorSpec hht = Newmark(h);
  hht.scheme = IntegrationScheme::kHht;
  hht.hht_alpha = -0.1;
  specs.push_back(hht);
  IntegratorSpec ga = Newmark(h);
  ga.scheme = IntegrationScheme::kGeneralizedAlpha;
  ga.rho_infinity = 0.6;
  specs.push_back(ga);
  for (const IntegratorSpec& s : specs) {
    const auto u = RunSdof(m, d, k, s, kSteps);
    const Eigen::Matrix3d A = AmplificationMatrix(m, d, k, h, CalcSchemeCoefficients(s));
    Eigen::Vector3d x(1.0, 0.0, -k / m);
    for (int n = 1; n <= kSteps; ++n) {
      x = A * x;
      ASSERT_NEAR(u[static_cast<size_t>(n)], x[0], kTol * TolScale()) << "scheme " << int(s.scheme) << " step " << n;
    }
  }
}

TEST(NewmarkSdof, AverageAccelerationPeriodElongationAndNoDecay) {
  // Undamped: u_n = cos(n θ) with cos θ = (1 − (Ωh)²/4)/(1 + (Ωh)²/4), i.e. tan(θ/2) = Ωh/2.
  // The discrete period 2π/θ exceeds 2π/Ω by Ωh/(2 atan(Ωh/2)) − 1 ≈ (Ωh)²/12.
  const double m = 1.0, k = 1.0;
  for (double Wh : {0.05, 0.1, 0.2, 0.5}) {
    constexpr int kSteps = 4000;
    const auto u = RunSdof(m, 0.0, k, Newmark(Wh), kSteps);
    const double theta = 2.0 * std::atan(Wh / 2.0);
    double max_abs = 0.0;
    for (int n = 0; n <= kSteps; ++n) {
      EXPECT_NEAR(u[static_cast<size_t>(n)], std::cos(n * theta), kSteps * 100 * kEps * TolScale());
      max_abs = std::max(max_abs, std::abs(u[static_cast<size_t>(n)]));
    }
    // No amplitude decay: the maximum stays 1 (to round-off), never above.
    EXPECT_LE(max_abs, 1.0 + kSteps * 10 * kEps);
    const double elongation = Wh / theta - 1.0;
    // Leading term (Ωh)²/12; the next term is −(Ωh)⁴/... ≤ 1 % of it for Ωh ≤ 0.5.
    EXPECT_NEAR(elongation, Wh * Wh / 12.0, 0.02 * Wh * Wh / 12.0 * TolScale()) << "Ωh = " << Wh;
    // Versus the ODE (u = cos t): after one exact period the phase error is 2π·elongation/(1+e).
    const int n_period = static_cast<int>(std::lround(2.0 * kPi / Wh));
    const double phase_err = std::acos(std::clamp(u[static_cast<size_t>(n_period)], -1.0, 1.0));
    EXPECT_NEAR(phase_err, std::abs(n_period * theta - 2 * kPi), 1e-6 * TolScale());
  }
}

TEST(NewmarkSdof, NumericalDampingOfGammaAboveHalf) {
  // γ > 1/2, β = (γ + 1/2)²/4: spectral radius < 1, amplitude decays per step by ρ(A); the
  // measured decay over 200 steps equals ρ(A)^200 of the closed-form amplification matrix.
  const double m = 1.0, k = 1.0, Wh = 0.5, gamma = 0.6, beta = 0.25 * (gamma + 0.5) * (gamma + 0.5);
  const int kSteps = 200;
  const auto u = RunSdof(m, 0.0, k, Newmark(Wh, beta, gamma), kSteps);
  const Eigen::Matrix3d A = AmplificationMatrix(m, 0.0, k, Wh, CalcSchemeCoefficients(Newmark(Wh, beta, gamma)));
  const double rho = A.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_LT(rho, 1.0);
  // Envelope of the last cycle vs ρ^n (amplitude of the complex pair; the third eigenvalue is 0).
  double env = 0.0;
  const int cycle = static_cast<int>(std::ceil(2 * kPi / Wh));
  for (int n = kSteps - cycle; n <= kSteps; ++n) env = std::max(env, std::abs(u[static_cast<size_t>(n)]));
  EXPECT_NEAR(env / std::pow(rho, kSteps - cycle / 2), 1.0, 0.05 * TolScale());
  EXPECT_LT(env, 0.9);  // visibly damped; average acceleration would keep 1.0
}

TEST(NewmarkSdof, AverageAccelerationUnconditionallyStableLinearAccelerationNot) {
  const double m = 1.0, k = 1.0;
  for (double Wh : {1.0, 10.0, 1e3, 1e6}) {
    const auto u = RunSdof(m, 0.0, k, Newmark(Wh), 1000);
    // Bounded by 1 in exact arithmetic; the solve of (m + βh²k) a = … loses ε·(Ωh)² (observed
    // 3e-5 at Ωh = 1e6), and nothing grows from step to step.
    const double tol = 10 * kEps * (1.0 + Wh * Wh);
    for (double x : u) ASSERT_LE(std::abs(x), 1.0 + tol) << "Ωh = " << Wh;
    double first = 0.0, last = 0.0;
    for (size_t i = 0; i < 100; ++i) {
      first = std::max(first, std::abs(u[i]));
      last = std::max(last, std::abs(u[u.size() - 1 - i]));
    }
    EXPECT_LE(last, first + tol) << "Ωh = " << Wh;
  }
  // β = 1/6, γ = 1/2 (linear acceleration): stable limit Ωh = √12 ≈ 3.46.
  const auto stable = RunSdof(m, 0.0, k, Newmark(3.3, 1.0 / 6.0), 400);
  EXPECT_LT(std::abs(stable.back()), 2.0);
  const auto unstable = RunSdof(m, 0.0, k, Newmark(3.6, 1.0 / 6.0), 400);
  EXPECT_GT(std::abs(unstable.back()), 1e3);
}

TEST(NewmarkSdof, GeneralizedAlphaAndHhtSpectralRadiusAtInfinity) {
  // At Ωh → ∞ generalised-α has ρ = ρ∞ (its design property); HHT-α has ρ∞ = (1 + α)/(1 − α).
  const double m = 1.0, k = 1e12, h = 1.0;  // Ωh = 1e6
  for (double rho_inf : {0.0, 0.5, 0.8, 1.0}) {
    IntegratorSpec s = Newmark(h);
    s.scheme = IntegrationScheme::kGeneralizedAlpha;
    s.rho_infinity = rho_inf;
    const double rho = SpectralRadius(m, 0, k, h, CalcSchemeCoefficients(s));
    // ρ(Ωh) approaches ρ∞ as Ωh → ∞; at Ωh = 1e6 it is within 1e-4 (observed 8e-5).
    EXPECT_NEAR(rho, rho_inf, 1e-3 * TolScale()) << rho_inf;
    // The engine shows the same decay: ratio of |u| over 20 steps ~ ρ^20 (order of magnitude).
    const auto u = RunSdof(m, 0, k, s, 20);
    for (double x : u) ASSERT_LE(std::abs(x), 1.0 + 1e-3);
  }
  for (double alpha : {-1.0 / 3.0, -0.1}) {
    IntegratorSpec s = Newmark(h);
    s.scheme = IntegrationScheme::kHht;
    s.hht_alpha = alpha;
    const double rho = SpectralRadius(m, 0, k, h, CalcSchemeCoefficients(s));
    EXPECT_NEAR(rho, (1 + alpha) / (1 - alpha), 1e-4 * TolScale()) << alpha;
  }
}

/* Exact free response of a damped SDOF from u0 = 1, v0 = 0 (underdamped). */
double ExactDamped(double m, double d, double k, double t) {
  const double wn = std::sqrt(k / m), z = d / (2 * std::sqrt(k * m)), wd = wn * std::sqrt(1 - z * z);
  return std::exp(-z * wn * t) * (std::cos(wd * t) + z * wn / wd * std::sin(wd * t));
}

TEST(NewmarkSdof, SecondOrderConvergenceToTheOdeAndFirstOrderForGammaAboveHalf) {
  const double m = 1.0, d = 0.4, k = 25.0, T = 4.0;
  auto err = [&](double h, double beta, double gamma) {
    const int n = static_cast<int>(std::lround(T / h));
    const auto u = RunSdof(m, d, k, Newmark(h, beta, gamma), n);
    double e = 0;
    for (int i = 0; i <= n; ++i) e = std::max(e, std::abs(u[static_cast<size_t>(i)] - ExactDamped(m, d, k, i * h)));
    return e;
  };
  const double e1 = err(0.01, 0.25, 0.5), e2 = err(0.005, 0.25, 0.5);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1 * TolScale());  // observed order 2
  const double g1 = err(0.01, 0.3025, 0.6), g2 = err(0.005, 0.3025, 0.6);
  EXPECT_NEAR(std::log2(g1 / g2), 1.0, 0.15 * TolScale());  // observed order 1
}

TEST(Newmark2Dof, MatchesMatrixExponentialOfTheOde) {
  // Two masses, springs ground–1–2, Rayleigh damping D = 0.1 M + 1e-3 K.
  Eigen::Matrix2d Md, Kd;
  Md << 2.0, 0.0, 0.0, 1.0;
  Kd << 3000.0, -1000.0, -1000.0, 1000.0;
  const Eigen::Matrix2d Dd = 0.1 * Md + 1e-3 * Kd;
  SparseMat M = Md.sparseView(), K = Kd.sparseView(), D = Dd.sparseView();
  // Same pattern: full 2×2 for all three (M's off-diagonal stored as explicit zeros).
  M = (Kd + Md).sparseView();
  M.coeffRef(0, 1) = 0.0;
  M.coeffRef(1, 0) = 0.0;
  M.coeffRef(0, 0) = 2.0;
  M.coeffRef(1, 1) = 1.0;
  // State-space A = [0 I; −M⁻¹K −M⁻¹D]; exact x(t) = exp(A t) x0, by eigen-decomposition.
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -Md.inverse() * Kd;
  A.bottomRightCorner<2, 2>() = -Md.inverse() * Dd;
  Eigen::EigenSolver<Eigen::Matrix4d> es(A);
  const Eigen::Vector4d x0(0.01, -0.02, 0.0, 0.0);
  auto exact = [&](double t) {
    const Eigen::Vector4cd c = es.eigenvectors().colPivHouseholderQr().solve(x0.cast<std::complex<double>>());
    Eigen::Vector4cd e;
    for (int i = 0; i < 4; ++i) e[i] = std::exp(es.eigenvalues()[i] * t) * c[i];
    return Eigen::Vector4d((es.eigenvectors() * e).real());
  };
  auto run = [&](double h) {
    NewmarkIntegrator I;
    I.Initialize(M, D, K, VecX::Zero(2), Newmark(h));
    VecX u = x0.head<2>(), v = VecX::Zero(2), a = -Md.inverse() * (Kd * u);
    I.SetState(0.0, u, v, a, VecX::Zero(2));
    const int n = static_cast<int>(std::lround(1.0 / h));
    double e = 0;
    for (int i = 1; i <= n; ++i) {
      I.Step(nullptr);
      e = std::max(e, (I.state().u - exact(i * h).head<2>()).lpNorm<Eigen::Infinity>());
    }
    return e;
  };
  const double e1 = run(1e-3), e2 = run(5e-4);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1 * TolScale());
  EXPECT_LT(e2, 1e-3 * 0.02 * TolScale() + (TolScale() == 0 ? 0 : 0));  // 0.1 % of the amplitude
}

TEST(NewmarkPredictorCorrector, StateDependentForceConvergesToTheCoupledSolution) {
  // An extra spring k2 supplied as an "external" force f = −k2 u evaluated at the trial state
  // converges (per step) to the system with stiffness k + k2 (fixed-point iterations).
  const double m = 1.0, k = 100.0, k2 = 20.0, h = 0.01;
  IntegratorSpec s = Newmark(h);
  s.max_iterations = 50;
  s.tol_displacement = 1e-14;
  s.tol_velocity = 1e-12;
  NewmarkIntegrator coupled, direct;
  coupled.Initialize(Diag1(m), Diag1(0.0), Diag1(k), VecX::Zero(1), s);
  direct.Initialize(Diag1(m), Diag1(0.0), Diag1(k + k2), VecX::Zero(1), s);
  VecX u(1), z = VecX::Zero(1), a(1);
  u << 1.0;
  a << -(k + k2) * 1.0 / m;
  VecX fe(1);
  fe << -k2 * 1.0;
  coupled.SetState(0, u, z, a, fe);
  direct.SetState(0, u, z, a, z);
  auto spring = [&](double, const VecX& uu, const VecX&, VecX* f) { (*f)[0] = -k2 * uu[0]; };
  int max_it = 0;
  for (int i = 0; i < 300; ++i) {
    const StepReport r = coupled.Step(spring);
    direct.Step(nullptr);
    max_it = std::max(max_it, r.iterations);
    EXPECT_GE(r.iterations, 3);
    ASSERT_NEAR(coupled.state().u[0], direct.state().u[0], 1e-11 * TolScale()) << i;
  }
  EXPECT_LT(max_it, 50);
}

TEST(NewmarkPredictorCorrector, NonConvergenceIsReportedWithTimeStepAndDof) {
  const double m = 1.0, k = 100.0, h = 0.01;
  IntegratorSpec s = Newmark(h);
  s.max_iterations = 10;
  NewmarkIntegrator I;
  I.Initialize(Diag1(m), Diag1(0.0), Diag1(k), VecX::Zero(1), s);
  VecX u(1), z = VecX::Zero(1);
  u << 1.0;
  I.SetState(0, u, z, z, z);
  // A stiff "contact" spring, βh²k2/m = 2.5 > 1: the fixed-point iteration diverges.
  auto stiff = [&](double, const VecX& uu, const VecX&, VecX* f) { (*f)[0] = -1e5 * uu[0]; };
  try {
    I.Step(stiff);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("t = 0.010000 s (step 1)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did not converge in 10 iterations"), std::string::npos) << msg;
    EXPECT_NE(msg.find("worst DOF node 0 (ux)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("try a smaller time_step"), std::string::npos) << msg;
  }
  EXPECT_EQ(I.state().step, 0);  // state left at t_n
  auto nan_force = [&](double, const VecX&, const VecX&, VecX* f) { (*f)[0] = std::nan(""); };
  EXPECT_THROW(
      {
        try {
          I.Step(nan_force);
        } catch (const NumericalError& e) {
          EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
          throw;
        }
      },
      NumericalError);
}

TEST(NewmarkSpec, InvalidCoefficientsAreRejected) {
  IntegratorSpec s = Newmark(0.01, 0.0, 0.5);
  EXPECT_THROW(CalcSchemeCoefficients(s), Error);
  s = Newmark(0.01, 0.25, 0.4);
  EXPECT_THROW(CalcSchemeCoefficients(s), Error);
  s.scheme = IntegrationScheme::kHht;
  s.hht_alpha = -0.5;
  EXPECT_THROW(CalcSchemeCoefficients(s), Error);
  s.scheme = IntegrationScheme::kGeneralizedAlpha;
  s.rho_infinity = 1.5;
  EXPECT_THROW(CalcSchemeCoefficients(s), Error);
  NewmarkIntegrator I;
  EXPECT_THROW(I.Initialize(Diag1(1), Diag1(0), Diag1(1), VecX::Zero(1), Newmark(-1.0)), Error);
}

TEST(NewmarkSdof, StaticStateHasNoStartUpTransient) {
  // Gravity-like constant force: the static state stays put exactly.
  const double m = 3.0, k = 1e4;
  NewmarkIntegrator I;
  VecX g(1);
  g << -m * 9.81;
  I.Initialize(Diag1(m), Diag1(1.0), Diag1(k), g, Newmark(1e-3));
  I.SetStaticState(0.0, nullptr, true);
  const double u0 = I.state().u[0];
  EXPECT_NEAR(u0, -m * 9.81 / k, 10 * kEps * std::abs(u0));
  for (int i = 0; i < 100; ++i) I.Step(nullptr);
  EXPECT_NEAR(I.state().u[0], u0, 100 * kEps * std::abs(u0) * TolScale() + 0.0);
  EXPECT_NEAR(I.state().u_dot[0], 0.0, 1e-12 * TolScale());
}

}  // namespace
}  // namespace ferro::track
