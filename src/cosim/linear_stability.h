#pragma once
/// @file Independent linear references for the hunting of a wheelset and a bogie, against which
/// the co-simulated runs are checked: Klingel's kinematic wavelength, the linear free wheelset with Kalker's creep forces,
/// a wheelset with primary lateral/yaw stiffness to a frame moving at V, and a 2-axle bogie on a
/// fixed carbody. They check the nonlinear co-simulation, so they take the creep coefficients
/// f11, f22 as inputs and use nothing of contact/ (depend only on common/ and Eigen).
///
/// Wheelset i, lateral displacement y and yaw ψ (track frame T, y left, ψ about Tz), conicity
/// λ_e, rolling radius r0, half the distance between the contact points b, speed V; Kalker's
/// linear creep coefficients per wheel f11 = G a b C11, f22 = G a b C22 (N); spin and
/// gravitational stiffness neglected [Wickens 1965; Iwnicki (ed.), Handbook of Railway Vehicle
/// Dynamics, 2006, ch. "Stability"; Knothe & Stichel, Rail Vehicle Dynamics, 2017, ch. 6]:
/// <pre>
///   m ÿ + 2 f22 (ẏ/V − ψ)                 + k_y (y − y_G)   + c_y (ẏ − ẏ_G)   = 0
///   I ψ̈ + 2 f11 b (b ψ̇/V + λ_e y / r0)    + k_ψ (ψ − ψ_G)   + c_ψ (ψ̇ − ψ̇_G)   = 0
/// </pre>
/// y_G = y_f + x_i ψ_f is the frame's lateral displacement over the wheelset (x_i = ±a, the
/// semi-wheelbase; zero for a frame moving straight at V). Written as M q̈ + (C0 + C1/V) q̇ + K q
/// = 0 and solved as the eigenproblem of the first-order state matrix (Eigen::EigenSolver).
///
/// Limits and checks: at V → 0 the hunting frequency of the free wheelset tends to Klingel's
/// ω = V √(λ_e/(r0 b)) (λ_w = 2π √(r0 b/λ_e)) and its real part grows as V³ (the free wheelset is
/// unstable at every speed); the constrained wheelset (k_y, k_ψ > 0, no dampers) has the
/// Routh–Hurwitz critical speed of ConstrainedWheelsetCriticalSpeedClosedForm.

#include <complex>
#include <string>
#include <vector>

#include "common/eigen_types.h"

namespace ferro::cosim {

/// Klingel's kinematic wavelength λ_w = 2π √(r0 b / λ_e), m.
/// @param r0 rolling radius, m, > 0. @param b half the distance between the contact points, m, > 0.
/// @param conicity (equivalent) conicity λ_e, −, > 0.
/// @throws ferro::Error if an argument is not > 0.
double KlingelWavelength(double r0, double b, double conicity);

/// One wheelset and its contact (the data of the linear model).
struct WheelsetParameters {
  double mass{1813.0};                 ///< m, kg, > 0 (Manchester vehicle 1 [Iwnicki 1998], docs/vehicles.md §2).
  double yaw_inertia{1120.0};          ///< I about the vertical axis, kg m², > 0.
  double rolling_radius{0.46};         ///< r0, m, > 0.
  double contact_half_distance{0.75};  ///< b, m, > 0.
  double conicity{0.2};                ///< λ_e, −, > 0.
  double f11{0.0};                     ///< Longitudinal creep coefficient per wheel G a b C11, N, > 0.
  double f22{0.0};                     ///< Lateral creep coefficient per wheel G a b C22, N, > 0.
};

/// Primary suspension of one wheelset, both axleboxes together.
struct PrimarySuspension {
  double k_y{0.0};    ///< Lateral stiffness, N/m, ≥ 0 (2 × per-axlebox k_y).
  double k_psi{0.0};  ///< Yaw stiffness, N m/rad, ≥ 0 (2 k_x d², d the lateral semi-spacing).
  double c_y{0.0};    ///< Lateral damping, N s/m, ≥ 0.
  double c_psi{0.0};  ///< Yaw damping, N m s/rad, ≥ 0.
};

/// A 2-axle bogie: two equal wheelsets at x = ±semi_wheelbase, frame, secondary to a fixed carbody.
struct BogieParameters {
  WheelsetParameters wheelset{};
  PrimarySuspension primary{};       ///< Per wheelset.
  double semi_wheelbase{1.28};       ///< a, m, > 0.
  double frame_mass{2615.0};         ///< kg, > 0.
  double frame_yaw_inertia{3067.0};  ///< kg m², > 0.
  double secondary_k_y{0.0};         ///< Lateral stiffness frame–carbody, N/m, ≥ 0 (both sides).
  double secondary_k_psi{0.0};       ///< Yaw stiffness frame–carbody, N m/rad, ≥ 0.
  double secondary_c_y{0.0};         ///< Lateral damping, N s/m, ≥ 0.
  double secondary_c_psi{0.0};       ///< Yaw damping (anti-yaw dampers), N m s/rad, ≥ 0.
};

/// M q̈ + (C0 + C1/V) q̇ + K q = 0: the creep damping is C1/V, the creep coupling is in K.
struct LinearSystem {
  MatX M{}, C0{}, C1{}, K{};        ///< (n × n)
  std::vector<std::string> dofs{};  ///< DOF names, e.g. "ws1.y", "ws1.psi", "frame.y" (dim n)
};

/// The free wheelset (q = [y, ψ]).
/// @throws ferro::Error if a parameter is out of range (the message names it).
LinearSystem FreeWheelsetSystem(const WheelsetParameters& w);
/// A wheelset tied by its primary suspension to a frame moving straight at V (q = [y, ψ]).
/// @throws ferro::Error if a parameter is out of range.
LinearSystem ConstrainedWheelsetSystem(const WheelsetParameters& w, const PrimarySuspension& p);
/// The 2-axle bogie (q = [y1, ψ1, y2, ψ2, y_f, ψ_f], wheelset 1 leading at x = +a).
/// @throws ferro::Error if a parameter is out of range.
LinearSystem BogieSystem(const BogieParameters& b);

/// One eigenvalue s of the state matrix at speed V and what it means.
struct LinearMode {
  std::complex<double> eigenvalue{};  ///< s, 1/s
  double frequency{0.0};              ///< |Im s| / 2π, Hz
  double wavelength{0.0};             ///< V / frequency, m (∞ for a real eigenvalue)
  double decay_rate{0.0};             ///< σ = −Re s, 1/s (> 0 decays; same sign as in hunting_analysis.h)
  double damping_ratio{0.0};          ///< ζ = −Re s / |s|
};

/// Every eigenvalue at speed V > 0 with Im s ≥ 0 (one per conjugate pair), least damped first.
/// @throws ferro::Error if V is not > 0, or the eigenvalue solver fails.
std::vector<LinearMode> CalcLinearModes(const LinearSystem& system, double speed);

/// The hunting mode at V: the least-damped eigenvalue with Im s > 0.
/// @throws ferro::Error as CalcLinearModes, or if no eigenvalue is oscillatory.
LinearMode CalcHuntingMode(const LinearSystem& system, double speed);

struct CriticalSpeedResult {
  bool found{false};       ///< A crossing of max Re s = 0 was found in [v_min, v_max].
  double speed{0.0};       ///< V_c, m/s (v_min if unstable already there, v_max if stable to the end).
  double frequency{0.0};   ///< Of the least-damped mode at V_c, Hz.
  double wavelength{0.0};  ///< m.
  bool unstable_at_v_min{false};
};

/// Critical speed: the lowest V in [v_min, v_max] at which the largest real part of the
/// eigenvalues crosses zero, by a scan of n_scan speeds followed by bisection to tolerance tol.
/// @throws ferro::Error if 0 < v_min < v_max, tol > 0 and n_scan ≥ 2 do not hold.
CriticalSpeedResult CalcLinearCriticalSpeed(const LinearSystem& system, double v_min, double v_max, double tol = 1e-4,
                                            int n_scan = 200);

/// Coefficients a4 … a0 of the characteristic quartic of the constrained wheelset (dim 5, a[0] = a4):
/// (m s² + (c_y + 2f22/V) s + k_y)(I s² + (c_ψ + 2 f11 b²/V) s + k_ψ) + 4 f11 f22 b λ_e / r0.
Eigen::Matrix<double, 5, 1> ConstrainedWheelsetQuartic(const WheelsetParameters& w, const PrimarySuspension& p,
                                                       double speed);
/// Hurwitz determinant Δ3 = a3 a2 a1 − a4 a1² − a3² a0 of that quartic: with every a_i > 0 the
/// wheelset is stable iff Δ3 > 0.
double ConstrainedWheelsetHurwitz(const WheelsetParameters& w, const PrimarySuspension& p, double speed);
/// Δ3 = 0 solved for V (no dampers, c_y = c_ψ = 0): with α = 2(m f11 b² + I f22),
/// β = 2(f22 k_ψ + f11 b² k_y), B = 4 f11 f22 b², A0 = m k_ψ + I k_y, a0 = k_y k_ψ + 4 f11 f22 b λ_e/r0:
/// <pre>  V_c² = α β B / (m I β² + α² a0 − α β A0)  </pre>
/// Returns +∞ if the denominator is ≤ 0 (stable at every speed).
/// @throws ferro::Error if c_y or c_ψ is not 0, or k_y, k_ψ are not > 0.
double ConstrainedWheelsetCriticalSpeedClosedForm(const WheelsetParameters& w, const PrimarySuspension& p);

}  // namespace ferro::cosim
