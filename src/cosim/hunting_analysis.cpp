#include "cosim/hunting_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "common/error.h"

namespace ferro::cosim {

const char* ToString(HuntingVerdict verdict) {
  switch (verdict) {
    case HuntingVerdict::kDecaying: return "decaying";
    case HuntingVerdict::kSustained: return "sustained";
    case HuntingVerdict::kGrowing: return "growing";
    case HuntingVerdict::kTooSmallToTell: return "too_small_to_tell";
    case HuntingVerdict::kNotAnalysed: return "not_analysed";
  }
  return "?";
}

const char* ToString(HuntingVerdictBasis basis) {
  switch (basis) {
    case HuntingVerdictBasis::kSettledAmplitude: return "settled_amplitude";
    case HuntingVerdictBasis::kNotAnalysed: return "not_analysed";
    case HuntingVerdictBasis::kEnvelopeRmsRatio: return "envelope_rms_ratio";
    case HuntingVerdictBasis::kLateHalfOfPeaks: return "late_half_of_peaks";
    case HuntingVerdictBasis::kAllPeaks: return "all_peaks";
  }
  return "?";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMinSamples = 8;
/* Fraction of the window used for the envelope of records without a full cycle. */
constexpr double kEnvelopeFraction = 0.2;
/* Passes of the midline refinement of the quasi-static part. */
constexpr int kQuasiStaticPasses = 4;

/* Weighted least-squares line v = c0 + c1 u; returns the slope c1 (needs ≥ 2 distinct u). */
double FitSlope(const std::vector<double>& u, const std::vector<double>& v, const std::vector<double>& w) {
  double sw = 0, su = 0, sv = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    sw += w[i];
    su += w[i] * u[i];
    sv += w[i] * v[i];
  }
  const double um = su / sw, vm = sv / sw;
  double suu = 0, suv = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    suu += w[i] * (u[i] - um) * (u[i] - um);
    suv += w[i] * (u[i] - um) * (v[i] - vm);
  }
  return suv / suu;
}

/* σ = −slope of ln|p − y_eq| vs t over peaks[first..], weighted by |p − y_eq|²: additive noise
   perturbs ln|p| by noise/|p|, so small peaks count less (no effect on an exact exponential). */
double DecayRate(const std::vector<HuntingPeak>& peaks, std::size_t first, double y_eq) {
  double sw = 0, st = 0, sl = 0;
  for (std::size_t k = first; k < peaks.size(); ++k) {
    const double a = std::abs(peaks[k].y - y_eq), w = a * a;
    sw += w;
    st += w * peaks[k].t;
    sl += w * std::log(a);
  }
  const double tm = st / sw, lm = sl / sw;
  double stt = 0, stl = 0;
  for (std::size_t k = first; k < peaks.size(); ++k) {
    const double a = std::abs(peaks[k].y - y_eq), w = a * a;
    stt += w * (peaks[k].t - tm) * (peaks[k].t - tm);
    stl += w * (peaks[k].t - tm) * (std::log(a) - lm);
  }
  return -stl / stt;
}

/* Standard deviation of white noise on y from the median absolute second difference
   (Var(n_{i+1} − 2 n_i + n_{i−1}) = 6 σ²; the median ignores the few kinks of a clipped signal). */
double NoiseLevel(std::span<const double> y) {
  std::vector<double> d2;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) d2.push_back(std::abs(y[i + 1] - 2.0 * y[i] + y[i - 1]));
  if (d2.empty()) return 0.0;
  std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(d2.size() / 2), d2.end());
  return 1.4826 * d2[d2.size() / 2] / std::sqrt(6.0);
}

struct Detection {
  std::vector<double> crossings;
  std::vector<HuntingPeak> peaks;
  std::vector<double> crossing_slopes;  // dy/dt at each crossing, m/s
  double half_period{0.0};              // median crossing spacing, s
};

/* Half-cycle index of each event: a half-cycle that stayed inside the noise band leaves a gap
   of about 3 half-periods, so the index advances by the rounded gap, not by 1. */
std::vector<double> HalfCycleIndex(const std::vector<double>& times, double half_period) {
  std::vector<double> idx(times.size(), 0.0);
  for (std::size_t k = 1; k < times.size(); ++k) {
    idx[k] = idx[k - 1] + std::max(1.0, std::round((times[k] - times[k - 1]) / half_period));
  }
  return idx;
}

/* The extremum of d = y − y_eq (sign s) around sample k: vertex of the least-squares parabola
   through the samples within ±half_width of t[k]; the middle of the plateau if that parabola is
   flat or has the wrong curvature (a clipped limit cycle). */
HuntingPeak RefinePeak(std::span<const double> t, std::span<const double> y, double y_eq, int s, std::size_t ia,
                       std::size_t ib, std::size_t k, double half_width, double amp) {
  // Centre on the plateau of samples within a hair of the largest one (a clipped top).
  const double top = s * (y[k] - y_eq);
  const double tol = 1e-9 * std::max(amp, std::abs(top));
  std::size_t lo = k, hi = k;
  while (lo > ia && s * (y[lo - 1] - y_eq) >= top - tol) --lo;
  while (hi < ib && s * (y[hi + 1] - y_eq) >= top - tol) ++hi;
  const double plateau_t = 0.5 * (t[lo] + t[hi]);
  if (hi > lo) k = (lo + hi) / 2;
  lo = k;
  hi = k;
  while (lo > ia && t[k] - t[lo - 1] <= half_width) --lo;
  while (hi < ib && t[hi + 1] - t[k] <= half_width) ++hi;
  if (hi - lo < 2) {  // fewer than 3 samples: take the neighbours
    lo = k > ia ? k - 1 : k;
    hi = k < ib ? k + 1 : k;
  }
  if (hi - lo >= 2) {
    const auto m = static_cast<Eigen::Index>(hi - lo + 1);
    Eigen::MatrixXd A(m, 3);
    Eigen::VectorXd b(m);
    for (Eigen::Index r = 0; r < m; ++r) {
      const double tau = t[lo + static_cast<std::size_t>(r)] - t[k];
      A(r, 0) = 1.0;
      A(r, 1) = tau;
      A(r, 2) = tau * tau;
      b(r) = y[lo + static_cast<std::size_t>(r)] - y_eq;
    }
    const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
    const double tau_star = -c(1) / (2.0 * c(2));
    const double tau_lo = t[lo] - t[k], tau_hi = t[hi] - t[k];
    // A genuine peak curves the right way, and its vertex lies inside the fitted samples.
    const double curvature_floor = 1e-6 * amp / (half_width * half_width + 1e-300);
    if (s * c(2) < -curvature_floor && tau_star >= tau_lo && tau_star <= tau_hi) {
      return {t[k] + tau_star, y_eq + c(0) - c(1) * c(1) / (4.0 * c(2))};
    }
  }
  return {plateau_t, y[k]};
}

/* The crossing of y_eq between the last sample beyond −h (j_exit) and the first beyond +h (i_in),
   for a rising crossing (mirrored for falling): the root of the least-squares cubic through
   the samples within ±w of it, recentred on the root until it stays put. The cubic follows the
   shape of a damped sine near its zero, and the fit averages noise, which would otherwise bias
   "the last sign change" towards the band's far edge. Falls back to the linear interpolation at
   the last sign change when the window holds too few samples or the cubic has no root in it. */
struct Crossing {
  double t{0.0};
  double slope{0.0};  // dy/dt there, m/s
};

Crossing CrossingTime(std::span<const double> t, std::span<const double> y, double y_eq, std::size_t j_exit,
                      std::size_t i_in, double half_period_hint) {
  // Fallback: the linear interpolation at the last sign change before i_in.
  std::size_t j = i_in;
  const double sgn = y[i_in] - y_eq > 0 ? 1.0 : -1.0;
  while (j > j_exit + 1 && sgn * (y[j - 1] - y_eq) > 0) --j;
  const double d0 = y[j - 1] - y_eq, d1 = y[j] - y_eq;
  const double t_lin = t[j - 1] + (d1 != d0 ? d0 / (d0 - d1) : 0.5) * (t[j] - t[j - 1]);
  // Without a fit the mean slope across the band (y from ∓h to ±h) is the robust estimate: two
  // noisy neighbours can differ by far more than the signal does.
  const double slope_lin = (y[i_in] - y[j_exit]) / (t[i_in] - t[j_exit]);
  double slope = slope_lin;
  // The fit starts from the middle of the band's span (noise makes the last sign change late).
  double tc = 0.5 * (t[j_exit] + t[i_in]);
  // The same window (±T/16) centred on the root at every crossing keeps the fit's small bias
  // equal for all of them, so it cancels in the frequency; the band's span is used until T is known.
  const double w = half_period_hint > 0.0 ? half_period_hint / 8.0 : 0.5 * (t[i_in] - t[j_exit]);
  bool fitted = false;
  for (int iter = 0; iter < 8; ++iter) {
    std::size_t hi = j_exit;
    while (hi + 1 < t.size() && t[hi] < tc) ++hi;
    std::size_t lo = hi;
    while (lo > 0 && tc - t[lo - 1] <= w) --lo;
    while (hi + 1 < t.size() && t[hi + 1] - tc <= w) ++hi;
    if (hi - lo < 5) break;
    const auto m = static_cast<Eigen::Index>(hi - lo + 1);
    fitted = false;
    Eigen::MatrixXd A(m, 4);
    Eigen::VectorXd b(m);
    for (Eigen::Index r = 0; r < m; ++r) {
      const double tau = (t[lo + static_cast<std::size_t>(r)] - tc) / w;
      A(r, 0) = 1.0;
      A(r, 1) = tau;
      A(r, 2) = tau * tau;
      A(r, 3) = tau * tau * tau;
      b(r) = y[lo + static_cast<std::size_t>(r)] - y_eq;
    }
    const Eigen::Vector4d c = A.colPivHouseholderQr().solve(b);
    // Root of the cubic nearest τ = 0, by Newton from 0 (the cubic term is a sine's, so the
    // root does not depend on how the samples fall in the window).
    auto p = [&](double x) { return c(0) + x * (c(1) + x * (c(2) + x * c(3))); };
    auto dp = [&](double x) { return c(1) + x * (2.0 * c(2) + 3.0 * x * c(3)); };
    double tau = 0.0;
    for (int it = 0; it < 20 && dp(tau) != 0.0; ++it) {
      const double step = p(tau) / dp(tau);
      tau -= step;
      if (std::abs(step) < 1e-14) break;
    }
    if (!(std::abs(tau) <= 1.0) || dp(tau) == 0.0 || !std::isfinite(tau)) break;
    tc += tau * w;
    slope = dp(tau) / w;
    fitted = true;
    if (std::abs(tau) < 1e-9) break;
  }
  return fitted ? Crossing{tc, slope} : Crossing{t_lin, slope_lin};
}

/* Crossings of y_eq with a Schmitt trigger of band ±h, then one extremum per half-cycle. */
Detection Detect(std::span<const double> t, std::span<const double> y, double y_eq, double h, double amp,
                 double half_period_hint) {
  Detection out;
  const std::size_t n = t.size();
  std::vector<std::size_t> after;  // index of the first sample after each crossing
  int state = 0;
  std::size_t last_beyond = 0;  // last sample beyond the band on the current side
  for (std::size_t i = 0; i < n; ++i) {
    const double d = y[i] - y_eq;
    const int now = d > h ? 1 : (d < -h ? -1 : 0);
    if (now == 0) continue;
    if (now == state) {
      last_beyond = i;
      continue;
    }
    if (state != 0) {
      const Crossing cr = CrossingTime(t, y, y_eq, last_beyond, i, half_period_hint);
      const double tc = cr.t;
      out.crossing_slopes.push_back(cr.slope);
      std::size_t j = last_beyond + 1;
      while (j < i && t[j] <= tc) ++j;
      out.crossings.push_back(tc);
      after.push_back(j);
    }
    state = now;
    last_beyond = i;
  }
  // Half-period for the peak fit window: the median crossing spacing, else the window.
  double half_period = t[n - 1] - t[0];
  if (out.crossings.size() >= 2) {
    std::vector<double> gaps;
    for (std::size_t c = 1; c < out.crossings.size(); ++c) gaps.push_back(out.crossings[c] - out.crossings[c - 1]);
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
    half_period = gaps[gaps.size() / 2];
  }
  out.half_period = half_period;
  const double half_width = half_period / 6.0;  // ±T/12
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + (y[i] - y_eq);
  // Segments: [0, after0 − 1], [after_m, after_{m+1} − 1], ..., [after_last, n − 1].
  const std::size_t n_seg = after.size() + 1;
  for (std::size_t g = 0; g < n_seg; ++g) {
    const std::size_t ia = g == 0 ? 0 : after[g - 1];
    const std::size_t ib = g + 1 < n_seg ? after[g] - 1 : n - 1;
    if (ib < ia) continue;
    // The largest |mean of d over ±T/12| (a box filter from prefix sums) marks the extremum:
    // a single noisy sample cannot.
    std::size_t k = ia;
    double best = -1.0;
    std::size_t lo = ia, hi = ia;
    for (std::size_t i = ia; i <= ib; ++i) {
      while (t[i] - t[lo] > half_width) ++lo;
      while (hi < ib && t[hi + 1] - t[i] <= half_width) ++hi;
      const double mean = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
      if (std::abs(mean) > best) {
        best = std::abs(mean);
        k = i;
      }
    }
    const int s = y[k] >= y_eq ? 1 : -1;
    // The open segments at both ends hold an extremum only if it is inside the record: a few
    // samples in, and the record's end sample less extreme than it (not a monotone run).
    if (g == 0 && (k < 3 || std::abs(y[0] - y_eq) >= std::abs(y[k] - y_eq))) continue;
    if (g + 1 == n_seg && (k + 3 >= n || std::abs(y[n - 1] - y_eq) >= std::abs(y[k] - y_eq))) continue;
    if (std::abs(y[k] - y_eq) <= h) continue;
    if (!out.peaks.empty() && (out.peaks.back().y >= y_eq) == (s > 0)) continue;  // keep alternation
    out.peaks.push_back(RefinePeak(t, y, y_eq, s, ia, ib, k, half_width, amp));
  }
  return out;
}

/* The analysis of rules 1–4 on the samples after the skip (ts, ys): y_eq, extrema, crossings,
   f, σ and the verdict. */
HuntingMetrics AnalyseWindow(std::span<const double> ts, std::span<const double> ys, const HuntingAnalysisOptions& o) {
  const std::size_t n = ts.size();

  HuntingMetrics m;
  m.n_samples = static_cast<int>(n);
  m.t_start = ts.front();
  m.t_end = ts.back();
  for (double v : ys) m.max_abs = std::max(m.max_abs, std::abs(v));

  auto max_dev = [&](double level) {
    double a = 0.0;
    for (double v : ys) a = std::max(a, std::abs(v - level));
    return a;
  };
  // Start from the mean, then let Aitken's Δ² on the extrema correct the equilibrium.
  double y_eq = 0.0;
  for (double v : ys) y_eq += v;
  y_eq /= static_cast<double>(n);
  const double noise = NoiseLevel(ys);
  m.noise_level = noise;
  Detection det;
  double h = 0.0;
  for (int pass = 0; pass < 4; ++pass) {
    const double amp = max_dev(y_eq);
    h = std::max({o.noise_threshold, o.noise_fraction * amp, o.noise_sigmas * noise});
    det = Detect(ts, ys, y_eq, h, amp, det.half_period);
    if (det.peaks.size() < 3) break;
    std::vector<double> est;
    for (std::size_t k = 0; k + 2 < det.peaks.size(); ++k) {
      // Only three consecutive half-cycles (no gap) form a geometric sequence.
      const double g1 = (det.peaks[k + 1].t - det.peaks[k].t) / det.half_period;
      const double g2 = (det.peaks[k + 2].t - det.peaks[k + 1].t) / det.half_period;
      if (std::abs(g1 - 1.0) > 0.25 || std::abs(g2 - 1.0) > 0.25) continue;
      const double p0 = det.peaks[k].y, p1 = det.peaks[k + 1].y, p2 = det.peaks[k + 2].y;
      const double den = p0 + p2 - 2.0 * p1;
      if (den != 0.0) est.push_back((p0 * p2 - p1 * p1) / den);
    }
    if (est.empty()) {
      if (pass > 0) break;
      continue;  // once more, with the half-period known
    }
    std::nth_element(est.begin(), est.begin() + static_cast<std::ptrdiff_t>(est.size() / 2), est.end());
    const double next = est[est.size() / 2];
    const bool converged = pass > 0 && std::abs(next - y_eq) <= 1e-3 * h;
    y_eq = next;
    if (converged) break;
  }
  if (det.peaks.size() < 3) {
    // No full cycle: the centreline is the equilibrium (documented in the header).
    y_eq = 0.0;
    h = std::max({o.noise_threshold, o.noise_fraction * max_dev(0.0), o.noise_sigmas * noise});
    det = Detect(ts, ys, 0.0, h, max_dev(0.0), 0.0);
  }
  m.equilibrium = y_eq;
  m.peaks = det.peaks;
  m.crossings = det.crossings;
  double sum2 = 0.0;
  for (double v : ys) sum2 += (v - y_eq) * (v - y_eq);
  m.rms = std::sqrt(sum2 / static_cast<double>(n));
  const double amp_max = max_dev(y_eq);

  // Frequency: crossings (least squares and end-to-end), and extrema.
  const auto nc = m.crossings.size();
  if (nc >= 2) {
    const std::vector<double> idx = HalfCycleIndex(m.crossings, det.half_period);
    // Noise σ_n moves a crossing by σ_n/|ẏ|: weight each by ẏ² (no effect on exact data).
    std::vector<double> w(nc);
    for (std::size_t c = 0; c < nc; ++c) w[c] = det.crossing_slopes[c] * det.crossing_slopes[c];
    double half = FitSlope(idx, m.crossings, w);
    // One pass of outlier rejection: a crossing that noise pushed by more than 5 % of T/2 off the
    // line (a half-cycle almost inside the noise band) is dropped and the line refitted.
    double sw = 0, si = 0, st = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      sw += w[c];
      si += w[c] * idx[c];
      st += w[c] * m.crossings[c];
    }
    const double c0 = st / sw - half * si / sw;
    std::vector<double> ki, kt, kw;
    for (std::size_t c = 0; c < nc; ++c) {
      if (std::abs(m.crossings[c] - (c0 + half * idx[c])) > 0.05 * half) continue;
      ki.push_back(idx[c]);
      kt.push_back(m.crossings[c]);
      kw.push_back(w[c]);
    }
    if (ki.size() >= 2 && ki.size() < nc) half = FitSlope(ki, kt, kw);
    m.frequency = 1.0 / (2.0 * half);
    m.frequency_zero_crossings = idx.back() / (2.0 * (m.crossings.back() - m.crossings.front()));
  } else {
    m.frequency = m.frequency_zero_crossings = kNaN;
  }
  const auto np = m.peaks.size();
  if (np >= 2) {
    std::vector<double> pt;
    for (const HuntingPeak& p : m.peaks) pt.push_back(p.t);
    m.frequency_peaks = HalfCycleIndex(pt, det.half_period).back() / (2.0 * (pt.back() - pt.front()));
  } else {
    m.frequency_peaks = kNaN;
  }
  if (std::isnan(m.frequency)) m.frequency = m.frequency_peaks;
  m.wavelength = o.speed / m.frequency;

  // Envelope of the first and last 20 % (used without a full cycle).
  const auto n_env = std::max<std::size_t>(2, static_cast<std::size_t>(kEnvelopeFraction * static_cast<double>(n)));
  double rms_first = 0.0, rms_last = 0.0, max_first = 0.0, max_last = 0.0;
  for (std::size_t i = 0; i < n_env; ++i) {
    const double a = ys[i] - y_eq, b = ys[n - 1 - i] - y_eq;
    rms_first += a * a;
    rms_last += b * b;
    max_first = std::max(max_first, std::abs(a));
    max_last = std::max(max_last, std::abs(b));
  }
  rms_first = std::sqrt(rms_first / static_cast<double>(n_env));
  rms_last = std::sqrt(rms_last / static_cast<double>(n_env));
  m.envelope_rms_ratio = rms_first > 0.0 ? rms_last / rms_first : kNaN;

  if (np >= 3) {
    m.decay_rate = DecayRate(m.peaks, 0, y_eq);
    m.decay_rate_late = DecayRate(m.peaks, std::min(np / 2, np - 3), y_eq);
    m.log_decrement = m.decay_rate / m.frequency;
    m.damping_ratio =
        m.log_decrement / std::sqrt(4.0 * std::numbers::pi * std::numbers::pi + m.log_decrement * m.log_decrement);
    m.amplitude_start = std::abs(m.peaks.front().y - y_eq);
    m.amplitude_end = std::abs(m.peaks.back().y - y_eq);
  } else {
    m.decay_rate = m.decay_rate_late = m.log_decrement = m.damping_ratio = kNaN;
    m.amplitude_start = max_first;
    m.amplitude_end = max_last;
  }

  // Verdict (rules 1–4 of the header), and the σ it was made from (NaN for the rules without σ).
  m.verdict_decay_rate = kNaN;
  const double periods = (m.t_end - m.t_start) * m.frequency;  // NaN without a frequency
  if (amp_max < o.settled_amplitude) {
    m.verdict = HuntingVerdict::kTooSmallToTell;
    m.verdict_basis = HuntingVerdictBasis::kSettledAmplitude;
  } else if (std::isfinite(m.frequency) && m.wavelength < o.min_wavelength) {
    m.verdict = HuntingVerdict::kNotAnalysed;
    m.verdict_basis = HuntingVerdictBasis::kNotAnalysed;
    m.note = fmt::format(
        "the oscillation found, f = {:.3g} Hz, has a wavelength V/f = {:.3g} m below {:.3g} m "
        "(min_wavelength): not wheelset hunting (sleeper passing, corrugation?); no verdict",
        m.frequency, m.wavelength, o.min_wavelength);
  } else if (std::isfinite(m.frequency) && periods < o.min_periods) {
    m.verdict = HuntingVerdict::kNotAnalysed;
    m.verdict_basis = HuntingVerdictBasis::kNotAnalysed;
    m.note = fmt::format(
        "the {:.3g} s after the skip hold {:.2g} periods of the {:.3g} Hz oscillation, fewer than "
        "{:.3g} (min_periods): too short to tell whether it decays; hint: a run of at least "
        "{:.3g} s after skip_time",
        m.t_end - m.t_start, periods, m.frequency, o.min_periods, o.min_periods / m.frequency);
  } else if (!std::isfinite(m.frequency) && o.speed * (m.t_end - m.t_start) < o.max_wavelength) {
    m.verdict = HuntingVerdict::kNotAnalysed;
    m.verdict_basis = HuntingVerdictBasis::kNotAnalysed;
    m.note = fmt::format(
        "no full oscillation in the {:.3g} s after the skip, which cover only {:.3g} m of travel, "
        "less than the {:.3g} m (max_wavelength) a hunting cycle may need: too short to tell "
        "whether it decays; hint: a run of at least {:.3g} s after skip_time",
        m.t_end - m.t_start, o.speed * (m.t_end - m.t_start), o.max_wavelength, o.max_wavelength / o.speed);
  } else if (np < 3) {
    m.verdict_basis = HuntingVerdictBasis::kEnvelopeRmsRatio;
    if (rms_last * o.growth_ratio < rms_first) {
      m.verdict = HuntingVerdict::kDecaying;
    } else if (rms_last > o.growth_ratio * rms_first) {
      m.verdict = HuntingVerdict::kGrowing;
    } else {
      m.verdict = HuntingVerdict::kSustained;
    }
  } else if (m.amplitude_end < o.settled_amplitude && m.decay_rate > 0.0) {
    m.verdict = HuntingVerdict::kDecaying;
    m.verdict_basis = HuntingVerdictBasis::kAllPeaks;
    m.verdict_decay_rate = m.decay_rate;
  } else {
    m.verdict_basis = HuntingVerdictBasis::kLateHalfOfPeaks;
    m.verdict_decay_rate = m.decay_rate_late;
    const double delta_late = m.decay_rate_late / m.frequency;
    if (delta_late > o.sustained_decrement) {
      m.verdict = HuntingVerdict::kDecaying;
    } else if (delta_late < -o.sustained_decrement) {
      m.verdict = HuntingVerdict::kGrowing;
    } else {
      m.verdict = HuntingVerdict::kSustained;
    }
  }
  return m;
}

/* Centred moving average of y over a time width w (the travel window L_qs / V): the mean of the
   samples with t in [t_i − w/2, t_i + w/2]; near the record's ends the window keeps its full
   width and is shifted inside the record (a shrinking window would follow the oscillation there).
   A record shorter than w gives its mean everywhere. */
std::vector<double> MovingAverage(std::span<const double> t, std::span<const double> y, double w) {
  const std::size_t n = t.size();
  std::vector<double> prefix(n + 1, 0.0), out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + y[i];
  const double a_max = std::max(t.front(), t.back() - w);
  std::size_t lo = 0, hi = 0;  // samples [lo, hi) are inside the window
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::clamp(t[i] - 0.5 * w, t.front(), a_max), b = a + w;
    while (lo < n && t[lo] < a) ++lo;
    hi = std::max(hi, lo);
    while (hi < n && t[hi] <= b) ++hi;
    out[i] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  }
  return out;
}

/* The midline of an oscillation about a slowly varying level, from its alternating extrema:
   (p_{k−1} + 2 p_k + p_{k+1})/4 at t_k. It is exact for a level that is linear over the three
   (the trend cancels for extrema T/2 apart, and a trend's shift of the maxima up and the minima
   down by the same g²/(2aω²) cancels too), zero for a sinusoid, and (1 − q)²/4 of the amplitude
   for one that decays by q = e^{−σT/2} per half-cycle (0.3 % at σT = 0.2). Linear between the
   t_k, constant outside them. */
std::vector<double> Midline(std::span<const double> t, const std::vector<HuntingPeak>& peaks) {
  std::vector<double> tk, ek;
  for (std::size_t k = 1; k + 1 < peaks.size(); ++k) {
    tk.push_back(peaks[k].t);
    ek.push_back(0.25 * (peaks[k - 1].y + 2.0 * peaks[k].y + peaks[k + 1].y));
  }
  std::vector<double> out(t.size(), 0.0);
  std::size_t j = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= tk.front()) {
      out[i] = ek.front();
    } else if (t[i] >= tk.back()) {
      out[i] = ek.back();
    } else {
      while (tk[j + 1] < t[i]) ++j;
      const double u = (t[i] - tk[j]) / (tk[j + 1] - tk[j]);
      out[i] = ek[j] + u * (ek[j + 1] - ek[j]);
    }
  }
  return out;
}
}  // namespace

HuntingMetrics AnalyseHunting(std::span<const double> t, std::span<const double> y, const HuntingAnalysisOptions& o) {
  FERRO_THROW_UNLESS(
      t.size() == y.size(),
      fmt::format("hunting analysis: t and y differ in size; expected equal, got {} and {}", t.size(), y.size()));
  FERRO_THROW_UNLESS(o.skip_time >= 0.0 && std::isfinite(o.skip_time),
                     fmt::format("hunting analysis: skip_time: expected a number >= 0 in s, got {}", o.skip_time));
  FERRO_THROW_UNLESS(o.speed > 0.0 && std::isfinite(o.speed),
                     fmt::format("hunting analysis: speed: expected a number > 0 in m/s, got {}", o.speed));
  FERRO_THROW_UNLESS(o.settled_amplitude > 0.0,
                     fmt::format("hunting analysis: settled_amplitude: expected > 0 m, got {}", o.settled_amplitude));
  FERRO_THROW_UNLESS(o.noise_threshold >= 0.0,
                     fmt::format("hunting analysis: noise_threshold: expected >= 0 m, got {}", o.noise_threshold));
  FERRO_THROW_UNLESS(o.noise_fraction >= 0.0 && o.noise_fraction < 0.5,
                     fmt::format("hunting analysis: noise_fraction: expected in [0, 0.5), got {}", o.noise_fraction));
  FERRO_THROW_UNLESS(o.noise_sigmas >= 0.0,
                     fmt::format("hunting analysis: noise_sigmas: expected >= 0, got {}", o.noise_sigmas));
  FERRO_THROW_UNLESS(o.sustained_decrement > 0.0,
                     fmt::format("hunting analysis: sustained_decrement: expected > 0, got {}", o.sustained_decrement));
  FERRO_THROW_UNLESS(o.growth_ratio > 1.0,
                     fmt::format("hunting analysis: growth_ratio: expected > 1, got {}", o.growth_ratio));
  FERRO_THROW_UNLESS(
      o.min_wavelength >= 0.0 && std::isfinite(o.min_wavelength),
      fmt::format("hunting analysis: min_wavelength: expected a number >= 0 in m, got {}", o.min_wavelength));
  FERRO_THROW_UNLESS(o.min_periods >= 0.0 && std::isfinite(o.min_periods),
                     fmt::format("hunting analysis: min_periods: expected a number >= 0, got {}", o.min_periods));
  FERRO_THROW_UNLESS(
      o.max_wavelength >= 0.0 && std::isfinite(o.max_wavelength),
      fmt::format("hunting analysis: max_wavelength: expected a number >= 0 in m, got {}", o.max_wavelength));
  FERRO_THROW_UNLESS(
      o.quasi_static_length > 0.0 && std::isfinite(o.quasi_static_length),
      fmt::format("hunting analysis: quasi_static_length: expected a number > 0 in m, got {}", o.quasi_static_length));
  FERRO_THROW_UNLESS(
      o.quasi_static_threshold >= 0.0,
      fmt::format("hunting analysis: quasi_static_threshold: expected >= 0 m, got {}", o.quasi_static_threshold));
  for (std::size_t i = 0; i < t.size(); ++i) {
    FERRO_THROW_UNLESS(std::isfinite(t[i]) && std::isfinite(y[i]),
                       fmt::format("hunting analysis: sample {} is not finite (t = {}, y = {})", i, t[i], y[i]));
    FERRO_THROW_UNLESS(i == 0 || t[i] > t[i - 1],
                       fmt::format("hunting analysis: t is not strictly increasing at sample {} (t = {} after {})", i,
                                   t[i], i > 0 ? t[i - 1] : 0.0));
  }
  std::size_t i0 = 0;
  if (!t.empty()) {
    while (i0 < t.size() && t[i0] < t[0] + o.skip_time) ++i0;
  }
  const std::size_t n = t.size() - i0;
  // Too short a record is the run's property, not a misuse: the message is for the user.
  if (n < static_cast<std::size_t>(kMinSamples))
    throw Error(
        fmt::format("hunting analysis: {} samples after the skip time {} s; expected at least {} "
                    "(hint: a longer run or a shorter skip_time)",
                    n, o.skip_time, kMinSamples));
  const auto ts = t.subspan(i0), ys = y.subspan(i0);

  // The quasi-static (curving) part y_qs: first the moving average over L_qs of travel.
  std::vector<double> qs = MovingAverage(t, y, o.quasi_static_length / o.speed);
  double qs_max = 0.0, osc_max = 0.0;
  for (std::size_t i = i0; i < t.size(); ++i) {
    qs_max = std::max(qs_max, std::abs(qs[i]));
    osc_max = std::max(osc_max, std::abs(y[i] - qs[i]));
  }
  const double qs_rise = qs_max - std::abs(qs[i0]);
  const bool remove = qs_rise > std::max(o.quasi_static_threshold, osc_max);
  if (remove) {
    // Refine y_qs by the midline of the oscillation about it (the moving average rounds the
    // kinks of a transition off by ΔkL_qs/8, more than a decayed hunting motion); a record
    // without a full cycle about the moving average is all quasi-static.
    std::vector<double> r(t.size());
    for (int pass = 0; pass < kQuasiStaticPasses; ++pass) {
      double r_max = 0.0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        r[i] = y[i] - qs[i];
        if (i >= i0) r_max = std::max(r_max, std::abs(r[i]));
      }
      const HuntingMetrics mr = AnalyseWindow(ts, std::span<const double>(r).subspan(i0), o);
      if (mr.peaks.size() < 3) {
        if (pass == 0) qs.assign(y.begin(), y.end());
        break;
      }
      const std::vector<double> c = Midline(t, mr.peaks);
      double c_max = 0.0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        qs[i] += c[i];
        if (i >= i0) c_max = std::max(c_max, std::abs(c[i]));
      }
      if (c_max <= 1e-4 * r_max) break;
    }
  }
  std::vector<double> res;
  if (remove) {
    res.resize(n);
    for (std::size_t i = 0; i < n; ++i) res[i] = ys[i] - qs[i0 + i];
  }
  HuntingMetrics m = AnalyseWindow(ts, remove ? std::span<const double>(res) : ys, o);
  m.curving_offset_removed = remove;
  m.max_abs = 0.0;
  for (double v : ys) m.max_abs = std::max(m.max_abs, std::abs(v));
  const auto n_env = std::max<std::size_t>(2, static_cast<std::size_t>(kEnvelopeFraction * static_cast<double>(n)));
  m.quasi_static_max_abs = 0.0;
  m.quasi_static_end = 0.0;
  for (std::size_t i = i0; i < t.size(); ++i)
    m.quasi_static_max_abs = std::max(m.quasi_static_max_abs, std::abs(qs[i]));
  for (std::size_t i = t.size() - n_env; i < t.size(); ++i) m.quasi_static_end += qs[i] / static_cast<double>(n_env);
  return m;
}

}  // namespace ferro::cosim
