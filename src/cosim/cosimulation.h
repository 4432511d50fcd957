#pragma once
/// @file The vehicle–track run (paper §8–9; docs/cosim.md): the coupled model built once, the
/// vehicle placed and settled on the track, and the co-simulation in one process — the vehicle's
/// variable-step integrator (CVODE) advancing to every track step, the track's Newmark step with
/// its predictor–corrector iterations calling the vehicle for the contact forces — or the same on
/// rigid track. The two-program deployment (cosim/mapped_deployment.h) runs the same code split
/// at the VehicleEndpoint.

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/state_archive.h"
#include "contact/wheel_rail_contact.h"
#include "cosim/run_spec.h"
#include "cosim/track_reference.h"
#include "cosim/track_side.h"
#include "cosim/vehicle_side.h"
#include "multibody/mbs_simulator.h"
#include "track/irregularities.h"
#include "track/track_model.h"

namespace ferro::cosim {

/// Everything a run needs, built once and then read only: what varies from run to run (speed,
/// duration, initial offset, …) is passed beside it as RunParameters; `run` holds the run file's.
struct CoupledModel {
  RunSpec run{};
  multibody::Model vehicle{};
  multibody::State vehicle_initial{};  ///< As assembled in the vehicle file (carbody at x = 0, z = 0 top of rail).
  std::vector<int> wheelsets{};        ///< Body indices, front to back.
  int carbody{-1};
  std::vector<int> bogie_frames{};  ///< Body indices of the bogie frames, front to back.
  contact::WheelsetTrackGeometry contact_geometry{};
  contact::ContactModelParameters contact_parameters{};
  track::TrackSpec track_spec{};
  std::optional<track::TrackModel> track_model{};   ///< The whole FE track (flexible runs).
  std::optional<track::TrackModel> window_model{};  ///< The travelling window (extent: window).
  std::optional<TrackReference> reference{};
  track::IrregularityField irregularities{};
  track::IntegratorSpec track_integrator{};
  bool track_gravity{true};
};

/// The vehicle placed on the track at t = 0 (at run.start_s, shifted and turned by the initial
/// offset and yaw of `parameters`): static equilibrium with the wheelsets held, then each
/// wheelset pressed into its rails by its static load (Hertz), forward speed V and spin V/r0.
struct PreparedVehicle {
  multibody::State initial{};
  std::vector<double> wheel_loads{};  ///< Q0 per wheel (w = 2k + side, 0 left), N.
  double total_weight{0.0};           ///< N.
};

/// @throws ferro::InputError when a wheelset is not seated on the rails or the vehicle is not on
/// the track for the whole run (V × duration); ferro::NumericalError when the statics fail.
PreparedVehicle PrepareVehicle(const CoupledModel& model, const RunParameters& parameters);

/// The window's s = 0 in track s for a vehicle around s_centre (sleepers of the window on the
/// track's sleepers).
double WindowOffset(const CoupledModel& model, double s_centre);

/// What a run reports at each output (every run.output_every exchange steps).
struct RunFrame {
  double t{0.0};
  long step{0};  ///< exchange steps so far
  const multibody::OutputSample* vehicle{nullptr};
  const std::array<WheelsetOutput, kMaxWheelsets>* wheelsets{nullptr};
  const std::array<WheelOutput, kMaxWheels>* wheels{nullptr};
  int num_wheelsets{0};
  const VehicleSide* coupling{nullptr};
  const FlexibleTrack* track{nullptr};  ///< null on rigid track
  track::StepReport last_track_step{};
  long track_iterations{0};  ///< sum over the steps so far
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Called at t = 0 and every output; return false to stop the run.
  virtual bool OnFrame(const RunFrame& frame) = 0;
  /// What the observer has gathered from the frames so far, under `prefix` (a checkpoint, taken
  /// right after a frame), and back before the run continues from that checkpoint. An observer
  /// whose result depends on earlier frames must implement both for a resumed run to repeat the
  /// uninterrupted one.
  virtual void SaveState(const std::string& /*prefix*/, StateArchive* /*archive*/) const {}
  virtual void RestoreState(const std::string& /*prefix*/, const StateArchive& /*archive*/) {}
};

/// Passes every frame to two observers (a result writer and a recorder, say); the run stops when
/// either asks. Either may be null.
class RunObserverPair final : public RunObserver {
 public:
  RunObserverPair(RunObserver* first, RunObserver* second) : first_(first), second_(second) {}
  bool OnFrame(const RunFrame& frame) override {
    // Both see the frame, even when the first asks to stop.
    const bool a = first_ == nullptr || first_->OnFrame(frame);
    const bool b = second_ == nullptr || second_->OnFrame(frame);
    return a && b;
  }
  void SaveState(const std::string& prefix, StateArchive* archive) const override {
    if (first_ != nullptr) first_->SaveState(prefix + "first.", archive);
    if (second_ != nullptr) second_->SaveState(prefix + "second.", archive);
  }
  void RestoreState(const std::string& prefix, const StateArchive& archive) override {
    if (first_ != nullptr) first_->RestoreState(prefix + "first.", archive);
    if (second_ != nullptr) second_->RestoreState(prefix + "second.", archive);
  }

 private:
  RunObserver* first_;
  RunObserver* second_;
};

struct RunOutcome {
  bool completed{false};
  std::string failure{};  ///< the NumericalError's message when !completed
  /// The run stopped because a model was used outside its validity (ModelValidityError), not
  /// because of what the vehicle did: no verdict (hunting, derailment) may be read from it.
  bool outside_validity{false};
  double t_end{0.0};
  long steps{0};
  long track_iterations{0};
  long track_solves{0};  ///< solves of the track's effective matrix (≤ iterations)
  long vehicle_rhs{0};
  double wall_seconds{0.0};
};

/// How the vehicle's run loop reaches the track: the FE track in this process, or the track
/// program at the other end of a memory-mapped file (cosim/mapped_deployment.h).
class TrackCoupling {
 public:
  virtual ~TrackCoupling() = default;
  /// At t = 0: the static loads to the track, the deflected rail back (the vehicle settles).
  virtual void Initialize(VehicleSide* vehicle, ExchangeBuffers* x) = 0;
  /// At t_{n+1} (the vehicle's current state): one track step with its iterations.
  virtual track::StepReport Step(VehicleSide* vehicle, ExchangeBuffers* x) = 0;
  /// The FE track when it is in this process (outputs), else null.
  virtual const FlexibleTrack* track() const { return nullptr; }
  /// The track's state for a checkpoint, and back (after Initialize). @throws ferro::Error when
  /// the deployment cannot (the track in another program).
  virtual void SaveState(const std::string& prefix, StateArchive* archive) const;
  virtual void RestoreState(const std::string& prefix, const StateArchive& archive);
};

/// The FE track in this process.
class InProcessTrack final : public TrackCoupling {
 public:
  explicit InProcessTrack(const CoupledModel& model) : model_(&model) {}
  void Initialize(VehicleSide* vehicle, ExchangeBuffers* x) override;
  track::StepReport Step(VehicleSide* vehicle, ExchangeBuffers* x) override { return track_->Step(vehicle, x); }
  const FlexibleTrack* track() const override { return track_.get(); }
  void SaveState(const std::string& prefix, StateArchive* archive) const override {
    track_->SaveState(prefix, archive);
  }
  void RestoreState(const std::string& prefix, const StateArchive& archive) override {
    track_->RestoreState(prefix, archive);
  }

 private:
  const CoupledModel* model_;
  std::unique_ptr<FlexibleTrack> track_{};
};

/// The track code's FE track for a run, placed for the wheel stations of x (the window around
/// the vehicle): used by InProcessTrack and by the track program.
std::unique_ptr<FlexibleTrack> MakeFlexibleTrack(const CoupledModel& model, const ExchangeBuffers& x);

/// Checkpoints of a run (docs/cosim.md §5): every `every` simulated seconds, at the first output
/// frame at or after each multiple of it, the whole state of the run (the vehicle integrator's
/// state and counters, the coupling's memory, the FE track, the observer's gathered results) is
/// handed to `write`, and the vehicle integrator restarts its multistep history there. A run
/// given `resume_from` (such a checkpoint of the same model and parameters) continues from it and
/// repeats, bit for bit, what the run that wrote it did afterwards.
struct RunCheckpoints {
  double every{0.0};                           ///< s of simulated time, > 0 (0: none).
  std::function<void(StateArchive*)> write{};  ///< Called with each checkpoint (may add to it).
  const StateArchive* resume_from{nullptr};    ///< Continue from this checkpoint.
};

/// The simulated time of a checkpoint (StateArchive from RunCheckpoints::write), s.
double CheckpointTime(const StateArchive& checkpoint);

/// Runs the vehicle with `parameters` on rigid track (coupling = null) or on the flexible track
/// through `coupling`. A NumericalError (derailment, divergence) ends the run: the outcome says
/// where and why; the observer has received every frame up to then. `checkpoints` may be null.
RunOutcome RunVehicle(const CoupledModel& model, const RunParameters& parameters, TrackCoupling* coupling,
                      RunObserver* observer, const RunCheckpoints* checkpoints = nullptr);

/// RunVehicle with the FE track in this process (flexible) or without a track code (rigid).
RunOutcome RunInProcess(const CoupledModel& model, const RunParameters& parameters, TrackFlexibility flexibility,
                        RunObserver* observer, const RunCheckpoints* checkpoints = nullptr);

/// The multibody settings of a run of `duration` s (stop at the exchange times on flexible track).
multibody::SimulationConfig VehicleIntegratorConfig(const RunSpec& run, double duration, TrackFlexibility flexibility);

}  // namespace ferro::cosim
