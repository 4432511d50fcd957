#pragma once
/// @file The flexible-track FE model (paper §4–6): the preprocessor that turns a TrackSpec into
/// a 3D mesh of rails and sleepers (Euler–Bernoulli beams) on pads and foundations (six-DOF
/// spring–dampers), and the assembled global M, D, K and gravity load. Immutable once built.
///
/// Mesh rules (docs/model-format.md):
/// - Sleepers sit at s_i = s_type + first + i·a in each track type (centred when `first` is
///   unset). Each rail has a node at every sleeper and (n + 1)·r elements per bay, with n the
///   rail nodes between sleepers and r the refinement level; the overhangs at the ends of a
///   track type are meshed with elements no longer than a/((n + 1)·r).
/// - Each sleeper has nodes at its two ends, its two rail seats and the intermediate nodes its
///   geometry asks for; its beam axis runs from the start (outside the right rail) to the end.
/// - A pad joins each rail-seat node of the sleeper to the rail node above it; with a centroid
///   height h it acts at the point h below the rail's beam axis (rigid offset).
/// - A foundation spring joins every sleeper node to the ground.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "common/eigen_types.h"
#include "fem/assembly.h"
#include "fem/mesh.h"
#include "track/rail_curve.h"
#include "track/track_spec.h"

namespace ferro::track {

/// A point on a rail located on its beam element: element index in the mesh and local
/// coordinate ξ ∈ [0, 1] from the element's node 1.
struct RailPoint {
  int beam{-1};
  double xi{0.0};
  double s{0.0};
  Mat3 R_WT{Mat3::Identity()};  ///< Track frame at s (columns t, n, b).
};

/// One sleeper of the mesh.
struct SleeperInfo {
  double s{0.0};                        ///< Arc length along the track, m.
  std::vector<fem::NodeIndex> nodes{};  ///< From start to end.
  fem::NodeIndex seat_right{};          ///< Node under the right rail.
  fem::NodeIndex seat_left{};           ///< Node under the left rail.
  fem::NodeIndex rail_right{};          ///< Rail node above the right seat.
  fem::NodeIndex rail_left{};           ///< Rail node above the left seat.
};

/// The element groups of a track mesh (fem::Mesh::group_names holds their names).
enum TrackGroup : int32_t {
  kGroupRailRight = 0,
  kGroupRailLeft = 1,
  kGroupSleeperStart = 2,
  kGroupSleeperMiddle = 3,
  kGroupSleeperEnd = 4,
  kGroupPad = 5,
  kGroupFoundation = 6,
};

class TrackModel {
 public:
  /// Builds the mesh and assembles M, D, K and the gravity load. Problems in the spec
  /// (inconsistent sleeper geometry, rails outside the sleeper, a floating part, ...) are
  /// reported to `diagnostics` with the spec's source locations.
  /// @returns the model, or nullopt if any error was reported.
  static std::optional<TrackModel> Build(const TrackSpec& spec, Diagnostics* diagnostics);

  const TrackSpec& spec() const { return spec_; }
  const fem::Mesh& mesh() const { return mesh_; }
  const fem::AssembledSystem& system() const { return system_; }
  /// Consistent gravity load vector (dim n_dof), N and N·m, for spec().constants.gravity.
  const VecX& gravity_load() const { return gravity_load_; }

  /// Rail nodes in order of increasing s, and their arc lengths.
  const std::vector<fem::NodeIndex>& rail_nodes(RailSide side) const;
  const std::vector<double>& rail_node_s(RailSide side) const;
  /// Rail beam elements in order of increasing s.
  const std::vector<int>& rail_beams(RailSide side) const;
  const std::vector<SleeperInfo>& sleepers() const { return sleepers_; }

  /// Total length of the track in m (the sum of the track types' lengths).
  double length() const { return length_; }

  /// Locates arc length s on a rail.
  /// @throws ferro::Error if s is outside [0, length()].
  RailPoint LocateOnRail(RailSide side, double s) const;

  /// Adds the consistent nodal forces of a point force and moment at a rail point, given in
  /// the track frame there, to `F` (dim n_dof).
  void AddPointLoad(const RailPoint& point, const Vec3& force_T, const Vec3& moment_T, VecX* F) const;

  /// The six displacements (ux, uy, uz, θx, θy, θz in W) of the rail's beam axis at a rail
  /// point, interpolated with the beam shape functions from the global displacements `u`.
  Vec6 SampleRail(const RailPoint& point, const VecX& u) const;

 private:
  TrackModel() = default;
  TrackSpec spec_{};
  fem::Mesh mesh_{};
  fem::AssembledSystem system_{};
  VecX gravity_load_{};
  std::array<std::vector<fem::NodeIndex>, 2> rail_nodes_{};
  std::array<std::vector<double>, 2> rail_node_s_{};
  std::array<std::vector<int>, 2> rail_beams_{};
  std::vector<SleeperInfo> sleepers_{};
  std::vector<RailCurve> curves_{};  // right, left
  double length_{0.0};
};

}  // namespace ferro::track
