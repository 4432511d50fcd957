#pragma once
/// @file What the vehicle code and the track code exchange (paper §8), as flat arrays of
/// doubles so that the in-process and the memory-mapped deployments carry exactly the same
/// numbers (docs/cosim.md §2).
///
/// Per wheel w (wheelset k = w / 2, side = w % 2 with 0 = left, 1 = right):
///   station  s_w                        (1)   track arc length of the wheelset centre, m
///   rail     RailKinematics at s_w      (13)  deviation of the rail cross-section from its
///                                              nominal place, in the track frame T at s_w
///   load     RailLoad                   (1 + 7·3) the wheel's contact forces on the rail
///
/// Rail deviation: translation d of the rail's beam axis and small rotation θ of the cross-
/// section (θy = −∂w/∂s and θz = ∂v/∂s are the slopes), with their rates; the vehicle code
/// evaluates the rail near the station by d(s, t) = d + ḋ (t − t_n) + (s − s_w)(0, θz, −θy),
/// θ(t) = θ + θ̇ (t − t_n).

#include <array>

#include "common/eigen_types.h"

namespace ferro::cosim {

inline constexpr int kMaxWheelsets = 8;
inline constexpr int kMaxWheels = 2 * kMaxWheelsets;
inline constexpr int kMaxContactsPerRailLoad = 3;

/// The rail under one wheel.
struct RailKinematics {
  double s{0.0};                   ///< arc length of the sample, m
  Vec3 d_T{Vec3::Zero()};          ///< beam-axis translation, m
  Vec3 theta_T{Vec3::Zero()};      ///< cross-section rotation, rad
  Vec3 d_dot_T{Vec3::Zero()};      ///< m/s
  Vec3 theta_dot_T{Vec3::Zero()};  ///< rad/s

  static constexpr int kSize = 13;
  void Pack(double* out) const;
  void Unpack(const double* in);
};

/// The track's loads at the sleeper nearest to one wheel (the rail-seat loads a track engineer
/// sizes fastenings, pads and sleepers with), in the track frame T at that sleeper, N. Filled by
/// the FE track at the end of each step (FlexibleTrack::CalcSleeperLoads); zero on rigid track.
struct SleeperLoad {
  double s{0.0};             ///< the sleeper's arc length along the track, m
  double pad_lateral{0.0};   ///< the pad's force on the rail along Ty (+ left), N
  double pad_vertical{0.0};  ///< along Tz, N (> 0 pushing the rail up: the rail-seat load)
  double foundation{0.0};    ///< the ground's force on the whole sleeper along Tz, N (> 0 up)

  static constexpr int kSize = 4;
};

/// One contact's force on the rail, applied at arc length s on the rail's beam axis: the force
/// and the moment (of the force at the contact point and the spin moment) about the beam axis,
/// both in the track frame at s.
struct RailContactLoad {
  double s{0.0};
  Vec3 f_T{Vec3::Zero()};
  Vec3 m_T{Vec3::Zero()};

  static constexpr int kSize = 7;  ///< packed as [s, f_T (3), m_T (3)] inside RailLoad.
};

/// Every contact of one wheel on its rail.
struct RailLoad {
  int count{0};
  std::array<RailContactLoad, kMaxContactsPerRailLoad> contacts{};

  static constexpr int kSize = 1 + RailContactLoad::kSize * kMaxContactsPerRailLoad;  ///< [count, contacts...]
  void Pack(double* out) const;
  void Unpack(const double* in);
};

/// One wheel's load as a resultant at its force-weighted contact position: [force; moment about
/// the rail axis there] in T (6), and that position (`s_mean`; the station if there is no load).
Vec6 RailLoadResultant(const RailLoad& load, double station, double* s_mean);

/// The whole exchange of one call, for n_wheels wheels (fixed-size storage: no allocation).
struct ExchangeBuffers {
  int n_wheels{0};
  std::array<double, kMaxWheels> stations{};
  std::array<RailKinematics, kMaxWheels> rail{};
  std::array<RailLoad, kMaxWheels> loads{};
  /// Track → vehicle with CalcLoads: also return each wheel's load Jacobian, and the factor
  /// γ/(βΔt) that turns a rail displacement correction into its velocity correction.
  std::array<bool, kMaxWheels> want_jacobian{};
  double velocity_factor{0.0};
  /// Vehicle → track: J = ∂(load resultant)/∂(rail d, θ) per wheel (6 × 6, row-major), the
  /// velocity changes included through velocity_factor (docs/cosim.md §2).
  std::array<std::array<double, 36>, kMaxWheels> jacobian{};
  /// Track → vehicle with SetInitialRail and EndStep: the loads at the sleeper nearest to each
  /// wheel (outputs only).
  std::array<SleeperLoad, kMaxWheels> sleepers{};
};

/// The vehicle code as the track code sees it (paper §8). The track code drives: per track step
/// it calls BeginStep once (the vehicle has reached t_{n+1}; it returns the wheel stations),
/// CalcLoads once per predictor–corrector iteration (rail kinematics in, contact forces out) and
/// EndStep with the converged rail kinematics. Implemented in process by VehicleSide and across
/// processes by the memory-mapped proxy, with identical arithmetic.
class VehicleEndpoint {
 public:
  virtual ~VehicleEndpoint() = default;
  /// Before the run: the stations and the static wheel loads of the vehicle at t = 0.
  virtual void InitialLoads(ExchangeBuffers* x) = 0;
  /// Before the run: the rail under the static loads (the vehicle settles onto it).
  virtual void SetInitialRail(const ExchangeBuffers& x) = 0;
  virtual void BeginStep(double t, ExchangeBuffers* x) = 0;
  virtual void CalcLoads(ExchangeBuffers* x) = 0;  ///< reads x->rail, writes x->loads
  virtual void EndStep(const ExchangeBuffers& x) = 0;
};

}  // namespace ferro::cosim
