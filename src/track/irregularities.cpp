#include "track/irregularities.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <random>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <fmt/format.h>
#include <unsupported/Eigen/FFT>

namespace ferro::track {
namespace {

constexpr double kPi = 3.14159265358979323846;

/* FRA (Hamid et al. 1980/81 as quoted in the secondary literature, docs/geometry.md §3.2):
   A in cm²·rad/m per class 1..6, k = 0.25, Ω in rad/m, S in cm²/(rad/m). */
constexpr double kFraAv[6] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
constexpr double kFraAa[6] = {3.3634, 1.2107, 0.4128, 0.3027, 0.0762, 0.0339};
constexpr double kFraK = 0.25;
constexpr double kFraOmegaC = 0.8245;
constexpr double kFraOmegaS = 0.4380;
constexpr double kCm2ToM2 = 1.0e-4;

/* German / ERRI B176 (docs/geometry.md §3.3): A in m·rad, Ω in rad/m, S in m²/(rad/m). */
constexpr double kDbOmegaC = 0.8246;
constexpr double kDbOmegaR = 0.0206;
constexpr double kDbOmegaS = 0.4380;
struct DbLevel {
  double Av, Aa, Ag;
};
constexpr DbLevel kDbLow{4.032e-7, 2.119e-7, 5.32e-8};
constexpr DbLevel kDbHigh{1.080e-6, 6.125e-7, 1.032e-7};

constexpr int kMinFrequencies = 256;
constexpr int kMaxFrequencies = 65536;
constexpr long kMaxGridPoints = 20'000'000;
/* The sum of cosines is advanced by complex rotation; re-seeded exactly this often so the
   rounding of the recurrence stays at machine precision. */
constexpr int kRecurrenceRestart = 1024;

int ComponentIndex(IrregularityComponent c) { return static_cast<int>(c); }

/* A uniform double in [0, 1) from the top 53 bits: the same on every platform (unlike
   std::uniform_real_distribution, whose algorithm is not specified). */
double Uniform01(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

/* Second derivatives M_i of the not-a-knot cubic spline through (s_i, y_i), i = 0..n−1, with
   the interval lengths h(i) = s_{i+1} − s_i (> 0): the continuity of the first derivative at the
   inner nodes,
     h_{i−1} M_{i−1} + 2(h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (d_i − d_{i−1}),  d_i = (y_{i+1} − y_i)/h_i,
   closed by a continuous third derivative at s_1 and s_{n−2} (not-a-knot: the first two and the
   last two pieces are one cubic each, so a cubic is reproduced exactly and the error is O(h⁴)
   up to the ends). M_0 and M_{n−1} are eliminated from the first and last rows, which leaves a
   row-diagonally-dominant tridiagonal system for M_1..M_{n−2}, solved by the Thomas algorithm.
   n = 2: a straight line (M = 0); n = 3: the parabola through the three points. */
template <typename Spacing>
std::vector<double> SplineCurvatures(const std::vector<double>& y, Spacing h) {
  const size_t n = y.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  const auto d = [&](size_t i) { return (y[i + 1] - y[i]) / h(i); };
  if (n == 3) {
    const double c = 2.0 * (d(1) - d(0)) / (h(0) + h(1));
    m.assign(3, c);
    return m;
  }
  // Rows i = 1..n−2 (unknowns M_1..M_{n−2}): sub-diagonal a, diagonal b, super-diagonal c, rhs r.
  const size_t k = n - 2;
  std::vector<double> c(k, 0.0), r(k, 0.0);
  double b_prev = 0.0;
  for (size_t j = 0; j < k; ++j) {
    const size_t i = j + 1;
    const double h0 = h(i - 1), h1 = h(i);
    double a = h0, b = 2.0 * (h0 + h1), cc = h1;
    if (i == 1) {  // M_0 = ((h_0 + h_1) M_1 − h_0 M_2) / h_1
      b += h0 * (h0 + h1) / h1;
      cc -= h0 * h0 / h1;
      a = 0.0;
    }
    if (i == n - 2) {  // M_{n−1} = ((h_{n−3} + h_{n−2}) M_{n−2} − h_{n−2} M_{n−3}) / h_{n−3}
      b += h1 * (h0 + h1) / h0;
      a -= h1 * h1 / h0;
      cc = 0.0;
    }
    double rhs = 6.0 * (d(i) - d(i - 1));
    // Forward elimination.
    if (j > 0) {
      const double f = a / b_prev;
      b -= f * c[j - 1];
      rhs -= f * r[j - 1];
    }
    c[j] = cc;
    r[j] = rhs;
    b_prev = b;
    m[i] = b;  // the eliminated diagonal, kept for the back substitution
  }
  for (size_t j = k; j-- > 0;) {
    const size_t i = j + 1;
    const double next = j + 1 < k ? m[i + 1] : 0.0;
    m[i] = (r[j] - c[j] * next) / m[i];
  }
  m[0] = ((h(0) + h(1)) * m[1] - h(0) * m[2]) / h(1);
  const double ha = h(n - 3), hb = h(n - 2);
  m[n - 1] = ((ha + hb) * m[n - 2] - hb * m[n - 3]) / ha;
  return m;
}

/* The cubic spline piece on [s_i, s_i + h] at t = (s − s_i)/h ∈ [0, 1], from the end values y0, y1
   and second derivatives m0, m1: value and d/ds. */
void SplinePiece(double t, double h, double y0, double y1, double m0, double m1, double* v, double* dv) {
  const double u = 1.0 - t;
  const double h2 = h * h / 6.0;
  *v = u * y0 + t * y1 + h2 * ((u * u * u - u) * m0 + (t * t * t - t) * m1);
  *dv = (y1 - y0) / h + h / 6.0 * ((1.0 - 3.0 * u * u) * m0 + (3.0 * t * t - 1.0) * m1);
}

/* A measured record at s by the not-a-knot cubic spline through its samples (second
   derivatives m from SplineCurvatures); 0 outside the record. */
double EvaluateRecord(const MeasuredIrregularitySpec& r, const std::vector<double>& m, double s) {
  if (s < r.s.front() || s > r.s.back()) return 0.0;
  const auto it = std::upper_bound(r.s.begin(), r.s.end(), s);
  size_t i = static_cast<size_t>(std::distance(r.s.begin(), it));
  i = std::clamp<size_t>(i, 1, r.s.size() - 1) - 1;
  const double h = r.s[i + 1] - r.s[i];
  double v = 0.0, dv = 0.0;
  SplinePiece((s - r.s[i]) / h, h, r.value[i], r.value[i + 1], m[i], m[i + 1], &v, &dv);
  return v;
}

/* Wavelength band [lambda_min, lambda_max] as a band of Ω, intersected with the spec's band;
   false if empty. */
bool BandOmega(const SyntheticIrregularitySpec& spec, double lambda_min, double lambda_max, double* w0, double* w1) {
  const double l0 = std::max(lambda_min, spec.wavelength_min), l1 = std::min(lambda_max, spec.wavelength_max);
  if (!(l1 > l0) || !(l0 > 0.0)) return false;
  *w0 = 2.0 * kPi / l1;
  *w1 = 2.0 * kPi / l0;
  return true;
}

/* The smallest n' ≥ n with no prime factor above 5 (a fast FFT length for Eigen's kissfft). */
size_t FastFftLength(size_t n) {
  for (size_t m = std::max<size_t>(n, 1);; ++m) {
    size_t r = m;
    for (size_t p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

std::string ComponentKey(const std::string& base, size_t i) { return fmt::format("{}[{}]", base, i); }

}  // namespace

const char* ComponentName(IrregularityComponent component) {
  switch (component) {
    case IrregularityComponent::kVerticalProfile: return "vertical_profile";
    case IrregularityComponent::kAlignment: return "alignment";
    case IrregularityComponent::kCrossLevel: return "cross_level";
    case IrregularityComponent::kGauge: return "gauge";
  }
  return "?";
}

const char* SpectrumName(IrregularitySpectrum spectrum) {
  switch (spectrum) {
    case IrregularitySpectrum::kFra: return "fra";
    case IrregularitySpectrum::kDbLow: return "db_low";
    case IrregularitySpectrum::kDbHigh: return "db_high";
  }
  return "?";
}

double IrregularityPsd(IrregularitySpectrum spectrum, int fra_class, IrregularityComponent component, double omega) {
  const double w2 = omega * omega;
  if (spectrum == IrregularitySpectrum::kFra) {
    const int i = std::clamp(fra_class, 1, 6) - 1;
    const double c2 = kFraOmegaC * kFraOmegaC, s2 = kFraOmegaS * kFraOmegaS;
    switch (component) {
      case IrregularityComponent::kVerticalProfile: return kCm2ToM2 * kFraK * kFraAv[i] * c2 / (w2 * (w2 + c2));
      case IrregularityComponent::kAlignment: return kCm2ToM2 * kFraK * kFraAa[i] * c2 / (w2 * (w2 + c2));
      case IrregularityComponent::kCrossLevel: return kCm2ToM2 * 4.0 * kFraK * kFraAv[i] * c2 / ((w2 + c2) * (w2 + s2));
      case IrregularityComponent::kGauge: return kCm2ToM2 * 4.0 * kFraK * kFraAv[i] * s2 / ((w2 + c2) * (w2 + s2));
    }
    return 0.0;
  }
  const DbLevel& a = spectrum == IrregularitySpectrum::kDbLow ? kDbLow : kDbHigh;
  const double c2 = kDbOmegaC * kDbOmegaC, r2 = kDbOmegaR * kDbOmegaR, s2 = kDbOmegaS * kDbOmegaS;
  switch (component) {
    case IrregularityComponent::kVerticalProfile: return a.Av * c2 / ((w2 + r2) * (w2 + c2));
    case IrregularityComponent::kAlignment: return a.Aa * c2 / ((w2 + r2) * (w2 + c2));
    // The source gives the cross-level angle (Av/b²)·…; the height difference c = 2b·angle has
    // 4b² times that PSD, so b cancels.
    case IrregularityComponent::kCrossLevel: return 4.0 * a.Av * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2));
    case IrregularityComponent::kGauge: return a.Ag * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2));
  }
  return 0.0;
}

double IrregularityBandVariance(IrregularitySpectrum spectrum, int fra_class, IrregularityComponent component,
                                double omega_min, double omega_max) {
  const auto f = [&](double w) { return IrregularityPsd(spectrum, fra_class, component, w); };
  // Integrate in log Ω: the spectra span decades and fall as Ω⁻⁴.
  const auto g = [&](double u) {
    const double w = std::exp(u);
    return f(w) * w;
  };
  return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(g, std::log(omega_min), std::log(omega_max), 15,
                                                                       1e-12);
}

bool ValidateSyntheticIrregularity(const SyntheticIrregularitySpec& spec, const std::string& key_path,
                                   Diagnostics* diagnostics) {
  const int before = diagnostics->error_count();
  if (spec.spectrum == IrregularitySpectrum::kFra && (spec.fra_class < 1 || spec.fra_class > 6))
    diagnostics->Error(spec.where, key_path + ".fra_class",
                       fmt::format("FRA track class out of range; expected an integer 1..6, got {}", spec.fra_class));
  if (spec.components.empty())
    diagnostics->Error(spec.where, key_path + ".components",
                       "no component to generate; expected at least one of vertical_profile, alignment, cross_level, "
                       "gauge, got none");
  if (!(spec.wavelength_min > 0.0) || !std::isfinite(spec.wavelength_min))
    diagnostics->Error(spec.where, key_path + ".wavelength_min",
                       fmt::format("expected a wavelength > 0 m, got {}", spec.wavelength_min));
  if (!(spec.wavelength_max > spec.wavelength_min) || !std::isfinite(spec.wavelength_max))
    diagnostics->Error(spec.where, key_path + ".wavelength_max",
                       fmt::format("empty band; expected wavelength_max > wavelength_min = {} m, got {} m",
                                   spec.wavelength_min, spec.wavelength_max));
  if (!(spec.sample_spacing > 0.0) || !(spec.sample_spacing <= spec.wavelength_min / 4.0))
    diagnostics->Error(spec.where, key_path + ".sample_spacing",
                       fmt::format("expected 0 < spacing ≤ wavelength_min/4 = {} m (at least 4 samples on the "
                                   "shortest wavelength), got {} m",
                                   spec.wavelength_min / 4.0, spec.sample_spacing));
  if (spec.num_frequencies != 0 && (spec.num_frequencies < 1 || spec.num_frequencies > kMaxFrequencies))
    diagnostics->Error(spec.where, key_path + ".num_frequencies",
                       fmt::format("expected 0 (automatic) or 1..{}, got {}", kMaxFrequencies, spec.num_frequencies));
  if (!std::isfinite(spec.scale))
    diagnostics->Error(spec.where, key_path + ".scale", fmt::format("expected a finite number, got {}", spec.scale));
  return diagnostics->error_count() == before;
}

std::vector<double> GenerateIrregularity(const SyntheticIrregularitySpec& spec, IrregularityComponent component,
                                         double s_begin, int n) {
  std::vector<double> x(static_cast<size_t>(std::max(n, 0)), 0.0);
  if (n <= 0) return x;
  const double ds = spec.sample_spacing;
  const double omega_min = 2.0 * kPi / spec.wavelength_max;
  const double omega_max = 2.0 * kPi / spec.wavelength_min;
  int num = spec.num_frequencies;
  if (num == 0) {
    const double length = std::max(n * ds, spec.wavelength_max);
    const double count = std::ceil((omega_max - omega_min) / (kPi / length));
    num = static_cast<int>(std::clamp(count, double{kMinFrequencies}, double{kMaxFrequencies}));
  }
  const double d_omega = (omega_max - omega_min) / num;

  // Each component has its own stream, so adding a component does not change the others.
  std::mt19937_64 engine(spec.seed ^
                         (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(ComponentIndex(component) + 1)));
  std::vector<double> omega(static_cast<size_t>(num)), amplitude(static_cast<size_t>(num)),
      phase(static_cast<size_t>(num));
  for (int k = 0; k < num; ++k) {
    const double jitter = Uniform01(engine);  // Uniform inside the bin: no period 2π/ΔΩ, and E[Σ S ΔΩ] = ∫ S.
    const double phi = 2.0 * kPi * Uniform01(engine);
    const double w = omega_min + (k + jitter) * d_omega;
    omega[static_cast<size_t>(k)] = w;
    const double psd = IrregularityPsd(spec.spectrum, spec.fra_class, component, w);
    amplitude[static_cast<size_t>(k)] = spec.scale * std::sqrt(2.0 * psd * d_omega);
    phase[static_cast<size_t>(k)] = phi;
  }

  // x_j = Re Σ_k z_k e^{iΩ_k j ds}: one complex rotation per cosine and sample instead of a cos().
  std::vector<std::complex<double>> z(static_cast<size_t>(num)), rot(static_cast<size_t>(num));
  for (size_t k = 0; k < z.size(); ++k) rot[k] = std::polar(1.0, omega[k] * ds);
  for (int j = 0; j < n; ++j) {
    if (j % kRecurrenceRestart == 0) {
      const double s = s_begin + j * ds;
      for (size_t k = 0; k < z.size(); ++k)
        z[k] = std::polar(amplitude[k], std::fmod(omega[k] * s, 2.0 * kPi) + phase[k]);
    }
    double sum = 0.0;
    for (size_t k = 0; k < z.size(); ++k) {
      sum += z[k].real();
      z[k] *= rot[k];
    }
    x[static_cast<size_t>(j)] = sum;
  }
  return x;
}

double IrregularityBandSigma(const SyntheticIrregularitySpec& spec, IrregularityComponent component, double lambda_min,
                             double lambda_max) {
  double w0 = 0.0, w1 = 0.0;
  if (!BandOmega(spec, lambda_min, lambda_max, &w0, &w1)) return 0.0;
  return std::abs(spec.scale) * std::sqrt(IrregularityBandVariance(spec.spectrum, spec.fra_class, component, w0, w1));
}

double BandPassSigma(const std::vector<double>& x, double ds, double lambda_min, double lambda_max) {
  const size_t n = x.size();
  if (n < 2 || !(ds > 0.0) || !(lambda_max > lambda_min) || !(lambda_min > 0.0)) return 0.0;
  const size_t m = FastFftLength(n);
  std::vector<double> padded(m, 0.0);
  std::copy(x.begin(), x.end(), padded.begin());
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);
  // Bin j (and its mirror m − j) is at Ω_j = 2π j/(m ds), wavelength m ds / j.
  const double length = static_cast<double>(m) * ds;
  for (size_t j = 0; j < m; ++j) {
    const size_t jj = std::min(j, m - j);
    const double lambda = jj == 0 ? std::numeric_limits<double>::infinity() : length / static_cast<double>(jj);
    if (lambda < lambda_min || lambda > lambda_max) spectrum[j] = 0.0;
  }
  fft.inv(padded, spectrum);
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) sum += padded[i] * padded[i];
  return std::sqrt(sum / static_cast<double>(n));
}

PsdEstimate EstimatePsdWelch(const std::vector<double>& x, double ds, int segment) {
  PsdEstimate out;
  const int m = segment;
  if (m < 16 || m % 2 != 0 || static_cast<size_t>(m) > x.size() || !(ds > 0.0)) return out;
  std::vector<double> window(static_cast<size_t>(m));
  double w2 = 0.0;
  for (int i = 0; i < m; ++i) {
    window[static_cast<size_t>(i)] = 0.5 * (1.0 - std::cos(2.0 * kPi * i / m));  // periodic Hann
    w2 += window[static_cast<size_t>(i)] * window[static_cast<size_t>(i)];
  }
  const int half = m / 2;
  out.omega.resize(static_cast<size_t>(half));
  out.psd.assign(static_cast<size_t>(half), 0.0);
  for (int j = 1; j <= half; ++j) out.omega[static_cast<size_t>(j - 1)] = 2.0 * kPi * j / (m * ds);
  Eigen::FFT<double> fft;
  std::vector<double> seg(static_cast<size_t>(m));
  std::vector<std::complex<double>> spec;
  int count = 0;
  for (size_t start = 0; start + static_cast<size_t>(m) <= x.size(); start += static_cast<size_t>(half)) {
    for (size_t i = 0; i < seg.size(); ++i) seg[i] = x[start + i] * window[i];
    fft.fwd(spec, seg);
    for (int j = 1; j <= half; ++j) {
      // One-sided: bins j and m−j folded (the Nyquist bin has no mirror).
      const double factor = j == half ? 1.0 : 2.0;
      out.psd[static_cast<size_t>(j - 1)] += factor * ds * std::norm(spec[static_cast<size_t>(j)]) / (2.0 * kPi * w2);
    }
    ++count;
  }
  for (double& p : out.psd) p /= count;
  return out;
}

IrregularityField IrregularityField::Build(const IrregularitySetSpec& spec, double s_begin, double s_end,
                                           Diagnostics* diagnostics) {
  IrregularityField field;
  if (!spec.present || (spec.measured.empty() && spec.synthetic.empty())) return field;
  const int errors_before = diagnostics->error_count();
  const double length = s_end - s_begin;
  if (!(length > 0.0)) {
    diagnostics->Error(
        spec.where, "irregularities",
        fmt::format("the track has no length; expected s_end > s_begin, got [{}, {}] m", s_begin, s_end));
    return field;
  }
  if (!(spec.taper_length >= 0.0) || 2.0 * spec.taper_length > length)
    diagnostics->Error(spec.where, "irregularities.taper_length",
                       fmt::format("expected 0 ≤ taper_length ≤ half the track length ({} m), got {} m", length / 2.0,
                                   spec.taper_length));

  double ds = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < spec.synthetic.size(); ++i) {
    const auto& syn = spec.synthetic[i];
    if (ValidateSyntheticIrregularity(syn, ComponentKey("irregularities.synthetic", i), diagnostics))
      ds = std::min(ds, syn.sample_spacing);
  }
  for (size_t i = 0; i < spec.measured.size(); ++i) {
    const auto& rec = spec.measured[i];
    const std::string key = ComponentKey("irregularities.measured", i);
    bool ok = rec.s.size() >= 2 && rec.s.size() == rec.value.size();
    for (size_t k = 1; ok && k < rec.s.size(); ++k) ok = rec.s[k] > rec.s[k - 1];
    if (!ok) {
      diagnostics->Error(rec.where, key,
                         fmt::format("the record of '{}' is not usable; expected at least 2 samples with strictly "
                                     "increasing distance, got {} samples",
                                     rec.file, rec.s.size()));
      continue;
    }
    if (rec.s.back() <= s_begin || rec.s.front() >= s_end) {
      diagnostics->Error(rec.where, key,
                         fmt::format("the record '{}' lies outside the track; expected it to overlap [{}, {}] m, got "
                                     "[{}, {}] m (check s_offset and the distance unit)",
                                     rec.file, s_begin, s_end, rec.s.front(), rec.s.back()));
      continue;
    }
    for (size_t k = 1; k < rec.s.size(); ++k) ds = std::min(ds, rec.s[k] - rec.s[k - 1]);
    // Outside its span a record contributes 0: a non-zero end value inside the (untapered)
    // track is a step in the rail, which the user should know about.
    const double tol = 1e-6;
    if (rec.s.front() > s_begin + spec.taper_length && std::abs(rec.value.front()) > tol)
      diagnostics->Warning(rec.where, key,
                           fmt::format("the record starts at s = {} m inside the track with value {} m: the rail steps "
                                       "from 0 there (extend the record, or start it at 0)",
                                       rec.s.front(), rec.value.front()));
    if (rec.s.back() < s_end - spec.taper_length && std::abs(rec.value.back()) > tol)
      diagnostics->Warning(rec.where, key,
                           fmt::format("the record ends at s = {} m inside the track with value {} m: the rail steps "
                                       "to 0 there (extend the record, or end it at 0)",
                                       rec.s.back(), rec.value.back()));
  }
  if (diagnostics->error_count() > errors_before) return field;

  const double cells = std::ceil(length / ds - 1e-9);
  if (cells + 1 > static_cast<double>(kMaxGridPoints)) {
    diagnostics->Error(spec.where, "irregularities",
                       fmt::format("too many samples: a {} m track at {} m spacing needs {} samples; expected at most "
                                   "{} (increase sample_spacing or wavelength_min)",
                                   length, ds, cells + 1, kMaxGridPoints));
    return field;
  }
  const int n = static_cast<int>(cells) + 1;
  field.s_begin_ = s_begin;
  field.s_end_ = s_end;
  field.taper_ = spec.taper_length;
  field.ds_ = length / cells;
  for (auto& v : field.values_) v.assign(static_cast<size_t>(n), 0.0);

  for (const auto& syn : spec.synthetic) {
    SyntheticIrregularitySpec on_grid = syn;
    on_grid.sample_spacing = field.ds_;
    for (const auto component : syn.components) {
      const std::vector<double> x = GenerateIrregularity(on_grid, component, s_begin, n);
      auto& v = field.values_[ComponentIndex(component)];
      for (size_t j = 0; j < v.size(); ++j) v[j] += x[j];
    }
  }
  for (const auto& rec : spec.measured) {
    const std::vector<double> m = SplineCurvatures(rec.value, [&](size_t i) { return rec.s[i + 1] - rec.s[i]; });
    auto& v = field.values_[ComponentIndex(rec.component)];
    for (size_t j = 0; j < v.size(); ++j) v[j] += EvaluateRecord(rec, m, s_begin + static_cast<double>(j) * field.ds_);
  }
  for (int c = 0; c < 4; ++c)
    field.curvatures_[c] = SplineCurvatures(field.values_[c], [h = field.ds_](size_t) { return h; });
  field.empty_ = false;
  return field;
}

IrregularityField IrregularityField::WithRunIn(double s_run_in, double length) const {
  FERRO_THROW_UNLESS(length >= 0.0, "WithRunIn: the run-in length must be ≥ 0");
  IrregularityField out = *this;
  out.run_in_begin_ = s_run_in;
  out.run_in_length_ = length;
  return out;
}

void IrregularityField::Taper(double s, double* w, double* dw) const {
  *w = 1.0;
  *dw = 0.0;
  if (taper_ > 0.0) {
    const double a = s - s_begin_, b = s_end_ - s;
    if (a < taper_) {
      *w = 0.5 * (1.0 - std::cos(kPi * a / taper_));
      *dw = 0.5 * kPi / taper_ * std::sin(kPi * a / taper_);
    } else if (b < taper_) {
      *w = 0.5 * (1.0 - std::cos(kPi * b / taper_));
      *dw = -0.5 * kPi / taper_ * std::sin(kPi * b / taper_);
    }
  }
  // The run-in fade multiplies the taper.
  const double x = s - run_in_begin_;
  if (x < 0.0) {
    *w = 0.0;
    *dw = 0.0;
  } else if (x < run_in_length_) {
    const double r = 0.5 * (1.0 - std::cos(kPi * x / run_in_length_));
    const double dr = 0.5 * kPi / run_in_length_ * std::sin(kPi * x / run_in_length_);
    *dw = *dw * r + *w * dr;
    *w *= r;
  }
}

void IrregularityField::Interpolate(int c, double s, double* v, double* dv) const {
  const auto& x = values_[c];
  const auto& m = curvatures_[c];
  const size_t n = x.size();
  const double u = (s - s_begin_) / ds_;
  const size_t i = std::min(static_cast<size_t>(std::max(u, 0.0)), n - 2);
  SplinePiece(u - static_cast<double>(i), ds_, x[i], x[i + 1], m[i], m[i + 1], v, dv);
}

IrregularityValues IrregularityField::EvaluateOrder(double s, int order) const {
  IrregularityValues out;
  if (empty_ || s < s_begin_ || s > s_end_) return out;
  double w = 0.0, dw = 0.0;
  Taper(s, &w, &dw);
  double v[4], dv[4], r[4];
  for (int c = 0; c < 4; ++c) {
    Interpolate(c, s, &v[c], &dv[c]);
    r[c] = order == 0 ? w * v[c] : dw * v[c] + w * dv[c];  // the tapered value, or its slope
  }
  out.vertical_profile = r[0];
  out.alignment = r[1];
  out.cross_level = r[2];
  out.gauge = r[3];
  return out;
}

IrregularityValues IrregularityField::Evaluate(double s) const { return EvaluateOrder(s, 0); }

IrregularityValues IrregularityField::EvaluateSlope(double s) const { return EvaluateOrder(s, 1); }

namespace {
/* Left rail (side 1): (y_a + g/2, z_v + c/2); right rail (side 0): (y_a − g/2, z_v − c/2). */
RailOffset Combine(int side, const IrregularityValues& v) {
  const double sign = side == 1 ? 1.0 : -1.0;
  return {v.alignment + sign * 0.5 * v.gauge, v.vertical_profile + sign * 0.5 * v.cross_level};
}
}  // namespace

RailOffset IrregularityField::Rail(int side, double s) const { return Combine(side, Evaluate(s)); }

RailOffset IrregularityField::RailSlope(int side, double s) const { return Combine(side, EvaluateSlope(s)); }

}  // namespace ferro::track
