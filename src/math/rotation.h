#pragma once
/// @file Rotation helpers shared by the modules (fem, multibody, cosim, io).
///
/// Conventions (docs/notation.md, docs/style.md §3):
/// - Frames are right-handed. R_AB is the rotation matrix of frame B in frame A: it maps the
///   components of a vector in B to its components in A, v_A = R_AB v_B, and its columns are
///   B's unit axes expressed in A. Rotations are active and orthonormal (R_ABᵀ = R_BA).
/// - Angles in rad, rotation vectors θ in rad (θ = angle · unit axis).
/// - Euler parameters (unit quaternions) follow Nikravesh, *Computer-Aided Analysis of
///   Mechanical Systems* (1988), ch. 6, scalar first: p = [e0, e1, e2, e3]ᵀ, e = [e1, e2, e3]ᵀ,
///   pᵀp = 1, e0 = cos(φ/2), e = sin(φ/2) u for a rotation φ about the unit axis u. They are the
///   w, x, y, z of Eigen::Quaterniond (note that Quaterniond::coeffs() is stored x, y, z, w).
/// <pre>
///   ã b = a × b                                   skew-symmetric matrix of a
///   A(p) = (2e0² − 1) I + 2 (e eᵀ + e0 ẽ)        rotation matrix R_WB (body → world)
///   R = Rz(yaw) Ry(pitch) Rx(roll)               railway Tait–Bryan angles (z–y–x)
/// </pre>
/// Everything here is inline and allocation-free (fixed-size Eigen types).

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "common/eigen_types.h"

namespace ferro::math {

/// The skew-symmetric matrix ã of a, such that ã b = a × b for every b.
inline Mat3 Skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// A(p) of Euler parameters p = [e0, e1, e2, e3] that need not be of unit norm: p is
/// normalised first, so a drifting norm never distorts the rotation. p must not be zero.
inline Mat3 RotationFromEulerParameters(const Vec4& p) {
  const Eigen::Quaterniond q(p[0], p[1], p[2], p[3]);
  return q.normalized().toRotationMatrix();
}

/// The Euler parameters [e0, e1, e2, e3] of a rotation matrix R (assumed orthonormal), with the
/// sign chosen so that e0 ≥ 0.
inline Vec4 EulerParametersFromRotation(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return Vec4(q.w(), q.x(), q.y(), q.z());
}

/// p ⊗ exp(½ θ'): the Euler parameters of a body after a further rotation θ' (rotation vector
/// in rad, expressed in the body frame), normalised.
inline Vec4 RotateInBodyFrame(const Vec4& p, const Vec3& theta_B) {
  const Eigen::Quaterniond q(p[0], p[1], p[2], p[3]);
  const double angle = theta_B.norm();
  const Eigen::Quaterniond dq =
      angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta_B / angle)) : Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond r = (q * dq).normalized();
  return Vec4(r.w(), r.x(), r.y(), r.z());
}

/// R = Rz(yaw) Ry(pitch) Rx(roll) (angles in rad): roll about x, then pitch about the new y,
/// then yaw about the new z (the railway's Tait–Bryan angles).
inline Mat3 RotationFromRollPitchYaw(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

/// [roll, pitch, yaw] (rad) of R, the inverse of RotationFromRollPitchYaw for |pitch| < π/2
/// (at |pitch| = π/2 roll and yaw are not separable).
inline Vec3 RollPitchYawFromRotation(const Mat3& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Vec3(roll, pitch, yaw);
}

/// Axes R_WF (columns x, y, z of frame F in W) whose z is `z` and whose x is `x_hint` made
/// orthogonal to z; without a hint, or with one parallel to z, x is the world x (or y when z is
/// near x) made orthogonal to z.
inline Mat3 FrameWithZAxis(const Vec3& z_axis, const std::optional<Vec3>& x_hint = std::nullopt) {
  const Vec3 z = z_axis.normalized();
  Vec3 h = x_hint ? *x_hint : (std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY());
  if ((h - h.dot(z) * z).norm() < 1e-9) h = std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 x = (h - h.dot(z) * z).normalized();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace ferro::math
