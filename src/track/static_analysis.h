#pragma once
/// @file Static analysis of the flexible track (paper §7): K u = f for gravity and the static
/// point loads, solved by a sparse Cholesky factorisation (CHOLMOD, through Eigen's
/// CholmodSupport).

#include <optional>
#include <string>
#include <vector>

#include "common/eigen_types.h"
#include "track/track_model.h"

namespace ferro::track {

/// Displacements at one loaded point.
struct LoadedPointResult {
  std::string name{};
  RailSide rail{RailSide::kLeft};
  double s{0.0};
  Vec6 displacement_W{Vec6::Zero()};  ///< (ux, uy, uz, θx, θy, θz) in W, m and rad.
};

/// The extreme vertical displacement of a group of nodes.
struct ExtremeDisplacement {
  fem::NodeIndex node{};
  double uz{0.0};  ///< m; the most negative (downward) value of the group.
};

/// Wall-clock time of each phase, seconds.
struct StaticTimings {
  double build{0.0};  ///< Mesh and assembly (TrackModel::Build), filled by the caller.
  double load_vector{0.0};
  double analyse{0.0};  ///< Symbolic analysis (ordering, pattern).
  double factorise{0.0};
  double solve{0.0};
};

/// What a track engineer reads off a displacement field: the displacements at the loaded
/// points and the largest downward displacement of each rail and of the sleepers.
struct StaticResponse {
  std::vector<LoadedPointResult> loaded_points{};
  ExtremeDisplacement max_down_rail_right{};
  ExtremeDisplacement max_down_rail_left{};
  ExtremeDisplacement max_down_sleepers{};
};

struct StaticSolution {
  VecX u{};  ///< (n_dof) nodal displacements in W.
  VecX f{};  ///< (n_dof) the load vector used.
  // The response to everything in f (loads, and gravity when included).
  std::vector<LoadedPointResult> loaded_points{};
  ExtremeDisplacement max_down_rail_right{};
  ExtremeDisplacement max_down_rail_left{};
  ExtremeDisplacement max_down_sleepers{};
  /// With gravity included: the response to the static loads alone (the system is linear, so
  /// this is the total minus the self-weight's part; the same factorisation, one more solve).
  std::optional<StaticResponse> loads_only{};
  double residual_norm{0.0};  ///< ‖K u − f‖ / ‖f‖.
  StaticTimings timings{};
};

/// Solves the static problem with the model's static loads (and gravity if
/// spec().static_analysis.include_gravity).
/// @throws ferro::InputError (with the source location of the pad or foundation data type and the
///         DOF) if K is not positive definite: the model is a mechanism.
StaticSolution SolveStatic(const TrackModel& model);

}  // namespace ferro::track
