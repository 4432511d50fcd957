#include "contact/kik_piotrowski.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;
/* Samples on each side of the contact point. */
constexpr int kSideSamples = (kMaxGapSamples - 1) / 2;
/* Newton on the rail parameter under a wheel sample: converged below this lateral miss, m. */
constexpr double kRailProjectionTolerance = 1e-10;

/* One sample of the two surfaces at a wheel profile parameter. */
struct Sample {
  double eta{0.0}, gap{0.0}, A{0.0}, slope{0.0}, zeta_rail{0.0}, zeta_wheel{0.0}, s_wheel{0.0}, s_rail{0.0},
      radius{0.0};
  bool ok{false};
};

/* The wheel and rail surfaces in the contact frame C of one contact. */
class CrossSection {
 public:
  CrossSection(const WheelsetTrackGeometry& g, Side side, const Eigen::Isometry3d& X_TS, const Eigen::Isometry3d& X_TR,
               const ContactPoint& c)
      : wheel_(g.wheel(side)),
        rail_(g.rail(side)),
        X_TS_(X_TS),
        X_TR_(X_TR),
        R_CT_(c.R_TC.transpose()),
        p_TC_(0.5 * (c.p_TCw + c.p_TCr)),
        sigma_(SideSign(side)),
        b_(g.tape_offset(side)),
        r0_(g.nominal_radius(side)),
        sin_theta_(std::sin(c.theta)),
        cos_theta_(std::cos(c.theta)),
        u_((X_TR.inverse() * c.p_TCr).x()) {}

  /* The wheel point at s_w and the rail point under it (same η), starting Newton from *s_r. */
  Sample At(double s_w, double* s_r) const {
    Sample out;
    const ProfileSample q = wheel_.Eval(s_w);
    const double rho = r0_ - q.z;
    const Vec3 p_S(rho * sin_theta_, sigma_ * (b_ + q.y), -rho * cos_theta_);
    const Vec3 w = R_CT_ * (X_TS_ * p_S - p_TC_);
    out.eta = w.y();
    out.zeta_wheel = w.z();
    out.s_wheel = s_w;
    out.radius = rho;
    // Circumferential curvature of the surface of revolution, cos γ_w / ρ (γ_w: the profile
    // normal against the radial direction); the rail is straight along x.
    out.A = 0.5 * std::abs(q.dy) / std::sqrt(q.dy * q.dy + q.dz * q.dz) / rho;
    double s = *s_r;
    for (int it = 0; it < 8; ++it) {
      const ProfileSample r = rail_.Eval(s);
      const Vec3 loc = R_CT_ * (X_TR_ * Vec3(u_, sigma_ * r.y, r.z) - p_TC_);
      const Vec3 d = R_CT_ * (X_TR_.linear() * Vec3(0.0, sigma_ * r.dy, r.dz));
      const double miss = loc.y() - out.eta;
      if (std::abs(miss) < kRailProjectionTolerance || it == 7) {
        out.zeta_rail = loc.z();
        out.slope = std::abs(d.y()) > 1e-12 ? d.z() / d.y() : 0.0;
        out.ok = std::abs(miss) < 1e-6 && std::abs(d.y()) > 1e-12;
        break;
      }
      if (std::abs(d.y()) < 1e-12) break;
      s = std::clamp(s - miss / d.y(), 0.0, rail_.length());
    }
    out.s_rail = s;
    out.gap = out.zeta_wheel - out.zeta_rail;
    *s_r = s;
    return out;
  }

  double wheel_length() const { return wheel_.length(); }

 private:
  const Profile& wheel_;
  const Profile& rail_;
  const Eigen::Isometry3d& X_TS_;
  const Eigen::Isometry3d& X_TR_;
  Mat3 R_CT_;
  Vec3 p_TC_;
  double sigma_, b_, r0_, sin_theta_, cos_theta_, u_;
};

void Store(const Sample& s, int k, LateralGap* out) {
  out->eta[k] = s.eta;
  out->gap[k] = s.gap;
  out->A[k] = s.A;
  out->slope[k] = s.slope;
  out->zeta_rail[k] = s.zeta_rail;
  out->zeta_wheel[k] = s.zeta_wheel;
  out->s_wheel[k] = s.s_wheel;
  out->s_rail[k] = s.s_rail;
  out->radius[k] = s.radius;
}

/* Walks from the contact point along the wheel profile in direction `dir` (±1 in s_w) with
 * step `step`; returns the samples in `side` and whether the walk ended inside the zone. With
 * `fixed` ≥ 0 it takes that many samples whatever the gap (a range kept from an earlier walk). */
int Walk(const CrossSection& x, const ContactPoint& c, double g0, double eta_sign, int dir, double step, double reach,
         int fixed, std::array<Sample, kSideSamples>* side, bool* truncated) {
  double s_r = c.s_r;
  double previous_eta = 0.0;
  const int limit = fixed >= 0 ? std::min(fixed, kSideSamples) : kSideSamples;
  for (int k = 0; k < limit; ++k) {
    const double s_w = c.s_w + dir * (k + 1) * step;
    if (s_w < 0.0 || s_w > x.wheel_length()) {
      *truncated = true;
      return k;
    }
    const Sample s = x.At(s_w, &s_r);
    // The zone must stay a graph over η: a walk that turns back (or a lost rail point) ends it.
    if (!s.ok || (s.eta - previous_eta) * eta_sign * dir <= 0.0) {
      *truncated = true;
      return k;
    }
    (*side)[k] = s;
    if (fixed < 0 && s.gap - g0 > reach) return k + 1;
    previous_eta = s.eta;
  }
  if (fixed < 0 || limit == 0 || (*side)[limit - 1].gap - g0 <= reach) *truncated = true;
  return limit;
}

/* Nodes of ∫_0^{π/2} f(sin t) cos² t dt in u, t = (π/2)u² (midpoint rule in u): sin t and the
 * weight cos² t · π u/n. Computed once (static, no allocation). */
struct QuadratureNode {
  double sin_t{0.0}, weight{0.0};
};
template <int kNodes>
std::array<QuadratureNode, kNodes> MakeQuadrature() {
  std::array<QuadratureNode, kNodes> nodes{};
  for (int k = 0; k < kNodes; ++k) {
    const double u = (k + 0.5) / kNodes, t = 0.5 * kPi * u * u, c = std::cos(t);
    nodes[k] = {std::sin(t), c * c * kPi * u / kNodes};
  }
  return nodes;
}

/* ∫_lo^hi dη/√(x² + η²) = asinh(hi/x) − asinh(lo/x) for x > 0, with one logarithm: ln of the
 * ratio of (|t| + √(t² + x²)) when lo and hi have one sign, of their product over x² when the
 * interval contains 0 (both forms free of cancellation). */
double LateralKernel(double lo, double hi, double x) {
  const double x2 = x * x;
  const double up = std::abs(hi) + std::sqrt(hi * hi + x2), down = std::abs(lo) + std::sqrt(lo * lo + x2);
  if (lo >= 0.0) return std::log(up / down);
  if (hi <= 0.0) return std::log(down / up);
  return std::log(up * down / x2);
}

}  // namespace

double InterpolateGapSample(const LateralGap& gap, const std::array<double, kMaxGapSamples>& values, double eta) {
  if (gap.count == 0) return 0.0;
  if (eta <= gap.eta[0]) return values[0];
  const int last = gap.count - 1;
  if (eta >= gap.eta[last]) return values[last];
  const auto begin = gap.eta.begin();
  const int k = static_cast<int>(std::upper_bound(begin, begin + gap.count, eta) - begin) - 1;
  const double t = (eta - gap.eta[k]) / (gap.eta[k + 1] - gap.eta[k]);
  return values[k] + t * (values[k + 1] - values[k]);
}

void CalcLateralGap(const WheelsetTrackGeometry& g, Side side, const Eigen::Isometry3d& X_TS,
                    const Eigen::Isometry3d& X_TR, const ContactPoint& c, double reach, LateralGap* out) {
  FERRO_THROW_UNLESS(reach > 0.0, fmt::format("CalcLateralGap: expected reach > 0, got {}", reach));
  const CrossSection x(g, side, X_TS, X_TR, c);
  double s_r = c.s_r;
  const Sample centre = x.At(c.s_w, &s_r);
  // The step along the wheel profile: about 24 samples over the zone's half-width, estimated from
  // the Hertzian B or the zone the search measured. It varies continuously with the contact, and
  // so do the samples and the patch (a vehicle integrator's steps need that); only a zone wider
  // than the samples reach coarsens it once, below.
  const double B = 0.5 * (c.kappa_wy + c.kappa_ry);
  double half_width = B > 1.0 ? std::sqrt(reach / B) : std::sqrt(reach);
  if (c.zone_half_width > 0.0) half_width = std::min(half_width, std::max(c.zone_half_width, 0.2e-3));
  double step = std::clamp(half_width / 24.0, 2e-6, 0.25e-3);
  const bool kept = c.gap_sampling.sampled();
  int coarsening = kept ? c.gap_sampling.coarsening : 0;
  for (int i = 0; i < coarsening; ++i) step *= 4.0;
  // Orientation of η along s_w (so that the samples can be stored by increasing η).
  double s_probe = c.s_r;
  const Sample probe = x.At(std::min(c.s_w + 1e-6, x.wheel_length()), &s_probe);
  const double eta_sign = probe.eta - centre.eta >= 0.0 ? 1.0 : -1.0;
  std::array<Sample, kSideSamples> minus{}, plus{};
  int n_minus = 0, n_plus = 0;
  bool truncated = false;
  // The kept range: s_w below the point is η below it when eta_sign > 0.
  const int fixed_minus = kept ? (eta_sign > 0.0 ? c.gap_sampling.low : c.gap_sampling.high) : -1;
  const int fixed_plus = kept ? (eta_sign > 0.0 ? c.gap_sampling.high : c.gap_sampling.low) : -1;
  for (int attempt = 0; attempt < 2; ++attempt) {
    bool cut_minus = false, cut_plus = false;
    n_minus = Walk(x, c, centre.gap, eta_sign, -1, step, reach, fixed_minus, &minus, &cut_minus);
    n_plus = Walk(x, c, centre.gap, eta_sign, +1, step, reach, fixed_plus, &plus, &cut_plus);
    truncated = cut_minus || cut_plus;
    if (kept || (n_minus < kSideSamples && n_plus < kSideSamples)) break;
    step *= 4.0;  // the zone is wider than estimated
    ++coarsening;
  }
  // Assemble by increasing η.
  std::array<Sample, kSideSamples>& low = eta_sign > 0.0 ? minus : plus;
  std::array<Sample, kSideSamples>& high = eta_sign > 0.0 ? plus : minus;
  const int n_low = eta_sign > 0.0 ? n_minus : n_plus, n_high = eta_sign > 0.0 ? n_plus : n_minus;
  int k = 0;
  for (int i = n_low - 1; i >= 0; --i) Store(low[i], k++, out);
  out->centre = k;
  Store(centre, k++, out);
  for (int i = 0; i < n_high; ++i) Store(high[i], k++, out);
  out->count = k;
  out->truncated = truncated;
  out->walk = {n_low, n_high, coarsening};
}

void CalcKikPiotrowskiPatch(const LateralGap& gap, double delta, double E_star, const KikPiotrowskiParameters& p,
                            KikPiotrowskiPatch* out) {
  FERRO_THROW_UNLESS(p.epsilon > 0.0 && p.epsilon <= 1.0,
                     fmt::format("Kik–Piotrowski: expected epsilon in (0, 1], got {}", p.epsilon));
  FERRO_THROW_UNLESS(
      p.strips >= 4 && p.strips <= kMaxKikPiotrowskiStrips,
      fmt::format("Kik–Piotrowski: expected strips in [4, {}], got {}", kMaxKikPiotrowskiStrips, p.strips));
  FERRO_THROW_UNLESS(E_star > 0.0, "Kik–Piotrowski: E* must be > 0");
  out->strips = 0;
  out->normal_force = out->p0 = out->area = out->pressure_centre = 0.0;
  out->truncated = gap.truncated;
  if (!(delta > 0.0) || gap.count < 2) return;
  const int c0 = gap.centre;
  const double g0 = gap.gap[c0], reach = p.epsilon * delta;
  const auto h = [&](int k) { return reach - (gap.gap[k] - g0); };
  // The zone's edges: the outermost zero crossings of h in the sampled range (linear between
  // samples), or its end sample (truncated). A ridge towards a shallower minimum does not end it
  // (the valley is one patch), and neither does a part where h dips below zero inside the range:
  // a range kept over a coupled step's iterations then gives a patch continuous in the rail's
  // position, where the connected part around the point would jump as a saddle of the gap
  // crosses εδ (seen in a flat tread valley: 10.7 N ⇄ 194 N for 5 nm of rail).
  const auto edge = [&](int dir) {
    const int end = dir < 0 ? 0 : gap.count - 1;
    if (h(end) > 0.0) {
      out->truncated = true;
      return gap.eta[end];
    }
    int k = end;
    while (k != c0 && h(k - dir) <= 0.0) k -= dir;
    const int inside = k - dir;  // h > 0 there (the centre has h = εδ > 0)
    const double t = h(inside) / (h(inside) - h(k));
    return gap.eta[inside] + t * (gap.eta[k] - gap.eta[inside]);
  };
  const double lo = edge(-1), hi = edge(+1);
  if (!(hi > lo)) return;
  const int n = p.strips;
  const double w = (hi - lo) / n;
  double h_max = 0.0;
  std::array<double, kMaxKikPiotrowskiStrips> hs{};
  for (int j = 0; j < n; ++j) {
    out->eta[j] = lo + (j + 0.5) * w;
    hs[j] = std::max(0.0, reach - (InterpolateGapSample(gap, gap.gap, out->eta[j]) - g0));
    h_max = std::max(h_max, hs[j]);
  }
  if (!(h_max > 0.0)) return;
  // S1 = ∫∫ φ dA and S2 = ∫∫ φ/r dA about the deepest point (η = 0), φ = p/p0. Strips near it
  // integrate the lateral 1/r exactly over the strip (asinh), far strips take the strip's centre
  // line; along x, x = x_L sin t with t = (π/2)u² clusters the nodes where r is smallest (it
  // removes the logarithmic singularity of the strip through the deepest point).
  static const std::array<QuadratureNode, 32> near_nodes = MakeQuadrature<32>();
  static const std::array<QuadratureNode, 16> far_nodes = MakeQuadrature<16>();
  constexpr double kNearStrips = 4.0;
  double S1 = 0.0, S2 = 0.0, area = 0.0, moment = 0.0, L_max = 0.0;
  for (int j = 0; j < n; ++j) {
    const double A = std::max(InterpolateGapSample(gap, gap.A, out->eta[j]), 1e-9);
    const double L = std::sqrt(hs[j] / A), amp = std::sqrt(hs[j] / h_max);
    out->half_length[j] = L;
    out->amplitude[j] = amp;
    if (L <= 0.0) continue;
    L_max = std::max(L_max, L);
    const double strip = amp * 0.5 * kPi * L * w;
    S1 += strip;
    moment += strip * out->eta[j];
    area += 2.0 * L * w;
    const double d = out->eta[j];
    double integral = 0.0;  // ∫_strip ∫ √(1 − x²/L²)/r dx dη over x > 0
    if (std::abs(d) < kNearStrips * w) {
      for (const QuadratureNode& q : near_nodes)
        integral += L * q.weight * LateralKernel(d - 0.5 * w, d + 0.5 * w, L * q.sin_t);
    } else {
      for (const QuadratureNode& q : far_nodes) {
        const double x = L * q.sin_t;
        integral += L * q.weight * w / std::sqrt(x * x + d * d);
      }
    }
    S2 += amp * 2.0 * integral;
  }
  if (!(S2 > 0.0)) return;
  out->strips = n;
  out->width = w;
  out->eta_min = lo;
  out->eta_max = hi;
  // The constant of the static relation calibrated on Hertz's circle: there the virtual patch's
  // radius is √(2ε) × Hertz's and the Boussinesq relation gives N √(2ε) × Hertz's, so 1/√(2ε)
  // makes N(δ) of two spheres Hertz's for any ε (and the relation itself at ε = 0.5).
  out->normal_force = kPi * E_star * delta * S1 / S2 / std::sqrt(2.0 * p.epsilon);
  out->p0 = out->normal_force / S1;
  out->area = area;
  out->pressure_centre = moment / S1;
  // The ellipse of the same area and the same length-to-width aspect, for Kalker's coefficients.
  const double aspect = L_max / (0.5 * (hi - lo));
  out->a_equivalent = std::sqrt(area * aspect / kPi);
  out->b_equivalent = out->a_equivalent / aspect;
}

CreepForce CalcKikPiotrowskiFastsim(const KikPiotrowskiPatch& patch, double normal_force, const CreepInput& in,
                                    int cells) {
  FERRO_THROW_UNLESS(cells >= 2, fmt::format("Kik–Piotrowski FASTSIM: expected cells >= 2, got {}", cells));
  CreepForce f;
  if (!(normal_force > 0.0) || patch.strips == 0 || !(patch.a_equivalent > 0.0)) return f;
  const internal::FastsimFlexibility flex =
      internal::CalcFastsimFlexibility(patch.a_equivalent, patch.b_equivalent, in.G, in.nu);
  const double dy = patch.width;
  // The traction bound uses FASTSIM's parabolic pressure along each strip with the strip's peak
  // amplitude² (on a Hertz ellipse exactly Kalker's p0 (1 − x²/a² − y²/b²)), normalised to N on
  // the cells, as Kalker's simplified theory is calibrated with it.
  double weight = 0.0;
  for (int j = 0; j < patch.strips; ++j) {
    const double L = patch.half_length[j], amp2 = patch.amplitude[j] * patch.amplitude[j];
    if (L <= 0.0) continue;
    const double dx = 2.0 * L / cells;
    for (int i = 0; i < cells; ++i) {
      const double x = L - (i + 0.5) * dx;
      weight += amp2 * (1.0 - (x / L) * (x / L)) * dx * dy;
    }
  }
  if (!(weight > 0.0)) return f;
  const double scale = normal_force / weight;
  for (int j = 0; j < patch.strips; ++j) {
    const double L = patch.half_length[j], peak = scale * patch.amplitude[j] * patch.amplitude[j];
    if (L <= 0.0) continue;
    // Lateral positions from the pressure centre, about which the moment is taken.
    const auto pressure = [&](double x) { return peak * (1.0 - (x / L) * (x / L)); };
    internal::AddFastsimStrip(patch.eta[j] - patch.pressure_centre, L, cells, dy, flex, in, pressure, &f);
  }
  return f;
}

void MoveToPressureCentre(const WheelsetTrackGeometry& g, Side side, const LateralGap& gap,
                          const KikPiotrowskiPatch& patch, ContactPoint* c) {
  if (patch.strips == 0 || gap.count == 0) return;
  const double eta = patch.pressure_centre;
  const Vec3 p_TC = 0.5 * (c->p_TCw + c->p_TCr);
  const Mat3 R_TC = c->R_TC;
  c->p_TCr = p_TC + R_TC * Vec3(0.0, eta, InterpolateGapSample(gap, gap.zeta_rail, eta));
  c->p_TCw = p_TC + R_TC * Vec3(0.0, eta, InterpolateGapSample(gap, gap.zeta_wheel, eta));
  // The rail normal there: the profile's tilt about Cx (dζ_r/dη = tan Δ).
  const double tilt = std::atan(InterpolateGapSample(gap, gap.slope, eta));
  c->R_TC = R_TC * Eigen::AngleAxisd(tilt, Vec3::UnitX()).toRotationMatrix();
  const Vec3 n = c->R_TC.col(2);
  c->contact_angle = std::atan2(-SideSign(side) * n.y(), n.z());
  c->s_w = InterpolateGapSample(gap, gap.s_wheel, eta);
  c->s_r = InterpolateGapSample(gap, gap.s_rail, eta);
  c->y_wheel = g.wheel(side).Eval(c->s_w).y;
  c->y_rail = g.rail(side).Eval(c->s_r).y;
  c->rolling_radius = InterpolateGapSample(gap, gap.radius, eta);
}

}  // namespace ferro::contact
