#pragma once
/// @file Creepages and creep forces: Kalker's linear theory (coefficients interpolated in a/b
/// and ν), Shen–Hedrick–Elkins saturation, Polach (with falling friction) and FASTSIM.
///
/// Conventions: creepages of the wheel relative to the rail, in the contact frame C,
/// <pre>
///   ξx = (v_Cw − v_Cr)·Cx / V,  ξy = (v_Cw − v_Cr)·Cy / V,  φ = (ω_A − ω_R)·Cz / V  (1/m)
/// </pre>
/// V the rolling speed (> 0). Forces are ON THE WHEEL, in C, opposing the slip:
/// <pre>
///   Kalker linear  Fx = −G a b C11 ξx,  Fy = −G a b (C22 ξy + √(ab) C23 φ),
///                  Mz = −G (ab)^{3/2} (−C23 ξy + √(ab) C33 φ)
/// </pre>
/// [Kalker 1990, Table E.3] (a = semi-axis along the rolling direction; docs/references.md).
/// Every law saturates at μN except Kalker linear (valid only for small creepage).

#include <cmath>

#include "contact/hertz.h"

namespace ferro::contact {

/// Kalker's C11, C22, C23, C33 for a/b > 0 and ν in [0, 0.5]: linear in a/b (a/b ≤ 1) or in b/a
/// (a/b > 1) between the tabulated points, quadratic Lagrange in 1/C through ν = 0, 0.25, 0.5
/// (the rule of CONTACT [Vollebregt]); outside 0.1 ≤ a/b ≤ 10 Kalker's asymptotes (as in CONTACT) scaled
/// to meet the table at its end (continuous; C33: ∝ 1/(a/b) below, constant above).
struct KalkerCoefficients {
  double c11{0.0}, c22{0.0}, c23{0.0}, c33{0.0};
};
KalkerCoefficients CalcKalkerCoefficients(double a_over_b, double poisson_ratio);

enum class CreepModel { kKalkerLinear, kShenHedrickElkins, kPolach, kFastsim };

/// Polach's parameters (Polach 2005; defaults: the commonly quoted dry set, UNVERIFIED).
struct PolachParameters {
  double k_a{1.0};  ///< reduction factor in the adhesion area, (0, 1]
  double k_s{0.4};  ///< reduction factor in the slip area, (0, k_a]
  double A{0.4};    ///< μ∞/μ0, (0, 1]
  double B{0.6};    ///< falling-friction exponent, s/m, ≥ 0
  bool spin{true};  ///< include the lateral force from spin (Polach 2000 formula)
};

struct FastsimParameters {
  int nx{20}, ny{20};  ///< elements along x per strip and number of strips, ≥ 2
};

struct CreepInput {
  double a{0.0}, b{0.0};                  ///< semi-axes (a along the rolling direction), m, > 0
  double N{0.0};                          ///< normal load, N, ≥ 0
  double G{0.0};                          ///< combined shear modulus, Pa, > 0
  double nu{0.28};                        ///< combined Poisson ratio
  double mu{0.3};                         ///< friction coefficient (static μ0 for Polach), ≥ 0
  double xi_x{0.0}, xi_y{0.0}, phi{0.0};  ///< creepages (phi in 1/m)
  double speed{1.0};                      ///< rolling speed V, m/s (Polach's slip velocity w = s V)
};

struct CreepForce {
  double fx{0.0}, fy{0.0};  ///< on the wheel, in C, N
  double mz{0.0};           ///< spin moment about Cz, N m
};

CreepForce CalcKalkerLinear(const CreepInput& in);
/// Kalker linear scaled by ε = F′/F_R, F′ = μN[r − r²/3 + r³/27] for r = F_R/(μN) ≤ 3, else μN.
CreepForce CalcShenHedrickElkins(const CreepInput& in);
/// <pre>
///   F = (2Qμ/π)[k_A ε/(1 + (k_A ε)²) + arctan(k_S ε)],  ε = (2/3) C π a² b s/(Qμ),
///   C = (3/8)(G/a)√((C11 ξx/s)² + (C22 ξy/s)²),  μ = μ0[(1 − A)e^{−B s V} + A]
/// </pre>
/// [Polach 1999; Polach 2005]; spin part in the form usually quoted for [Polach 1999], not checked
/// against the paper;
/// Mz = 0 (Polach gives none).
CreepForce CalcPolach(const CreepInput& in, const PolachParameters& p);
/// Kalker's simplified theory on an nx × ny grid with the flexibilities
/// L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G), L3 = π a √(a/b)/(4 C23 G) and the parabolic pressure.
/// [Kalker, VSD 11, 1982]
CreepForce CalcFastsim(const CreepInput& in, const FastsimParameters& p);

namespace internal {

/* FASTSIM's flexibilities L1, L2, L3 (m/Pa) for the ellipse a, b with Kalker's coefficients. */
struct FastsimFlexibility {
  double L1{0.0}, L2{0.0}, L3{0.0};
};
FastsimFlexibility CalcFastsimFlexibility(double a, double b, double G, double nu);

/* FASTSIM along one strip at lateral position y (m) from its leading edge x = half_length to the
   trailing edge in `cells` cells, strip width dy (m): the rigid slip integrated exactly between
   cell centres, the traction bounded by μ·pressure(x) (Pa). Adds the strip's forces and moment
   (about the origin of x, y) to *f. Shared by the elliptic and the Kik–Piotrowski patch. */
template <class Pressure>
void AddFastsimStrip(double y, double half_length, int cells, double dy, const FastsimFlexibility& flex,
                     const CreepInput& in, const Pressure& pressure, CreepForce* f) {
  const double dx = 2.0 * half_length / cells;
  double px = 0.0, py = 0.0, x_prev = half_length;
  for (int i = 0; i < cells; ++i) {
    const double x = half_length - (i + 0.5) * dx, step = x_prev - x;
    px -= (in.xi_x / flex.L1 - in.phi * y / flex.L3) * step;
    py -= (in.xi_y / flex.L2) * step + (in.phi / flex.L3) * 0.5 * (x_prev * x_prev - x * x);
    x_prev = x;
    const double pmax = in.mu * pressure(x), pt = std::hypot(px, py);
    if (pt > pmax) {
      const double sc = pt > 0.0 ? pmax / pt : 0.0;
      px *= sc;
      py *= sc;
    }
    const double dA = dx * dy;
    f->fx += px * dA;
    f->fy += py * dA;
    f->mz += (x * py - y * px) * dA;
  }
}

}  // namespace internal

CreepForce CalcCreepForce(CreepModel model, const CreepInput& in, const PolachParameters& polach,
                          const FastsimParameters& fastsim);

/// "kalker_linear", "shen_hedrick_elkins", "polach", "fastsim".
const char* ToString(CreepModel model);

}  // namespace ferro::contact
