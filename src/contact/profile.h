#pragma once
/// @file Wheel and rail profiles: point sets, their validation, and the smooth parametric
/// interpolation the contact search needs (positions, tangents and curvatures).
///
/// Profile frame P (one convention for every profile, the one of the EN 15302 .dat files):
/// <pre>
///   y  lateral, positive towards the FIELD side (away from the flange / gauge face);
///   z  up (towards the wheel for a rail, away from the rail for a wheel);
///   wheel: origin at the tape circle, z = −(radius increment), so the flange hangs at z < 0
///          and the rolling radius at a profile point is r = r0 − z;
///   rail:  origin at the crown (top of the un-inclined head), head material below the curve;
///   points ordered from the flange / gauge side to the field side (y increasing overall).
/// </pre>
/// The same frame serves a left and a right wheel: contact_geometry.h mirrors it for the right
/// side. All values are SI (m); readers convert from the file units (profile_reader.h).

#include <string>
#include <vector>

#include "common/diagnostics.h"

namespace ferro::contact {

enum class ProfileKind { kWheel, kRail };

/// Raw profile points in frame P, in m, with the source line of each point (0 if generated).
struct ProfilePoints {
  ProfileKind kind{ProfileKind::kWheel};
  std::string source{};     ///< file name, or a description such as "S1002 (generated)"
  std::vector<double> y{};  ///< (n) lateral coordinate, m
  std::vector<double> z{};  ///< (n) vertical coordinate, m
  std::vector<int> line{};  ///< (n) 1-based source line, or 0
};

/// Smallest number of points accepted for a profile.
inline constexpr int kMinProfilePoints = 5;
/// Two consecutive points closer than this (m) are "duplicated".
inline constexpr double kDuplicatePointDistance = 1e-7;
/// A step back in y larger than this (m) means the points are not sorted; smaller overhangs
/// are accepted (a vertical flange back measured with noise).
inline constexpr double kMaxOverhang = 0.5e-3;

/// Longest profile accepted, m, measured along its points (the sum of the chords). A wheel or rail
/// profile is a cross-section some 0.1–0.3 m long; a longer point set is a wrong unit (mm read as
/// m) or not a profile, and the samplings along the profile (Profile::Build, the contact search)
/// would grow with its length without bound.
inline constexpr double kMaxProfileLength = 1.0;

/// Checks a point set: at least kMinProfilePoints points, all finite, at most kMaxProfileLength
/// long, no duplicated consecutive points, sorted (y increasing, overhang ≤ kMaxOverhang), no
/// self-intersection (loop).
/// Every problem is reported to `diagnostics`, located at the point's source line.
/// @returns true if the points can be interpolated.
bool ValidateProfilePoints(const ProfilePoints& points, Diagnostics* diagnostics);

/// Options of the interpolation.
struct ProfileOptions {
  /// Gaussian smoothing length σ along the profile in m, ≥ 0; 0 interpolates the points exactly.
  /// Use about 1e-3 … 3e-3 for measured profiles whose noise would spoil the curvatures (a
  /// ±2 µm noise at 0.2 mm spacing: 2 mm brings the curvature error from 70× to 8 % of an R300).
  double smoothing_length{0.0};
};

/// A profile evaluated at parameter s (chord length from the first point, m).
struct ProfileSample {
  double y{0.0}, z{0.0};      ///< position, m
  double dy{0.0}, dz{0.0};    ///< d/ds, unit-free (|(dy, dz)| ≈ 1)
  double ddy{0.0}, ddz{0.0};  ///< d²/ds², 1/m
};

/// A profile interpolated by a natural cubic spline in chord length (both y(s) and z(s)), so
/// that steep and even vertical parts (flange back, rail flank) are smooth and the curvature
/// is continuous. Immutable once built.
/// <pre>
///   κ(s) = (y′ z″ − z′ y″) / (y′² + z′²)^{3/2}     signed curvature, > 0 where the curve turns
///                                                  left (counter-clockwise) walking along s
/// </pre>
/// For a rail (material below) κ > 0 means convex; for a wheel (material above) κ < 0 is
/// convex. `ConvexCurvature()` returns the body's curvature with convex positive.
class Profile {
 public:
  Profile() = default;

  /// Builds the spline. @throws InputError with every validation message if the points are
  /// invalid (see ValidateProfilePoints).
  static Profile Build(const ProfilePoints& points, const ProfileOptions& options = {});

  ProfileKind kind() const { return kind_; }
  const std::string& source() const { return source_; }
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  int num_points() const { return static_cast<int>(s_.size()); }
  const std::vector<double>& knots() const { return s_; }

  /// Position and derivatives at s, clamped to [0, length()].
  ProfileSample Eval(double s) const;
  /// Signed curvature of the body, 1/m, convex positive (rail crown > 0, wheel tread > 0).
  double ConvexCurvature(double s) const;

  double y_min() const { return y_min_; }
  double y_max() const { return y_max_; }
  /// The highest point (max z) of the profile: its z and parameter s.
  double z_top() const { return z_top_; }

  /// Parameter of the first point, scanning from the flange/gauge side, where the curve is at
  /// height z (linear search on a fine sampling, then bisection). Used for the gauge point of a
  /// rail (z = z_top − 14 mm) and the wheel's flange measurements. Returns < 0 if none.
  double FirstCrossingOfHeight(double z) const;

 private:
  ProfileKind kind_{ProfileKind::kWheel};
  std::string source_{};
  std::vector<double> s_{}, y_{}, z_{}, my_{}, mz_{};  // knots, values, second derivatives
  double y_min_{0.0}, y_max_{0.0}, z_top_{0.0};
};

/// Rotates rail profile points by the inclination angle α (rad, > 0 tilts the head towards the
/// gauge side, i.e. towards the track centre, as 1:20 and 1:40 rails are laid):
///   y′ = y cos α − z sin α,  z′ = y sin α + z cos α.
ProfilePoints InclineRail(const ProfilePoints& points, double inclination);

}  // namespace ferro::contact
