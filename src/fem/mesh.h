#pragma once
/// @file A generic 3D frame mesh: nodes with six DOFs (ux, uy, uz, θx, θy, θz in the world
/// frame W), Euler–Bernoulli beam elements and six-DOF spring–damper elements. The track
/// preprocessor builds one; fem/ assembles it; io/ writes it (VTK, CalculiX).
///
/// Global DOF numbering: dof = 6·node + k, k = 0..5 for (ux, uy, uz, θx, θy, θz).

#include <cstdint>
#include <string>
#include <vector>

#include "common/eigen_types.h"

namespace ferro::fem {

/// Typed node index (docs/style.md §2). kGround marks the fixed ground end of a spring.
struct NodeIndex {
  int32_t value{-1};
  constexpr bool is_ground() const { return value < 0; }
  constexpr bool operator==(const NodeIndex&) const = default;
};
inline constexpr NodeIndex kGround{-1};

inline constexpr int kDofsPerNode = 6;

/// Material and cross-section of a beam, in the element's local frame L.
/// Iy: second moment about Ly (bending in the Lx–Lz plane); Iz: about Lz (bending in the
/// Lx–Ly plane); J: torsion constant. Polar inertia for rotary mass: ρ(Iy + Iz).
struct BeamSection {
  double E{0.0};                   ///< Pa, > 0.
  double G{0.0};                   ///< Pa, > 0.
  double A{0.0};                   ///< m², > 0.
  double Iy{0.0};                  ///< m⁴, > 0.
  double Iz{0.0};                  ///< m⁴, > 0.
  double J{0.0};                   ///< m⁴, > 0.
  double density{0.0};             ///< kg/m³, ≥ 0.
  double rayleigh_mass{0.0};       ///< a_M in 1/s (per-element-type damping).
  double rayleigh_stiffness{0.0};  ///< a_K in s.
  std::string name{};
};

/// A two-node 3D Euler–Bernoulli beam. Its local frame L: Lx from node 1 to node 2; Lz is the
/// component of `z_ref_W` orthogonal to Lx (the section's "up" axis, e.g. the rail's tilted web);
/// Ly = Lz × Lx.
struct BeamElement {
  NodeIndex n1{};
  NodeIndex n2{};
  int32_t section{-1};  ///< Index into Mesh::beam_sections.
  Vec3 z_ref_W{Vec3::UnitZ()};
  int32_t group{0};  ///< Element group (e.g. rail_right, sleeper_middle) for outputs.
};

/// Six-DOF spring–damper between the attachment point P1 on node n1 and P2 on node n2 (or the
/// ground), with P = node + offset rigidly attached to the node (small rotations: the point
/// moves by u + θ × offset). Stiffness and damping act on the relative motion (P2 − P1) and the
/// relative rotation, along the axes of the spring frame S (columns of R_WS). Zero-length
/// springs (P1 = P2) are the usual case.
///   f_S = diag(k)·Δu_S,  Δu_S = R_WSᵀ (u_P2 − u_P1)  (translations first, then rotations).
struct SpringElement {
  NodeIndex n1{};
  NodeIndex n2{kGround};
  Mat3 R_WS{Mat3::Identity()};
  Vec6 stiffness{Vec6::Zero()};  ///< (6) N/m ×3 then N·m/rad ×3, ≥ 0.
  Vec6 damping{Vec6::Zero()};    ///< (6) N·s/m ×3 then N·m·s/rad ×3, ≥ 0.
  Vec3 offset1_W{Vec3::Zero()};  ///< P1 − node n1, m.
  Vec3 offset2_W{Vec3::Zero()};  ///< P2 − node n2 (or the ground point), m.
  int32_t group{0};
};

/// Node roles, for outputs and plots.
enum class NodeRole : int8_t { kRailRight = 0, kRailLeft = 1, kSleeper = 2, kOther = 3 };

/// The mesh. Nodes are stored as structure of arrays.
struct Mesh {
  std::vector<Vec3> node_p_W{};       ///< (n_nodes) node positions in W, m.
  std::vector<NodeRole> node_role{};  ///< (n_nodes)
  std::vector<BeamSection> beam_sections{};
  std::vector<BeamElement> beams{};
  std::vector<SpringElement> springs{};
  std::vector<std::string> group_names{};  ///< Element group names, indexed by group.

  int num_nodes() const { return static_cast<int>(node_p_W.size()); }
  int num_dofs() const { return kDofsPerNode * num_nodes(); }
};

}  // namespace ferro::fem
