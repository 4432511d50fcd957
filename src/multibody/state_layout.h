#pragma once
/// @file Typed body indices and the layout of the multibody generalized coordinates.
///
/// The state of n bodies is stored body after body (State::q, State::v):
/// <pre>
///   q = [q_0, …, q_{n−1}],  q_b = [p_WB (3, m, in W), Euler parameters of R_WB (4)]   (7 n)
///   v = [v_0, …, v_{n−1}],  v_b = [v_WB (3, m/s, in W), w_WB_B (3, rad/s, in B)]      (6 n)
/// </pre>
/// Every vector with the layout of v uses the same per-body split into a linear part (first 3)
/// and an angular part (last 3): the accelerations v̇, the generalized forces h = [f_W (N, in W);
/// n' (N m, in B)] and position increments δx = [δp_W (m); θ' (rad, body frame)].
///
/// The accessors below return Eigen views (VectorBlock) into the caller's vector: no copy and no
/// allocation; they are writable when the vector is. Nobody outside this file computes 7 b or
/// 6 b by hand. The views reference the vector, so pass a named vector (an lvalue), never a
/// temporary.
///
/// Example: `Position(state.q, b) += dx;  const Vec3 w_WB_B = AngularVelocity(state.v, b);`

#include <type_traits>

#include "common/eigen_types.h"
#include "common/error.h"

namespace ferro::multibody {

/// Index of a body in Model::bodies; kGround (−1) is the fixed world.
///
/// A strong type after Drake's TypeSafeIndex (multibody/tree/multibody_tree_indexes.h): it is
/// made from an int only explicitly, `BodyIndex{k}` or `BodyIndex(k)`, so a joint number, a
/// wheelset number or a coordinate offset cannot be passed where a body is expected, and it
/// does not convert back to int implicitly. `value` is the raw index, for subscripting the
/// per-body std::vectors (Model::bodies, Workspace::R_WB, ExternalLoads::f_W) and for messages.
/// Default-constructed it is kGround.
struct BodyIndex {
  constexpr BodyIndex() = default;
  constexpr explicit BodyIndex(int index) : value(index) {}
  /// True for the ground (the world frame, which has no coordinates).
  constexpr bool is_ground() const { return value < 0; }
  constexpr bool operator==(const BodyIndex&) const = default;

  int value{-1};  ///< position in Model::bodies, or −1 for the ground.
};
inline constexpr BodyIndex kGround{-1};

/// Coordinates per body in State::q: p_WB (3) and the Euler parameters (4).
inline constexpr int kPositionsPerBody = 7;
/// Coordinates per body in State::v (and v̇, h, δx): linear (3) and angular (3).
inline constexpr int kVelocitiesPerBody = 6;

/// Index in q of body b's first coordinate (p_WB.x). b must not be the ground.
inline int PositionStart(BodyIndex b) {
  FERRO_ASSERT(!b.is_ground());
  return kPositionsPerBody * b.value;
}
/// Index in v (or v̇, h, δx) of body b's first coordinate. b must not be the ground.
inline int VelocityStart(BodyIndex b) {
  FERRO_ASSERT(!b.is_ground());
  return kVelocitiesPerBody * b.value;
}

namespace internal {
/* A named Eigen vector (lvalue reference, const or not): the views below point into it. */
template <typename V>
concept NamedEigenVector = std::is_lvalue_reference_v<V> && bool(std::remove_reference_t<V>::IsVectorAtCompileTime);
}  // namespace internal

/// p_WB of body b in q (3, m, in W).
template <typename V>
requires internal::NamedEigenVector<V&&>
auto Position(V&& q, BodyIndex b) { return q.template segment<3>(PositionStart(b)); }

/// The Euler parameters [e0, e1, e2, e3] of R_WB of body b in q (4; math/rotation.h).
template <typename V>
requires internal::NamedEigenVector<V&&>
auto EulerParameters(V&& q, BodyIndex b) { return q.template segment<4>(PositionStart(b) + 3); }

/// The linear part of body b in a vector laid out like v (3): v_WB (m/s, in W) in v, its
/// derivative in v̇, the force f_W (N) in h, δp_W (m) in a position increment.
template <typename V>
requires internal::NamedEigenVector<V&&>
auto Linear(V&& x, BodyIndex b) { return x.template segment<3>(VelocityStart(b)); }

/// The angular part of body b in a vector laid out like v (3, body frame): w_WB_B (rad/s) in v,
/// its derivative in v̇, the moment n' (N m) in h, θ' (rad) in a position increment.
template <typename V>
requires internal::NamedEigenVector<V&&>
auto Angular(V&& x, BodyIndex b) { return x.template segment<3>(VelocityStart(b) + 3); }

/// Both parts of body b in a vector laid out like v (6): [linear; angular].
template <typename V>
requires internal::NamedEigenVector<V&&>
auto Spatial(V&& x, BodyIndex b) { return x.template segment<6>(VelocityStart(b)); }

/// v_WB of body b in v (3, m/s, in W): Linear(v, b), named for reading.
template <typename V>
requires internal::NamedEigenVector<V&&>
auto Velocity(V&& v, BodyIndex b) { return Linear(v, b); }

/// w_WB_B of body b in v (3, rad/s, in the body frame B): Angular(v, b), named for reading.
template <typename V>
requires internal::NamedEigenVector<V&&>
auto AngularVelocity(V&& v, BodyIndex b) { return Angular(v, b); }

}  // namespace ferro::multibody
