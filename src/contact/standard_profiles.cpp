#include "contact/standard_profiles.h"

#include <algorithm>
#include <cmath>

namespace ferro::contact {
namespace {

/* Emits points of a curve given on a dense parameter grid so that consecutive points are about
   `step` apart (arc length); the first and last points are always kept. */
template <class F>
void Resample(F&& f, double t0, double t1, int n_dense, double step, std::vector<double>* ys, std::vector<double>* zs) {
  double py = 0.0, pz = 0.0, acc = 0.0, ly = 0.0, lz = 0.0;
  for (int k = 0; k <= n_dense; ++k) {
    const double t = t0 + (t1 - t0) * k / n_dense;
    double y = 0.0, z = 0.0;
    f(t, &y, &z);
    if (k == 0) {
      ys->push_back(y);
      zs->push_back(z);
    } else {
      acc += std::hypot(y - py, z - pz);
      if (acc >= step || k == n_dense) {
        ys->push_back(y);
        zs->push_back(z);
        acc = 0.0;
      }
    }
    py = y;
    pz = z;
    ly = y;
    lz = z;
  }
  (void)ly;
  (void)lz;
}

}  // namespace

double S1002RadiusIncrementMm(double s) {
  s = std::clamp(s, -70.0, 60.0);
  const auto sq = [](double v) { return v * v; };
  if (s >= 32.15796) return 1.364323640 - 0.066666667 * s;
  if (s >= -26.0) {
    const double c[] = {0.0,
                        -3.358537058e-02,
                        1.565681624e-03,
                        -2.810427944e-05,
                        5.844240864e-08,
                        -1.562379023e-08,
                        5.309217349e-15,
                        -5.957839843e-12,
                        2.646656573e-13};
    double f = 0.0;
    for (int k = 8; k >= 0; --k) f = f * s + c[k];
    return f;
  }
  if (s >= -35.0) {
    const double c[] = {-4.320221063e+03, -1.038384026e+03, -1.065501873e+02, -6.051367875,
                        -2.054332446e-01, -4.169739389e-03, -4.687195829e-05, -2.252755540e-07};
    double f = 0.0;
    for (int k = 7; k >= 0; --k) f = f * s + c[k];
    return f;
  }
  if (s >= -38.426669071) return 16.446 - std::sqrt(std::max(0.0, sq(13.0) - sq(s + 26.210665)));
  if (s >= -39.764473993) return -93.576667419 - 2.747477419 * s;
  if (s >= -49.662510381) return 8.834924130 + std::sqrt(std::max(0.0, sq(20.0) - sq(s + 58.558326413)));
  if (s >= -62.764705882) return 16.0 + std::sqrt(std::max(0.0, sq(12.0) - sq(s + 55.0)));
  return 9.519259302 + std::sqrt(std::max(0.0, sq(20.5) - sq(s + 49.5)));
}

ProfilePoints MakeS1002(double step_mm) {
  ProfilePoints p;
  p.kind = ProfileKind::kWheel;
  p.source = "S1002 (generated from the EN 13715 defining sections)";
  std::vector<double> ys, zs;
  // Dense in S near the vertical flange back (S = −70) by the substitution S = −70 + 130 u².
  Resample(
      [](double u, double* y, double* z) {
        const double s = -70.0 + 130.0 * u * u;
        *y = s;
        *z = -S1002RadiusIncrementMm(s);
      },
      0.0, 1.0, 400000, step_mm, &ys, &zs);
  for (size_t i = 0; i < ys.size(); ++i) {
    p.y.push_back(ys[i] * 1e-3);
    p.z.push_back(zs[i] * 1e-3);
    p.line.push_back(0);
  }
  return p;
}

ProfilePoints Make60E1(double step_mm) {
  // Field half (y ≥ 0), parametrised by arc angle so that the gauge corner is sampled evenly.
  std::vector<double> ys, zs;
  struct Arc {
    double cy, cz, r, y0, y1;
  };
  const Arc arcs[] = {{0.0, -300.0, 300.0, 0.0, 10.5},
                      {7.7003126, -80.134802, 80.0, 10.5, 26.0},
                      {23.0263401, -14.911241, 13.0, 26.0, 36.0101205}};
  for (const Arc& a : arcs) {
    const double t0 = std::asin((a.y0 - a.cy) / a.r), t1 = std::asin(std::min(1.0, (a.y1 - a.cy) / a.r));
    std::vector<double> yy, zz;
    Resample(
        [&](double t, double* y, double* z) {
          *y = a.cy + a.r * std::sin(t);
          *z = a.cz + a.r * std::cos(t);
        },
        t0, t1, 20000, step_mm, &yy, &zz);
    const size_t start = ys.empty() ? 0 : 1;  // the joint point once
    for (size_t i = start; i < yy.size(); ++i) {
      ys.push_back(yy[i]);
      zs.push_back(zz[i]);
    }
  }
  {
    const double y0 = ys.back(), z0 = zs.back(), z1 = -27.263;
    const double y1 = y0 + (z0 - z1) / 20.0;  // 1:20 from vertical
    std::vector<double> yy, zz;
    Resample(
        [&](double t, double* y, double* z) {
          *y = y0 + (y1 - y0) * t;
          *z = z0 + (z1 - z0) * t;
        },
        0.0, 1.0, 2000, step_mm, &yy, &zz);
    for (size_t i = 1; i < yy.size(); ++i) {
      ys.push_back(yy[i]);
      zs.push_back(zz[i]);
    }
  }
  ProfilePoints p;
  p.kind = ProfileKind::kRail;
  p.source = "60E1 head (generated from the EN 13674-1 arcs)";
  for (size_t i = ys.size(); i-- > 1;) {  // gauge half, mirrored, from the flank up to the crown
    p.y.push_back(-ys[i] * 1e-3);
    p.z.push_back(zs[i] * 1e-3);
  }
  for (size_t i = 0; i < ys.size(); ++i) {
    p.y.push_back(ys[i] * 1e-3);
    p.z.push_back(zs[i] * 1e-3);
  }
  p.line.assign(p.y.size(), 0);
  return p;
}

}  // namespace ferro::contact
