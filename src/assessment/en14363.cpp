#include "assessment/en14363.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "assessment/iir_filter.h"
#include "assessment/signal_statistics.h"
#include "common/error.h"

namespace ferro::assessment {
namespace {

/* EN 14363's Y/Q limit and the radius from which it applies. */
constexpr double kYOverQLimit = 0.8;
constexpr double kYOverQMinRadiusM = 250.0;
/* Prud'homme: 10 kN + P/3. */
constexpr double kSumYConstantN = 10.0e3;
/* Q_lim = 90 kN + Q0 (capped by the speed band). */
constexpr double kQmaxConstantN = 90.0e3;

void CheckSameSize(const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b, const char* what) {
  FERRO_THROW_UNLESS(a.size() == b.size(),
                     fmt::format("{}: expected {} samples (as the positions s), got {}", what, a.size(), b.size()));
}

}  // namespace

VecX SlidingMeanOverDistance(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& x,
                             const SlidingMeanOptions& options, VecX* centres_m) {
  CheckSameSize(s, x, "sliding mean");
  FERRO_THROW_UNLESS(s.size() >= 2, fmt::format("expected at least 2 samples for a sliding mean, got {}", s.size()));
  FERRO_THROW_UNLESS(
      std::isfinite(options.window_m) && options.window_m > 0.0 && std::isfinite(options.step_m) &&
          options.step_m > 0.0,
      fmt::format("expected a window and a step > 0 m, got {} and {}", options.window_m, options.step_m));
  const Eigen::Index n = s.size();
  for (Eigen::Index j = 1; j < n; ++j)
    FERRO_THROW_UNLESS(s[j] > s[j - 1], fmt::format("expected strictly increasing positions, got s[{}] = {} after "
                                                    "s[{}] = {}",
                                                    j, s[j], j - 1, s[j - 1]));
  // Cumulative trapezoidal integral I_j = ∫_{s_0}^{s_j} x ds of the piecewise-linear x.
  VecX integral(n);
  integral[0] = 0.0;
  for (Eigen::Index j = 1; j < n; ++j) integral[j] = integral[j - 1] + 0.5 * (x[j] + x[j - 1]) * (s[j] - s[j - 1]);

  const double half = 0.5 * options.window_m;
  const double length = s[n - 1] - s[0];
  // Full windows only; the 1e-9 keeps a window that ends exactly at s_{n−1} despite rounding.
  const Eigen::Index m =
      length + 1e-9 < options.window_m
          ? 0
          : static_cast<Eigen::Index>(std::floor((length - options.window_m) / options.step_m + 1e-9)) + 1;
  VecX means(m);
  if (centres_m != nullptr) centres_m->resize(m);
  // ∫_{s_0}^{a} x ds at any a in [s_0, s_{n−1}]: I_j plus the part of segment j up to a.
  Eigen::Index j = 0;  // segment index, advanced monotonically (a increases with k)
  const auto integral_to = [&](double a, Eigen::Index* seg) {
    while (*seg + 1 < n - 1 && s[*seg + 1] < a) ++(*seg);
    const Eigen::Index i = *seg;
    const double h = s[i + 1] - s[i];
    const double u = std::clamp(a - s[i], 0.0, h);
    const double xa = x[i] + (x[i + 1] - x[i]) * u / h;  // x at a
    return integral[i] + 0.5 * (x[i] + xa) * u;
  };
  Eigen::Index j_end = 0;
  for (Eigen::Index k = 0; k < m; ++k) {
    const double c = s[0] + half + static_cast<double>(k) * options.step_m;
    const double a = c - half;
    const double b = std::min(c + half, s[n - 1]);
    means[k] = (integral_to(b, &j_end) - integral_to(a, &j)) / options.window_m;
    if (centres_m != nullptr) (*centres_m)[k] = c;
  }
  return means;
}

SectionStatistics CalcSectionStatistics(const Eigen::Ref<const VecX>& values, const SectionPercentiles& p) {
  FERRO_THROW_UNLESS(values.size() > 0, "expected at least one value for section statistics, got none");
  std::vector<double> sorted(values.data(), values.data() + values.size());
  std::sort(sorted.begin(), sorted.end());
  SectionStatistics st;
  st.p_low = PercentileOfSorted(sorted, p.low);
  st.median = PercentileOfSorted(sorted, 50.0);
  st.p_high = PercentileOfSorted(sorted, p.high);
  st.max_abs = std::max(std::abs(st.p_low), std::abs(st.p_high));
  return st;
}

std::optional<double> YOverQLimit(double curve_radius_m) {
  FERRO_THROW_UNLESS(curve_radius_m > 0.0,
                     fmt::format("expected a curve radius > 0 m (inf for straight track), got {}", curve_radius_m));
  if (curve_radius_m >= kYOverQMinRadiusM) return kYOverQLimit;
  return std::nullopt;
}

double TrackShiftForceLimit(double static_axle_load_n, double alpha) {
  FERRO_THROW_UNLESS(std::isfinite(static_axle_load_n) && static_axle_load_n >= 0.0,
                     fmt::format("expected a static axle load >= 0 N, got {}", static_axle_load_n));
  FERRO_THROW_UNLESS(alpha > 0.0 && alpha <= 1.0, fmt::format("expected alpha in (0, 1], got {}", alpha));
  return alpha * (kSumYConstantN + static_axle_load_n / 3.0);
}

double TrackShiftForceRmsLimit(double static_axle_load_n, double alpha) {
  return 0.5 * TrackShiftForceLimit(static_axle_load_n, alpha);
}

double BogieFrameAccelerationRmsLimit(double bogie_mass_kg) {
  FERRO_THROW_UNLESS(
      std::isfinite(bogie_mass_kg) && bogie_mass_kg > 0.0 && bogie_mass_kg < kBogieMassWithoutYPlusLimitKg,
      fmt::format("expected a bogie mass in (0, {}) kg for the ÿ+ limit, got {}", kBogieMassWithoutYPlusLimitKg,
                  bogie_mass_kg));
  return 0.5 * (12.0 - bogie_mass_kg / 1000.0 / 5.0);
}

VecX BandPassAround(double fs_hz, const Eigen::Ref<const VecX>& x, double f0_hz, const StabilityOptions& options) {
  const double lo = f0_hz - options.half_band_hz, hi = f0_hz + options.half_band_hz;
  FERRO_THROW_UNLESS(options.half_band_hz > 0.0 && lo > 0.0,
                     fmt::format("expected f0 > the half band {} Hz > 0, got f0 = {} Hz", options.half_band_hz, f0_hz));
  FERRO_THROW_UNLESS(
      std::isfinite(fs_hz) && fs_hz > 2.0 * hi,
      fmt::format("expected a sampling rate above twice the band's upper edge {} Hz, got {} Hz", hi, fs_hz));
  FERRO_THROW_UNLESS(
      options.order >= 1 && options.order <= IirCascade::kMaxSections,
      fmt::format("expected a band-pass order in [1, {}], got {}", IirCascade::kMaxSections, options.order));
  const IirCascade filter = IirCascade::Design(ButterworthBandPass(options.order, lo, hi), fs_hz);
  VecX y(x.size());
  filter.Filter(x, y);
  return y;
}

StabilityAssessment AssessStability(double fs_hz, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& x,
                                    double limit, const StabilityOptions& options, VecX* rms) {
  CheckSameSize(s, x, "stability");
  FERRO_THROW_UNLESS(limit > 0.0, fmt::format("expected a stability limit > 0, got {}", limit));
  FERRO_THROW_UNLESS(options.f0_step_hz > 0.0 && options.f0_max_hz >= options.f0_min_hz,
                     fmt::format("expected band centres f0_min <= f0_max and a step > 0, got {} … {} Hz every {} Hz",
                                 options.f0_min_hz, options.f0_max_hz, options.f0_step_hz));
  StabilityAssessment r;
  r.limit = limit;
  if (s.size() < 2 || s[s.size() - 1] - s[0] + 1e-9 < options.sliding.window_m) {
    if (rms != nullptr) rms->resize(0);
    return r;
  }
  r.evaluated = true;
  const auto centres =
      static_cast<int>(std::floor((options.f0_max_hz - options.f0_min_hz) / options.f0_step_hz + 1e-9));
  VecX positions;
  for (int i = 0; i <= centres; ++i) {
    const double f0 = options.f0_min_hz + i * options.f0_step_hz;
    const VecX band = BandPassAround(fs_hz, x, f0, options);
    const VecX mean_square = SlidingMeanOverDistance(s, band.array().square().matrix(), options.sliding, &positions);
    Eigen::Index k = 0;
    const double peak = std::sqrt(std::max(0.0, mean_square.maxCoeff(&k)));
    if (i == 0 || peak > r.max_rms) {
      r.f0_hz = f0;
      r.max_rms = peak;
      r.at_m = positions[k];
      if (rms != nullptr) *rms = mean_square.array().max(0.0).sqrt().matrix();
    }
  }
  r.pass = r.max_rms <= limit;
  return r;
}

TestZoneEstimate EstimateTestZone(std::span<const double> values, double k) {
  FERRO_THROW_UNLESS(values.size() >= 2,
                     fmt::format("expected at least 2 sections in a test zone, got {}", values.size()));
  FERRO_THROW_UNLESS(std::isfinite(k) && k >= 0.0, fmt::format("expected a factor k >= 0, got {}", k));
  TestZoneEstimate e;
  e.sections = static_cast<int>(values.size());
  e.k = k;
  e.largest = -std::numeric_limits<double>::infinity();
  for (const double x : values) {
    FERRO_THROW_UNLESS(std::isfinite(x), fmt::format("expected finite section values, got {}", x));
    e.mean += x;
    e.largest = std::max(e.largest, x);
  }
  e.mean /= static_cast<double>(values.size());
  double squares = 0.0;
  for (const double x : values) squares += (x - e.mean) * (x - e.mean);
  e.std_dev = std::sqrt(squares / static_cast<double>(values.size() - 1));
  e.estimate = e.mean + k * e.std_dev;
  return e;
}

VecX LowPassForce(double fs_hz, const Eigen::Ref<const VecX>& x, const En14363Options& options) {
  FERRO_THROW_UNLESS(
      std::isfinite(fs_hz) && fs_hz > 2.0 * options.lowpass_hz,
      fmt::format("expected a sampling rate above twice the {} Hz low-pass, got {} Hz", options.lowpass_hz, fs_hz));
  const std::vector<AnalogSection> sections = ButterworthLowPass(options.lowpass_order, options.lowpass_hz);
  const IirCascade filter = IirCascade::Design(sections, fs_hz);
  VecX y(x.size());
  filter.Filter(x, y);
  return y;
}

WheelForceLimits TrackLoadingLimits(double static_wheel_load_n, double speed_m_s) {
  FERRO_THROW_UNLESS(std::isfinite(static_wheel_load_n) && static_wheel_load_n >= 0.0,
                     fmt::format("expected a static wheel load >= 0 N, got {}", static_wheel_load_n));
  FERRO_THROW_UNLESS(std::isfinite(speed_m_s) && speed_m_s >= 0.0,
                     fmt::format("expected a speed >= 0 m/s, got {}", speed_m_s));
  // The speed-dependent cap Q_V: (upper speed of the band in km/h, Q_V in kN).
  constexpr double kBands[][2] = {{160.0, 200.0}, {200.0, 190.0}, {250.0, 180.0}, {300.0, 170.0}};
  const double v_kmh = 3.6 * speed_m_s;
  double cap_kn = 160.0;
  for (const auto& band : kBands) {
    if (v_kmh <= band[0]) {
      cap_kn = band[1];
      break;
    }
  }
  WheelForceLimits limits;
  limits.q_max_n = std::min(kQmaxConstantN + static_wheel_load_n, 1e3 * cap_kn);
  return limits;
}

VecX BandPassAcceleration(double fs_hz, const Eigen::Ref<const VecX>& a, const En14363Options& options) {
  FERRO_THROW_UNLESS(options.accel_highpass_hz > 0.0 && options.accel_lowpass_hz > options.accel_highpass_hz,
                     fmt::format("expected a band 0 < f_low < f_high, got {} … {} Hz", options.accel_highpass_hz,
                                 options.accel_lowpass_hz));
  FERRO_THROW_UNLESS(std::isfinite(fs_hz) && fs_hz > 2.0 * options.accel_lowpass_hz,
                     fmt::format("expected a sampling rate above twice the {} Hz low-pass, got {} Hz",
                                 options.accel_lowpass_hz, fs_hz));
  FERRO_THROW_UNLESS(
      options.accel_order >= 1 && options.accel_order <= IirCascade::kMaxSections,
      fmt::format("expected a band-pass order in [1, {}], got {}", IirCascade::kMaxSections, options.accel_order));
  std::vector<AnalogSection> sections = ButterworthHighPass(options.accel_order, options.accel_highpass_hz);
  const std::vector<AnalogSection> low = ButterworthLowPass(options.accel_order, options.accel_lowpass_hz);
  sections.insert(sections.end(), low.begin(), low.end());
  const IirCascade filter = IirCascade::Design(sections, fs_hz);
  VecX y(a.size());
  filter.Filter(a, y);
  return y;
}

AccelerationAssessment AssessCarbodyAcceleration(double fs_hz, const Eigen::Ref<const VecX>& a, double max_limit_m_s2,
                                                 double rms_limit_m_s2, const En14363Options& options) {
  FERRO_THROW_UNLESS(a.size() > 0, "expected an acceleration record, got none");
  FERRO_THROW_UNLESS(max_limit_m_s2 > 0.0 && rms_limit_m_s2 > 0.0,
                     fmt::format("expected limits > 0 m/s^2, got {} and {}", max_limit_m_s2, rms_limit_m_s2));
  const VecX band = BandPassAcceleration(fs_hz, a, options);
  AccelerationAssessment r;
  r.band = CalcSectionStatistics(band, options.percentiles);
  r.rms_m_s2 = std::sqrt(band.squaredNorm() / static_cast<double>(band.size()));
  r.max_limit_m_s2 = max_limit_m_s2;
  r.rms_limit_m_s2 = rms_limit_m_s2;
  r.max_pass = r.band.max_abs <= max_limit_m_s2;
  r.rms_pass = r.rms_m_s2 <= rms_limit_m_s2;
  return r;
}

WheelAssessment AssessWheel(double fs_hz, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& y_n,
                            const Eigen::Ref<const VecX>& q_n, double curve_radius_m, const En14363Options& options,
                            VecX* y_over_q_2m, VecX* q_filtered_n) {
  CheckSameSize(s, y_n, "Y");
  CheckSameSize(s, q_n, "Q");
  WheelAssessment w;
  w.y_over_q_limit = YOverQLimit(curve_radius_m);
  const VecX y = LowPassForce(fs_hz, y_n, options);
  const VecX q = LowPassForce(fs_hz, q_n, options);
  VecX ratio(y.size());
  for (Eigen::Index k = 0; k < y.size(); ++k) ratio[k] = q[k] > 0.0 ? y[k] / q[k] : 0.0;
  const VecX mean = SlidingMeanOverDistance(s, ratio, options.sliding);
  FERRO_THROW_UNLESS(mean.size() > 0, fmt::format("expected a section of at least {} m, got {} m",
                                                  options.sliding.window_m, s[s.size() - 1] - s[0]));
  w.y_over_q_2m = CalcSectionStatistics(mean, options.percentiles);
  w.y_over_q_pass = !w.y_over_q_limit || w.y_over_q_2m.max_abs <= *w.y_over_q_limit;
  const SectionStatistics ys = CalcSectionStatistics(y, options.percentiles);
  const SectionStatistics qs = CalcSectionStatistics(q, options.percentiles);
  w.y_qst_n = ys.median;
  w.q_qst_n = qs.median;
  w.q_max_n = qs.p_high;
  if (y_over_q_2m != nullptr) *y_over_q_2m = mean;
  if (q_filtered_n != nullptr) *q_filtered_n = q;
  return w;
}

AxleAssessment AssessAxle(double fs_hz, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& sum_y_n,
                          double static_axle_load_n, double alpha, const En14363Options& options, VecX* sum_y_2m) {
  CheckSameSize(s, sum_y_n, "sum Y");
  AxleAssessment a;
  a.sum_y_limit_n = TrackShiftForceLimit(static_axle_load_n, alpha);
  const VecX filtered = LowPassForce(fs_hz, sum_y_n, options);
  const VecX mean = SlidingMeanOverDistance(s, filtered, options.sliding);
  FERRO_THROW_UNLESS(mean.size() > 0, fmt::format("expected a section of at least {} m, got {} m",
                                                  options.sliding.window_m, s[s.size() - 1] - s[0]));
  a.sum_y_2m = CalcSectionStatistics(mean, options.percentiles);
  a.sum_y_pass = a.sum_y_2m.max_abs <= a.sum_y_limit_n;
  if (sum_y_2m != nullptr) *sum_y_2m = mean;
  return a;
}

}  // namespace ferro::assessment
