#include "assessment/signal_statistics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::assessment {

double PercentileOfSorted(std::span<const double> sorted, double percent) {
  FERRO_THROW_UNLESS(!sorted.empty(), "expected at least one value for a percentile, got none");
  FERRO_THROW_UNLESS(percent >= 0.0 && percent <= 100.0,
                     fmt::format("expected a percentile in [0, 100], got {}", percent));
  const double h = static_cast<double>(sorted.size() - 1) * percent / 100.0;
  const size_t i = static_cast<size_t>(std::floor(h));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

double Percentile(std::span<const double> values, double percent) {
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return PercentileOfSorted(sorted, percent);
}

void CalcBlockRms(const Eigen::Ref<const VecX>& x, Eigen::Index n, Eigen::Ref<VecX> out) {
  FERRO_THROW_UNLESS(n >= 1, fmt::format("expected a block of at least 1 sample, got {}", n));
  const Eigen::Index blocks = x.size() / n;
  FERRO_THROW_UNLESS(out.size() == blocks, fmt::format("expected storage for {} blocks, got {}", blocks, out.size()));
  for (Eigen::Index k = 0; k < blocks; ++k)
    out[k] = std::sqrt(x.segment(k * n, n).squaredNorm() / static_cast<double>(n));
}

Eigen::Index NumSlidingWindows(Eigen::Index size, Eigen::Index n, Eigen::Index step) {
  if (n < 1 || step < 1 || size < n) return 0;
  return (size - n) / step + 1;
}

void CalcSlidingRms(const Eigen::Ref<const VecX>& x, Eigen::Index n, Eigen::Index step, Eigen::Ref<VecX> out) {
  FERRO_THROW_UNLESS(n >= 1 && step >= 1,
                     fmt::format("expected a window and a step of at least 1 sample, got {} and {}", n, step));
  const Eigen::Index windows = NumSlidingWindows(x.size(), n, step);
  FERRO_THROW_UNLESS(out.size() == windows,
                     fmt::format("expected storage for {} windows, got {}", windows, out.size()));
  if (windows == 0) return;
  // sum = Σ x² over the window ending at `end`; advanced one sample at a time and re-summed
  // exactly whenever it has been advanced by a full window length.
  double sum = x.head(n).squaredNorm();
  Eigen::Index end = n - 1;
  Eigen::Index since_resum = 0;
  for (Eigen::Index k = 0; k < windows; ++k) {
    const Eigen::Index target = n - 1 + k * step;
    while (end < target) {
      ++end;
      sum += x[end] * x[end] - x[end - n] * x[end - n];
      if (++since_resum >= n) {
        sum = x.segment(end - n + 1, n).squaredNorm();
        since_resum = 0;
      }
    }
    out[k] = std::sqrt(std::max(sum, 0.0) / static_cast<double>(n));
  }
}

}  // namespace ferro::assessment
