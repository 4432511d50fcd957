#include "assessment/iir_filter.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::assessment {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
/* Above this fraction of the sampling rate a section is not pre-warped (tan(π f_w/f_s) → ∞ at
   the Nyquist frequency). */
constexpr double kMaxPrewarpFraction = 0.45;

}  // namespace

std::complex<double> AnalogSection::Response(double f_hz) const {
  const std::complex<double> s(0.0, kTwoPi * f_hz);
  return (b2 * s * s + b1 * s + b0) / (a2 * s * s + a1 * s + a0);
}

std::complex<double> AnalogResponse(std::span<const AnalogSection> sections, double f_hz) {
  std::complex<double> h(1.0, 0.0);
  for (const AnalogSection& section : sections) h *= section.Response(f_hz);
  return h;
}

std::complex<double> Biquad::Response(double f_hz, double fs_hz) const {
  const std::complex<double> z1 = std::polar(1.0, -kTwoPi * f_hz / fs_hz);  // z⁻¹
  return (b0 + b1 * z1 + b2 * z1 * z1) / (1.0 + a1 * z1 + a2 * z1 * z1);
}

Biquad BilinearTransform(const AnalogSection& a, double fs_hz) {
  FERRO_THROW_UNLESS(std::isfinite(fs_hz) && fs_hz > 0.0,
                     fmt::format("expected a sampling rate > 0 Hz, got {}", fs_hz));
  double c = 2.0 * fs_hz;
  if (a.prewarp_hz > 0.0 && a.prewarp_hz < kMaxPrewarpFraction * fs_hz)
    c = kTwoPi * a.prewarp_hz / std::tan(std::numbers::pi * a.prewarp_hz / fs_hz);
  const double c2 = c * c;
  // s = c (1 − z⁻¹)/(1 + z⁻¹), multiplied through by (1 + z⁻¹)²:
  //   b2 c² (1 − z⁻¹)² + b1 c (1 − z⁻²) + b0 (1 + z⁻¹)².
  const double n0 = a.b2 * c2 + a.b1 * c + a.b0;
  const double n1 = 2.0 * (a.b0 - a.b2 * c2);
  const double n2 = a.b2 * c2 - a.b1 * c + a.b0;
  const double d0 = a.a2 * c2 + a.a1 * c + a.a0;
  const double d1 = 2.0 * (a.a0 - a.a2 * c2);
  const double d2 = a.a2 * c2 - a.a1 * c + a.a0;
  FERRO_THROW_UNLESS(d0 != 0.0 && std::isfinite(d0),
                     fmt::format("the analogue section has a pole at s = +{} rad/s (unstable), which the "
                                 "bilinear transform maps to z = infinity; expected a stable section",
                                 c));
  Biquad b;
  b.b0 = n0 / d0;
  b.b1 = n1 / d0;
  b.b2 = n2 / d0;
  b.a1 = d1 / d0;
  b.a2 = d2 / d0;
  return b;
}

IirCascade IirCascade::Design(std::span<const AnalogSection> analog, double fs_hz) {
  FERRO_THROW_UNLESS(!analog.empty() && static_cast<int>(analog.size()) <= kMaxSections,
                     fmt::format("expected 1 to {} filter sections, got {}", kMaxSections, analog.size()));
  IirCascade cascade;
  cascade.fs_hz_ = fs_hz;
  cascade.n_ = static_cast<int>(analog.size());
  for (int i = 0; i < cascade.n_; ++i) {
    cascade.analog_[i] = analog[i];
    cascade.sections_[i] = BilinearTransform(analog[i], fs_hz);
  }
  return cascade;
}

std::complex<double> IirCascade::Response(double f_hz) const {
  std::complex<double> h(1.0, 0.0);
  for (int i = 0; i < n_; ++i) h *= sections_[i].Response(f_hz, fs_hz_);
  return h;
}

std::complex<double> IirCascade::AnalogResponse(double f_hz) const {
  return assessment::AnalogResponse(std::span<const AnalogSection>(analog_.data(), n_), f_hz);
}

void IirCascade::InitializeSteadyState(double x0, IirState* state) const {
  double u = x0;
  for (int i = 0; i < n_; ++i) {
    const Biquad& b = sections_[i];
    // A stable section has 1 + a1 + a2 ≠ 0 (no pole at z = 1), so its DC gain is finite.
    const double y = u * (b.b0 + b.b1 + b.b2) / (1.0 + b.a1 + b.a2);
    const double z2 = b.b2 * u - b.a2 * y;
    const double z1 = b.b1 * u - b.a1 * y + z2;
    state->z[2 * i] = z1;
    state->z[2 * i + 1] = z2;
    u = y;
  }
}

double IirCascade::Step(double x, IirState* state) const {
  double u = x;
  for (int i = 0; i < n_; ++i) {
    const Biquad& b = sections_[i];
    double& z1 = state->z[2 * i];
    double& z2 = state->z[2 * i + 1];
    const double y = b.b0 * u + z1;
    z1 = b.b1 * u - b.a1 * y + z2;
    z2 = b.b2 * u - b.a2 * y;
    u = y;
  }
  return u;
}

void IirCascade::Filter(const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> y) const {
  FERRO_THROW_UNLESS(y.size() == x.size(), fmt::format("expected an output of {} samples, got {}", x.size(), y.size()));
  if (x.size() == 0) return;
  IirState state;
  InitializeSteadyState(x[0], &state);
  for (Eigen::Index k = 0; k < x.size(); ++k) y[k] = Step(x[k], &state);
}

namespace {

/* The Butterworth prototype's sections for cut-off ω_c; high_pass applies s → ω_c²/s. */
std::vector<AnalogSection> Butterworth(int order, double fc_hz, bool high_pass) {
  FERRO_THROW_UNLESS(
      order >= 1 && order <= 2 * IirCascade::kMaxSections,
      fmt::format("expected a Butterworth order from 1 to {}, got {}", 2 * IirCascade::kMaxSections, order));
  FERRO_THROW_UNLESS(std::isfinite(fc_hz) && fc_hz > 0.0,
                     fmt::format("expected a cut-off frequency > 0 Hz, got {}", fc_hz));
  const double wc = kTwoPi * fc_hz;
  std::vector<AnalogSection> sections;
  for (int k = 0; k < order / 2; ++k) {
    // The conjugate pole pair ω_c e^{±jπ(2k+n+1)/(2n)}: s² + 2 sin(π(2k+1)/(2n)) ω_c s + ω_c².
    const double damping = 2.0 * std::sin(std::numbers::pi * (2 * k + 1) / (2.0 * order));
    AnalogSection s;
    s.a2 = 1.0;
    s.a1 = damping * wc;
    s.a0 = wc * wc;
    if (high_pass) {
      s.b2 = 1.0;
      s.b0 = 0.0;
    } else {
      s.b0 = wc * wc;
    }
    s.prewarp_hz = fc_hz;
    sections.push_back(s);
  }
  if (order % 2 == 1) {
    AnalogSection s;  // the real pole −ω_c
    s.a1 = 1.0;
    s.a0 = wc;
    if (high_pass) {
      s.b1 = 1.0;
      s.b0 = 0.0;
    } else {
      s.b0 = wc;
    }
    s.prewarp_hz = fc_hz;
    sections.push_back(s);
  }
  return sections;
}

}  // namespace

std::vector<AnalogSection> ButterworthLowPass(int order, double fc_hz) { return Butterworth(order, fc_hz, false); }

std::vector<AnalogSection> ButterworthHighPass(int order, double fc_hz) { return Butterworth(order, fc_hz, true); }

std::vector<AnalogSection> ButterworthBandPass(int order, double f_lo_hz, double f_hi_hz) {
  FERRO_THROW_UNLESS(
      order >= 1 && order <= IirCascade::kMaxSections,
      fmt::format("expected a Butterworth band-pass order in [1, {}], got {}", IirCascade::kMaxSections, order));
  FERRO_THROW_UNLESS(std::isfinite(f_lo_hz) && std::isfinite(f_hi_hz) && f_lo_hz > 0.0 && f_hi_hz > f_lo_hz,
                     fmt::format("expected band edges 0 < f_lo < f_hi, got {} and {} Hz", f_lo_hz, f_hi_hz));
  const double w0_sq = kTwoPi * f_lo_hz * kTwoPi * f_hi_hz, B = kTwoPi * (f_hi_hz - f_lo_hz);
  const double f0 = std::sqrt(f_lo_hz * f_hi_hz);
  std::vector<AnalogSection> sections;
  // One section per band-pass pole of the upper half plane and its conjugate: (B s)/(s² − 2 Re q s + |q|²).
  const auto add = [&](std::complex<double> q) {
    AnalogSection s;
    s.a2 = 1.0;
    s.a1 = -2.0 * q.real();
    s.a0 = std::norm(q);
    s.b1 = B;
    s.b0 = 0.0;
    s.prewarp_hz = f0;
    sections.push_back(s);
  };
  for (int k = 0; k < order / 2; ++k) {
    // The prototype's pole p in the upper left quadrant maps to the roots of s² − B p s + ω0² = 0,
    // one above and one below the real axis (their product is ω0² > 0); with p̄'s roots, their
    // conjugates, they make two sections.
    const std::complex<double> p = std::polar(1.0, std::numbers::pi * (2 * k + order + 1) / (2.0 * order));
    const std::complex<double> root = std::sqrt(B * B * p * p - 4.0 * w0_sq);
    add(0.5 * (B * p + root));
    add(0.5 * (B * p - root));
  }
  if (order % 2 == 1) {
    // The real pole p = −1: s² + B s + ω0², a section of its own.
    AnalogSection s;
    s.a2 = 1.0;
    s.a1 = B;
    s.a0 = w0_sq;
    s.b1 = B;
    s.b0 = 0.0;
    s.prewarp_hz = f0;
    sections.push_back(s);
  }
  return sections;
}

}  // namespace ferro::assessment
