#pragma once
/// @file Hertz's elliptical contact from the principal curvatures, by complete elliptic
/// integrals (Boost.Math), and the normal-force laws with hysteresis damping.
///
/// <pre>
///   relative curvatures  A = (κ_wx + κ_rx)/2 (rolling direction x), B = (κ_wy + κ_ry)/2
///   eccentricity e of the ellipse (major semi-axis along the smaller of A, B):
///        B′/A′ = [E(e)/(1 − e²) − K(e)] / [K(e) − E(e)]      (A′ ≤ B′)
///   major semi-axis  a³ = 3 N (K − E) / (2π A′ E* e²),  minor b = a √(1 − e²)
///   approach δ = 3 N K(e) / (2π a E*),   so N = K_H δ^{3/2}
///   m = [2 E(e) / (π (1 − e²))]^{1/3},  n = m √(1 − e²)  (a = m [3N/(4E*(A+B))]^{1/3})
///   1/E* = (1 − ν_w²)/E_w + (1 − ν_r²)/E_r
/// </pre>
/// [Johnson 1985, §4.2] (docs/references.md).
/// Invariants: a, b, δ scale as N^{1/3}, N^{1/3}, N^{2/3}; A = B gives a circle (e = 0).
/// Failure: A + B ≤ 0 or one of A, B ≤ 0 (conformal or concave contact, outside Hertz) is
/// clamped to kMinRelativeCurvature and flagged `clamped`.

#include "contact/contact_geometry.h"

namespace ferro::contact {

/// Smallest relative curvature used, 1/m (a radius of 500 m): beyond, the contact is non-Hertzian.
inline constexpr double kMinRelativeCurvature = 1e-3;

struct ElasticMaterial {
  double youngs_modulus{210e9};  ///< E, Pa, > 0
  double poisson_ratio{0.28};    ///< ν, in [0, 0.5)
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// The Hertz solution for given curvatures (independent of the load except through scaling).
struct HertzEllipse {
  double A{0.0}, B{0.0};   ///< relative curvatures (x, y), 1/m, after clamping
  double e{0.0};           ///< eccentricity
  double m{1.0}, n{1.0};   ///< Hertz coefficients
  double stiffness{0.0};   ///< K_H in N/m^{3/2}: N = K_H δ^{3/2}
  double a_per_load{0.0};  ///< semi-axis along x per N^{1/3}, m/N^{1/3}
  double b_per_load{0.0};  ///< semi-axis along y per N^{1/3}
  bool clamped{false};
  /// Semi-axes (along x = rolling, y = lateral) for a normal load N ≥ 0, m.
  void SemiAxes(double N, double* a, double* b) const;
};

/// Eccentricity e in [0, 1) for the curvature ratio r = B′/A′ ≥ 1 (Newton on the integral
/// relation, bracketed). @throws ferro::Error if r < 1 or not finite.
double HertzEccentricity(double ratio);

/// Hertz m, n for the angle θ, cos θ = |B − A|/(A + B) (the classical table).
void HertzMn(double theta, double* m, double* n);

/// The lateral relative curvature B used by the normal law. Hertz's B = (κ_wy + κ_ry)/2 holds
/// where the gap is a parabola over the whole contact; in conformal contact (a flange root on a
/// gauge corner of nearly the same radius, B → 0 or < 0) the local B says nothing about the
/// interpenetration zone, which the profiles' change of curvature keeps narrow, and a clamped B
/// makes the ellipse hundreds of millimetres wide and the contact absurdly stiff (810 kN at
/// 71 µm measured). For a Hertzian gap φ = −δ + B u² the zone's half-width is u0 = √(δ/B), so the
/// secant curvature B_z = δ/(u0 + h/4)² of the measured zone (δ the geometric depth, u0 the
/// zone's half-width along the profile, h the scan step that locates its edges: the quarter step
/// keeps B_z below B for any zone the scan resolves with 3 steps a side, and can only soften a
/// contact the scan hardly resolves) is at most B; where the zone is narrower than the local B
/// predicts (B_z > kSecantOnset·B, non-Hertzian), B_z takes over, continuously:
///   B_used = B                                    if B_z ≤ kSecantOnset·B or u0 = 0 (no zone)
///   B_used = B_z − (kSecantOnset − 1)·max(B, 0)   otherwise (B ≤ 0: B_z itself).
/// A semi-Hertzian treatment of the same zone is the complete answer (Kik–Piotrowski); this
/// keeps the elliptic patch but sizes it by the zone. Returns B_used, 1/m.
inline constexpr double kSecantOnset = 1.25;
double EffectiveLateralCurvature(double B_local, double depth, double zone_half_width, double zone_resolution);

/// Computes the ellipse for relative curvatures A (x), B (y) and the effective modulus E*.
HertzEllipse CalcHertzEllipse(double A, double B, double E_star);

/// 1/E* = (1−ν_w²)/E_w + (1−ν_r²)/E_r.
double EffectiveModulus(const ElasticMaterial& wheel, const ElasticMaterial& rail);

/// Hysteresis laws F = K δ^{3/2} [1 + χ δ̇/δ̇⁻], with χ:
///   kLankaraniNikravesh 3(1 − e²)/4 [Lankarani & Nikravesh 1990];
///   kHuntCrossley 3(1 − e)/2 [Hunt & Crossley 1975, in its common form];
///   kFlores 8(1 − e)/(5e) [Flores et al. 2011];  kGonthier (1 − e²)/e [Gonthier et al. 2004];
///   kNone 0 (pure Hertz). References in docs/references.md.
enum class NormalDampingLaw { kNone, kLankaraniNikravesh, kHuntCrossley, kFlores, kGonthier };

struct NormalForceParameters {
  NormalDampingLaw law{NormalDampingLaw::kLankaraniNikravesh};
  double restitution{0.9};  ///< coefficient of restitution e, in (0, 1]
  /// Floor on the impact velocity δ̇⁻ in m/s (> 0): a rolling contact that starts with a tiny
  /// approach speed would otherwise get an unbounded damping coefficient.
  double min_impact_velocity{1.0};
};

/// The factor χ of the law. @throws ferro::Error if e is outside (0, 1].
double HysteresisFactor(NormalDampingLaw law, double restitution);

/// Normal force for penetration δ (m, force 0 if δ ≤ 0), rate δ̇ (m/s, > 0 approaching) and
/// impact velocity δ̇⁻ (m/s). The force never pulls (clamped at 0).
double NormalForce(double K_H, double delta, double delta_dot, double impact_velocity, const NormalForceParameters& p);

}  // namespace ferro::contact
