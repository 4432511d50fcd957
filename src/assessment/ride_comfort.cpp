#include "assessment/ride_comfort.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "assessment/comfort_weightings.h"
#include "assessment/signal_statistics.h"
#include "common/error.h"

namespace ferro::assessment {
namespace {

/* Whole samples in `seconds` at fs (at least 1). */
Eigen::Index Samples(double seconds, double fs_hz) {
  return std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::llround(seconds * fs_hz)));
}

void CheckOptions(const RideComfortOptions& o) {
  FERRO_THROW_UNLESS(std::isfinite(o.block_s) && o.block_s > 0.0,
                     fmt::format("block_s: expected a duration > 0 s, got {}", o.block_s));
  FERRO_THROW_UNLESS(std::isfinite(o.period_s) && o.period_s >= o.block_s,
                     fmt::format("period_s: expected a duration >= block_s = {} s, got {}", o.block_s, o.period_s));
  FERRO_THROW_UNLESS(o.percentile >= 0.0 && o.percentile <= 100.0,
                     fmt::format("percentile: expected a value in [0, 100] %, got {}", o.percentile));
  FERRO_THROW_UNLESS(std::isfinite(o.cc_window_s) && o.cc_window_s > 0.0,
                     fmt::format("cc_window_s: expected a duration > 0 s, got {}", o.cc_window_s));
  FERRO_THROW_UNLESS(std::isfinite(o.cc_step_s) && o.cc_step_s > 0.0,
                     fmt::format("cc_step_s: expected a duration > 0 s, got {}", o.cc_step_s));
}

}  // namespace

std::string_view ComfortScale(double n_mv) {
  if (n_mv < 1.0) return "very comfortable";
  if (n_mv < 2.0) return "comfortable";
  if (n_mv < 4.0) return "medium";
  if (n_mv < 5.0) return "uncomfortable";
  return "very uncomfortable";
}

double SperlingIndexOfWeighted(const Eigen::Ref<const VecX>& a_b) {
  FERRO_THROW_UNLESS(a_b.size() > 0, "expected a weighted signal for Wz, got none");
  constexpr double kCmPerM = 100.0;
  const double mean_square_cm = kCmPerM * kCmPerM * a_b.squaredNorm() / static_cast<double>(a_b.size());
  return std::pow(2.0 * mean_square_cm, 0.15);
}

RideComfortResult EvaluateRideComfort(double fs_hz, double t0_s, const Eigen::Ref<const VecX>& ax,
                                      const Eigen::Ref<const VecX>& ay, const Eigen::Ref<const VecX>& az,
                                      const RideComfortOptions& options) {
  CheckOptions(options);
  const Eigen::Ref<const VecX>* axes[3] = {&ax, &ay, &az};
  RideComfortResult r;
  r.fs_hz = fs_hz;
  Eigen::Index n = 0;
  for (int i = 0; i < 3; ++i) {
    r.has_axis[i] = axes[i]->size() > 0;
    if (!r.has_axis[i]) continue;
    FERRO_THROW_UNLESS(
        n == 0 || axes[i]->size() == n,
        fmt::format("expected the acceleration axes to have the same length, got {} and {}", n, axes[i]->size()));
    n = axes[i]->size();
  }
  FERRO_THROW_UNLESS(n > 0, "expected at least one acceleration axis, got none");

  // 1. Frequency weighting: Wd for x and y, Wb for z (EN 12299); Sperling B for Wz.
  const IirCascade wd = DesignWeighting(Weighting::kWd, fs_hz);
  const IirCascade wb = DesignWeighting(Weighting::kWb, fs_hz);
  const IirCascade bl = DesignSperlingFilter(SperlingDirection::kLateral, fs_hz);
  const IirCascade bv = DesignSperlingFilter(SperlingDirection::kVertical, fs_hz);
  const IirCascade* comfort_filter[3] = {&wd, &wd, &wb};
  const IirCascade* sperling_filter[3] = {&bl, &bl, &bv};

  r.block_samples = Samples(options.block_s, fs_hz);
  const Eigen::Index blocks = n / r.block_samples;
  FERRO_THROW_UNLESS(blocks >= 1, fmt::format("expected a record of at least one {} s block ({} samples), got {} "
                                              "samples ({} s)",
                                              options.block_s, r.block_samples, n, static_cast<double>(n) / fs_hz));
  r.num_blocks = static_cast<int>(blocks);
  const Eigen::Index cc_window = Samples(options.cc_window_s, fs_hz);
  const Eigen::Index cc_step = Samples(options.cc_step_s, fs_hz);
  const Eigen::Index n_cc = NumSlidingWindows(n, cc_window, cc_step);

  r.block_rms_m_s2 = MatX::Zero(blocks, 3);
  r.cc_m_s2 = MatX::Zero(n_cc, 3);
  r.wz.setConstant(std::numeric_limits<double>::quiet_NaN());
  VecX weighted(n);
  VecX column_blocks(blocks);
  VecX column_cc(n_cc);
  for (int i = 0; i < 3; ++i) {
    if (!r.has_axis[i]) continue;
    // 2. Weighted signal, its 5 s block r.m.s. values, the sliding Cc and the overall r.m.s.
    comfort_filter[i]->Filter(*axes[i], weighted);
    CalcBlockRms(weighted, r.block_samples, column_blocks);
    r.block_rms_m_s2.col(i) = column_blocks;
    CalcSlidingRms(weighted, cc_window, cc_step, column_cc);
    r.cc_m_s2.col(i) = column_cc;
    r.weighted_rms_m_s2[i] = std::sqrt(weighted.squaredNorm() / static_cast<double>(n));
    // 3. Sperling: the same record through B.
    sperling_filter[i]->Filter(*axes[i], weighted);
    r.wz[i] = SperlingIndexOfWeighted(weighted);
  }
  r.block_end_t_s.resize(blocks);
  for (Eigen::Index k = 0; k < blocks; ++k)
    r.block_end_t_s[k] = t0_s + static_cast<double>((k + 1) * r.block_samples) / fs_hz;
  r.cc_t_s.resize(n_cc);
  for (Eigen::Index k = 0; k < n_cc; ++k) r.cc_t_s[k] = t0_s + static_cast<double>(cc_window - 1 + k * cc_step) / fs_hz;

  // 4. Periods of 60 blocks (5 min); P95 of each axis over a period; N_MV.
  const Eigen::Index per_period =
      std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::llround(options.period_s / options.block_s)));
  Eigen::Index n_periods = blocks / per_period;
  Eigen::Index period_blocks = per_period;
  if (n_periods == 0) {
    r.partial = true;
    n_periods = 1;
    period_blocks = blocks;
  }
  r.unused_blocks = static_cast<int>(blocks - n_periods * period_blocks);
  std::vector<double> sorted(static_cast<size_t>(period_blocks));
  for (Eigen::Index p = 0; p < n_periods; ++p) {
    ComfortPeriod period;
    period.num_blocks = static_cast<int>(period_blocks);
    period.t_start_s = t0_s + static_cast<double>(p * period_blocks * r.block_samples) / fs_hz;
    period.t_end_s = t0_s + static_cast<double>((p + 1) * period_blocks * r.block_samples) / fs_hz;
    for (int i = 0; i < 3; ++i) {
      if (!r.has_axis[i]) continue;
      for (Eigen::Index k = 0; k < period_blocks; ++k) sorted[k] = r.block_rms_m_s2(p * period_blocks + k, i);
      std::sort(sorted.begin(), sorted.end());
      period.a_p95_m_s2[i] = PercentileOfSorted(sorted, options.percentile);
    }
    period.n_mv = 6.0 * period.a_p95_m_s2.norm();
    if (period.n_mv > r.n_mv || p == 0) {
      r.n_mv = period.n_mv;
      r.n_mv_period = static_cast<int>(p);
    }
    r.periods.push_back(period);
  }
  return r;
}

}  // namespace ferro::assessment
