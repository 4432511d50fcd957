#pragma once
/// @file The vehicle code's half of the coupling (paper §8; docs/cosim.md §1–2): the wheel–rail
/// contact of every wheelset evaluated online, at every right-hand side of the multibody
/// integrator, against rails whose place is the nominal geometry plus the irregularities plus the
/// track's deformation received from the track code; and the contact forces sent back to the
/// track code as loads on the rails.
///
/// Frames: W world; T(s) the track frame at the wheelset's arc length (cosim/track_reference.h);
/// S the wheelset body frame (cm at the axle centre, y along the axle, to the left); R the rail
/// profile frame of contact/contact_geometry.h. Wheel w = 2k + side (side 0 left, 1 right).

#include <array>
#include <string>
#include <vector>

#include "common/state_archive.h"
#include "contact/wheel_rail_contact.h"
#include "cosim/exchange.h"
#include "cosim/run_spec.h"
#include "cosim/track_reference.h"
#include "multibody/mbs_system.h"
#include "track/irregularities.h"

namespace ferro::cosim {

/// Per wheel, what a vehicle engineer reads (docs/cosim.md §4), at one instant.
struct WheelOutput {
  double Y{0.0};       ///< lateral force of the wheel on the rail, N, in T (+ left)
  double Q{0.0};       ///< vertical force of the wheel on the rail, N (+ down)
  double Y_Q{0.0};     ///< derailment quotient: Y towards the field side of that rail over Q
  double dQ_Q{0.0};    ///< wheel unloading (Q − Q0)/Q0
  double Tgamma{0.0};  ///< wear number Σ −(Fx ξx + Fy ξy) over the contacts, N
  int n_contacts{0};
  double contact_y{0.0};      ///< lateral position of the largest contact on the rail head (frame R), m
  double contact_angle{0.0};  ///< of the largest contact, rad
  double penetration{0.0};    ///< largest δ, m
  double hertz_energy{
      0.0};  ///< Σ (2/5) N δ: the elastic energy of the Hertz contacts (exact without normal damping), J
};

struct WheelsetOutput {
  double s{0.0};     ///< arc length of the axle centre, m
  double y{0.0};     ///< lateral displacement of the axle centre in T, m
  double z{0.0};     ///< vertical displacement of the axle centre from its nominal height r0, m
  double yaw{0.0};   ///< rad, in T
  double roll{0.0};  ///< rad, in T
};

/// A model used outside its validity (a law far beyond the range it holds for, such as Kalker's
/// linear creep law with no friction limit at creep forces of several μN): the run stops, as for a
/// NumericalError, but its motion from then on says nothing about the vehicle, so an analysis that
/// judges runs (a critical-speed search, a stability diagram) must not read the stop as a verdict.
class ModelValidityError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

/// A run with Kalker's linear creep law stops when a contact's creep force passes this multiple
/// of μN (an accepted state's): the law is then far outside its validity (docs/cosim.md §1).
inline constexpr double kKalkerLinearLimit = 3.0;

class VehicleSide final : public VehicleEndpoint {
 public:
  /// `wheelsets`: body indices, front to back; `static_wheel_loads`: Q0 per wheel (N), used for
  /// ΔQ/Q and as the track's initial loads. References are kept (they must outlive this).
  VehicleSide(const multibody::Model& model, std::vector<int> wheelsets, const contact::WheelsetTrackGeometry& geometry,
              const contact::ContactModelParameters& parameters, const TrackReference& reference,
              const track::IrregularityField& irregularities, std::vector<double> static_wheel_loads,
              DerailmentLimits limits = {});

  /// Rigid track: a rail mass under each wheel (RailBodySpec), with 4 auxiliary states per wheel
  /// w in the multibody state's `aux`: [y_r, z_r, ẏ_r, ż_r] at 4w (T, m and m/s). Call before
  /// the run; the rail bodies are off unless enabled here.
  void EnableRailBodies(const RailBodySpec& spec);
  int num_rail_body_states() const { return rail_body_.enabled ? 4 * num_wheels() : 0; }
  /// The rail bodies' static deflection under Q0 (z_r = −Q0/k_z), and the vehicle lowered onto
  /// them (the bodies jointed to each wheelset follow it; the rest by the mean): sets the
  /// initial state's `aux`.
  void SeatOnRailBodies();
  /// d/dt of the rail bodies' states at `state`, from the contact forces of the last
  /// AddContactForces at that state (Simulator::AuxiliaryRhsFn).
  void CalcRailBodyDerivatives(const multibody::State& state, double* aux_dot) const;

  int num_wheelsets() const { return static_cast<int>(wheelsets_.size()); }
  int num_wheels() const { return 2 * num_wheelsets(); }
  const std::vector<int>& wheelsets() const { return wheelsets_; }

  /// The multibody applied force: contact forces of every wheel at `state` against the rail
  /// extrapolated from the last EndStep (cosim/exchange.h). The contact search's warm start and
  /// impact velocities are those of the last CalcOutputs (an accepted state) once there is one,
  /// so that between two outputs the result depends on `state` alone. No heap allocation.
  /// @throws NumericalError on a derailment (naming the time, place and cause).
  void AddContactForces(const multibody::State& state, multibody::ExternalLoads* loads);

  /// The state the endpoint calls refer to (the multibody state at t_{n+1}); set by the driver.
  void SetCurrentState(const multibody::State* state) { current_ = state; }
  /// The vehicle's state at t = 0 (adjusted by SetInitialRail).
  multibody::State* mutable_initial_state() { return &initial_; }
  void SetInitialState(const multibody::State& state) { initial_ = state; }

  // VehicleEndpoint.
  void InitialLoads(ExchangeBuffers* x) override;
  void SetInitialRail(const ExchangeBuffers& x) override;
  void BeginStep(double t, ExchangeBuffers* x) override;
  void CalcLoads(ExchangeBuffers* x) override;
  void EndStep(const ExchangeBuffers& x) override;

  /// Outputs at `state` against the current rail (after EndStep at that time).
  void CalcOutputs(const multibody::State& state, std::array<WheelsetOutput, kMaxWheelsets>* wheelsets,
                   std::array<WheelOutput, kMaxWheels>* wheels);

  /// The rail under wheel w in the last EndStep (deformation only), for the outputs.
  const RailKinematics& rail(int w) const { return rail_[static_cast<size_t>(w)]; }
  /// The loads at the sleeper nearest to wheel w from the last EndStep (zero on rigid track).
  const SleeperLoad& sleeper_load(int w) const { return sleepers_[static_cast<size_t>(w)]; }
  double static_wheel_load(int w) const { return q0_[static_cast<size_t>(w)]; }
  double rail_time() const { return t_rail_; }

  /// What the coupling carries from step to step besides the multibody state (the rail of the
  /// last exchange, the contact searches' warm starts and memories, the rail bodies' loads) under
  /// `prefix` in `archive`, and back (a checkpoint, docs/cosim.md §5). RestoreState needs a
  /// VehicleSide built as the saved one was.
  void SaveState(const std::string& prefix, StateArchive* archive) const;
  void RestoreState(const std::string& prefix, const StateArchive& archive);

 private:
  struct WheelsetFrame {
    double s{0.0};
    Eigen::Isometry3d X_WT{Eigen::Isometry3d::Identity()};
    Vec3 p_WB{Vec3::Zero()};
    contact::WheelsetState state{};
  };
  struct Memory {
    contact::ContactSearchWorkspace search{};
    contact::ContactMemory contact{};
  };

  void CalcWheelsetFrame(const multibody::State& state, int k, WheelsetFrame* out);
  /* Moves each wheelset (and the bodies jointed to it) rigidly with its two rails' deviations
     d_T, and the rest of the vehicle down by the wheelsets' mean: the initial state seated on
     deflected rails (SetInitialRail, SeatOnRailBodies). */
  void FollowRailsDown(const std::array<RailKinematics, kMaxWheels>& rails);
  /* The rail body's displacement and velocity of wheel w (from state.aux) added to `rail`. */
  void AddRailBody(int w, const multibody::State& state, contact::RailState* rail) const;
  /// Rail state of wheel w at (s, t) from `kin` sampled at (kin.s, t_kin).
  contact::RailState RailStateAt(int w, const RailKinematics& kin, double t_kin, double s, double t) const;
  /// `trial`: the state is an integrator's trial state (in the right-hand side), whose failures
  /// are RecoverableError; otherwise an accepted state's, a NumericalError.
  void EvalWheel(int w, const WheelsetFrame& f, const contact::RailState& rail, Memory* memory,
                 contact::WheelForces* out, bool trial) const;
  void CheckDerailment(int k, const WheelsetFrame& f, const contact::WheelForces* wheel, double t, bool trial) const;
  /// The wheel's contact forces as loads on its rail.
  void FillLoad(int w, const WheelsetFrame& f, const RailKinematics& kin, const contact::WheelForces& wf,
                RailLoad* load) const;
  /// x->jacobian[w] by forward differences on the step's contact points.
  void CalcLoadJacobian(int w, const WheelsetFrame& f, const RailKinematics& kin, ExchangeBuffers* x);

  const multibody::Model* model_;
  std::vector<int> wheelsets_;
  const contact::WheelsetTrackGeometry* geometry_;
  const contact::ContactModelParameters* parameters_;
  const TrackReference* reference_;
  const track::IrregularityField* irregularities_;
  std::vector<double> q0_;
  DerailmentLimits limits_;
  RailBodySpec rail_body_{false};
  std::array<Vec3, kMaxWheels> rail_body_force_T_{};  // contact force on each rail body, T, N

  multibody::State initial_{};
  const multibody::State* current_{nullptr};
  std::array<RailKinematics, kMaxWheels> rail_{};   // from the last EndStep
  std::array<SleeperLoad, kMaxWheels> sleepers_{};  // from the last EndStep
  double t_rail_{0.0};
  std::array<double, kMaxWheelsets> s_guess_{};
  std::array<Memory, kMaxWheelsets> rhs_memory_{}, track_memory_{}, output_memory_{};
  // output_memory_ holds an accepted state's contacts: the right-hand side starts from it.
  bool has_output_memory_{false};
  std::array<WheelsetFrame, kMaxWheelsets> step_frames_{};  // at t_{n+1}, from BeginStep
  std::array<contact::WheelForces, 2> scratch_{};
  contact::WheelForces jac_forces_{};
  // The step's contact points, searched at its first CalcLoads (see CalcLoads).
  std::array<bool, kMaxWheels> step_searched_{};
  std::array<contact::WheelContacts, kMaxWheels> step_contacts_{};
  std::array<Eigen::Isometry3d, kMaxWheels> step_rail_{};
};

}  // namespace ferro::cosim
