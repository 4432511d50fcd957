#include "track/alignment.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"
#include "track/track_spec.h"

namespace ferro::track {
namespace {

constexpr double kPi = 3.14159265358979323846;
/* Upper bound on the generated samples (a guard against sample_spacing: 1e-9). */
constexpr double kMaxSamples = 1.0e6;

/* 8-point Gauss–Legendre nodes and weights on [−1, 1] (exact for degree 15). The integrand
   (the unit tangent) is analytic between knots, and knots are at most one sample spacing
   apart, so the error is far below round-off for any track curvature (κ·h ≪ 1). */
constexpr double kGaussX[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double kGaussW[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

std::string Mm(double metres) { return fmt::format("{:.6g} mm", metres * 1e3); }

const char* ShapeName(TransitionShape s) {
  switch (s) {
    case TransitionShape::kLinear: return "linear";
    case TransitionShape::kBloss: return "bloss";
    case TransitionShape::kCosine: return "cosine";
    case TransitionShape::kSinusoidal: return "sinusoidal";
  }
  return "?";
}

}  // namespace

double TransitionValue(TransitionShape shape, double xi) {
  switch (shape) {
    case TransitionShape::kLinear: return xi;
    case TransitionShape::kBloss: return xi * xi * (3.0 - 2.0 * xi);
    case TransitionShape::kCosine: return 0.5 * (1.0 - std::cos(kPi * xi));
    case TransitionShape::kSinusoidal: return xi - std::sin(2.0 * kPi * xi) / (2.0 * kPi);
  }
  return xi;
}

double TransitionSlope(TransitionShape shape, double xi) {
  switch (shape) {
    case TransitionShape::kLinear: return 1.0;
    case TransitionShape::kBloss: return 6.0 * xi * (1.0 - xi);
    case TransitionShape::kCosine: return 0.5 * kPi * std::sin(kPi * xi);
    case TransitionShape::kSinusoidal: return 1.0 - std::cos(2.0 * kPi * xi);
  }
  return 1.0;
}

double TransitionIntegral(TransitionShape shape, double xi) {
  switch (shape) {
    case TransitionShape::kLinear: return 0.5 * xi * xi;
    case TransitionShape::kBloss: return xi * xi * xi * (1.0 - 0.5 * xi);
    case TransitionShape::kCosine: return 0.5 * xi - std::sin(kPi * xi) / (2.0 * kPi);
    case TransitionShape::kSinusoidal: return 0.5 * xi * xi + (std::cos(2.0 * kPi * xi) - 1.0) / (4.0 * kPi * kPi);
  }
  return 0.5 * xi * xi;
}

double TransitionMaxSlope(TransitionShape shape) {
  switch (shape) {
    case TransitionShape::kLinear: return 1.0;
    case TransitionShape::kBloss: return 1.5;
    case TransitionShape::kCosine: return 0.5 * kPi;
    case TransitionShape::kSinusoidal: return 2.0;
  }
  return 1.0;
}

bool Alignment::Init(const AlignmentSpec& spec, Diagnostics* diagnostics) {
  FERRO_THROW_UNLESS(diagnostics != nullptr, "Alignment::Init needs a Diagnostics sink");
  const int errors_before = diagnostics->error_count();
  spec_ = spec;
  horizontal_.clear();
  vertical_.clear();
  cant_.clear();
  widening_.clear();
  const std::string base = "geometry.alignment";
  const auto error = [&](const SourceLocation& w, const std::string& key, const std::string& m) {
    diagnostics->Error(w, key, m);
  };
  if (!(spec.rail_distance > 0.0) || !std::isfinite(spec.rail_distance)) {
    error(spec.where, base + ".rail_distance", fmt::format("expected a number > 0 in m, got {}", spec.rail_distance));
  }
  if (!(spec.sample_spacing > 0.0) || !std::isfinite(spec.sample_spacing)) {
    error(spec.where, base + ".sample_spacing", fmt::format("expected a number > 0 in m, got {}", spec.sample_spacing));
  }
  if (spec.horizontal.empty()) {
    error(spec.where, base + ".horizontal", "expected at least one horizontal element, got none");
    return false;
  }

  // 1. Horizontal elements: stations, lengths, radii; curvature at each end.
  double s = 0.0;
  const size_t nh = spec.horizontal.size();
  std::vector<double> k_start(nh, 0.0), k_end(nh, 0.0);
  std::vector<bool> known_start(nh, true), known_end(nh, true);
  for (size_t i = 0; i < nh; ++i) {
    const HorizontalElementSpec& e = spec.horizontal[i];
    const std::string key = fmt::format("{}.horizontal[{}]", base, i);
    if (!(e.length > 0.0) || !std::isfinite(e.length)) {
      error(e.where, key + ".length", fmt::format("expected a number > 0 in m, got {}", e.length));
    }
    if (e.has_station && std::abs(e.station - s) > AlignmentLimits::kStationTolerance) {
      error(e.where, key + ".station",
            fmt::format("the element does not start where the previous one ends: {} of {:.9g} m; "
                        "expected station = {:.9g} m (the sum of the lengths before it), got {:.9g}",
                        e.station > s ? "a gap" : "an overlap", std::abs(e.station - s), s, e.station));
    }
    switch (e.kind) {
      case HorizontalElementSpec::Kind::kStraight: break;
      case HorizontalElementSpec::Kind::kArc:
        if (!(e.radius != 0.0) || !std::isfinite(e.radius)) {
          error(e.where, key + ".radius",
                fmt::format("expected a radius != 0 in m (> 0 turns left, < 0 right), got {}", e.radius));
        } else {
          k_start[i] = k_end[i] = 1.0 / e.radius;
        }
        break;
      case HorizontalElementSpec::Kind::kTransition:
        known_start[i] = e.has_start_radius;
        known_end[i] = e.has_end_radius;
        if (e.has_start_radius) k_start[i] = e.start_radius == 0.0 ? 0.0 : 1.0 / e.start_radius;
        if (e.has_end_radius) k_end[i] = e.end_radius == 0.0 ? 0.0 : 1.0 / e.end_radius;
        break;
    }
    s += std::max(e.length, 0.0);
  }
  length_ = s;
  if (diagnostics->error_count() > errors_before) return false;
  // Transitions take the curvature of their neighbours; a stated radius must match it.
  for (size_t i = 0; i < nh; ++i) {
    const HorizontalElementSpec& e = spec.horizontal[i];
    if (e.kind != HorizontalElementSpec::Kind::kTransition) continue;
    const std::string key = fmt::format("{}.horizontal[{}]", base, i);
    const bool prev_fixed = i > 0 && spec.horizontal[i - 1].kind != HorizontalElementSpec::Kind::kTransition;
    const bool next_fixed = i + 1 < nh && spec.horizontal[i + 1].kind != HorizontalElementSpec::Kind::kTransition;
    const auto check = [&](bool fixed, double neighbour, bool stated, double* k, const char* end_key,
                           const char* where_text) {
      if (fixed) {
        if (stated && std::abs(*k - neighbour) > AlignmentLimits::kCurvatureTolerance) {
          error(e.where, key + "." + end_key,
                fmt::format("the transition does not join the {} element continuously (a curvature jump where "
                            "a transition is required); expected curvature {:.9g} 1/m (radius {}), got {:.9g} "
                            "1/m (radius {}); hint: omit {} to take it from the neighbour",
                            where_text, neighbour,
                            neighbour == 0.0 ? std::string("0 = straight") : fmt::format("{:.9g} m", 1.0 / neighbour),
                            *k, *k == 0.0 ? std::string("0 = straight") : fmt::format("{:.9g} m", 1.0 / *k), end_key));
        }
        *k = neighbour;
      } else if (!stated) {
        error(e.where, key + "." + end_key,
              fmt::format("the transition's {} curvature is not known: the {} element is {}; expected {} "
                          "(0 = straight), got nothing",
                          end_key[0] == 's' ? "start" : "end", where_text,
                          (end_key[0] == 's' ? i == 0 : i + 1 == nh) ? "missing" : "another transition", end_key));
      }
    };
    check(prev_fixed, prev_fixed ? k_end[i - 1] : 0.0, known_start[i], &k_start[i], "start_radius", "previous");
    check(next_fixed, next_fixed ? k_start[i + 1] : 0.0, known_end[i], &k_end[i], "end_radius", "next");
  }
  // Two transitions in a row must agree at their common end.
  for (size_t i = 0; i + 1 < nh; ++i) {
    const bool both = spec.horizontal[i].kind == HorizontalElementSpec::Kind::kTransition &&
                      spec.horizontal[i + 1].kind == HorizontalElementSpec::Kind::kTransition;
    if (both && known_end[i] && known_start[i + 1] &&
        std::abs(k_end[i] - k_start[i + 1]) > AlignmentLimits::kCurvatureTolerance) {
      error(spec.horizontal[i + 1].where, fmt::format("{}.horizontal[{}].start_radius", base, i + 1),
            fmt::format("a curvature jump between two transitions; expected curvature {:.9g} 1/m (the end of "
                        "horizontal[{}]), got {:.9g} 1/m",
                        k_end[i], i, k_start[i + 1]));
    }
  }
  if (diagnostics->error_count() > errors_before) return false;
  // Abrupt curvature changes between straights and arcs are allowed (switches, low speed), but
  // worth a warning: a vehicle sees a step in lateral acceleration there.
  for (size_t i = 0; i + 1 < nh; ++i) {
    if (std::abs(k_end[i] - k_start[i + 1]) > AlignmentLimits::kCurvatureTolerance) {
      diagnostics->Warning(spec.horizontal[i + 1].where, fmt::format("{}.horizontal[{}]", base, i + 1),
                           fmt::format("the curvature jumps from {:.6g} to {:.6g} 1/m here (no transition); "
                                       "position and heading are continuous; hint: insert a transition",
                                       k_end[i], k_start[i + 1]));
    }
  }
  double theta = spec.start_heading;
  s = 0.0;
  for (size_t i = 0; i < nh; ++i) {
    Piece p;
    p.s0 = s;
    p.s1 = s + spec.horizontal[i].length;
    p.k0 = k_start[i];
    p.k1 = k_end[i];
    p.shape = spec.horizontal[i].shape;
    p.varying = spec.horizontal[i].kind == HorizontalElementSpec::Kind::kTransition;
    p.theta0 = theta;
    const double L = p.s1 - p.s0;
    theta += p.varying ? L * (p.k0 + (p.k1 - p.k0) * TransitionIntegral(p.shape, 1.0)) : L * p.k0;
    horizontal_.push_back(p);
    s = p.s1;
  }

  // 2. Vertical elements.
  if (!spec.vertical.empty()) {
    const size_t nv = spec.vertical.size();
    double sv = 0.0;
    for (size_t i = 0; i < nv; ++i) {
      const VerticalElementSpec& e = spec.vertical[i];
      const std::string key = fmt::format("{}.vertical[{}]", base, i);
      if (!(e.length > 0.0) || !std::isfinite(e.length)) {
        error(e.where, key + ".length", fmt::format("expected a number > 0 in m, got {}", e.length));
      }
      if (e.has_station && std::abs(e.station - sv) > AlignmentLimits::kStationTolerance) {
        error(e.where, key + ".station",
              fmt::format("the element does not start where the previous one ends: {} of {:.9g} m; expected "
                          "station = {:.9g} m, got {:.9g}",
                          e.station > sv ? "a gap" : "an overlap", std::abs(e.station - sv), sv, e.station));
      }
      if (e.kind == VerticalElementSpec::Kind::kCurve &&
          (i == 0 || i + 1 == nv || spec.vertical[i - 1].kind != VerticalElementSpec::Kind::kGrade ||
           spec.vertical[i + 1].kind != VerticalElementSpec::Kind::kGrade)) {
        error(e.where, key,
              "a vertical curve joins two grades; expected a grade element before and after it, got none");
      }
      Piece p;
      p.s0 = sv;
      p.s1 = sv + std::max(e.length, 0.0);
      p.varying = e.kind == VerticalElementSpec::Kind::kCurve;
      p.k0 = p.k1 = e.gradient;
      vertical_.push_back(p);
      sv = p.s1;
    }
    if (std::abs(sv - length_) > AlignmentLimits::kStationTolerance) {
      error(spec.vertical.back().where, base + ".vertical",
            fmt::format("the vertical elements do not cover the horizontal alignment; expected lengths adding up "
                        "to {:.9g} m, got {:.9g} m",
                        length_, sv));
    }
    if (diagnostics->error_count() > errors_before) return false;
    for (size_t i = 0; i < nv; ++i) {
      if (!vertical_[i].varying) continue;
      vertical_[i].k0 = vertical_[i - 1].k1;
      vertical_[i].k1 = vertical_[i + 1].k0;
    }
  }

  // 3. Cant and gauge widening ranges.
  const auto read_ranges = [&](const std::vector<ProfileRangeSpec>& in, const std::string& key, const char* what,
                               std::vector<Range>* out) {
    double prev_to = 0.0;
    double prev_value = 0.0;  // 0 before the first range and in gaps
    for (size_t i = 0; i < in.size(); ++i) {
      const ProfileRangeSpec& r = in[i];
      const std::string k = fmt::format("{}[{}]", key, i);
      if (!(r.to > r.from) || !std::isfinite(r.from) || !std::isfinite(r.to)) {
        error(r.where, k, fmt::format("expected from < to, got from = {} m, to = {} m", r.from, r.to));
        continue;
      }
      if (r.from < -AlignmentLimits::kStationTolerance || r.to > length_ + AlignmentLimits::kStationTolerance) {
        error(r.where, k,
              fmt::format("the range is off the alignment; expected stations within [0, {:.9g}] m, got [{}, {}]",
                          length_, r.from, r.to));
        continue;
      }
      if (r.from < prev_to - AlignmentLimits::kStationTolerance) {
        error(r.where, k + ".from",
              fmt::format("the range overlaps the previous one by {:.9g} m; expected from >= {:.9g} m (the "
                          "previous range's end), got {}",
                          prev_to - r.from, prev_to, r.from));
        continue;
      }
      // A gap holds the value 0: the value must be continuous across it.
      const bool gap = r.from > prev_to + AlignmentLimits::kStationTolerance;
      const double before = gap ? 0.0 : prev_value;
      // The track may start with any value (e.g. inside a canted curve).
      const bool at_start = i == 0 && !gap;
      if (gap && i > 0 && std::abs(prev_value) > 1e-12) {
        error(in[i - 1].where, fmt::format("{}[{}]", key, i - 1),
              fmt::format("the {} jumps from {} to 0 at station {:.9g} m (the gap before the next range); "
                          "expected a ramp to 0",
                          what, Mm(prev_value), prev_to));
      }
      if (!at_start && std::abs(r.start_value - before) > 1e-12) {
        error(r.where, k,
              fmt::format("the {} jumps from {} to {} at station {:.9g} m; expected a continuous {} (a ramp "
                          "between different values)",
                          what, Mm(before), Mm(r.start_value), r.from, what));
      }
      Range g{r.from, r.to, r.start_value, r.ramp ? r.end_value : r.start_value, r.shape};
      out->push_back(g);
      prev_to = r.to;
      prev_value = g.v1;
    }
    if (!in.empty() && std::abs(prev_value) > 1e-12 && prev_to < length_ - AlignmentLimits::kStationTolerance) {
      error(in.back().where, fmt::format("{}[{}]", key, in.size() - 1),
            fmt::format("the {} jumps from {} to 0 at station {:.9g} m (after the last range); expected a ramp "
                        "to 0 or a range up to the end ({:.9g} m)",
                        what, Mm(prev_value), prev_to, length_));
    }
  };
  read_ranges(spec.cant, base + ".cant", "cant", &cant_);
  read_ranges(spec.gauge_widening, base + ".gauge_widening", "gauge widening", &widening_);
  for (size_t i = 0; i < cant_.size() && i < spec.cant.size(); ++i) {
    const Range& r = cant_[i];
    const ProfileRangeSpec& rs = spec.cant[i];
    const std::string k = fmt::format("{}.cant[{}]", base, i);
    const double peak = std::max(std::abs(r.v0), std::abs(r.v1));
    if (peak > AlignmentLimits::kMaxCant || peak >= 0.5 * spec.rail_distance) {
      error(rs.where, k,
            fmt::format("cant beyond the physical limit; expected |cant| <= {} (EN 13803 absolute limit; 180 mm "
                        "on lines with passenger traffic), got {}",
                        Mm(AlignmentLimits::kMaxCant), Mm(peak)));
    } else if (peak > AlignmentLimits::kRecommendedMaxCant) {
      diagnostics->Warning(rs.where, k,
                           fmt::format("cant {} exceeds EN 13803's 180 mm for lines with passenger traffic", Mm(peak)));
    }
    if (r.v1 != r.v0) {
      const double gradient = std::abs(r.v1 - r.v0) / (r.s1 - r.s0) * TransitionMaxSlope(r.shape);
      if (gradient > AlignmentLimits::kMaxCantGradient) {
        error(rs.where, k,
              fmt::format("the cant ramp is too steep: its steepest gradient ({} ramp) is {:.4g} mm/m; expected "
                          "<= {:.4g} mm/m (EN 13803); hint: lengthen the ramp to at least {:.6g} m",
                          ShapeName(r.shape), gradient * 1e3, AlignmentLimits::kMaxCantGradient * 1e3,
                          std::abs(r.v1 - r.v0) * TransitionMaxSlope(r.shape) / AlignmentLimits::kMaxCantGradient));
      } else if (gradient > AlignmentLimits::kRecommendedMaxCantGradient) {
        diagnostics->Warning(rs.where, k,
                             fmt::format("cant gradient {:.4g} mm/m exceeds EN 13803's 2.25 mm/m", gradient * 1e3));
      }
    }
  }
  for (size_t i = 0; i < widening_.size() && i < spec.gauge_widening.size(); ++i) {
    const Range& r = widening_[i];
    if (std::min(r.v0, r.v1) < 0.0 || std::max(r.v0, r.v1) > AlignmentLimits::kMaxGaugeWidening) {
      error(spec.gauge_widening[i].where, fmt::format("{}.gauge_widening[{}]", base, i),
            fmt::format("expected a gauge widening in [0, {}], got {} .. {}", Mm(AlignmentLimits::kMaxGaugeWidening),
                        Mm(r.v0), Mm(r.v1)));
    }
  }
  if (spec.sample_spacing > 0.0 && length_ / spec.sample_spacing > kMaxSamples) {
    error(spec.where, base + ".sample_spacing",
          fmt::format("too many samples; expected a spacing >= length / 1e6 = {:.6g} m, got {}", length_ / kMaxSamples,
                      spec.sample_spacing));
  }
  if (diagnostics->error_count() > errors_before) return false;

  // 4. Breakpoints and quadrature knots; centreline positions at the knots.
  breakpoints_ = {0.0, length_};
  for (const Piece& p : horizontal_) breakpoints_.push_back(p.s1);
  for (const Piece& p : vertical_) breakpoints_.push_back(p.s1);
  for (const Range& r : cant_) breakpoints_.insert(breakpoints_.end(), {r.s0, r.s1});
  for (const Range& r : widening_) breakpoints_.insert(breakpoints_.end(), {r.s0, r.s1});
  for (double& b : breakpoints_) b = std::clamp(b, 0.0, length_);
  std::sort(breakpoints_.begin(), breakpoints_.end());
  std::vector<double> merged;
  for (double b : breakpoints_)
    if (merged.empty() || b - merged.back() > AlignmentLimits::kStationTolerance) merged.push_back(b);
  if (merged.size() >= 2 && length_ - merged.back() <= AlignmentLimits::kStationTolerance)
    merged.back() = length_;
  else if (merged.back() != length_)
    merged.push_back(length_);
  breakpoints_ = std::move(merged);

  knot_s_.clear();
  for (size_t i = 0; i + 1 < breakpoints_.size(); ++i) {
    const double a = breakpoints_[i], b = breakpoints_[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / spec_.sample_spacing - 1e-9)));
    for (int k = 0; k < n; ++k) knot_s_.push_back(a + (b - a) * k / n);
  }
  knot_s_.push_back(length_);
  knot_p_W_.assign(knot_s_.size(), spec_.start_position_W);
  for (size_t k = 0; k + 1 < knot_s_.size(); ++k) {
    const double a = knot_s_[k], b = knot_s_[k + 1];
    Vec3 sum = Vec3::Zero();
    for (int q = 0; q < 8; ++q) sum += kGaussW[q] * Tangent(0.5 * (a + b) + 0.5 * (b - a) * kGaussX[q]);
    knot_p_W_[k + 1] = knot_p_W_[k] + 0.5 * (b - a) * sum;
  }
  // 5. Cant that raises the inner rail (D > 0 raises the right rail, the outer one of a left-hand
  //    curve, κ > 0): allowed (negative cant exists, e.g. at turnouts) but more often a sign slip.
  for (size_t i = 0; i < cant_.size() && i < spec.cant.size(); ++i) {
    const Range& r = cant_[i];
    for (int q = 1; q < 8; ++q) {
      const double sq = r.s0 + (r.s1 - r.s0) * q / 8.0;
      double slope = 0.0, curvature = 0.0;
      const double cant = RangeValue(cant_, sq, false, &slope);
      Heading(sq, false, &curvature);
      if (cant * curvature < 0.0 && std::abs(cant) > 1e-3 && std::abs(curvature) > 1e-6) {
        diagnostics->Warning(
            spec.cant[i].where, fmt::format("{}.cant[{}]", base, i),
            fmt::format("the cant ({}) raises the inner rail of the {} curve (R = {:.6g} m) at "
                        "station {:.6g} m; expected cant_mm > 0 (right rail higher) on a left-hand "
                        "curve and < 0 on a right-hand one",
                        Mm(cant), curvature > 0.0 ? "left-hand" : "right-hand", 1.0 / std::abs(curvature), sq));
        break;
      }
    }
  }
  return true;
}

namespace {
/* The piece holding s: from the right (s in [s0, s1)) or, at a breakpoint, from the left. */
template <typename T>
size_t FindPiece(const std::vector<T>& pieces, double s, bool from_left) {
  size_t i = 0;
  if (from_left) {
    while (i + 1 < pieces.size() && s > pieces[i].s1) ++i;
  } else {
    while (i + 1 < pieces.size() && s >= pieces[i].s1) ++i;
  }
  return i;
}
}  // namespace

double Alignment::RangeValue(const std::vector<Range>& ranges, double s, bool from_left, double* slope) const {
  *slope = 0.0;
  double value = 0.0;
  for (const Range& r : ranges) {
    if (s < r.s0 || s > r.s1) continue;
    const double L = r.s1 - r.s0;
    const double xi = (s - r.s0) / L;
    value = r.v0 + (r.v1 - r.v0) * TransitionValue(r.shape, xi);
    // The slope from the side asked for (at the ends of the track, the only side there is).
    const bool inside = from_left ? (s > r.s0 || s <= 0.0) : (s < r.s1 || s >= length_);
    if (inside) *slope = (r.v1 - r.v0) / L * TransitionSlope(r.shape, xi);
  }
  return value;
}

double Alignment::Heading(double s, bool from_left, double* curvature) const {
  const Piece& p = horizontal_[FindPiece(horizontal_, s, from_left)];
  const double L = p.s1 - p.s0;
  const double xi = (s - p.s0) / L;
  if (!p.varying) {
    *curvature = p.k0;
    return p.theta0 + (s - p.s0) * p.k0;
  }
  *curvature = p.k0 + (p.k1 - p.k0) * TransitionValue(p.shape, xi);
  return p.theta0 + L * (p.k0 * xi + (p.k1 - p.k0) * TransitionIntegral(p.shape, xi));
}

double Alignment::Gradient(double s, bool from_left, double* slope) const {
  *slope = 0.0;
  if (vertical_.empty()) return 0.0;
  const Piece& p = vertical_[FindPiece(vertical_, s, from_left)];
  if (!p.varying) return p.k0;
  const double L = p.s1 - p.s0;
  *slope = (p.k1 - p.k0) / L;
  return p.k0 + (p.k1 - p.k0) * (s - p.s0) / L;
}

Vec3 Alignment::Tangent(double s) const {
  double k = 0.0, dg = 0.0;
  const double theta = Heading(s, false, &k);
  const double gamma = std::atan(Gradient(s, false, &dg));
  return Vec3(std::cos(gamma) * std::cos(theta), std::cos(gamma) * std::sin(theta), std::sin(gamma));
}

Vec3 Alignment::Position(double s) const {
  auto it = std::upper_bound(knot_s_.begin(), knot_s_.end(), s);
  size_t k = static_cast<size_t>(std::distance(knot_s_.begin(), it));
  k = std::clamp<size_t>(k, 1, knot_s_.size() - 1) - 1;
  const double a = knot_s_[k];
  if (s == a) return knot_p_W_[k];
  Vec3 sum = Vec3::Zero();
  for (int q = 0; q < 8; ++q) sum += kGaussW[q] * Tangent(0.5 * (a + s) + 0.5 * (s - a) * kGaussX[q]);
  return knot_p_W_[k] + 0.5 * (s - a) * sum;
}

AlignmentPoint Alignment::EvaluateSided(double s, bool from_left) const {
  AlignmentPoint out;
  out.s = s;
  out.p_W = Position(s);
  double kappa = 0.0, dg = 0.0, dcant = 0.0, dwide = 0.0;
  const double theta = Heading(s, from_left, &kappa);
  const double g = Gradient(s, from_left, &dg);
  const double cant = RangeValue(cant_, s, from_left, &dcant);
  const double wide = RangeValue(widening_, s, from_left, &dwide);
  out.curvature = kappa;
  out.heading = theta;
  out.gradient = g;
  out.cant = cant;
  out.widening = wide;

  const double gamma = std::atan(g);
  const double dgamma = dg / (1.0 + g * g);
  const Vec3 t(std::cos(gamma) * std::cos(theta), std::cos(gamma) * std::sin(theta), std::sin(gamma));
  const Vec3 n0(-std::sin(theta), std::cos(theta), 0.0);
  const Vec3 b0 = t.cross(n0);
  const double e = spec_.rail_distance;
  const double phi = std::asin(cant / e);
  const double dphi = dcant / (e * std::cos(phi));
  // D > 0 raises the right rail: the frame rolls about −t by φ (b leans to the left, +n0).
  const double alpha = -phi, dalpha = -dphi;
  const Vec3 n = std::cos(alpha) * n0 + std::sin(alpha) * b0;
  const Vec3 b = t.cross(n);
  out.R_WT.col(0) = t;
  out.R_WT.col(1) = n;
  out.R_WT.col(2) = b;

  // Frame angular velocity per unit s (without the roll): heading about z, pitch about −n0.
  const Vec3 omega = kappa * Vec3::UnitZ() - dgamma * n0;
  const double half = 0.5 * (e + wide);
  const double offset[2] = {-half, half};
  const double doffset[2] = {-0.5 * dwide, 0.5 * dwide};
  int pivot = -1;  // centreline
  if (spec_.cant_rotation == CantRotation::kLowRail && cant != 0.0) pivot = cant > 0.0 ? 1 : 0;
  const double op = pivot < 0 ? 0.0 : offset[pivot];
  const double dop = pivot < 0 ? 0.0 : doffset[pivot];
  for (int side = 0; side < 2; ++side) {
    const double rel = offset[side] - op;
    out.rail_p_W[side] = out.p_W + op * n0 + rel * n;
    const Vec3 dp =
        t + dop * n0 + op * omega.cross(n0) + (doffset[side] - dop) * n + rel * (dalpha * b + omega.cross(n));
    const Vec3 ti = dp.normalized();
    const Vec3 ni = (n - n.dot(ti) * ti).normalized();
    out.rail_R_WT[side].col(0) = ti;
    out.rail_R_WT[side].col(1) = ni;
    out.rail_R_WT[side].col(2) = ti.cross(ni);
  }
  return out;
}

AlignmentPoint Alignment::Evaluate(double s) const {
  FERRO_THROW_UNLESS(s >= -AlignmentLimits::kStationTolerance && s <= length_ + AlignmentLimits::kStationTolerance,
                     fmt::format("alignment: s = {} m is outside 0 .. {} m", s, length_));
  return EvaluateSided(std::clamp(s, 0.0, length_), false);
}

void Alignment::MakeRailTables(std::vector<double>* s, std::vector<AlignmentPoint>* points) const {
  s->clear();
  points->clear();
  size_t next_break = 0;
  for (const double sk : knot_s_) {
    while (next_break < breakpoints_.size() && breakpoints_[next_break] < sk - 1e-12) ++next_break;
    const bool is_break = next_break < breakpoints_.size() && std::abs(breakpoints_[next_break] - sk) <= 1e-12;
    AlignmentPoint p = EvaluateSided(sk, false);
    if (is_break && sk > 0.0) {
      // A kink of a rail (e.g. the start of a linear cant ramp): the table holds one tangent per
      // sample, so take the mean of the two one-sided tangents.
      const AlignmentPoint left = EvaluateSided(sk, true);
      for (int side = 0; side < 2; ++side) {
        const Vec3 t = (left.rail_R_WT[side].col(0) + p.rail_R_WT[side].col(0)).normalized();
        const Vec3 n0 = p.R_WT.col(1);
        const Vec3 n = (n0 - n0.dot(t) * t).normalized();
        p.rail_R_WT[side].col(0) = t;
        p.rail_R_WT[side].col(1) = n;
        p.rail_R_WT[side].col(2) = t.cross(n);
      }
    }
    s->push_back(sk);
    points->push_back(p);
  }
}

bool MakeAlignmentTrackGeometry(const AlignmentSpec& spec, TrackGeometrySpec* geometry, Diagnostics* diagnostics) {
  Alignment alignment;
  if (!alignment.Init(spec, diagnostics)) return false;
  std::vector<double> s;
  std::vector<AlignmentPoint> points;
  alignment.MakeRailTables(&s, &points);
  geometry->right.samples.clear();
  geometry->left.samples.clear();
  for (size_t k = 0; k < s.size(); ++k) {
    for (int side = 0; side < 2; ++side) {
      RailGeometrySample sample;
      sample.s = s[k];
      sample.p_W = points[k].rail_p_W[side];
      sample.t_W = points[k].rail_R_WT[side].col(0);
      sample.n_W = points[k].rail_R_WT[side].col(1);
      sample.b_W = points[k].rail_R_WT[side].col(2);
      sample.where = spec.where;
      (side == 0 ? geometry->right : geometry->left).samples.push_back(sample);
    }
  }
  geometry->right.where = geometry->left.where = spec.where;
  double max_widening = 0.0;
  for (const ProfileRangeSpec& r : spec.gauge_widening)
    max_widening = std::max({max_widening, r.start_value, r.ramp ? r.end_value : 0.0});
  geometry->max_gauge_widening = max_widening;
  return true;
}

}  // namespace ferro::track
