#include "contact/contact_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::contact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/* Scan step along the wheel profile (chord length), m. */
constexpr double kScanStep = 1.0e-3;
/* Scan minima farther than this above the lowest one are not contact candidates, m. */
constexpr double kCandidateWindow = 2.0e-3;
/* Newton: finite-difference step, convergence and step limit (m). */
constexpr double kFdStep = 1e-7;
constexpr double kNewtonTol = 1e-11;
constexpr double kMaxNewtonStep = 2e-3;
constexpr int kMaxNewtonIterations = 40;
/* Two solutions closer than this on the wheel profile are the same contact, m. */
constexpr double kSameContact = 0.2e-3;

/* sin θ, cos θ of the wheel point whose normal is perpendicular to Rx (t_rᵀ n_w = 0), the root
   nearest the bottom of the wheel. */
inline void TangencyAngle(const Mat3& R, double sg, double dy, double dz, double* s, double* c) {
  const double A = R(0, 0) * dy, B = -R(0, 2) * dy, C = -R(0, 1) * sg * dz;
  const double r2 = A * A + B * B;
  if (r2 < 1e-28) {
    *s = 0.0;
    *c = 1.0;
    return;
  }
  const double inv_r = 1.0 / std::sqrt(r2);  // one division: this runs at every scan node
  const double ch = std::clamp(C * inv_r, -1.0, 1.0), sh = std::sqrt(1.0 - ch * ch);
  const double c1 = (B * ch + A * sh) * inv_r, s1 = (A * ch - B * sh) * inv_r;
  const double c2 = (B * ch - A * sh) * inv_r, s2 = (A * ch + B * sh) * inv_r;
  if (c1 >= c2) {
    *s = s1;
    *c = c1;
  } else {
    *s = s2;
    *c = c2;
  }
}

/* Everything about a wheel point and a rail point in the rail frame R. */
struct PairEval {
  ProfileSample wq, rq;
  double st{0.0}, ct{1.0}, rho{0.0};
  Vec3 w{Vec3::Zero()}, n_w{Vec3::Zero()}, q{Vec3::Zero()}, n_r{Vec3::Zero()}, b_r{Vec3::Zero()};
  double e2{0.0}, e4{0.0};
};

struct Surfaces {
  const Profile* wheel;
  const Profile* rail;
  double sg, r0, b;
  Mat3 R;
  Vec3 p;

  void Eval(double s_w, double s_r, PairEval* e) const {
    e->wq = wheel->Eval(s_w);
    const ProfileSample& a = e->wq;
    TangencyAngle(R, sg, a.dy, a.dz, &e->st, &e->ct);
    e->rho = r0 - a.z;
    const Vec3 pS(e->rho * e->st, sg * (b + a.y), -e->rho * e->ct);
    e->w = R * pS + p;
    const double tn = std::sqrt(a.dy * a.dy + a.dz * a.dz);
    e->n_w = R * Vec3(a.dy * e->st, sg * a.dz, -a.dy * e->ct) / tn;
    e->rq = rail->Eval(s_r);
    const ProfileSample& r = e->rq;
    const double rn = std::sqrt(r.dy * r.dy + r.dz * r.dz);
    e->q = Vec3(e->w.x(), sg * r.y, r.z);
    e->b_r = Vec3(0.0, sg * r.dy, r.dz) / rn;
    e->n_r = Vec3(0.0, -sg * r.dz, r.dy) / rn;
    e->e2 = e->b_r.dot(e->n_w);
    e->e4 = e->b_r.dot(e->w - e->q);
  }
};

/* The rail envelope's height at y (linear between bins) and the rail parameter there, or −∞
   outside the table; `inv_dy` = 1/env.dy. Inlined into the scan, which calls it at every scan
   node (hence no division and no floor: x < 0 is outside, and truncation is floor above). */
template <class Envelope>
inline double LookUpEnvelope(const Envelope& env, double inv_dy, double y, double* s_r) {
  const double x = (y - env.y0) * inv_dy;
  if (!(x >= 0.0)) return -kInf;
  const int k = static_cast<int>(std::min(x, 1e9));
  if (k + 1 >= static_cast<int>(env.z.size())) return -kInf;
  const double t = x - k;
  if (!std::isfinite(env.z[k]) || !std::isfinite(env.z[k + 1])) return -kInf;
  *s_r = env.s[k] + t * (env.s[k + 1] - env.s[k]);
  return env.z[k] + t * (env.z[k + 1] - env.z[k]);
}

/* Fills a ContactPoint from a converged pair. */
void FillPoint(const Surfaces& S, const Eigen::Isometry3d& X_TR, const PairEval& e, double s_w, double s_r,
               ContactPoint* c) {
  c->gap_sampling = {};  // a new search: no patch sampled here yet
  c->s_w = s_w;
  c->s_r = s_r;
  c->y_wheel = e.wq.y;
  c->y_rail = e.rq.y;
  c->theta = std::atan2(e.st, e.ct);
  c->p_TCw = X_TR * e.w;
  c->p_TCr = X_TR * e.q;
  const Vec3 n_T = X_TR.linear() * e.n_r;
  const Vec3 x_T = X_TR.linear().col(0);
  c->R_TC.col(0) = x_T;
  c->R_TC.col(2) = n_T;
  c->R_TC.col(1) = n_T.cross(x_T);
  c->gap = (e.w - e.q).dot(e.n_r);
  c->contact_angle = std::atan2(-S.sg * n_T.y(), n_T.z());
  c->rolling_radius = e.rho;
  const double tn = std::sqrt(e.wq.dy * e.wq.dy + e.wq.dz * e.wq.dz);
  c->kappa_wx = (e.wq.dy / tn) / e.rho;
  c->kappa_wy = S.wheel->ConvexCurvature(s_w);
  c->kappa_rx = 0.0;
  c->kappa_ry = S.rail->ConvexCurvature(s_r);
}

/* Newton–Raphson on (s_w, s_r); returns false if it does not converge. */
bool Newton(const Surfaces& S, double* s_w, double* s_r, PairEval* e, int* iterations, double max_step = kMaxNewtonStep,
            int max_iterations = kMaxNewtonIterations) {
  const double Lw = S.wheel->length(), Lr = S.rail->length();
  for (int it = 0; it < max_iterations; ++it) {
    S.Eval(*s_w, *s_r, e);
    PairEval ea, eb;
    S.Eval(*s_w + kFdStep, *s_r, &ea);
    S.Eval(*s_w, *s_r + kFdStep, &eb);
    const double j11 = (ea.e2 - e->e2) / kFdStep, j12 = (eb.e2 - e->e2) / kFdStep;
    const double j21 = (ea.e4 - e->e4) / kFdStep, j22 = (eb.e4 - e->e4) / kFdStep;
    const double det = j11 * j22 - j12 * j21;
    if (!(std::abs(det) > 1e-300)) return false;
    double dw = -(j22 * e->e2 - j12 * e->e4) / det;
    double dr = -(-j21 * e->e2 + j11 * e->e4) / det;
    const double step = std::max(std::abs(dw), std::abs(dr));
    if (step > max_step) {
      dw *= max_step / step;
      dr *= max_step / step;
    }
    *s_w = std::clamp(*s_w + dw, 0.0, Lw);
    *s_r = std::clamp(*s_r + dr, 0.0, Lr);
    *iterations = it + 1;
    if (step < kNewtonTol) {
      S.Eval(*s_w, *s_r, e);
      return std::isfinite(e->e2) && e->n_w.dot(e->n_r) < -0.5;
    }
  }
  return false;
}

/* Insertion sort of a small range (std::sort trips GCC 12's -Warray-bounds on std::array). */
template <class T, class Less>
void SmallSort(T* first, int n, Less less) {
  for (int a = 1; a < n; ++a)
    for (int b = a; b > 0 && less(first[b], first[b - 1]); --b) std::swap(first[b], first[b - 1]);
}

/* Golden-section minimum of f on [a, b]. */
template <class F>
double Golden(F&& f, double a, double b, double tol, double* fmin) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  while (b - a > tol) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2);
    }
  }
  const double x = 0.5 * (a + b);
  *fmin = f(x);
  return x;
}

/* Fallback for nearly conformal or noisy profiles where the 2 × 2 Newton fails: minimise the
   normal gap along the wheel profile (golden section on [lo, hi]); for each wheel point the rail
   point comes from a 1-D Newton projection (b_rᵀd = 0). At the minimum b_rᵀn_w = 0 holds to
   the accuracy of the minimisation. */
bool MinimizeGap(const Surfaces& S, double lo, double hi, double* s_w, double* s_r, PairEval* e) {
  const double Lr = S.rail->length();
  double sr = *s_r;
  const auto project = [&](double sw, PairEval* pe) {
    for (int it = 0; it < 30; ++it) {
      S.Eval(sw, sr, pe);
      PairEval pb;
      S.Eval(sw, sr + kFdStep, &pb);
      const double d = (pb.e4 - pe->e4) / kFdStep;
      if (!(std::abs(d) > 1e-12)) return false;
      const double step = std::clamp(-pe->e4 / d, -kMaxNewtonStep, kMaxNewtonStep);
      sr = std::clamp(sr + step, 0.0, Lr);
      if (std::abs(step) < kNewtonTol) {
        S.Eval(sw, sr, pe);
        return true;
      }
    }
    return false;
  };
  bool ok = true;
  const auto gap = [&](double sw) {
    PairEval pe;
    if (!project(sw, &pe)) ok = false;
    return (pe.w - pe.q).dot(pe.n_r);
  };
  double f = 0.0;
  *s_w = Golden(gap, std::max(0.0, lo), std::min(S.wheel->length(), hi), 1e-10, &f);
  if (!ok || !project(*s_w, e)) return false;
  *s_r = sr;
  return e->n_w.dot(e->n_r) < -0.5;
}

}  // namespace

WheelsetTrackGeometry WheelsetTrackGeometry::Build(const WheelsetTrackSetup& setup, Diagnostics* diagnostics) {
  WheelsetTrackGeometry g;
  g.setup_ = setup;
  const int errors_before = diagnostics->error_count();
  for (int i = 0; i < 2; ++i) {
    const ProfilePoints rail_points =
        setup.rail_inclination != 0.0 ? InclineRail(setup.rail[i], setup.rail_inclination) : setup.rail[i];
    const bool wheel_ok = ValidateProfilePoints(setup.wheel[i], diagnostics);
    const bool rail_ok = ValidateProfilePoints(rail_points, diagnostics);
    if (!wheel_ok || !rail_ok) continue;
    g.wheel_[i] = Profile::Build(setup.wheel[i], setup.wheel_options);
    g.rail_[i] = Profile::Build(rail_points, setup.rail_options);
    if (!(setup.nominal_radius[i] > 0.0)) {
      diagnostics->Error({}, "nominal_radius", fmt::format("expected a radius > 0 m, got {}", setup.nominal_radius[i]));
      continue;
    }
  }
  if (diagnostics->error_count() > errors_before) return g;
  for (int i = 0; i < 2; ++i) {
    const Side side = static_cast<Side>(i);
    const double sg = SideSign(side);
    const Profile& w = g.wheel_[i];
    const Profile& r = g.rail_[i];
    g.r0_[i] = setup.nominal_radius[i];
    const double y_back = std::isnan(setup.flange_back[i]) ? w.y_min() : setup.flange_back[i];
    // A wrong datum is off by tens of mm (a tape circle taken for the flange back); a measured
    // wheel may start a few mm up its back face, which the instrument does not reach.
    if (y_back < w.y_min() - 5e-3 || y_back > w.y_min() + 2e-3)
      diagnostics->Warning({w.source(), 0, 0}, "flange_back",
                           fmt::format("the {} wheel profile starts at y = {:.3f} mm but the flange back is set at "
                                       "{:.3f} mm; check the profile's origin (tape circle)",
                                       ToString(side), w.y_min() * 1e3, y_back * 1e3));
    g.b_[i] = 0.5 * setup.back_to_back - y_back;
    const double s_gauge = r.FirstCrossingOfHeight(r.z_top() - setup.gauge_depth);
    if (s_gauge < 0.0) {
      diagnostics->Error({r.source(), 0, 0}, "rail_profile",
                         fmt::format("the {} rail profile does not reach {} mm below its top, where the gauge is "
                                     "measured; expected a profile covering the gauge face",
                                     ToString(side), setup.gauge_depth * 1e3));
      continue;
    }
    g.gauge_y_[i] = r.Eval(s_gauge).y;
    const double c = sg * (0.5 * setup.gauge - g.gauge_y_[i]);
    g.X_TR_[i] = Eigen::Isometry3d::Identity();
    g.X_TR_[i].translation() = Vec3(0.0, c, -r.z_top());
    // Seating: the flange face 10 mm below the tape circle must lie inside the gauge point, and
    // the tape circle must lie over the rail head.
    double y_face = -kInf;
    for (int k = 0; k <= 20000; ++k) {
      const ProfileSample q = w.Eval(w.length() * k / 20000.0);
      if (q.z <= -0.010 && q.y < 0.0) y_face = std::max(y_face, q.y);
    }
    const double face_T = g.b_[i] + y_face;  // |y| of the flange face in T
    const double gauge_point_T = 0.5 * setup.gauge;
    if (y_face > -kInf && face_T >= gauge_point_T) {
      diagnostics->Error(
          {}, "gauge",
          fmt::format("the wheelset cannot be seated: the {} flange face ({:.2f} mm from the axle "
                      "centre, back-to-back {:.1f} mm) reaches beyond the gauge point ({:.2f} mm, "
                      "gauge {:.1f} mm); expected back_to_back + 2 × flange thickness < gauge",
                      ToString(side), face_T * 1e3, setup.back_to_back * 1e3, gauge_point_T * 1e3, setup.gauge * 1e3));
      continue;
    }
    const double tape_rail = g.b_[i] - std::abs(c);  // tape circle in the rail's frame P
    if (tape_rail < r.y_min() || tape_rail > r.y_max()) {
      diagnostics->Error({}, "back_to_back",
                         fmt::format("the wheelset cannot be seated: the {} tape circle lies {:.1f} mm from the rail "
                                     "profile origin, outside the rail head [{:.1f}, {:.1f}] mm; check gauge and "
                                     "back_to_back (in m)",
                                     ToString(side), tape_rail * 1e3, r.y_min() * 1e3, r.y_max() * 1e3));
      continue;
    }
    // Scan nodes of the wheel.
    // The scan step resolves narrow rails too (at least 20 nodes across the rail head).
    const double scan_step = std::min(kScanStep, (r.y_max() - r.y_min()) / 20.0);
    g.scan_step_[i] = scan_step;
    const int n = std::max(8, static_cast<int>(w.length() / scan_step));
    g.scan_[i].clear();
    for (int k = 0; k <= n; ++k) {
      const double s = w.length() * k / n;
      const ProfileSample q = w.Eval(s);
      g.scan_[i].push_back({s, q.y, q.z, q.dy, q.dz});
    }
    // Rail envelope (highest point above each y of frame P).
    Envelope& env = g.envelope_[i];
    env.dy = std::min(0.05e-3, (r.y_max() - r.y_min()) / 400.0);
    env.y0 = r.y_min();
    const int nb = static_cast<int>((r.y_max() - r.y_min()) / env.dy) + 2;
    env.z.assign(nb, -kInf);
    env.s.assign(nb, 0.0);
    const int ns = static_cast<int>(r.length() / 0.01e-3) + 2;
    ProfileSample prev = r.Eval(0.0);
    double s_prev = 0.0;
    for (int k = 1; k <= ns; ++k) {
      const double s = r.length() * k / ns;
      const ProfileSample q = r.Eval(s);
      const double ylo = std::min(prev.y, q.y), yhi = std::max(prev.y, q.y);
      const int b0 = static_cast<int>(std::ceil((ylo - env.y0) / env.dy)),
                b1 = static_cast<int>((yhi - env.y0) / env.dy);
      for (int bin = std::max(0, b0); bin <= std::min(nb - 1, b1); ++bin) {
        const double yb = env.y0 + bin * env.dy;
        const double t = yhi > ylo ? (yb - prev.y) / (q.y - prev.y) : 0.0;
        const double zb = prev.z + t * (q.z - prev.z);
        if (zb > env.z[bin]) {
          env.z[bin] = zb;
          env.s[bin] = s_prev + t * (s - s_prev);
        }
      }
      prev = q;
      s_prev = s;
    }
  }
  g.ok_ = diagnostics->error_count() == errors_before;
  return g;
}

double WheelsetTrackGeometry::RailEnvelope(Side side, double y, double* s_r) const {
  const Envelope& env = envelope_[static_cast<int>(side)];
  return LookUpEnvelope(env, 1.0 / env.dy, y, s_r);
}

Eigen::Isometry3d WheelsetTrackGeometry::PoseToTransform(const WheelsetPose& pose) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(pose.yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pose.roll, Vec3::UnitX()) *
                Eigen::AngleAxisd(pose.pitch, Vec3::UnitY()))
                   .toRotationMatrix();
  X.translation() = Vec3(0.0, pose.y, 0.5 * (r0_[0] + r0_[1]) + pose.z);
  return X;
}

void WheelsetTrackGeometry::CalcWheelContacts(Side side, const Eigen::Isometry3d& X_TS, const Eigen::Isometry3d& X_TR,
                                              ContactSearchWorkspace* ws, WheelContacts* out) const {
  const int i = static_cast<int>(side);
  const Eigen::Isometry3d X_RS = X_TR.inverse() * X_TS;
  Surfaces S{&wheel_[i], &rail_[i], SideSign(side), r0_[i], b_[i], X_RS.linear(), X_RS.translation()};
  // 1. Scan the vertical gap along the wheel profile; keep its interior local minima.
  struct Candidate {
    double g, s_w, s_r;
  };
  std::array<Candidate, 8> cand{};
  int n_cand = 0;
  const auto& nodes = scan_[i];
  const Envelope& env = envelope_[i];
  // The envelope's domain in the rail's y (beyond it the gap is +∞), and the most a wheel
  // point's y in R can differ from that of its angle-free part R(1,1)·y_S + p_y per metre of
  // ρ: |R(1,0) sin θ − R(1,2) cos θ| ≤ hypot(R(1,0), R(1,2)).
  const double env_lo = env.y0, env_hi = env.y0 + env.dy * static_cast<double>(env.z.size());
  const double swing = std::hypot(S.R(1, 0), S.R(1, 2));
  const double inv_dy = 1.0 / env.dy;
  // Vertical gap at scan node k (and the rail parameter there).
  const auto scan_gap = [&](size_t k, double* s_r) {
    const ScanNode& nd = nodes[k];
    const double rho = S.r0 - nd.z;
    const double y_S = S.sg * (S.b + nd.y);
    // A node that cannot lie over the rail head whatever its angle θ: +∞ without solving for
    // θ (the lookup below would say the same).
    const double y_mid = S.sg * (S.R(1, 1) * y_S + S.p.y()), y_swing = 1.01 * swing * std::abs(rho) + 1e-9;
    if (y_mid + y_swing < env_lo || y_mid - y_swing > env_hi) return kInf;
    double st = 0.0, ct = 1.0;
    TangencyAngle(S.R, S.sg, nd.dy, nd.dz, &st, &ct);
    const Vec3 w = S.R * Vec3(rho * st, y_S, -rho * ct) + S.p;
    const double zt = LookUpEnvelope(env, inv_dy, S.sg * w.y(), s_r);
    return std::isfinite(zt) ? w.z() - zt : kInf;
  };
  double g_prev2 = kInf, g_prev = kInf, s_prev = 0.0, sr_prev = 0.0;
  for (size_t k = 0; k < nodes.size(); ++k) {
    const ScanNode& nd = nodes[k];
    double s_r = 0.0;
    const double g = scan_gap(k, &s_r);
    if (k < ws->scan_gap.size()) ws->scan_gap[k] = g;
    if (k >= 2 && std::isfinite(g_prev) && g_prev <= g_prev2 && g_prev < g) {
      Candidate c{g_prev, s_prev, sr_prev};
      if (n_cand < static_cast<int>(cand.size())) {
        cand[n_cand++] = c;
      } else {
        int worst = 0;
        for (int kk = 1; kk < n_cand; ++kk)
          if (cand[kk].g > cand[worst].g) worst = kk;
        if (c.g < cand[worst].g) cand[worst] = c;
      }
    }
    g_prev2 = g_prev;
    g_prev = g;
    s_prev = nd.s;
    sr_prev = s_r;
  }
  SmallSort(cand.data(), n_cand, [](const Candidate& a, const Candidate& b2) { return a.g < b2.g; });
  out->count = 0;
  out->failed = 0;
  if (n_cand == 0) {
    ws->previous[i].count = 0;
    return;
  }
  const double g_min = cand[0].g;
  // 2. Newton from each candidate (or the previous solution near it).
  const auto& prev = ws->previous[i];
  for (int c = 0; c < n_cand && out->count < kMaxContactsPerWheel; ++c) {
    if (cand[c].g > g_min + kCandidateWindow) break;
    double s_w = cand[c].s_w, s_r = cand[c].s_r;
    if (ws->warm_start) {
      for (int p = 0; p < prev.count; ++p) {
        if (std::abs(prev.s_w[p] - s_w) < 2.0 * scan_step_[i]) {
          s_w = prev.s_w[p];
          s_r = prev.s_r[p];
          break;
        }
      }
    }
    PairEval e;
    int its = 0;
    bool converged = Newton(S, &s_w, &s_r, &e, &its);
    if (!converged) {
      // Retry from the scan's start values with a short, damped step (deep flange penetration).
      s_w = cand[c].s_w;
      s_r = cand[c].s_r;
      converged = Newton(S, &s_w, &s_r, &e, &its, 0.1 * kMaxNewtonStep, 10 * kMaxNewtonIterations);
    }
    if (!converged) {
      s_w = cand[c].s_w;
      s_r = cand[c].s_r;
      converged = MinimizeGap(S, s_w - 1.5 * scan_step_[i], s_w + 1.5 * scan_step_[i], &s_w, &s_r, &e);
      its = kMaxNewtonIterations;
    }
    if (!converged) {
      ++out->failed;
      continue;
    }
    bool duplicate = false;
    for (int k = 0; k < out->count; ++k)
      if (std::abs(out->points[k].s_w - s_w) < kSameContact) duplicate = true;
    if (duplicate) continue;
    ContactPoint& cp = out->points[out->count++];
    FillPoint(S, X_TR, e, s_w, s_r, &cp);
    cp.iterations = its;
  }
  SmallSort(out->points.data(), out->count,
            [](const ContactPoint& a, const ContactPoint& b2) { return a.gap < b2.gap; });
  // 3. Contacts sharing one interpenetration (docs/contact.md §2). For each point, its ridge r is
  //    the lowest, over the other points, of the highest scanned gap between the two (its
  //    partner: that other point). Below zero, the depth −r is shared between the two in
  //    proportion to their prominences p = r − φ (their own depth below the ridge): the
  //    penetration is p + (−r)·p/(p + p_partner). A point born inside the other's region (p = 0)
  //    starts unloaded, the two are treated alike when they swap order, and the correction
  //    vanishes as the ridge rises to zero: the normal force stays continuous.
  for (int p = 0; p < out->count; ++p) out->points[p].ridge_depth = 0.0;
  if (out->count >= 2) {
    // Highest scanned gap between each pair, once per pair; +∞ unless both penetrate (a ridge
    // below zero lies above both points).
    std::array<std::array<double, kMaxContactsPerWheel>, kMaxContactsPerWheel> top{};
    for (int p = 0; p < out->count; ++p) {
      top[p][p] = kInf;
      for (int q = p + 1; q < out->count; ++q) {
        double t = kInf;
        if (out->points[p].gap < 0.0 && out->points[q].gap < 0.0) {
          const double lo = std::min(out->points[p].s_w, out->points[q].s_w);
          const double hi = std::max(out->points[p].s_w, out->points[q].s_w);
          t = -kInf;
          auto k = static_cast<size_t>(
              std::upper_bound(nodes.begin(), nodes.end(), lo, [](double v, const ScanNode& n) { return v < n.s; }) -
              nodes.begin());
          for (; k < nodes.size() && nodes[k].s < hi; ++k) {
            double s_r = 0.0;
            t = std::max(t, k < ws->scan_gap.size() ? ws->scan_gap[k] : scan_gap(k, &s_r));
          }
        }
        top[p][q] = top[q][p] = t;
      }
    }
    std::array<double, kMaxContactsPerWheel> ridge{}, prominence{};
    std::array<int, kMaxContactsPerWheel> partner{};
    for (int p = 0; p < out->count; ++p) {
      ridge[p] = kInf;
      partner[p] = -1;
      for (int q = 0; q < out->count; ++q) {
        if (top[p][q] < ridge[p]) {
          ridge[p] = top[p][q];
          partner[p] = q;
        }
      }
      prominence[p] = std::max(0.0, ridge[p] * std::cos(out->points[p].contact_angle) - out->points[p].gap);
    }
    for (int p = 0; p < out->count; ++p) {
      const int q = partner[p];
      if (q < 0 || !std::isfinite(ridge[p]) || ridge[p] >= 0.0) continue;
      const double sum = prominence[p] + prominence[q];
      const double share = sum > 0.0 ? prominence[p] / sum : 0.5;
      ContactPoint& cp = out->points[p];
      cp.ridge_depth = -ridge[p] * std::cos(cp.contact_angle) * (1.0 - share);
    }
  }
  // 4. Each penetrating point's interpenetration zone along the wheel profile: outwards from its
  //    lowest scan node while the vertical gap stays below zero (two contacts in one valley share
  //    the whole zone: it is then wider than either one's Hertz patch, and the shared-depth rule
  //    above sizes their loads); the zero crossings are interpolated linearly between nodes.
  const size_t n_scan = std::min(nodes.size(), ws->scan_gap.size());
  for (int p = 0; p < out->count; ++p) {
    ContactPoint& cp = out->points[p];
    cp.zone_half_width = 0.0;
    if (!(cp.gap < 0.0) || n_scan < 3) continue;
    const auto it = std::lower_bound(nodes.begin(), nodes.begin() + static_cast<long>(n_scan), cp.s_w,
                                     [](const ScanNode& nd, double v) { return nd.s < v; });
    size_t k0 = static_cast<size_t>(std::distance(nodes.begin(), it));
    if (k0 >= n_scan) k0 = n_scan - 1;
    if (k0 > 0 && std::abs(nodes[k0 - 1].s - cp.s_w) < std::abs(nodes[k0].s - cp.s_w)) --k0;
    // The lowest scan node of this minimum (the point may lie between nodes).
    while (k0 > 0 && ws->scan_gap[k0 - 1] < ws->scan_gap[k0]) --k0;
    while (k0 + 1 < n_scan && ws->scan_gap[k0 + 1] < ws->scan_gap[k0]) ++k0;
    if (!(ws->scan_gap[k0] < 0.0)) continue;
    double edge[2] = {cp.s_w, cp.s_w};
    bool resolved = true;
    for (int dir = 0; dir < 2; ++dir) {
      const long step = dir == 0 ? -1 : 1;
      long k = static_cast<long>(k0);
      for (;;) {
        const long next = k + step;
        if (next < 0 || next >= static_cast<long>(n_scan)) {
          resolved = false;  // the zone reaches the end of the wheel profile
          break;
        }
        const double g0 = ws->scan_gap[static_cast<size_t>(k)], g1 = ws->scan_gap[static_cast<size_t>(next)];
        if (!std::isfinite(g1)) {
          edge[dir] = nodes[static_cast<size_t>(k)].s;
          break;
        }
        if (g1 >= 0.0) {
          const double t = g0 / (g0 - g1);
          edge[dir] = nodes[static_cast<size_t>(k)].s +
                      t * (nodes[static_cast<size_t>(next)].s - nodes[static_cast<size_t>(k)].s);
          break;
        }
        k = next;
      }
    }
    if (resolved) {
      cp.zone_half_width = 0.5 * std::abs(edge[1] - edge[0]);
      cp.zone_resolution = scan_step_[i];
    }
  }
  auto& save = ws->previous[i];
  save.count = out->count;
  for (int k = 0; k < out->count; ++k) {
    save.s_w[k] = out->points[k].s_w;
    save.s_r[k] = out->points[k].s_r;
  }
}

void WheelsetTrackGeometry::CalcWheelContactsBruteForce(Side side, const Eigen::Isometry3d& X_TS,
                                                        const Eigen::Isometry3d& X_TR, WheelContacts* out) const {
  const int i = static_cast<int>(side);
  const double sg = SideSign(side);
  const Profile& W = wheel_[i];
  const Profile& Rp = rail_[i];
  const Eigen::Isometry3d X_RS = X_TR.inverse() * X_TS;
  // Rail samples every 1 mm for the coarse nearest-point search.
  std::vector<double> rs;
  for (double s = 0.0; s <= Rp.length(); s += 1e-3) rs.push_back(s);
  rs.push_back(Rp.length());
  // Signed distance from (y, z) in R to the rail curve; also returns the rail parameter.
  const auto rail_distance = [&](double y, double z, double* s_best) {
    double best = kInf, sb = 0.0;
    for (double s : rs) {
      const ProfileSample q = Rp.Eval(s);
      const double d2 = (sg * q.y - y) * (sg * q.y - y) + (q.z - z) * (q.z - z);
      if (d2 < best) {
        best = d2;
        sb = s;
      }
    }
    double f = 0.0;
    const auto dist2 = [&](double s) {
      const ProfileSample q = Rp.Eval(s);
      return (sg * q.y - y) * (sg * q.y - y) + (q.z - z) * (q.z - z);
    };
    const double s = Golden(dist2, std::max(0.0, sb - 1.5e-3), std::min(Rp.length(), sb + 1.5e-3), 1e-12, &f);
    const ProfileSample q = Rp.Eval(s);
    const double ny = -sg * q.dz, nz = q.dy;  // outward rail normal direction
    const double side_sign = (y - sg * q.y) * ny + (z - q.z) * nz >= 0.0 ? 1.0 : -1.0;
    *s_best = s;
    return side_sign * std::sqrt(f);
  };
  const auto wheel_point = [&](double s_w, double theta) {
    const ProfileSample a = W.Eval(s_w);
    const double rho = r0_[i] - a.z;
    return Vec3(X_RS * Vec3(rho * std::sin(theta), sg * (b_[i] + a.y), -rho * std::cos(theta)));
  };
  // D(s_w) = min over θ of the signed distance.
  const auto D = [&](double s_w, double* theta_out, double* s_r_out) {
    double f = 0.0, sr = 0.0;
    const auto of_theta = [&](double th) {
      const Vec3 w = wheel_point(s_w, th);
      return rail_distance(w.y(), w.z(), &sr);
    };
    const double th = Golden(of_theta, -0.15, 0.15, 1e-11, &f);
    if (theta_out) *theta_out = th;
    if (s_r_out) {
      const Vec3 w = wheel_point(s_w, th);
      rail_distance(w.y(), w.z(), s_r_out);
    }
    return f;
  };
  struct Min {
    double d, s;
  };
  std::vector<Min> minima;
  const double step = 0.5e-3;
  const int n = static_cast<int>(W.length() / step);
  std::vector<double> d(n + 1);
  for (int k = 0; k <= n; ++k) {
    const Vec3 w0 = wheel_point(k * step, 0.0);
    // Skip wheel points not above the rail head.
    if (sg * w0.y() < Rp.y_min() || sg * w0.y() > Rp.y_max()) {
      d[k] = kInf;
      continue;
    }
    d[k] = D(k * step, nullptr, nullptr);
  }
  for (int k = 1; k < n; ++k)
    if (std::isfinite(d[k]) && d[k] <= d[k - 1] && d[k] < d[k + 1]) minima.push_back({d[k], k * step});
  std::sort(minima.begin(), minima.end(), [](auto& a, auto& b2) { return a.d < b2.d; });
  out->count = 0;
  out->failed = 0;
  for (const Min& m : minima) {
    if (out->count >= kMaxContactsPerWheel || m.d > minima[0].d + kCandidateWindow) break;
    double f = 0.0;
    const double s_w = Golden([&](double s) { return D(s, nullptr, nullptr); }, std::max(0.0, m.s - step),
                              std::min(W.length(), m.s + step), 1e-10, &f);
    double theta = 0.0, s_r = 0.0;
    const double gap = D(s_w, &theta, &s_r);
    ContactPoint& c = out->points[out->count++];
    c = ContactPoint{};
    c.s_w = s_w;
    c.s_r = s_r;
    c.theta = theta;
    c.gap = gap;
    const Vec3 w = wheel_point(s_w, theta);
    const ProfileSample q = Rp.Eval(s_r);
    c.p_TCw = X_TR * w;
    c.p_TCr = X_TR * Vec3(w.x(), sg * q.y, q.z);
    c.y_wheel = W.Eval(s_w).y;
    c.y_rail = q.y;
    c.rolling_radius = r0_[i] - W.Eval(s_w).z;
  }
}

WheelsetPose SolveRigidContact(const WheelsetTrackGeometry& g, double y, double yaw, ContactSearchWorkspace* ws,
                               std::array<WheelContacts, 2>* contacts, RigidSeat seat) {
  const bool level = seat == RigidSeat::kLevelWheels;
  WheelsetPose pose;
  pose.y = y;
  pose.yaw = yaw;
  const double bc = 0.5 * (g.tape_offset(Side::kLeft) + g.tape_offset(Side::kRight));
  double h[2] = {0.0, 0.0};
  if (ws->warm_start && ws->has_rigid_heights) {
    h[0] = ws->rigid_heights[0];
    h[1] = ws->rigid_heights[1];
  }
  double h_prev[2] = {0.0, 0.0}, gap_prev[2] = {0.0, 0.0};
  bool have_prev[2] = {false, false};
  // Bracket per wheel [in the rail, separated]: the secant step falls back to bisection outside
  // it, and a bracket closed on a jump of the gap (a contact changing zone) counts as converged.
  double lower[2] = {-1e9, -1e9}, upper[2] = {1e9, 1e9};
  for (int it = 0; it < 200; ++it) {
    pose.z = 0.5 * (h[0] + h[1]);
    pose.roll = level ? 0.0 : (h[0] - h[1]) / (2.0 * bc);
    const Eigen::Isometry3d X_TS = g.PoseToTransform(pose);
    double worst = 0.0;
    const double h_old[2] = {h[0], h[1]};
    for (int i = 0; i < 2; ++i) {
      const Side side = static_cast<Side>(i);
      WheelContacts& wc = (*contacts)[i];
      WheelsetPose own = pose;  // level wheels: this wheel at its own height
      own.z = h[i];
      g.CalcWheelContacts(side, level ? g.PoseToTransform(own) : X_TS, g.X_TR(side), ws, &wc);
      if (wc.count == 0 && wc.failed > 0 && it < 150) {
        lower[i] = std::max(lower[i], h[i]);  // deep in the rail where the search fails: lift and retry
        h[i] = upper[i] < 1e8 ? 0.5 * (h[i] + upper[i]) : h[i] + 1e-3;
        worst = 1.0;
        continue;
      }
      if (wc.count == 0)
        throw NoContactError(
            fmt::format("y = {:.4f} mm, yaw = {:.4f} mrad: no contact found on the {} wheel (the "
                        "wheel is off the rail); reduce the lateral displacement",
                        y * 1e3, yaw * 1e3, ToString(side)));
      const ContactPoint& c = wc.points[0];
      // Secant step on the wheel height (the gap falls by about n_z per unit of height); the
      // first step, and any step with an implausible slope, uses −n_z.
      const double nz = std::max(0.2, c.R_TC(2, 2));
      double slope = -nz;
      if (have_prev[i] && std::abs(h[i] - h_prev[i]) > 1e-15) {
        const double sec = (c.gap - gap_prev[i]) / (h[i] - h_prev[i]);
        if (sec > 0.0 && sec < 1.5) slope = -sec;  // gap decreases as the wheel is lowered
      }
      if (c.gap > 0.0)
        upper[i] = std::min(upper[i], h[i]);
      else
        lower[i] = std::max(lower[i], h[i]);
      h_prev[i] = h[i];
      gap_prev[i] = c.gap;
      have_prev[i] = true;
      double proposal = h[i] + c.gap / slope;
      if (lower[i] > -1e8 && upper[i] < 1e8 && !(proposal > lower[i] && proposal < upper[i]))
        proposal = 0.5 * (lower[i] + upper[i]);
      h[i] = proposal;
      if (!(upper[i] - lower[i] < 1e-10)) worst = std::max(worst, std::abs(c.gap));
    }
    for (int i = 0; i < 2 && !level; ++i) {  // brackets hold for the other wheel's height only
      lower[i] -= std::abs(h[1 - i] - h_old[1 - i]);
      upper[i] += std::abs(h[1 - i] - h_old[1 - i]);
    }
    if (worst < 1e-11) {
      ws->rigid_heights = level ? std::array<double, 2>{h_old[0], h_old[1]}
                                : std::array<double, 2>{pose.z + bc * pose.roll, pose.z - bc * pose.roll};
      ws->has_rigid_heights = true;
      return pose;
    }
  }
  throw NumericalError(
      fmt::format("y = {:.4f} mm, yaw = {:.4f} mrad: the rigid contact position did not converge in "
                  "200 iterations; the profiles may have a contact jump here",
                  y * 1e3, yaw * 1e3));
}

}  // namespace ferro::contact
