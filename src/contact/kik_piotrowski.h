#pragma once
/// @file Non-Hertzian normal contact of the Kik–Piotrowski class [Kik & Piotrowski 1996;
/// Piotrowski & Kik 2008] (docs/references.md), and FASTSIM on its non-elliptic patch.
///
/// Frame: the contact frame C of the point found by the search (Cx rolling, Cy lateral in the
/// tangent plane, Cz the rail normal into the wheel); η is the lateral coordinate along Cy from
/// the contact point, x the rolling coordinate. The profiles' separation along Cz in the plane
/// x = 0 is g(η) (its minimum g(0) = −δ at the contact point), and along x it grows as A(η) x²
/// with A = κ_wx/2 = cos γ_w/(2ρ) of the wheel at η (the rail is straight along x).
/// <pre>
///   virtual interpenetration  h(η) = ε δ − (g(η) − g(0)),      patch: h > 0 (strips in η)
///   strip half-length         x_L(η) = √(h(η)/A(η))
///   pressure                  p(x, η) = p0 √(h(η)/h_max) √(1 − x²/x_L(η)²)
///   normal force (Boussinesq at the deepest point equal to the approach δ)
///        δ = (1/(π E*)) ∫∫ p / r dA   ⇒   N = κ π E* δ ∫∫ φ dA / ∫∫ (φ/r) dA,   p = p0 φ
///        κ = 1/√(2ε), the constant calibrated on Hertz's circle (N(δ) of two spheres exact)
///   pressure centre           η_c = ∫∫ η p dA / N
/// </pre>
/// ε = 0.5 makes the virtual patch of two spheres exactly Hertz's circle (interpenetration
/// radius² = 2Rδ, Hertz a² = Rδ), and with it the pressure and N are Hertz's exactly (κ = 1);
/// Piotrowski & Kik take ε ≈ 0.55 for the elongated patches of wheel–rail contact. At ε ≠ 0.5
/// a circle's patch is 2ε × Hertz's area and its peak 1/(2ε) × Hertz's, N(δ) still Hertz's (κ).
/// The force acts at the pressure centre, along the rail normal there, not at the deepest point.
/// What it does not do: no influence-coefficient solution (the pressure shape is assumed); the
/// plane x = 0 only (the relative yaw of the profiles is neglected); every contact point of the
/// search gets its own patch over its whole virtual region, not cut at a ridge towards another
/// point of the same valley (the two split the valley's depth, wheel_rail_contact.cpp).
/// The sampled range is walked from the point until h < 0; a later evaluation at a point carrying
/// an earlier walk's counts (ContactPoint::gap_sampling) takes that range, and the patch spans
/// every part of it where h > 0, so that it is continuous in the rail's position within a
/// coupled step (docs/contact.md §3a).
/// Failure modes: a patch wider than the sampled range is truncated and flagged `truncated`.

#include <array>

#include <Eigen/Geometry>

#include "contact/contact_geometry.h"
#include "contact/creep.h"

namespace ferro::contact {

/// Most samples of the gap function across one contact.
inline constexpr int kMaxGapSamples = 192;
/// Most strips of one patch.
inline constexpr int kMaxKikPiotrowskiStrips = 96;

struct KikPiotrowskiParameters {
  double epsilon{0.55};  ///< virtual penetration factor ε, in (0, 1]; 0.55 after Piotrowski & Kik (2008)
  int strips{48};        ///< strips across the patch, in [4, kMaxKikPiotrowskiStrips]
};

/// The separation of the two profiles across one contact in the plane x = 0, in C (input of the
/// patch). Samples are sorted by η; sample `centre` is the contact point (η = 0).
struct LateralGap {
  int count{0};
  int centre{0};
  std::array<double, kMaxGapSamples> eta{};    ///< η along Cy, m, increasing
  std::array<double, kMaxGapSamples> gap{};    ///< g along Cz, m
  std::array<double, kMaxGapSamples> A{};      ///< relative curvature along x, 1/m, > 0
  std::array<double, kMaxGapSamples> slope{};  ///< rail slope dζ_r/dη in C (tan of the normal's tilt about Cx)
  std::array<double, kMaxGapSamples> zeta_rail{}, zeta_wheel{};  ///< surface heights along Cz, m
  std::array<double, kMaxGapSamples> s_wheel{}, s_rail{};        ///< profile parameters, m
  std::array<double, kMaxGapSamples> radius{};                   ///< wheel rolling radius ρ, m
  bool truncated{false};  ///< the sampling ended (profile end, sample limit) inside the zone
  GapSampling walk{};     ///< the walk that made the samples (for ContactPoint::gap_sampling)
};

/// The non-elliptic patch of one contact.
struct KikPiotrowskiPatch {
  int strips{0};
  std::array<double, kMaxKikPiotrowskiStrips> eta{};          ///< strip centre η, m
  std::array<double, kMaxKikPiotrowskiStrips> half_length{};  ///< x_L, m
  std::array<double, kMaxKikPiotrowskiStrips> amplitude{};    ///< p(0, η)/p0 = √(h/h_max)
  double width{0.0};                                          ///< strip width, m
  double eta_min{0.0}, eta_max{0.0};                          ///< lateral extent, m
  double p0{0.0};                                             ///< maximum pressure, Pa
  double normal_force{0.0};                                   ///< N, ≥ 0
  double area{0.0};                                           ///< m²
  double pressure_centre{0.0};                                ///< η_c, m
  double a_equivalent{0.0}, b_equivalent{0.0};  ///< ellipse of the same area and aspect (Kalker's flexibilities), m
  bool truncated{false};
};

/// Samples the separation across contact `c` of wheel `side` for the wheelset pose X_TS and rail
/// pose X_TR (the rail surface is found under each wheel sample by Newton along Cy). The walk
/// along the wheel profile goes out from the point until the separation above g(0) exceeds
/// `reach` (m, > 0), the profile ends or the sample limit is reached (`truncated`); where `c`
/// carries an earlier walk (ContactPoint::gap_sampling), it takes exactly that range.
void CalcLateralGap(const WheelsetTrackGeometry& g, Side side, const Eigen::Isometry3d& X_TS,
                    const Eigen::Isometry3d& X_TR, const ContactPoint& c, double reach, LateralGap* out);

/// The patch, pressure and normal force for the approach δ (m, > 0) from the sampled gap: every
/// part of the sampled range where h > 0, between the outermost zero crossings of h.
/// E_star: effective modulus (hertz.h), Pa. No contact (δ ≤ 0 or an empty zone) gives N = 0.
/// @throws ferro::Error if ε is outside (0, 1] or the strip count outside [4, kMaxKikPiotrowskiStrips].
void CalcKikPiotrowskiPatch(const LateralGap& gap, double delta, double E_star, const KikPiotrowskiParameters& p,
                            KikPiotrowskiPatch* out);

/// FASTSIM strip by strip on the patch with its pressure scaled to `normal_force` (N, ≥ 0), and
/// Kalker's flexibilities of the equivalent ellipse (creep.h). Creepages (in.xi_x, xi_y, phi) and
/// material (in.G, nu, mu) from `in` (its a, b, N are ignored); `cells` cells per strip (≥ 2).
/// The spin slip is taken about the pressure centre, and so is the moment Mz.
CreepForce CalcKikPiotrowskiFastsim(const KikPiotrowskiPatch& patch, double normal_force, const CreepInput& in,
                                    int cells);

/// Moves contact point `c` to the pressure centre of `patch` (the point where the load is
/// carried): its wheel and rail points, the frame C rotated about Cx onto the rail normal there,
/// the contact angle, profile parameters and coordinates, and the rolling radius. The gap and
/// curvatures stay those of the search's (deepest) point.
void MoveToPressureCentre(const WheelsetTrackGeometry& g, Side side, const LateralGap& gap,
                          const KikPiotrowskiPatch& patch, ContactPoint* c);

/// Interpolates a sampled quantity of the gap at η (linear, clamped at the ends).
double InterpolateGapSample(const LateralGap& gap, const std::array<double, kMaxGapSamples>& values, double eta);

}  // namespace ferro::contact
