#include "contact/profile.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::contact {
namespace {

SourceLocation At(const ProfilePoints& p, size_t i) {
  return SourceLocation{p.source, i < p.line.size() ? p.line[i] : 0, 0};
}

std::string Mm(double v) { return fmt::format("{:.6g} mm", v * 1e3); }

/* Proper intersection of segments p1p2 and p3p4 (shared end points do not count). */
bool SegmentsCross(double x1, double y1, double x2, double y2, double x3, double y3, double x4, double y4) {
  const auto orient = [](double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  };
  const double d1 = orient(x3, y3, x4, y4, x1, y1), d2 = orient(x3, y3, x4, y4, x2, y2);
  const double d3 = orient(x1, y1, x2, y2, x3, y3), d4 = orient(x1, y1, x2, y2, x4, y4);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/* Natural cubic spline second derivatives for values f at knots s (tridiagonal Thomas solve). */
std::vector<double> NaturalSplineMoments(const std::vector<double>& s, const std::vector<double>& f) {
  const size_t n = s.size();
  std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
  if (n < 3) return m;
  // Rows i = 1 .. n-2: h_{i-1} m_{i-1} + 2(h_{i-1}+h_i) m_i + h_i m_{i+1} = 6 (Δ_i − Δ_{i-1}).
  std::vector<double> diag(n, 1.0), rhs(n, 0.0), lower(n, 0.0), upper(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = s[i] - s[i - 1], h1 = s[i + 1] - s[i];
    lower[i] = h0;
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6.0 * ((f[i + 1] - f[i]) / h1 - (f[i] - f[i - 1]) / h0);
  }
  // Forward sweep (rows 0 and n-1 are m = 0).
  c[0] = 0.0;
  d[0] = 0.0;
  for (size_t i = 1; i < n; ++i) {
    const double denom = diag[i] - lower[i] * c[i - 1];
    c[i] = upper[i] / denom;
    d[i] = (rhs[i] - lower[i] * d[i - 1]) / denom;
  }
  m[n - 1] = d[n - 1];
  for (size_t i = n - 1; i-- > 0;) m[i] = d[i] - c[i] * m[i + 1];
  return m;
}

}  // namespace

bool ValidateProfilePoints(const ProfilePoints& p, Diagnostics* diagnostics) {
  const int errors_before = diagnostics->error_count();
  const std::string what = p.kind == ProfileKind::kWheel ? "wheel profile" : "rail profile";
  const size_t n = p.y.size();
  if (n != p.z.size()) {
    diagnostics->Error(At(p, 0), what, fmt::format("expected as many z as y values, got {} and {}", n, p.z.size()));
    return false;
  }
  if (static_cast<int>(n) < kMinProfilePoints) {
    diagnostics->Error(At(p, 0), what,
                       fmt::format("too few points; expected at least {}, got {}; hint: is the file empty or "
                                   "is the column separator wrong?",
                                   kMinProfilePoints, n));
    return false;
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(p.y[i]) || !std::isfinite(p.z[i])) {
      diagnostics->Error(At(p, i), what,
                         fmt::format("point {}: expected finite coordinates, got ({}, {})", i + 1, p.y[i], p.z[i]));
      return false;
    }
  }
  double length = 0.0;
  for (size_t i = 1; i < n; ++i) length += std::hypot(p.y[i] - p.y[i - 1], p.z[i] - p.z[i - 1]);
  if (!(length <= kMaxProfileLength)) {
    diagnostics->Error(At(p, 0), what,
                       fmt::format("the points span {:.4g} m along the profile; expected a wheel or rail "
                                   "cross-section at most {} m long; hint: are millimetres read as metres (the "
                                   "csv header y_mm or y_m, SIMPACK's units.len.f)?",
                                   length, kMaxProfileLength));
    return false;
  }
  if (p.y.back() < p.y.front()) {
    diagnostics->Error(At(p, 0), what,
                       fmt::format("points run from the field side to the flange side (first y = {}, last y = {}); "
                                   "expected y increasing from the flange/gauge side; hint: set mirror_y or reverse "
                                   "the points (format conventions in docs/contact.md)",
                                   Mm(p.y.front()), Mm(p.y.back())));
    return false;
  }
  for (size_t i = 1; i < n; ++i) {
    const double dy = p.y[i] - p.y[i - 1], dz = p.z[i] - p.z[i - 1];
    if (std::hypot(dy, dz) < kDuplicatePointDistance) {
      diagnostics->Error(At(p, i), what,
                         fmt::format("point {} duplicates point {} at ({}, {}); expected distinct consecutive points",
                                     i + 1, i, Mm(p.y[i]), Mm(p.z[i])));
      continue;
    }
    if (dy < -kMaxOverhang) {
      diagnostics->Error(
          At(p, i), what,
          fmt::format("points not sorted: point {} (y = {}) lies {} before point {} (y = {}); expected y "
                      "increasing (overhang up to {} is accepted)",
                      i + 1, Mm(p.y[i]), Mm(-dy), i, Mm(p.y[i - 1]), Mm(kMaxOverhang)));
    }
  }
  if (diagnostics->error_count() > errors_before) return false;
  // Loops: any two non-adjacent segments crossing. A sweep over the segments sorted by their
  // lowest y: each is tested against those whose y-range overlaps its own, a handful on a profile
  // sorted in y (overhang ≤ kMaxOverhang), so the test is O(n log n) instead of all pairs. The
  // crossing reported is the first in the file's order (smallest i, then j), as before.
  const size_t n_seg = n - 1;
  std::vector<size_t> order(n_seg);
  std::iota(order.begin(), order.end(), size_t{0});
  const auto ylo = [&](size_t k) { return std::min(p.y[k], p.y[k + 1]); };
  const auto yhi = [&](size_t k) { return std::max(p.y[k], p.y[k + 1]); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ylo(a) < ylo(b); });
  size_t first_i = n_seg, first_j = n_seg;
  for (size_t a = 0; a < n_seg; ++a) {
    const size_t sa = order[a];
    const double hi = yhi(sa);
    const double zlo = std::min(p.z[sa], p.z[sa + 1]), zhi = std::max(p.z[sa], p.z[sa + 1]);
    for (size_t b = a + 1; b < n_seg && ylo(order[b]) <= hi; ++b) {
      const size_t sb = order[b];
      const size_t i = std::min(sa, sb), j = std::max(sa, sb);
      if (j < i + 2) continue;  // adjacent segments share a point
      if (std::max(p.z[sb], p.z[sb + 1]) < zlo || std::min(p.z[sb], p.z[sb + 1]) > zhi) continue;
      if (!SegmentsCross(p.y[i], p.z[i], p.y[i + 1], p.z[i + 1], p.y[j], p.z[j], p.y[j + 1], p.z[j + 1])) continue;
      if (i < first_i || (i == first_i && j < first_j)) {
        first_i = i;
        first_j = j;
      }
    }
  }
  if (first_i < n_seg) {
    const size_t i = first_i, j = first_j;
    diagnostics->Error(At(p, j), what,
                       fmt::format("the profile crosses itself (a loop): segment {}–{} crosses segment {}–{} near "
                                   "y = {}, z = {}; expected a simple curve",
                                   i + 1, i + 2, j + 1, j + 2, Mm(p.y[j]), Mm(p.z[j])));
    return false;
  }
  return true;
}

Profile Profile::Build(const ProfilePoints& points, const ProfileOptions& options) {
  Diagnostics diagnostics;
  if (!ValidateProfilePoints(points, &diagnostics)) throw InputError(diagnostics.Format());
  FERRO_THROW_UNLESS(options.smoothing_length >= 0.0, "smoothing_length must be >= 0");
  Profile p;
  p.kind_ = points.kind;
  p.source_ = points.source;
  const size_t n = points.y.size();
  std::vector<double> y = points.y, z = points.z, s(n, 0.0);
  for (size_t i = 1; i < n; ++i) s[i] = s[i - 1] + std::hypot(y[i] - y[i - 1], z[i] - z[i - 1]);
  if (options.smoothing_length > 0.0) {
    // Gaussian kernel in chord length; the end points are kept (the kernel is renormalised).
    const double sigma = options.smoothing_length;
    std::vector<double> ys(n), zs(n);
    // s increases: the points within 4σ of point i form one window [first, …), which moves
    // forward with i (the same terms in the same order as a scan of all points).
    size_t first = 0;
    for (size_t i = 0; i < n; ++i) {
      double w_sum = 0.0, y_sum = 0.0, z_sum = 0.0;
      while (first < n && (s[first] - s[i]) / sigma < -4.0) ++first;
      for (size_t j = first; j < n; ++j) {
        const double u = (s[j] - s[i]) / sigma;
        if (u > 4.0) break;
        const double w = std::exp(-0.5 * u * u);
        w_sum += w;
        y_sum += w * y[j];
        z_sum += w * z[j];
      }
      ys[i] = y_sum / w_sum;
      zs[i] = z_sum / w_sum;
    }
    y = ys;
    z = zs;
    for (size_t i = 1; i < n; ++i) s[i] = s[i - 1] + std::hypot(y[i] - y[i - 1], z[i] - z[i - 1]);
  }
  p.s_ = s;
  p.y_ = y;
  p.z_ = z;
  p.my_ = NaturalSplineMoments(s, y);
  p.mz_ = NaturalSplineMoments(s, z);
  p.y_min_ = *std::min_element(y.begin(), y.end());
  p.y_max_ = *std::max_element(y.begin(), y.end());
  // Highest point on a fine sampling of the spline.
  p.z_top_ = -1e30;
  const int n_fine = static_cast<int>(p.length() / 1e-5) + 2;
  for (int k = 0; k <= n_fine; ++k) p.z_top_ = std::max(p.z_top_, p.Eval(p.length() * k / n_fine).z);
  return p;
}

ProfileSample Profile::Eval(double s) const {
  ProfileSample out;
  const size_t n = s_.size();
  if (n < 2) return out;
  s = std::clamp(s, 0.0, s_.back());
  size_t i = static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  i = std::clamp<size_t>(i, 1, n - 1) - 1;
  const double h = s_[i + 1] - s_[i];
  const double a = (s_[i + 1] - s) / h, b = (s - s_[i]) / h;
  const auto eval = [&](const std::vector<double>& f, const std::vector<double>& m, double* v, double* d, double* dd) {
    *v = a * f[i] + b * f[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6.0;
    *d = (f[i + 1] - f[i]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m[i] + (3.0 * b * b - 1.0) / 6.0 * h * m[i + 1];
    *dd = a * m[i] + b * m[i + 1];
  };
  eval(y_, my_, &out.y, &out.dy, &out.ddy);
  eval(z_, mz_, &out.z, &out.dz, &out.ddz);
  return out;
}

double Profile::ConvexCurvature(double s) const {
  const ProfileSample q = Eval(s);
  const double k = (q.dy * q.ddz - q.dz * q.ddy) / std::pow(q.dy * q.dy + q.dz * q.dz, 1.5);
  // Walking towards the field side with the material below (rail), a convex crown turns right
  // (clockwise, k < 0); with the material above (wheel) a convex tread turns left (k > 0).
  return kind_ == ProfileKind::kRail ? -k : k;
}

double Profile::FirstCrossingOfHeight(double z) const {
  const int n = static_cast<int>(length() / 1e-4) + 2;
  double s_prev = 0.0, f_prev = Eval(0.0).z - z;
  for (int k = 1; k <= n; ++k) {
    const double s = length() * k / n, f = Eval(s).z - z;
    if ((f_prev <= 0.0) != (f <= 0.0)) {
      double lo = s_prev, hi = s, flo = f_prev;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi), fm = Eval(mid).z - z;
        if ((fm <= 0.0) == (flo <= 0.0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      return 0.5 * (lo + hi);
    }
    s_prev = s;
    f_prev = f;
  }
  return -1.0;
}

ProfilePoints InclineRail(const ProfilePoints& points, double inclination) {
  ProfilePoints out = points;
  const double c = std::cos(inclination), s = std::sin(inclination);
  for (size_t i = 0; i < points.y.size(); ++i) {
    out.y[i] = points.y[i] * c - points.z[i] * s;
    out.z[i] = points.y[i] * s + points.z[i] * c;
  }
  return out;
}

}  // namespace ferro::contact
