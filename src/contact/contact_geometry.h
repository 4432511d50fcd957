#pragma once
/// @file Online wheel–rail contact search for a wheelset in any pose on two rails in any pose
/// (after [Pombo, Ambrósio & Silva 2007], docs/references.md).
///
/// Surfaces (frames of docs/style.md §3; σ = +1 left, −1 right; profile frame P of profile.h):
/// <pre>
///   wheel  p_S(s_w, θ) = [ρ sin θ, σ (b + y_w(s_w)), −ρ cos θ],  ρ = r0 − z_w(s_w)
///          (b: axle centre to tape circle = back_to_back/2 − y_P of the flange back)
///   rail   p_R(s_r, u) = [u, σ y_r(s_r), z_r(s_r)]   (prismatic along Rx at this cross-section)
/// </pre>
/// Pombo's four conditions t_rᵀn_w = 0, b_rᵀn_w = 0, t_rᵀd = 0, b_rᵀd = 0 (d = p_w − p_r) in the
/// unknowns (s_w, θ, s_r, u): because the rail is prismatic, t_r = Rx, so u = d·Rx is explicit and
/// t_rᵀn_w = 0 gives θ(s_w) in closed form (A sin θ + B cos θ = C, the root nearest the bottom).
/// The remaining two, b_rᵀn_w = 0 and b_rᵀd = 0, are solved by Newton–Raphson in (s_w, s_r),
/// started from the previous step's solution (warm start) or from a scan of the vertical gap
/// along the wheel profile, which also finds every local minimum: tread and flange contacts
/// (two-point contact), each reported separately.
///
/// Results: gap φ = dᵀn_r (> 0 separated, < 0 penetration δ = −φ), contact angle γ (angle of the
/// normal from Tz, positive when the normal tilts towards the track centre, flange ≈ 70°),
/// rolling radius ρ, principal curvatures (wheel: profile κ_wy and κ_wx = cos γ_w/ρ; rail: profile
/// κ_ry and κ_rx = 0), contact frame C (Cz = rail normal into the wheel, Cx = Rx).
/// Failure: a Newton solve that does not converge is dropped (counted in `failed`); no contact
/// candidate at all (wheel off the rail) gives count = 0.

#include <array>

#include <Eigen/Geometry>

#include "common/diagnostics.h"
#include "common/error.h"
#include "common/eigen_types.h"
#include "contact/profile.h"

namespace ferro::contact {

enum class Side { kLeft = 0, kRight = 1 };
inline double SideSign(Side side) { return side == Side::kLeft ? 1.0 : -1.0; }
inline const char* ToString(Side side) { return side == Side::kLeft ? "left" : "right"; }

/// Most contacts reported per wheel.
inline constexpr int kMaxContactsPerWheel = 3;

/// Input of the wheelset–track geometry (all SI).
struct WheelsetTrackSetup {
  std::array<ProfilePoints, 2> wheel{};              ///< [left, right], frame P
  std::array<ProfilePoints, 2> rail{};               ///< [left, right], frame P, as laid unless `rail_inclination`
  std::array<double, 2> nominal_radius{0.46, 0.46};  ///< r0 at the tape circle, m, > 0
  /// Lateral coordinate of the flange back in the wheel's frame P, m (< 0; EN 13715 wheels such
  /// as S1002: −0.070, the tape circle 70 mm from the flange back). NaN: the profile's smallest y.
  std::array<double, 2> flange_back{-0.070, -0.070};
  double back_to_back{1.360};  ///< flange-back distance, m, > 0
  double gauge{1.435};         ///< gauge between gauge points, m, > 0
  double gauge_depth{0.014};   ///< gauge point below the top of rail, m, > 0
  /// Rotation applied to the rail profiles (rad, > 0 tilts the head towards the track centre;
  /// atan(1/40) for 1:40); 0 if the profile files are already inclined.
  double rail_inclination{0.0};
  ProfileOptions wheel_options{}, rail_options{};
};

/// Wheelset pose relative to the track frame T, and the pose helper.
struct WheelsetPose {
  double y{0.0};      ///< lateral displacement of the axle centre, m
  double z{0.0};      ///< vertical displacement from the nominal height (mean r0), m
  double roll{0.0};   ///< rad, about Tx
  double yaw{0.0};    ///< rad, about Tz
  double pitch{0.0};  ///< rad, about Sy (no effect on a surface of revolution)
};

/// How the non-Hertzian patch's gap was sampled around a contact point (kik_piotrowski.h): the
/// samples below and above it along the wheel profile and the coarsening of their step (×4 each).
struct GapSampling {
  int low{-1}, high{-1}, coarsening{0};  ///< −1: not sampled yet
  bool sampled() const { return low >= 0 && high >= 0; }
};

/// A contact point between one wheel and its rail.
struct ContactPoint {
  double s_w{0.0}, s_r{0.0};         ///< profile parameters (chord length), m
  double y_wheel{0.0}, y_rail{0.0};  ///< lateral coordinate of the point in the wheel / rail frame P, m
  double theta{0.0};                 ///< wheel angle of the point (> 0 ahead of the axle), rad
  Vec3 p_TCw{Vec3::Zero()};          ///< wheel surface point, in T, m
  Vec3 p_TCr{Vec3::Zero()};          ///< rail surface point, in T, m
  Mat3 R_TC{Mat3::Identity()};       ///< contact frame C in T (columns Cx, Cy, Cz)
  double gap{0.0};                   ///< φ, > 0 separated, m
  /// The part of this point's depth it shares with another contact in one interpenetration,
  /// along Cz, m (0 when the ridge between them is above zero): the penetration is
  /// −φ − ridge_depth, the shared depth split by prominence, so the normal force stays continuous
  /// when a second minimum is born inside the first one's region or the two swap (contact.md §2).
  double ridge_depth{0.0};
  /// Half-width of the interpenetration zone around this point along the wheel profile (chord
  /// length), m, from the scan's vertical gaps (their zero crossings, linearly interpolated; two
  /// contacts in one valley share it); 0 when the point does not penetrate or the zone reaches
  /// the end of the wheel profile. The normal law uses it where the local curvatures are not
  /// Hertzian (hertz.h, EffectiveLateralCurvature).
  double zone_half_width{0.0};
  /// The scan step there, m: the zone's edges are known to within it (hertz.h adds a quarter of
  /// it to u0, so that a zone the scan hardly resolves can only make the contact softer).
  double zone_resolution{0.0};
  /// How the non-Hertzian patch's gap was sampled here: not yet until a patch is first
  /// evaluated after the search, which records it. Kept, the later evaluations of one coupled
  /// step sample the same range (a smooth function of the rail).
  GapSampling gap_sampling{};
  double contact_angle{0.0};                                          ///< γ, rad
  double rolling_radius{0.0};                                         ///< ρ, m
  double kappa_wx{0.0}, kappa_wy{0.0}, kappa_rx{0.0}, kappa_ry{0.0};  ///< convex positive, 1/m
  int iterations{0};
};

struct WheelContacts {
  int count{0};   ///< contacts found, sorted by gap (the first is the closest)
  int failed{0};  ///< Newton solves that did not converge
  std::array<ContactPoint, kMaxContactsPerWheel> points{};
};

/// Scratch and warm-start memory of the contact search, one per wheelset (docs/style.md §1 Workspace).
struct ContactSearchWorkspace {
  struct Previous {
    int count{0};
    std::array<double, kMaxContactsPerWheel> s_w{}, s_r{};
  };
  std::array<Previous, 2> previous{};
  /// The last scan's vertical gaps per scan node (the ridges between contacts read them back).
  static constexpr int kMaxScanNodes = 512;
  std::array<double, kMaxScanNodes> scan_gap{};
  bool warm_start{true};  ///< use the previous solutions as Newton start values
  /// SolveRigidContact: wheel heights of the last solution (warm start of the next position).
  std::array<double, 2> rigid_heights{};
  bool has_rigid_heights{false};
};

/// The immutable wheelset–track geometry (Model): interpolated profiles and nominal placement.
class WheelsetTrackGeometry {
 public:
  /// Builds the geometry. Reports to `diagnostics` (and returns false in ok) profiles that cannot
  /// be interpolated, and a gauge / back-to-back pair that cannot seat the wheelset (flanges
  /// overlapping the rail heads, or wheels off the rails).
  static WheelsetTrackGeometry Build(const WheelsetTrackSetup& setup, Diagnostics* diagnostics);

  const Profile& wheel(Side s) const { return wheel_[static_cast<int>(s)]; }
  const Profile& rail(Side s) const { return rail_[static_cast<int>(s)]; }
  double nominal_radius(Side s) const { return r0_[static_cast<int>(s)]; }
  /// Axle centre to tape circle, m.
  double tape_offset(Side s) const { return b_[static_cast<int>(s)]; }
  /// Nominal pose of the rail frame R in T (origin at the profile origin, top of rail at z = 0).
  const Eigen::Isometry3d& X_TR(Side s) const { return X_TR_[static_cast<int>(s)]; }
  /// Lateral coordinate (frame P) of the rail's gauge point.
  double gauge_point_y(Side s) const { return gauge_y_[static_cast<int>(s)]; }
  const WheelsetTrackSetup& setup() const { return setup_; }
  bool ok() const { return ok_; }

  /// X_TS of a pose (yaw, then roll, then pitch; height mean r0 + z).
  Eigen::Isometry3d PoseToTransform(const WheelsetPose& pose) const;

  /// Newton search of every contact of one wheel. `X_TS`: wheelset; `X_TR`: that side's rail.
  void CalcWheelContacts(Side side, const Eigen::Isometry3d& X_TS, const Eigen::Isometry3d& X_TR,
                         ContactSearchWorkspace* ws, WheelContacts* out) const;

  /// Independent check: brute-force minimum signed distance on the sampled surfaces (grids and
  /// golden-section refinement, no derivatives, no tangency conditions). Slow (tens of ms).
  void CalcWheelContactsBruteForce(Side side, const Eigen::Isometry3d& X_TS, const Eigen::Isometry3d& X_TR,
                                   WheelContacts* out) const;

  /// The rail's highest point under a canonical rail y (envelope table), for the scan.
  double RailEnvelope(Side side, double y_rail, double* s_r) const;

 private:
  WheelsetTrackSetup setup_{};
  std::array<Profile, 2> wheel_{}, rail_{};
  std::array<double, 2> r0_{}, b_{}, gauge_y_{}, scan_step_{};
  std::array<Eigen::Isometry3d, 2> X_TR_{};
  struct ScanNode {
    double s, y, z, dy, dz;
  };
  std::array<std::vector<ScanNode>, 2> scan_{};
  struct Envelope {
    double y0{0.0}, dy{1e-4};
    std::vector<double> z{}, s{};
  };
  std::array<Envelope, 2> envelope_{};
  bool ok_{false};
};

/// No contact candidate at all on a wheel (the wheel is off its rail): a consequence of the input
/// (a lateral displacement beyond what the profiles allow), reported as such by the CLI.
class NoContactError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

/// How SolveRigidContact seats the wheels on their rails.
enum class RigidSeat {
  /// One rigid wheelset: height and roll such that both wheels touch. The roll φ ≈ Δr/(2b) swings
  /// the wheels' lowest points sideways by r0·φ, so at the contact points the wheels are displaced
  /// by y + r0·φ, not by y (the static pose, e.g. a curving offset).
  kWheelset,
  /// Zero roll, each wheel lowered onto its rail on its own: the wheel profiles translated
  /// laterally over the rails by y. This is the Δr function of EN 15302 (its published Δr functions
  /// are reproduced this way, not with the roll) and of the kinematic oscillation, whose
  /// no-lateral-slip condition moves the wheelset at the contact points (ẏ + r0·φ̇ = Vψ), so Δr
  /// must be a function of the displacement there. The returned pose has roll 0 and the mean height.
  kLevelWheels,
};

/// Rigid contact (zero penetration): the vertical displacement z and roll of the wheelset at
/// lateral displacement y and yaw such that the closest contact of each wheel has zero gap
/// (`seat` = kLevelWheels: each wheel's own height at zero roll, see RigidSeat).
/// @throws NoContactError if a wheel is off its rail; NumericalError if no seat is found.
WheelsetPose SolveRigidContact(const WheelsetTrackGeometry& g, double y, double yaw, ContactSearchWorkspace* ws,
                               std::array<WheelContacts, 2>* contacts, RigidSeat seat = RigidSeat::kWheelset);

}  // namespace ferro::contact
