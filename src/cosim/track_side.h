#pragma once
/// @file The track code's half of the coupling (paper §5 and §8; docs/cosim.md §2): the FE track
/// integrated by Newmark with the predictor–corrector iterations, the contact forces of the
/// vehicle re-evaluated at every iteration from the corrected rail kinematics, either on the
/// whole track or on a window travelling with the vehicle.

#include <array>
#include <functional>

#include <Eigen/QR>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/state_archive.h"
#include "cosim/exchange.h"
#include "track/track_dynamics.h"
#include "track/moving_loads.h"
#include "track/track_model.h"
#include "track/track_window.h"

namespace ferro::cosim {

class FlexibleTrack {
 public:
  /// `model` is the whole track, or a window (then `window` is true and the window's s = 0 sits
  /// at `s_offset` of the track). References are kept.
  FlexibleTrack(const track::TrackModel& model, const track::IntegratorSpec& integrator, bool include_gravity,
                bool window, double s_offset);
  FlexibleTrack(const FlexibleTrack&) = delete;
  FlexibleTrack& operator=(const FlexibleTrack&) = delete;

  /// Static equilibrium under gravity and the loads of `x` (x->loads), at t = 0.
  void InitializeStatic(const ExchangeBuffers& x);

  /// The rail kinematics under every station of `x` from the displacements u and velocities
  /// u_dot (window or track coordinates) into x->rail.
  void Sample(const VecX& u, const VecX& u_dot, ExchangeBuffers* x) const;
  /// Same at the current state.
  void SampleState(ExchangeBuffers* x) const { Sample(state().u, state().u_dot, x); }
  /// Per wheel w < n_wheels (even w on the left rail): the pad under its rail and the foundation
  /// of the sleeper nearest to its station stations[w] (track s, m), at the current state (spring
  /// and damper forces). No allocation.
  void CalcSleeperLoads(const std::array<double, kMaxWheels>& stations, int n_wheels,
                        std::array<SleeperLoad, kMaxWheels>* out) const;
  /// The consistent nodal forces of x.loads, added to f.
  void AddLoads(const ExchangeBuffers& x, VecX* f) const;

  /// One step t_n → t_{n+1} with the vehicle (paper §8): BeginStep, the predictor–corrector
  /// iterations each calling CalcLoads, EndStep with the converged rail.
  track::StepReport Step(VehicleEndpoint* vehicle, ExchangeBuffers* x);

  const track::DynamicState& state() const;
  double time_step() const { return integrator_spec_.time_step; }
  double s_offset() const;
  const track::TrackModel& model() const { return *model_; }
  bool is_window() const { return window_ != nullptr; }
  int num_dofs() const { return model_->mesh().num_dofs(); }
  /// The track's mechanical energy at the current state, ½u̇ᵀMu̇ + ½uᵀKu − f_gᵀu (J; gravity as
  /// the constant load f_g), for energy balances. Allocates: not for the step loop.
  double Energy() const;

  /// The state carried from step to step (the Newmark state, the window's place, the load
  /// history of the iterations) under `prefix` in `archive`, and back (a checkpoint, docs/cosim.md
  /// §5). RestoreState needs a FlexibleTrack built as the saved one was.
  void SaveState(const std::string& prefix, StateArchive* archive) const;
  void RestoreState(const std::string& prefix, const StateArchive& archive);

 private:
  double WindowS(double s) const;

  const track::TrackModel* model_;
  std::vector<track::SleeperProbe> sleeper_probes_{};  // one per sleeper of model_, by increasing s
  std::vector<double> sleeper_s_{};                    // their s (model coordinates), m
  track::IntegratorSpec integrator_spec_;
  bool include_gravity_;
  std::unique_ptr<track::TravellingWindow> window_{};
  std::unique_ptr<track::NewmarkIntegrator> whole_{};
  double s_offset_whole_{0.0};
  // The iteration callback, built once (no allocation per step); it reads these two.
  VehicleEndpoint* vehicle_{nullptr};
  ExchangeBuffers* exchange_{nullptr};
  track::ExternalForceFn contact_fn_{};
  // Newton's method on each wheel's load over the iterations of a step (see Relax).
  void BuildFlexibilityTable();
  Mat6 FlexibilityAt(int w, double s) const;
  void Relax(ExchangeBuffers* x);
  static constexpr int kGrid = 24;                        // flexibility samples per bay
  std::array<std::array<Mat6, kGrid>, 2> flexibility_{};  // [left, right][grid]
  double bay_start_{0.0}, bay_{0.6};
  std::array<Vec6, kMaxWheels> applied_{};
  std::array<Mat6, kMaxWheels> newton_{};
  std::array<double, kMaxWheels> residual_{};            // last |L̃ − L|∞ per wheel
  std::array<Vec6, kMaxWheels> last_{}, before_last_{};  // converged loads of the last two steps
  long history_steps_{0};
  int iteration_{0};
};

}  // namespace ferro::cosim
