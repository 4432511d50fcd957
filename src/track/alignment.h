#pragma once
/// @file Track alignment from design data (docs/geometry.md §1): horizontal elements (straights, circular
/// arcs, transitions with a closed-form curvature law), vertical elements (constant gradients and
/// vertical curves), cant (constant and ramps) and gauge widening by station ranges, and the
/// generator of the paper's Table 1 (s, X, Y, Z, t, n, b for each rail) from them.
/// docs/geometry.md §1 documents the formulation, the conventions and the limits.
///
/// Conventions (SI inside; docs/notation.md):
/// - s is the centreline's arc length (3D), the common s of both rail tables. Every element
///   length is measured along s.
/// - Horizontal curvature κ(s) = dθ/ds, θ the heading in the world x–y plane from +x; κ > 0
///   (radius > 0) turns left. On a gradient the plan radius is R·cos γ (γ = atan(gradient)).
/// - Cant D(s) > 0 raises the right rail (the outer rail of a left-hand curve); the track frame
///   is rolled about −t by φ = asin(D / rail_distance). The rotation is about the low rail
///   (practice: the low rail keeps its design level) or about the centreline.
/// - Gauge widening w(s) ≥ 0 moves each rail w/2 outwards.

#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "common/eigen_types.h"

namespace ferro::track {

struct TrackGeometrySpec;  // track_spec.h (which holds an AlignmentSpec)

/// How a quantity q changes along a transition of length L from q0 to q1, with ξ = (s − s0)/L:
/// q = q0 + (q1 − q0)·f(ξ). Each law has f(0) = 0, f(1) = 1 and a closed-form integral.
enum class TransitionShape {
  kLinear,      ///< f = ξ: the clothoid (curvature) / straight-line ramp (cant).
  kBloss,       ///< f = 3ξ² − 2ξ³ (Bloss): zero slope at both ends.
  kCosine,      ///< f = (1 − cos πξ)/2 (half-cosine): zero slope at both ends.
  kSinusoidal,  ///< f = ξ − sin(2πξ)/(2π) (Klein/sinusoidal): zero slope and curvature at both ends.
};

/// f(ξ), f'(ξ) = df/dξ, and F(ξ) = ∫₀^ξ f of a transition law.
double TransitionValue(TransitionShape shape, double xi);
double TransitionSlope(TransitionShape shape, double xi);
double TransitionIntegral(TransitionShape shape, double xi);
/// max over ξ ∈ [0, 1] of f'(ξ) (1, 3/2, π/2, 2): the steepest part of a ramp relative to a
/// linear one of the same length.
double TransitionMaxSlope(TransitionShape shape);

/// One horizontal element.
struct HorizontalElementSpec {
  enum class Kind { kStraight, kArc, kTransition };
  Kind kind{Kind::kStraight};
  double length{0.0};  ///< m along s, > 0.
  /// kArc: radius in m, ≠ 0 (> 0 turns left). Unused otherwise.
  double radius{0.0};
  /// kTransition: curvature law from the previous element's end curvature to the next
  /// element's start curvature.
  TransitionShape shape{TransitionShape::kLinear};
  /// kTransition: radii the user stated at its ends (0 = straight, i.e. curvature 0), checked
  /// against the neighbours (a transition must join them continuously). Unset: taken from them.
  bool has_start_radius{false};
  double start_radius{0.0};
  bool has_end_radius{false};
  double end_radius{0.0};
  /// Station (s) at which the user says the element starts; checked against the sum of the
  /// lengths before it (gaps and overlaps are errors). Unset: not checked.
  bool has_station{false};
  double station{0.0};
  SourceLocation where{};
};

/// One vertical element.
struct VerticalElementSpec {
  enum class Kind { kGrade, kCurve };
  Kind kind{Kind::kGrade};
  double length{0.0};    ///< m along s, > 0.
  double gradient{0.0};  ///< kGrade: rise per unit horizontal distance (tan γ), dimensionless.
  /// kCurve: a vertical curve, the gradient varying linearly in s from the previous grade to
  /// the next one (a parabola in the usual small-slope reading).
  bool has_station{false};
  double station{0.0};
  SourceLocation where{};
};

/// One station range of a profile (cant or gauge widening): constant, or a ramp.
struct ProfileRangeSpec {
  double from{0.0};                                 ///< Station where the range starts, m.
  double to{0.0};                                   ///< Station where it ends, m, > from.
  bool ramp{false};                                 ///< false: value = start_value over the range.
  double start_value{0.0};                          ///< m (cant in m, widening in m).
  double end_value{0.0};                            ///< m (ramps only).
  TransitionShape shape{TransitionShape::kLinear};  ///< Ramps only.
  SourceLocation where{};
};

/// Where the cant rotation is applied.
enum class CantRotation {
  kLowRail,     ///< The low rail keeps the uncanted position (practice).
  kCentreline,  ///< The centreline keeps its position; the rails move ±D/2.
};

/// The alignment of a track (model file `geometry: {alignment: {...}}`).
struct AlignmentSpec {
  Vec3 start_position_W{Vec3::Zero()};  ///< Centreline at s = 0, m.
  double start_heading{0.0};            ///< θ at s = 0 in rad, from +x, positive to the left.
  double rail_distance{1.5};            ///< Distance between the two rails' beam axes, m, > 0.
  double sample_spacing{1.0};           ///< Table 1 spacing, m, > 0 (element ends are added).
  CantRotation cant_rotation{CantRotation::kLowRail};
  std::vector<HorizontalElementSpec> horizontal{};  ///< At least one; they set the length.
  /// Empty: level at start_position_W.z(). Otherwise they must cover the horizontal length.
  std::vector<VerticalElementSpec> vertical{};
  std::vector<ProfileRangeSpec> cant{};            ///< Sorted, not overlapping; 0 outside.
  std::vector<ProfileRangeSpec> gauge_widening{};  ///< Sorted, not overlapping; 0 outside; ≥ 0.
  SourceLocation where{};
};

/// Limits the generator enforces (docs/geometry.md §1.5 cites them).
struct AlignmentLimits {
  /// EN 13803: maximum cant 180 mm on lines with passenger traffic; 200 mm is the absolute
  /// limit we accept (an error beyond it, a warning beyond 180 mm).
  static constexpr double kMaxCant = 0.200;
  static constexpr double kRecommendedMaxCant = 0.180;
  /// EN 13803-1: maximum cant gradient dD/ds of a ramp, 2.25 mm/m (warning beyond it), and the
  /// exceptional 2.5 mm/m (an error beyond it), checked at the steepest point of the ramp.
  static constexpr double kMaxCantGradient = 2.5e-3;
  static constexpr double kRecommendedMaxCantGradient = 2.25e-3;
  /// Gauge widening up to 30 mm (larger values are not a widening but a different gauge).
  static constexpr double kMaxGaugeWidening = 0.030;
  /// Continuity tolerances: stations (m) and curvatures at a stated transition end (1/m).
  static constexpr double kStationTolerance = 1e-6;
  static constexpr double kCurvatureTolerance = 1e-9;
};

/// The centreline and rails at one s (the generator's exact evaluation, used by tests).
struct AlignmentPoint {
  double s{0.0};
  Vec3 p_W{Vec3::Zero()};                                 ///< Centreline (uncanted reference line), m.
  Mat3 R_WT{Mat3::Identity()};                            ///< Track frame with cant: columns t, n, b.
  double curvature{0.0};                                  ///< κ = dθ/ds, 1/m.
  double heading{0.0};                                    ///< θ, rad.
  double gradient{0.0};                                   ///< tan γ.
  double cant{0.0};                                       ///< D, m.
  double widening{0.0};                                   ///< w, m.
  Vec3 rail_p_W[2]{Vec3::Zero(), Vec3::Zero()};           ///< Right (0) and left (1) rail axes.
  Mat3 rail_R_WT[2]{Mat3::Identity(), Mat3::Identity()};  ///< Rail frames (t = dp/ds normalised).
};

/// An alignment checked and ready to evaluate (immutable).
class Alignment {
 public:
  /// Checks `spec` (continuity, limits) and reports every problem to `diagnostics` at the
  /// element's location. @returns false if any error was reported (the object is then unusable).
  bool Init(const AlignmentSpec& spec, Diagnostics* diagnostics);

  double length() const { return length_; }
  /// Every station where some law changes (element and range ends), sorted, in [0, length].
  const std::vector<double>& breakpoints() const { return breakpoints_; }
  /// The exact alignment at s ∈ [0, length] (positions by 8-point Gauss–Legendre quadrature of
  /// the tangent between breakpoints and sample stations, cached per interval).
  AlignmentPoint Evaluate(double s) const;

  /// The Table 1 data of both rails: samples every spec.sample_spacing plus every breakpoint,
  /// one common s. Requires Init() to have succeeded.
  void MakeRailTables(std::vector<double>* s, std::vector<AlignmentPoint>* points) const;

 private:
  struct Piece {  // a horizontal or vertical element, resolved
    double s0{0.0}, s1{0.0};
    double k0{0.0}, k1{0.0};  // curvature (horizontal) or gradient (vertical) at the ends
    TransitionShape shape{TransitionShape::kLinear};
    bool varying{false};
    double theta0{0.0};  // heading at s0 (horizontal only)
  };
  struct Range {
    double s0{0.0}, s1{0.0}, v0{0.0}, v1{0.0};
    TransitionShape shape{TransitionShape::kLinear};
  };
  /* Value of a profile at s (0 outside its ranges) and its one-sided slope. */
  double RangeValue(const std::vector<Range>& ranges, double s, bool from_left, double* slope) const;
  double Heading(double s, bool from_left, double* curvature) const;
  double Gradient(double s, bool from_left, double* slope) const;
  AlignmentPoint EvaluateSided(double s, bool from_left) const;
  Vec3 Tangent(double s) const;
  Vec3 Position(double s) const;

  AlignmentSpec spec_{};
  double length_{0.0};
  std::vector<Piece> horizontal_{};
  std::vector<Piece> vertical_{};
  std::vector<Range> cant_{};
  std::vector<Range> widening_{};
  std::vector<double> breakpoints_{};
  std::vector<double> knot_s_{};  // quadrature knots (breakpoints and every sample spacing)
  std::vector<Vec3> knot_p_W_{};  // centreline positions at the knots
};

/// Fills `geometry` (both rail tables) from `spec`, with every sample's source location the
/// alignment's. @returns false after reporting to `diagnostics` if the spec is not usable.
bool MakeAlignmentTrackGeometry(const AlignmentSpec& spec, TrackGeometrySpec* geometry, Diagnostics* diagnostics);

}  // namespace ferro::track
