#pragma once
/// @file One wheel's complete contact evaluation: detection (contact_geometry.h), Hertz normal
/// force with hysteresis damping (hertz.h), creepages and creep forces (creep.h); and the
/// quasi-static wheelset solutions used by `ferro contact` and `ferro conicity`.
///
/// Per contact: δ = −φ; δ̇ = −(v_Cw − v_Cr)·Cz; N from the law of NormalForceParameters with
/// K_H of the Hertz ellipse of the local curvatures; semi-axes from N; creepages from the
/// relative velocity of the material points (creep.h); force on the wheel
/// f_T = R_TC [Fx, Fy, N] and moment R_TC [0, 0, Mz] at the contact point. The rail gets the
/// opposite (Newton's third law).

#include <array>

#include "contact/contact_geometry.h"
#include "contact/creep.h"
#include "contact/hertz.h"
#include "contact/kik_piotrowski.h"

namespace ferro::contact {

/// The normal contact law: Hertz's ellipse of the local curvatures (hertz.h), or the
/// non-elliptic Kik–Piotrowski patch of the profiles' interpenetration (kik_piotrowski.h), whose
/// force acts at its pressure centre.
enum class NormalModel { kHertz, kKikPiotrowski };
/// "hertz", "kik_piotrowski".
const char* ToString(NormalModel model);

/// Everything of the contact model that is not geometry.
struct ContactModelParameters {
  ElasticMaterial wheel_material{};
  ElasticMaterial rail_material{};
  NormalForceParameters normal{};
  NormalModel normal_model{NormalModel::kHertz};
  KikPiotrowskiParameters kik_piotrowski{};
  CreepModel creep_model{CreepModel::kFastsim};
  double friction{0.3};  ///< μ (μ0 for Polach), ≥ 0
  PolachParameters polach{};
  FastsimParameters fastsim{};
  double min_speed{0.01};  ///< floor on the rolling speed V for the creepages, m/s, > 0
};

/// Wheelset state: pose, velocity of the axle centre and angular velocity of S (in T), and the
/// spin rate Ω about Sy (rolling forward at V: Ω ≈ V/r0).
struct WheelsetState {
  Eigen::Isometry3d X_TS{Eigen::Isometry3d::Identity()};
  Vec3 v_TS{Vec3::Zero()};
  Vec3 w_TS{Vec3::Zero()};
  double spin_rate{0.0};
};

/// A rail's state (flexible-rail displacement and velocity at the cross-section).
struct RailState {
  Eigen::Isometry3d X_TR{Eigen::Isometry3d::Identity()};
  Vec3 v_TR{Vec3::Zero()};
  Vec3 w_TR{Vec3::Zero()};
};

struct ContactForces {
  ContactPoint point{};
  double penetration{0.0};       ///< δ, m
  double penetration_rate{0.0};  ///< δ̇, m/s
  double a{0.0}, b{0.0};         ///< semi-axes (rolling, lateral), m (Kik–Piotrowski: the equivalent ellipse)
  double area{0.0};              ///< patch area, m²
  double max_pressure{0.0};      ///< peak normal pressure, Pa
  /// Lateral position of the load resultant along Cy of the search's (deepest) point, m: 0 for
  /// Hertz; for Kik–Piotrowski `point` has been moved there.
  double pressure_centre{0.0};
  double normal_force{0.0};  ///< N, ≥ 0
  double xi_x{0.0}, xi_y{0.0}, phi{0.0};
  CreepForce creep{};      ///< in C, on the wheel
  Vec3 f_T{Vec3::Zero()};  ///< force on the wheel at the contact point, in T, N
  Vec3 t_T{Vec3::Zero()};  ///< spin moment on the wheel, in T, N m
  bool hertz_clamped{false};
};

struct WheelForces {
  int count{0};  ///< contacts with δ > 0
  std::array<ContactForces, kMaxContactsPerWheel> contacts{};
  WheelContacts geometry{};  ///< every candidate of the search, penetrating or not
  Vec3 f_T{Vec3::Zero()};    ///< sum on the wheel, N
};

/// Memory of impact velocities δ̇⁻ (one per wheel and contact slot).
struct ContactMemory {
  std::array<std::array<double, kMaxContactsPerWheel>, 2> impact_velocity{};
  std::array<std::array<double, kMaxContactsPerWheel>, 2> previous_s_w{};
  std::array<int, 2> previous_count{};
};

/// The complete evaluation for one wheel (no heap allocation).
void CalcWheelForces(const WheelsetTrackGeometry& g, const ContactModelParameters& p, Side side,
                     const WheelsetState& wheelset, const RailState& rail, ContactSearchWorkspace* ws,
                     ContactMemory* memory, WheelForces* out);

/// Quasi-static solution with a vertical load per wheel: the vertical displacement and roll
/// such that the vertical force of each wheel equals `wheel_load` (N, > 0), at lateral y and
/// yaw, rolling at `speed` (m/s). Starts from the rigid contact. @throws NumericalError if it
/// does not converge.
/// The forces of the contacts already in out->geometry (found by an earlier search): the normal,
/// creep and spin forces for the given states, without a new contact search. Used by the
/// track's predictor–corrector iterations, whose small rail corrections must not make the
/// search jump between contact candidates (docs/cosim.md §2).
void CalcForcesAtContacts(const WheelsetTrackGeometry& g, const ContactModelParameters& p, Side side,
                          const WheelsetState& wheelset, const RailState& rail, ContactMemory* memory,
                          WheelForces* out);

/// Moves the rail points of `contacts` with the rail from pose X_TR_from to X_TR_to (a small
/// motion) and updates their gaps to first order along the contact normal.
void MoveContactsWithRail(const Eigen::Isometry3d& X_TR_from, const Eigen::Isometry3d& X_TR_to,
                          WheelContacts* contacts);

WheelsetPose SolveLoadedContact(const WheelsetTrackGeometry& g, const ContactModelParameters& p, double y, double yaw,
                                double wheel_load, double speed, ContactSearchWorkspace* ws,
                                std::array<WheelForces, 2>* forces);

/// The wheelset state of a pose rolling forward at `speed` (Ω = speed / mean r0).
WheelsetState RollingState(const WheelsetTrackGeometry& g, const WheelsetPose& pose, double speed);

/// Rolling-radius difference Δr(y) = r_left − r_right of the closest contacts at zero yaw and
/// zero penetration, for each y of `ys` (m), the wheels seated as `seat` says: kLevelWheels for
/// EN 15302's Δr function and the equivalent conicity, kWheelset for the static pose of the rolled
/// wheelset (RigidSeat). @throws NumericalError where no seat is found.
std::vector<double> CalcRollingRadiusDifference(const WheelsetTrackGeometry& g, const std::vector<double>& ys,
                                                RigidSeat seat);

/// Methods for the equivalent conicity tan γe of a Δr function at an amplitude ŷ.
enum class ConicityMethod {
  /// EN 15302's reference procedure (its Annex B): integration of the nonlinear kinematic equation
  /// y'' = −Δr(y)/(2 e0 r0) between the turning points y1, y1 + 2ŷ (∫ Δr dy = 0 between them),
  /// and the cone of the same wavelength (Klingel). The method of the standard's Annex E results.
  kNonlinearIntegration,
  /// First harmonic of Δr(y0 + ŷ sin t), y0 making its mean zero: tan γe = b1/(2ŷ).
  kHarmonicLinearisation,
  /// Least-squares line through Δr over [c − ŷ, c + ŷ] (c the centre of the reference procedure's
  /// oscillation): tan γe = slope/2 (EN 15302 Annex C, informative).
  kLinearRegression,
};
const char* ToString(ConicityMethod method);

/// Equivalent conicity of Δr(y) (`ys` uniform and increasing, m; `dr` its values, m, linear in
/// between) for each amplitude (m) by `method`. `centres` (optional) receives the centre of each
/// oscillation (m). NaN where the oscillation leaves `ys` or does not exist; 0 where Δr ≡ 0 over it.
std::vector<double> CalcEquivalentConicity(const std::vector<double>& ys, const std::vector<double>& dr,
                                           const std::vector<double>& amplitudes, ConicityMethod method,
                                           std::vector<double>* centres);

}  // namespace ferro::contact
