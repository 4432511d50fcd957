// Track irregularities: the spectra against their source definitions, the synthetic
// realisations against the target PSD and variance (statistical error bounds), the band limits,
// and the field (taper, rail combination, slopes). docs/validation.md "Track irregularities".

#include "track/irregularities.h"

#include <cmath>
#include <complex>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

namespace ferro::track {
namespace {

constexpr double kPi = 3.14159265358979323846;
using C = IrregularityComponent;

SyntheticIrregularitySpec Fra6(double lambda_min, double lambda_max, std::uint64_t seed) {
  SyntheticIrregularitySpec s;
  s.spectrum = IrregularitySpectrum::kFra;
  s.fra_class = 6;
  s.components = {C::kVerticalProfile};
  s.wavelength_min = lambda_min;
  s.wavelength_max = lambda_max;
  s.sample_spacing = 0.25;
  s.seed = seed;
  return s;
}

// The source forms, restated in their own units (docs/geometry.md §3.2–3.3): FRA in cm² with
// k = 0.25 and A in cm²·rad/m; the German cross level as the PSD of the cross-level angle with
// b = 0.75 m. Our SI values must be these converted, to rounding.
TEST(IrregularityPsd, FraMatchesTheSourceFormInCentimetres) {
  const double av6 = 0.0339, aa1 = 3.3634, wc = 0.8245, ws = 0.4380, k = 0.25;
  for (double w : {0.05, 0.3, 1.0, 4.0}) {
    const double sv_cm2 = k * av6 * wc * wc / (w * w * (w * w + wc * wc));
    const double sa_cm2 = k * aa1 * wc * wc / (w * w * (w * w + wc * wc));
    const double sc_cm2 = 4 * k * av6 * wc * wc / ((w * w + wc * wc) * (w * w + ws * ws));
    const double sg_cm2 = 4 * k * av6 * ws * ws / ((w * w + wc * wc) * (w * w + ws * ws));
    EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kFra, 6, C::kVerticalProfile, w), 1e-4 * sv_cm2, 1e-15 * sv_cm2);
    EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kFra, 1, C::kAlignment, w), 1e-4 * sa_cm2, 1e-15 * sa_cm2);
    EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kFra, 6, C::kCrossLevel, w), 1e-4 * sc_cm2, 1e-15 * sc_cm2);
    EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kFra, 6, C::kGauge, w), 1e-4 * sg_cm2, 1e-15 * sg_cm2);
  }
}

TEST(IrregularityPsd, GermanCrossLevelIsTheAnglePsdTimesTrackWidthSquared) {
  const double av = 1.080e-6, wc = 0.8246, wr = 0.0206, ws = 0.4380, b = 0.75;
  for (double w : {0.05, 0.3, 1.0, 4.0}) {
    const double den = (w * w + wr * wr) * (w * w + wc * wc) * (w * w + ws * ws);
    const double angle = (av / (b * b)) * wc * wc * w * w / den;  // rad²/(rad/m)
    const double expected = (2 * b) * (2 * b) * angle;            // c = z_l − z_r = 2b·angle
    EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kDbHigh, 0, C::kCrossLevel, w), expected, 1e-14 * expected);
    const double sv = 4.032e-7 * wc * wc / ((w * w + wr * wr) * (w * w + wc * wc));
    EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kDbLow, 0, C::kVerticalProfile, w), sv, 1e-14 * sv);
  }
}

// ∫ k A Ωc²/(Ω²(Ω² + Ωc²)) dΩ = k A [1/Ω + atan(Ω/Ωc)/Ωc] between the limits (partial fractions);
// the quadrature must reproduce it to its tolerance (1e-12 relative asked, 1e-10 allowed).
TEST(IrregularityBandVariance, MatchesTheClosedFormIntegralOfFraProfile) {
  const double a = 0.25 * 0.0339e-4, wc = 0.8245, w0 = 2 * kPi / 120.0, w1 = 2 * kPi / 1.0;
  const auto F = [&](double w) { return -a * (1.0 / w + std::atan(w / wc) / wc); };
  const double exact = F(w1) - F(w0);
  const double quad = IrregularityBandVariance(IrregularitySpectrum::kFra, 6, C::kVerticalProfile, w0, w1);
  EXPECT_NEAR(quad, exact, 1e-10 * exact);
}

TEST(GenerateIrregularity, IsReproducibleAndDependsOnSeedAndComponent) {
  const auto spec = Fra6(1.0, 120.0, 42);
  const auto a = GenerateIrregularity(spec, C::kVerticalProfile, 0.0, 2000);
  const auto b = GenerateIrregularity(spec, C::kVerticalProfile, 0.0, 2000);
  EXPECT_EQ(a, b);
  const auto c = GenerateIrregularity(Fra6(1.0, 120.0, 43), C::kVerticalProfile, 0.0, 2000);
  const auto d = GenerateIrregularity(spec, C::kAlignment, 0.0, 2000);
  EXPECT_NE(a, c);
  EXPECT_NE(a, d);
  // The same s gives the same value whatever the start of the record (N fixed).
  auto fixed = spec;
  fixed.num_frequencies = 1000;
  const auto whole = GenerateIrregularity(fixed, C::kVerticalProfile, 0.0, 2000);
  const auto tail = GenerateIrregularity(fixed, C::kVerticalProfile, 100.0, 1600);  // s = 100 m is sample 400
  for (size_t j = 0; j < tail.size(); j += 97) EXPECT_NEAR(tail[j], whole[j + 400], 1e-12);
}

/* Periodic-Hann spectral window W(ν) = Σ_n w_n e^{−iνn ds} in closed form (three Dirichlet
   kernels), for the exact expected periodogram. */
std::complex<double> HannWindowTransform(double nu, double ds, int m) {
  const auto dirichlet = [m](double theta) -> std::complex<double> {
    const double half = 0.5 * theta;
    const double s = std::sin(half);
    const double magnitude = std::abs(s) < 1e-12 ? static_cast<double>(m) : std::sin(m * half) / s;
    return std::polar(1.0, -half * (m - 1)) * magnitude;
  };
  const double theta = nu * ds, step = 2 * kPi / m;
  return 0.5 * dirichlet(theta) - 0.25 * dirichlet(theta - step) - 0.25 * dirichlet(theta + step);
}

/* E[Welch estimate at Ω_j] for the sum of cosines with uniformly jittered frequencies and random
   phases: E|X_j|² = ½ ∫_band S(Ω)(|W(Ω_j − Ω)|² + |W(Ω_j + Ω)|²) dΩ exactly (the jitter turns
   the sum over cosines into the integral), times the estimator's 2Δs/(2π Σw²). This includes the
   window's leakage, so the comparison has no bias left: only the statistical error. */
double ExpectedWelch(const SyntheticIrregularitySpec& spec, double omega_j, double ds, int m) {
  double w2 = 0.0;
  for (int i = 0; i < m; ++i) w2 += std::pow(0.5 * (1 - std::cos(2 * kPi * i / m)), 2);
  const double w0 = 2 * kPi / spec.wavelength_max, w1 = 2 * kPi / spec.wavelength_min;
  const double bin = 2 * kPi / (m * ds);
  const int steps = static_cast<int>(std::ceil((w1 - w0) / (bin / 16)));  // 16 points per bin (kernel width ≥ 4 bins)
  const double h = (w1 - w0) / steps;
  double sum = 0.0;
  for (int i = 0; i <= steps; ++i) {
    const double w = w0 + i * h;
    const double f =
        IrregularityPsd(spec.spectrum, spec.fra_class, spec.components[0], w) *
        (std::norm(HannWindowTransform(omega_j - w, ds, m)) + std::norm(HannWindowTransform(omega_j + w, ds, m)));
    sum += (i == 0 || i == steps ? 0.5 : 1.0) * f;
  }
  return 2 * ds * 0.5 * sum * h / (2 * kPi * w2);
}

// Error model: for K independent seeds the band mean of the estimate, averaged over seeds, has
// standard error σ_b/√K (σ_b the spread between seeds, estimated from them); we require the
// mean within 3σ_b/√K of its exact expectation in every band (K = 64).
TEST(GenerateIrregularity, WelchPsdOf64SeedsMatchesTheTargetWithinStatisticalError) {
  const int n = 8192, m = 1024, seeds = 64;
  const double ds = 0.25;
  auto spec = Fra6(1.0, 120.0, 0);
  // Log-spaced bands from bin 4 to the bin below Ω_max, ≥ 4 bins each.
  const double bin = 2 * kPi / (m * ds);
  std::vector<int> edges = {4};
  while (true) {
    const int next = std::max(edges.back() + 4, static_cast<int>(edges.back() * 1.6));
    if (next * bin > 2 * kPi / spec.wavelength_min) break;
    edges.push_back(next);
  }
  const size_t bands = edges.size() - 1;
  std::vector<double> sum(bands, 0.0), sum2(bands, 0.0), expected(bands, 0.0), nominal(bands, 0.0);
  for (size_t b = 0; b < bands; ++b) {
    for (int j = edges[b]; j < edges[b + 1]; ++j) {
      expected[b] += ExpectedWelch(spec, j * bin, ds, m);
      nominal[b] += IrregularityPsd(spec.spectrum, 6, C::kVerticalProfile, j * bin);
    }
    expected[b] /= edges[b + 1] - edges[b];
    nominal[b] /= edges[b + 1] - edges[b];
  }
  for (int k = 0; k < seeds; ++k) {
    spec.seed = 1000 + static_cast<std::uint64_t>(k);
    const auto x = GenerateIrregularity(spec, C::kVerticalProfile, 0.0, n);
    const PsdEstimate est = EstimatePsdWelch(x, ds, m);
    ASSERT_EQ(est.psd.size(), static_cast<size_t>(m / 2));
    for (size_t b = 0; b < bands; ++b) {
      double v = 0.0;
      for (int j = edges[b]; j < edges[b + 1]; ++j) v += est.psd[static_cast<size_t>(j - 1)];
      v /= edges[b + 1] - edges[b];
      sum[b] += v;
      sum2[b] += v * v;
    }
  }
  for (size_t b = 0; b < bands; ++b) {
    const double mean = sum[b] / seeds;
    const double sigma = std::sqrt((sum2[b] - seeds * mean * mean) / (seeds - 1));
    const double bound = 3 * sigma / std::sqrt(double{seeds});
    EXPECT_NEAR(mean, expected[b], bound) << "band of bins [" << edges[b] << ", " << edges[b + 1] << ")";
    std::printf(
        "band Ω [%.4f, %.4f) rad/m: mean estimate %.4e, expected %.4e, nominal S %.4e, "
        "(mean−expected)/expected %+.2f %%, 3σ/√K %.2f %%\n",
        edges[b] * bin, edges[b + 1] * bin, mean, expected[b], nominal[b], 100 * (mean - expected[b]) / expected[b],
        100 * bound / expected[b]);
  }
}

// E[mean of x² over the record] = E[Σ a_k²/2] = E[Σ S(Ω_k) ΔΩ] = ∫_band S dΩ (jittered Ω_k);
// the record's variance of 64 seeds must match within 3σ/√64.
TEST(GenerateIrregularity, VarianceMatchesTheBandIntegralOfThePsd) {
  for (const auto spectrum : {IrregularitySpectrum::kFra, IrregularitySpectrum::kDbLow}) {
    for (const auto component : {C::kVerticalProfile, C::kCrossLevel, C::kGauge}) {
      auto spec = Fra6(1.0, 120.0, 0);
      spec.spectrum = spectrum;
      spec.components = {component};
      spec.num_frequencies = 1024;  // the expectation holds for any N; fewer cosines keep the test fast
      const int n = 4000, seeds = 64;
      double sum = 0.0, sum2 = 0.0;
      for (int k = 0; k < seeds; ++k) {
        spec.seed = 77 + static_cast<std::uint64_t>(k);
        const auto x = GenerateIrregularity(spec, component, 0.0, n);
        double v = 0.0;
        for (double xi : x) v += xi * xi;
        v /= n;
        sum += v;
        sum2 += v * v;
      }
      const double mean = sum / seeds;
      const double sigma = std::sqrt((sum2 - seeds * mean * mean) / (seeds - 1));
      const double target = IrregularityBandVariance(spectrum, 6, component, 2 * kPi / 120.0, 2 * kPi / 1.0);
      EXPECT_NEAR(mean, target, 3 * sigma / std::sqrt(double{seeds}))
          << SpectrumName(spectrum) << " " << ComponentName(component);
      std::printf("%s %s: RMS over 64 seeds %.4f mm, sqrt(∫S dΩ) %.4f mm, variance error %+.2f %% (3σ/√K %.2f %%)\n",
                  SpectrumName(spectrum), ComponentName(component), 1e3 * std::sqrt(mean), 1e3 * std::sqrt(target),
                  100 * (mean - target) / target, 300 * sigma / std::sqrt(double{seeds}) / target);
    }
  }
}

// No energy outside [Ω_min, Ω_max]: more than 6 bins away from the band the Welch estimate
// holds only the Hann window's leakage of the in-band spectrum, whose exact expectation is
// ExpectedWelch. The measured out-of-band fraction must not exceed twice that (the factor 2
// covers the scatter of one realisation's estimate over ~1000 bins and 15 segments); energy
// generated outside the band, even 10 % beyond its edge, is orders of magnitude above it.
TEST(GenerateIrregularity, PutsNoEnergyOutsideTheBand) {
  auto spec = Fra6(2.0, 20.0, 5);
  const int n = 16384, m = 2048;
  const double ds = 0.25, bin = 2 * kPi / (m * ds);
  const auto x = GenerateIrregularity(spec, C::kVerticalProfile, 0.0, n);
  const PsdEstimate est = EstimatePsdWelch(x, ds, m);
  const double w0 = 2 * kPi / spec.wavelength_max, w1 = 2 * kPi / spec.wavelength_min;
  double total = 0.0, outside = 0.0, leakage = 0.0;
  for (size_t j = 0; j < est.psd.size(); ++j) {
    total += est.psd[j] * bin;
    if (est.omega[j] < w0 - 6 * bin || est.omega[j] > w1 + 6 * bin) {
      outside += est.psd[j] * bin;
      leakage += ExpectedWelch(spec, est.omega[j], ds, m) * bin;
    }
  }
  std::printf("energy outside the band (beyond ±6 bins): %.3e of the total %.4e m²; expected Hann leakage %.3e\n",
              outside / total, total, leakage / total);
  EXPECT_LT(outside, 2.0 * leakage);
}

TEST(ValidateSyntheticIrregularity, ReportsEveryProblem) {
  SyntheticIrregularitySpec s = Fra6(1.0, 0.5, 1);
  s.fra_class = 7;
  s.sample_spacing = 0.5;
  s.where = {"model.yaml", 12, 5};
  Diagnostics d;
  EXPECT_FALSE(ValidateSyntheticIrregularity(s, "irregularities.synthetic[0]", &d));
  const std::string text = d.Format();
  EXPECT_NE(text.find("model.yaml:12:5: error: irregularities.synthetic[0].fra_class"), std::string::npos) << text;
  EXPECT_NE(text.find("wavelength_max"), std::string::npos) << text;
  EXPECT_NE(text.find("sample_spacing"), std::string::npos) << text;
}

IrregularitySetSpec Constants(double zv, double ya, double c, double g, double length, double taper) {
  IrregularitySetSpec set;
  set.present = true;
  set.taper_length = taper;
  const double values[4] = {zv, ya, c, g};
  const C comps[4] = {C::kVerticalProfile, C::kAlignment, C::kCrossLevel, C::kGauge};
  for (int i = 0; i < 4; ++i) {
    MeasuredIrregularitySpec r;
    r.component = comps[i];
    r.file = "const";
    for (int k = 0; k <= 100; ++k) {
      r.s.push_back(length * k / 100.0);
      r.value.push_back(values[i]);
    }
    set.measured.push_back(r);
  }
  return set;
}

// Signs of irregularity_spec.h: left rail (y_a + g/2, z_v + c/2), right (y_a − g/2, z_v − c/2).
TEST(IrregularityField, CombinesTheComponentsWithTheDocumentedSigns) {
  Diagnostics d;
  const auto f = IrregularityField::Build(Constants(1e-3, 0.5e-3, 2e-3, 4e-3, 100.0, 0.0), 0.0, 100.0, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const RailOffset left = f.Rail(1, 37.3), right = f.Rail(0, 37.3);
  EXPECT_NEAR(left.lateral, 0.5e-3 + 2e-3, 1e-15);
  EXPECT_NEAR(left.vertical, 1e-3 + 1e-3, 1e-15);
  EXPECT_NEAR(right.lateral, 0.5e-3 - 2e-3, 1e-15);
  EXPECT_NEAR(right.vertical, 1e-3 - 1e-3, 1e-15);
  // Cross level is z_left − z_right, gauge the lateral distance change.
  EXPECT_NEAR(left.vertical - right.vertical, 2e-3, 1e-15);
  EXPECT_NEAR(left.lateral - right.lateral, 4e-3, 1e-15);
  EXPECT_EQ(f.Rail(1, 100.5).vertical, 0.0);  // outside the track
}

// Raised-cosine taper: w = (1 − cos(πx/T))/2, so 0 at the ends, ½ at T/2, 1 from T on, with
// slope (π/2T)·v at T/2 and a continuous slope at x = T.
TEST(IrregularityField, TapersBothEndsWithARaisedCosine) {
  Diagnostics d;
  const double T = 10.0, v = 1e-3;
  const auto f = IrregularityField::Build(Constants(v, 0, 0, 0, 200.0, T), 0.0, 200.0, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_NEAR(f.Evaluate(0.0).vertical_profile, 0.0, 1e-18);
  EXPECT_NEAR(f.Evaluate(T / 4).vertical_profile, 0.5 * (1 - std::cos(kPi / 4)) * v, 1e-15);  // a ramp: v/4
  EXPECT_NEAR(f.Evaluate(T / 2).vertical_profile, 0.5 * v, 1e-15);
  EXPECT_NEAR(f.Evaluate(T).vertical_profile, v, 1e-15);
  EXPECT_NEAR(f.Evaluate(100.0).vertical_profile, v, 1e-15);
  EXPECT_NEAR(f.Evaluate(200.0 - T / 2).vertical_profile, 0.5 * v, 1e-15);
  EXPECT_NEAR(f.Evaluate(200.0).vertical_profile, 0.0, 1e-18);
  EXPECT_NEAR(f.EvaluateSlope(T / 2).vertical_profile, kPi / (2 * T) * v, 1e-15);
  EXPECT_NEAR(f.EvaluateSlope(200.0 - T / 2).vertical_profile, -kPi / (2 * T) * v, 1e-15);
  EXPECT_NEAR(f.EvaluateSlope(T - 1e-9).vertical_profile, 0.0, 1e-12);
}

// The run-in of a coupled run: 0 behind s0, the raised cosine over L, then the field itself; the
// slope includes the fade's own derivative (so the contact sees a C¹ rail).
TEST(IrregularityField, RunInFadesTheFieldInAheadOfTheVehicle) {
  Diagnostics d;
  const double v = 1e-3, s0 = 30.0, L = 20.0;
  const auto full = IrregularityField::Build(Constants(v, 0, 0, 0, 200.0, 0.0), 0.0, 200.0, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const auto f = full.WithRunIn(s0, L);
  EXPECT_EQ(f.Evaluate(0.0).vertical_profile, 0.0);
  EXPECT_EQ(f.Evaluate(s0 - 1e-9).vertical_profile, 0.0);
  EXPECT_EQ(f.Rail(0, 10.0).vertical, 0.0);
  EXPECT_NEAR(f.Evaluate(s0 + L / 2).vertical_profile, 0.5 * v, 1e-15);
  EXPECT_NEAR(f.EvaluateSlope(s0 + L / 2).vertical_profile, kPi / (2 * L) * v, 1e-15);
  EXPECT_NEAR(f.Evaluate(s0 + L).vertical_profile, v, 1e-15);
  EXPECT_EQ(f.Evaluate(150.0).vertical_profile, full.Evaluate(150.0).vertical_profile);
  EXPECT_NEAR(f.EvaluateSlope(s0 + L - 1e-9).vertical_profile, 0.0, 1e-12);
  // No fade: the field unchanged.
  EXPECT_EQ(full.WithRunIn(s0, 0.0).Evaluate(s0 + 1e-6).vertical_profile, full.Evaluate(s0 + 1e-6).vertical_profile);
}

/* FRA class 6 in all four components over 300 m with 20 m tapers (seed 9). */
IrregularityField AllFourComponentsOver300m() {
  IrregularitySetSpec set;
  set.present = true;
  set.taper_length = 20.0;
  auto syn = Fra6(1.0, 60.0, 9);
  syn.components = {C::kVerticalProfile, C::kAlignment, C::kCrossLevel, C::kGauge};
  set.synthetic.push_back(syn);
  Diagnostics d;
  auto f = IrregularityField::Build(set, 0.0, 300.0, &d);
  EXPECT_FALSE(d.has_errors()) << d.Format();
  return f;
}

// The slopes the contact uses are the derivatives of the values: central differences inside one
// cubic piece err by h²/6·|v'''| + ε|v|/h ≈ 1e-13 here (h = ds/10⁴), far below the 1e-6 of the
// slope scale asked; and the slope is continuous across grid nodes (C¹ Hermite).
TEST(IrregularityField, SlopesMatchFiniteDifferencesAndAreContinuous) {
  const IrregularityField f = AllFourComponentsOver300m();
  const double ds = f.grid_spacing(), h = ds * 1e-4;
  double scale = 0.0, worst = 0.0, jump = 0.0;
  for (double s = 1.0; s < 299.0; s += 0.731) {
    // Within one cubic piece (a node inside [s − h, s + h] would add the O(h) jump of v'').
    if (std::abs(s / ds - std::round(s / ds)) * ds < 2 * h) continue;
    for (int side = 0; side < 2; ++side) {
      const RailOffset a = f.Rail(side, s + h), b = f.Rail(side, s - h), slope = f.RailSlope(side, s);
      scale = std::max({scale, std::abs(slope.lateral), std::abs(slope.vertical)});
      worst = std::max({worst, std::abs((a.lateral - b.lateral) / (2 * h) - slope.lateral),
                        std::abs((a.vertical - b.vertical) / (2 * h) - slope.vertical)});
    }
  }
  for (double s = 30.0; s < 270.0; s += 10 * ds) {  // grid nodes away from the taper
    const double node = std::round(s / ds) * ds;
    const auto l = f.RailSlope(1, node - 1e-9), r = f.RailSlope(1, node + 1e-9);
    jump = std::max({jump, std::abs(l.vertical - r.vertical), std::abs(l.lateral - r.lateral)});
  }
  std::printf("slope vs central difference: max error %.2e (slope scale %.2e); slope jump at nodes %.2e\n", worst,
              scale, jump);
  EXPECT_LT(worst, 1e-6 * scale);
  EXPECT_LT(jump, 1e-6 * scale);
}

// On the grid the field is the generated realisation, and a measured record whose samples fall
// on the grid is reproduced exactly at its samples.
TEST(IrregularityField, IsExactAtTheSamples) {
  IrregularitySetSpec set;
  set.present = true;
  set.synthetic.push_back(Fra6(1.0, 60.0, 3));
  MeasuredIrregularitySpec rec;
  rec.component = C::kAlignment;
  rec.file = "rec";
  for (int k = 0; k <= 400; ++k) {
    rec.s.push_back(0.25 * k);
    rec.value.push_back(1e-3 * std::sin(0.1 * k) + 2e-4 * std::cos(0.37 * k));
  }
  set.measured.push_back(rec);
  Diagnostics d;
  const auto f = IrregularityField::Build(set, 0.0, 100.0, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  ASSERT_DOUBLE_EQ(f.grid_spacing(), 0.25);
  auto on_grid = set.synthetic[0];
  const auto x = GenerateIrregularity(on_grid, C::kVerticalProfile, 0.0, 401);
  for (size_t k = 0; k < rec.s.size(); ++k) {
    EXPECT_NEAR(f.Evaluate(rec.s[k]).alignment, rec.value[k], 1e-18);
    EXPECT_NEAR(f.Evaluate(rec.s[k]).vertical_profile, x[k], 1e-18);
  }
}

// C²: the curvature d²/ds² is continuous across the grid nodes. One-sided differences of the
// slope over h = 10⁻⁴·Δs just left and right of a node differ by ≈ h·|v‴| for a C² spline
// (≈ 10⁻⁴ of the curvature scale here); a C¹ Hermite with finite-difference slopes jumps by the
// order of the curvature itself there.
TEST(IrregularityField, CurvatureIsContinuousAcrossGridNodes) {
  const IrregularityField f = AllFourComponentsOver300m();
  const double ds = f.grid_spacing(), h = 1e-4 * ds;
  double scale = 0.0, jump = 0.0;
  for (double s = 30.0; s < 270.0; s += 3 * ds) {  // grid nodes away from the taper
    const double node = std::round(s / ds) * ds;
    for (int side = 0; side < 2; ++side) {
      const RailOffset l = f.RailSlope(side, node - h), m = f.RailSlope(side, node), r = f.RailSlope(side, node + h);
      const double kl_v = (m.vertical - l.vertical) / h, kr_v = (r.vertical - m.vertical) / h;
      const double kl_l = (m.lateral - l.lateral) / h, kr_l = (r.lateral - m.lateral) / h;
      scale = std::max({scale, std::abs(kl_v), std::abs(kl_l)});
      jump = std::max({jump, std::abs(kr_v - kl_v), std::abs(kr_l - kl_l)});
    }
  }
  std::printf("curvature jump at grid nodes: max %.3e 1/m, curvature scale %.3e 1/m (ratio %.2e)\n", jump, scale,
              jump / scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(jump, 1e-3 * scale);
}

/* Max |error| of the value and of the slope of the field built from the record
   A cos(2π s / 1 m) sampled every h on [0, 20 m] (no taper), over 20001 irregularly placed
   points, in the interior (2–18 m) and on the whole record; the grid is the record's own
   (grid = 0) or a finer one forced by a zero synthetic contribution. */
struct CosineErrors {
  double inner_value{0.0}, inner_slope{0.0}, all_value{0.0}, all_slope{0.0};
};
CosineErrors CosineRecordErrors(double h, double grid) {
  const double a = 1e-3, k = 2 * kPi, length = 20.0;
  IrregularitySetSpec set;
  set.present = true;
  MeasuredIrregularitySpec rec;
  rec.component = C::kVerticalProfile;
  rec.file = "cosine";
  const int n = static_cast<int>(std::lround(length / h));
  for (int i = 0; i <= n; ++i) {
    rec.s.push_back(length * i / n);
    rec.value.push_back(a * std::cos(k * rec.s.back()));
  }
  set.measured.push_back(rec);
  if (grid > 0.0) {
    auto zero = Fra6(1.0, 60.0, 1);
    zero.sample_spacing = grid;
    zero.scale = 0.0;
    zero.num_frequencies = 1;
    set.synthetic.push_back(zero);
  }
  Diagnostics d;
  const auto f = IrregularityField::Build(set, 0.0, length, &d);
  EXPECT_FALSE(d.has_errors()) << d.Format();
  CosineErrors e;
  for (int i = 0; i <= 20000; ++i) {
    const double s = length * (i + 0.5 * std::sin(i)) / 20000;  // irregular points, nodes and ends included
    if (s < 0.0 || s > length) continue;
    const double ev = std::abs(f.Evaluate(s).vertical_profile - a * std::cos(k * s));
    const double es = std::abs(f.EvaluateSlope(s).vertical_profile + a * k * std::sin(k * s));
    e.all_value = std::max(e.all_value, ev);
    e.all_slope = std::max(e.all_slope, es);
    if (s > 2.0 && s < 18.0) {
      e.inner_value = std::max(e.inner_value, ev);
      e.inner_slope = std::max(e.inner_slope, es);
    }
  }
  return e;
}

// The cubic spline's error is O(h⁴) in the value and O(h³) in the slope; the observed orders
// log(e₁/e₂)/log 5 must exceed 3.7 and 2.7 (the C¹ Hermite with central-difference slopes gives
// 3 and 2): from h = 0.25 m to 0.05 m (4 and 20 samples per wavelength) in the interior, and
// from 0.05 m to 0.01 m on the whole record (the not-a-knot ends are 4th order too, but at 4
// samples per wavelength not yet asymptotic there). Both on the record's own grid and for a
// record resampled onto a finer grid (0.002 m), where the record's spline (EvaluateRecord) sets
// the error.
TEST(IrregularityField, SplineConvergesAtFourthOrderInValueAndThirdInSlope) {
  const auto order = [](double coarse, double fine) { return std::log(coarse / fine) / std::log(5.0); };
  for (const double grid : {0.0, 0.002}) {
    const CosineErrors e1 = CosineRecordErrors(0.25, grid), e2 = CosineRecordErrors(0.05, grid),
                       e3 = CosineRecordErrors(0.01, grid);
    std::printf(
        "cosine λ = 1 m, A = 1 mm, %s:\n  interior: h = 0.25 m value %.3e m slope %.3e, h = 0.05 m %.3e m "
        "%.3e: orders %.2f, %.2f\n  whole record: h = 0.05 m value %.3e m slope %.3e, h = 0.01 m %.3e m "
        "%.3e: orders %.2f, %.2f (h = 0.25 m: %.3e m, %.3e)\n",
        grid > 0.0 ? "resampled on a 0.002 m grid" : "on its own grid", e1.inner_value, e1.inner_slope, e2.inner_value,
        e2.inner_slope, order(e1.inner_value, e2.inner_value), order(e1.inner_slope, e2.inner_slope), e2.all_value,
        e2.all_slope, e3.all_value, e3.all_slope, order(e2.all_value, e3.all_value), order(e2.all_slope, e3.all_slope),
        e1.all_value, e1.all_slope);
    EXPECT_GT(order(e1.inner_value, e2.inner_value), 3.7);
    EXPECT_GT(order(e1.inner_slope, e2.inner_slope), 2.7);
    EXPECT_GT(order(e2.all_value, e3.all_value), 3.7);
    EXPECT_GT(order(e2.all_slope, e3.all_slope), 2.7);
  }
}

// The not-a-knot spline reproduces a cubic exactly: a record of p(s) = a + b s + c s² + d s³ on
// non-uniform samples, resampled onto a 0.01 m grid, gives p and p' to rounding (the previous
// three-point-slope Hermite did not: its slopes are exact for parabolas only).
TEST(IrregularityField, ReproducesACubicFromANonUniformRecord) {
  const auto p = [](double s) { return 1e-3 * (0.5 + 0.2 * s - 0.03 * s * s + 0.001 * s * s * s); };
  const auto dp = [](double s) { return 1e-3 * (0.2 - 0.06 * s + 0.003 * s * s); };
  IrregularitySetSpec set;
  set.present = true;
  MeasuredIrregularitySpec rec;
  rec.component = C::kGauge;
  rec.file = "cubic";
  for (int k = 0; k <= 40; ++k) {
    rec.s.push_back(k == 40 ? 20.0 : 0.5 * k + 0.15 * std::sin(1.7 * k) * (k > 0));
    rec.value.push_back(p(rec.s.back()));
  }
  set.measured.push_back(rec);
  auto zero = Fra6(1.0, 60.0, 1);
  zero.sample_spacing = 0.01;
  zero.scale = 0.0;
  zero.num_frequencies = 1;
  set.synthetic.push_back(zero);
  Diagnostics d;
  const auto f = IrregularityField::Build(set, 0.0, 20.0, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  double e_value = 0.0, e_slope = 0.0;
  for (double s = 0.0; s <= 20.0; s += 0.0137) {
    e_value = std::max(e_value, std::abs(f.Evaluate(s).gauge - p(s)));
    e_slope = std::max(e_slope, std::abs(f.EvaluateSlope(s).gauge - dp(s)));
  }
  std::printf("cubic from a non-uniform record: value error %.2e m, slope error %.2e\n", e_value, e_slope);
  EXPECT_LT(e_value, 1e-15);
  EXPECT_LT(e_slope, 1e-13);
}

// A cosine with a whole number of periods in the record lies on one DFT bin: inside the band
// its σ is A/√2, outside 0.
TEST(BandPassSigma, KeepsExactlyTheCosinesInsideTheBand) {
  const double ds = 0.25, a = 2e-3;
  const int n = 4000;  // 1000 m
  std::vector<double> inside(n), outside(n);
  for (int i = 0; i < n; ++i) {
    const double s = i * ds;
    inside[static_cast<size_t>(i)] = a * std::cos(2 * kPi * s / 10.0 + 0.3) + 1e-3;  // the mean is removed too
    outside[static_cast<size_t>(i)] = a * std::cos(2 * kPi * s / 2.0) + a * std::cos(2 * kPi * s / 40.0 + 1.0);
  }
  EXPECT_NEAR(BandPassSigma(inside, ds, kBandD1Min, kBandD1Max), a / std::sqrt(2.0), 1e-12 * a);
  EXPECT_NEAR(BandPassSigma(outside, ds, kBandD1Min, kBandD1Max), 0.0, 1e-12 * a);
  EXPECT_NEAR(BandPassSigma(outside, ds, kBandD2Min, kBandD2Max), a / std::sqrt(2.0), 1e-12 * a);
}

/* σ_D1 of one realisation (band-passed, BandPassSigma) against the spectral one
   (IrregularityBandSigma), as the relative difference, with the 3-sigma tolerance: for a
   Gaussian process the sample variance over a length L has Var ≈ (2π/L)∫ S² dΩ (one-sided S;
   the sum of cosines with deterministic amplitudes scatters less), so the σ of one realisation
   has relative standard deviation ≈ ½ sqrt(2π ∫S² dΩ / L) / ∫S dΩ. */
void CheckRealisedD1(const SyntheticIrregularitySpec& spec, C component, double realised_scale, bool expect_pass) {
  const int n = 40001;  // 20 km at 0.5 m
  auto realised = spec;
  realised.scale = realised_scale;
  const auto x = GenerateIrregularity(realised, component, 0.0, n);
  const double measured = BandPassSigma(x, spec.sample_spacing, kBandD1Min, kBandD1Max);
  const double target = IrregularityBandSigma(spec, component, kBandD1Min, kBandD1Max);
  const double w0 = 2 * kPi / kBandD1Max, w1 = 2 * kPi / kBandD1Min;
  double s1 = 0.0, s2 = 0.0;
  const int steps = 20000;
  for (int i = 0; i <= steps; ++i) {
    const double w = w0 + (w1 - w0) * i / steps;
    const double psd = spec.scale * spec.scale * IrregularityPsd(spec.spectrum, spec.fra_class, component, w);
    const double weight = (i == 0 || i == steps ? 0.5 : 1.0) * (w1 - w0) / steps;
    s1 += weight * psd;
    s2 += weight * psd * psd;
  }
  const double length = n * spec.sample_spacing;
  const double rel_sd = 0.5 * std::sqrt(2 * kPi * s2 / length) / s1;
  const double rel = (measured - target) / target;
  std::printf(
      "%s %s σ_D1: realised %.4f mm, spectral %.4f mm (√∫S %.4f mm), difference %+.2f %%, "
      "tolerance 3σ = %.2f %%\n",
      SpectrumName(spec.spectrum), ComponentName(component), 1e3 * measured, 1e3 * target, 1e3 * std::sqrt(s1),
      100 * rel, 300 * rel_sd);
  if (expect_pass) {
    EXPECT_LT(std::abs(rel), 3 * rel_sd);
  } else {
    EXPECT_GT(std::abs(rel), 3 * rel_sd);
  }
}

TEST(IrregularityBandSigma, RealisedD1SigmaOfALongRealisationMatchesTheSpectralOne) {
  auto fra4 = Fra6(2.0, 120.0, 2024);
  fra4.fra_class = 4;
  fra4.sample_spacing = 0.5;
  fra4.num_frequencies = 4096;
  CheckRealisedD1(fra4, C::kVerticalProfile, 1.0, true);
  auto db = fra4;
  db.spectrum = IrregularitySpectrum::kDbHigh;
  db.seed = 7;
  CheckRealisedD1(db, C::kAlignment, 1.0, true);
  CheckRealisedD1(db, C::kVerticalProfile, 1.0, true);
  // A deliberately wrong realisation (10 % too large) is caught.
  CheckRealisedD1(db, C::kVerticalProfile, 1.1, false);
  // The band is intersected with the spec's: nothing of D1 in a 30–120 m realisation.
  auto long_waves = db;
  long_waves.wavelength_min = 30.0;
  EXPECT_EQ(IrregularityBandSigma(long_waves, C::kVerticalProfile, kBandD1Min, kBandD1Max), 0.0);
}

TEST(IrregularityField, ReportsARecordOutsideTheTrackAndATooLongTaper) {
  auto set = Constants(1e-3, 0, 0, 0, 100.0, 60.0);
  for (auto& r : set.measured) {
    for (double& s : r.s) s += 500.0;
    r.where = {"model.yaml", 30, 7};
  }
  Diagnostics d;
  const auto f = IrregularityField::Build(set, 0.0, 100.0, &d);
  EXPECT_TRUE(f.empty());
  const std::string text = d.Format();
  EXPECT_NE(text.find("model.yaml:30:7: error: irregularities.measured[0]"), std::string::npos) << text;
  EXPECT_NE(text.find("outside the track"), std::string::npos) << text;
  EXPECT_NE(text.find("taper_length"), std::string::npos) << text;
}

}  // namespace
}  // namespace ferro::track
