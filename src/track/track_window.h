#pragma once
/// @file A window of track that travels with the moving loads, so that the cost per step does
/// not depend on the length of the track (docs/performance.md). The window is a uniform track of
/// whole sleeper bays; the loads stay near its middle. When they have moved one bay a forward,
/// the window moves one bay: by uniformity the window's mesh, matrices and K_eff factorisation
/// are unchanged (one factorisation serves every position), and the state is shifted by one
/// bay's DOFs:
/// <pre>
///   u_new[i] = u_static[i] + (u_old[j] − u_static[j]),   u̇, ü_new[i] = u̇, ü_old[j],
///        p_j = p_i + a·t   (the node one bay ahead, i.e. the same point of the track)
///   x_new[i] = x_old[i]   for the bay entering at the front (no node one bay ahead)
/// </pre>
/// with u_static the window under gravity alone: its free-end shape stays with the nodes near
/// the ends, and the entering bay keeps its state so that the rails stay smooth where the
/// deflection bowl reaches the window's front.
/// Assumptions (checked at construction): a straight, uniform window whose every node has a
/// partner one bay ahead except in the front bay. Error versus the full track: the window's free
/// ends; with ≥ 30 m on each side and realistic damping it is below 1e-3 under the loads
/// (tests/track/track_window_test.cpp).

#include <optional>
#include <string>
#include <vector>

#include "track/track_dynamics.h"
#include "track/track_spec.h"

namespace ferro::track {

/// The model spec of a travelling window for `track`: `length` m of its (single) track type on
/// a straight, level line along +x with the track's rail distance, without the track's
/// irregularities, static loads, moving loads and output points.
///
/// On a curved, canted or irregular track the window is the track's structure in the track frame
/// T (x along the centreline's arc length s, y in the track plane, z normal to it): the
/// co-simulation exchanges the rail's deviation from its nominal place in T, and the vehicle
/// adds it to the curve's geometry and the irregularities at each wheel (docs/cosim.md §2a).
/// What the window leaves out: the coupling of the rails' vertical and lateral bending through
/// the plan curvature (of order L_c/R with L_c ≈ 1 m the rail's characteristic length: 0.3 % at
/// R = 300 m), the component g·sin φ of the track's own weight in the canted plane (the window's
/// weight acts along −z of T), the extra length of the outer rail (e/(2R), e the rail distance)
/// and gauge widening; tests/cosim/window_on_curve_test.cpp measures their effect against the
/// whole curved FE track.
/// Returns nullopt and the reason in `why` if the track has more than one track type (the window
/// must be uniform bay by bay).
std::optional<TrackSpec> MakeTravellingWindowSpec(const TrackSpec& track, double length, std::string* why);

class TravellingWindow {
 public:
  /// `window`: the uniform window model (its s = 0 is at arc length `s_offset` of the full track);
  /// `spec`: the dynamic analysis with the loads' s0 in full-track arc length.
  /// @throws ferro::Error if the window is not uniform bay by bay or a load is outside it.
  TravellingWindow(const TrackModel& window, const DynamicAnalysisSpec& spec, double s_offset);

  /// One step; shifts the window first if the rearmost load has passed the window's middle by a bay.
  StepReport Step();

  /// Co-simulation (no moving loads in the spec): the window is first shifted, bay by bay, so
  /// that `s_centre` (the middle of the loaded length, in the full track's s) is within one bay
  /// of the window's middle; then one step with the forces of `contact`, which receives the
  /// window's state (window s = full-track s − s_offset()).
  StepReport StepCoupled(const ExternalForceFn& contact, double s_centre);

  /// Replaces the initial state by the static equilibrium under gravity and `loads` (window
  /// coordinates), e.g. the vehicle's static wheel loads at t = 0.
  void SetStaticStateWithLoads(double t, const ExternalForceFn& loads);

  const NewmarkIntegrator& integrator() const { return integrator_; }
  const TrackModel& window() const { return *window_; }

  const DynamicState& state() const { return integrator_.state(); }
  double s_offset() const { return s_offset_; }
  int shifts() const { return shifts_; }
  /// Puts back the window's place and state saved from s_offset(), shifts() and state() (a
  /// checkpoint).
  void RestoreState(double s_offset, int shifts, const DynamicState& state);
  /// Rail displacement under load i (full-track arc length s) from the window state.
  Vec6 SampleUnderLoad(size_t i) const;

 private:
  void AddLoads(double t, VecX* f) const;
  void Shift();

  const TrackModel* window_;
  DynamicAnalysisSpec spec_;
  double s_offset_;
  double bay_{0.0};
  std::vector<int> source_dof_;  // (n_dof) DOF one bay ahead, or −1 for the entering bay
  VecX u_static_;
  VecX f_constant_;  // gravity (or zero): subtracted from the state's f when shifting
  NewmarkIntegrator integrator_{};
  ExternalForceFn forces_{};
  VecX su_, sv_, sa_, sf_;
  int shifts_{0};
};

}  // namespace ferro::track
