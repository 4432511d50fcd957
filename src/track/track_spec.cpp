#include "track/track_spec.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::track {

namespace {
/* Upper bound of the number of generated samples per rail (a guard against a typo such as
   sample_spacing: 1e-9, which would otherwise exhaust memory). */
constexpr double kMaxStraightSamples = 1.0e6;
}  // namespace

TrackGeometrySpec MakeStraightTrackGeometry(double length, double rail_distance, double z, double sample_spacing) {
  FERRO_THROW_UNLESS(std::isfinite(length) && length > 0.0,
                     fmt::format("straight track: expected length > 0 m, got {}", length));
  FERRO_THROW_UNLESS(std::isfinite(rail_distance) && rail_distance > 0.0,
                     fmt::format("straight track: expected rail_distance > 0 m, got {}", rail_distance));
  FERRO_THROW_UNLESS(std::isfinite(z), fmt::format("straight track: expected a finite height, got {}", z));
  FERRO_THROW_UNLESS(
      std::isfinite(sample_spacing) && sample_spacing >= 0.0,
      fmt::format("straight track: expected sample_spacing >= 0 m (0: the two ends only), got {}", sample_spacing));
  FERRO_THROW_UNLESS(sample_spacing == 0.0 || length / sample_spacing <= kMaxStraightSamples,
                     fmt::format("straight track: expected at most {} samples, got length / sample_spacing = {}",
                                 kMaxStraightSamples, length / sample_spacing));

  /* Samples at s = i·spacing while short of the end, then at s = length; a final interval
     shorter than 1e-9·spacing is merged into the previous one. */
  std::vector<double> s_values;
  if (sample_spacing > 0.0) {
    const int n_intervals = std::max(1, static_cast<int>(std::ceil(length / sample_spacing - 1e-9)));
    for (int i = 0; i < n_intervals; ++i) s_values.push_back(i * sample_spacing);
  } else {
    s_values.push_back(0.0);
  }
  s_values.push_back(length);

  TrackGeometrySpec geometry;
  const double half = 0.5 * rail_distance;
  for (const double s : s_values) {
    RailGeometrySample right;
    right.s = s;
    right.p_W = Vec3(s, -half, z);
    RailGeometrySample left = right;
    left.p_W = Vec3(s, half, z);
    geometry.right.samples.push_back(right);
    geometry.left.samples.push_back(left);
  }
  return geometry;
}

}  // namespace ferro::track
