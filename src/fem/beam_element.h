#pragma once
/// @file The two-node 3D Euler–Bernoulli beam element (12 DOF: at each node ux, uy, uz, θx,
/// θy, θz): axial bar, two bending planes, Saint-Venant torsion, no shear deformation
/// [Przemieniecki, Theory of Matrix Structural Analysis, 1968, §5.6 and §11.5;
/// Reddy, An Introduction to the Finite Element Method, 3rd ed., 2005].
///
/// Local frame L: Lx from node 1 to node 2, Lz along the part of the reference vector normal
/// to Lx, Ly = Lz × Lx. Local DOF order per node: (u, v, w, θx, θy, θz) along (Lx, Ly, Lz).
/// Bending in the Lx–Lz plane uses Iy with θy = −dw/dx; bending in the Lx–Ly plane uses Iz with
/// θz = dv/dx.
/// <pre>
///   K_L: axial EA/L, torsion GJ/L, bending 12EI/L³, 6EI/L², 4EI/L, 2EI/L
///   M_L: consistent (cubic Hermite) mass ρAL/420·[156, 22L, 54, −13L, 4L², −3L²], axial ρAL/6·[2 1; 1 2],
///        torsion ρ(Iy + Iz)L/6·[2 1; 1 2]
/// </pre>
/// Invariants: K symmetric positive semi-definite with exactly six zero eigenvalues (rigid-body
/// modes); M symmetric positive definite; translation mass ρAL.

#include "common/eigen_types.h"
#include "fem/mesh.h"

namespace ferro::fem {

/// Rotation from L to W: columns Lx, Ly, Lz expressed in W.
/// @throws ferro::Error if the nodes coincide or z_ref_W is (nearly) parallel to the axis.
Mat3 CalcBeamFrame(const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W);

/// 12×12 local stiffness of a beam of length L > 0.
void CalcBeamLocalStiffness(const BeamSection& section, double L, Mat12* K_L);

/// 12×12 local consistent mass of a beam of length L > 0.
void CalcBeamLocalMass(const BeamSection& section, double L, Mat12* M_L);

/// Stiffness and consistent mass in the world frame: K_W = Tᵀ K_L T with T = diag(R_WLᵀ ×4).
void CalcBeamMatrices(const BeamSection& section, const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W, Mat12* K_W,
                      Mat12* M_W);

/// Shape functions at ξ ∈ [0, 1]: the 6×12 matrix N with [u, v, w, θx, θy, θz]_L(ξ) = N·q_L,
/// q_L the local element DOFs. Axial and torsion linear, bending cubic Hermite (rotations are
/// the derivatives of the Hermite deflections, consistent with the sign rules above).
Eigen::Matrix<double, 6, 12> CalcBeamShapeFunctions(double xi, double L);

/// Equivalent nodal forces (dim 12, world frame) of a point force f_W and moment m_W at ξ:
/// F = Tᵀ Nᵀ [R_WLᵀ f; R_WLᵀ m] (the work-equivalent, "consistent" load).
Vec12 CalcBeamPointLoad(const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W, double xi, const Vec3& f_W,
                        const Vec3& m_W);

/// Consistent nodal forces (dim 12, world frame) of a uniform line load q_W in N/m along the
/// whole element (gravity: q_W = ρA·g_W).
Vec12 CalcBeamUniformLoad(const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W, const Vec3& q_W);

/// Six displacements (ux, uy, uz, θx, θy, θz in W) at ξ from the element's world DOFs q_W.
Vec6 CalcBeamInterpolation(const Vec3& p1_W, const Vec3& p2_W, const Vec3& z_ref_W, double xi, const Vec12& q_W);

}  // namespace ferro::fem

namespace ferro::fem {

/// The displacements (ux, uy, uz, θx, θy, θz in W) at ξ_eval of the element clamped at both ends
/// under a point force f_W at ξ_load. With exact nodal values (Euler–Bernoulli elements loaded
/// at points are exact at the nodes), the exact field inside the element is the cubic
/// interpolation of the nodal values plus this clamped-beam part, which the cubic misses:
/// <pre>
///   w(x ≤ a) = P b² x² (3aL − (3a + b)x) / (6EIL³),  b = L − a  (mirror for x ≥ a)
///   u(x ≤ a) = P b x / (EAL)                                      (mirror for x ≥ a)
/// </pre>
/// [Roark's Formulas for Stress and Strain, 7th ed., Table 8.1 case 1d]. Point moments are not
/// included (their field is left to the cubic interpolation).
Vec6 CalcClampedBeamPointForceResponse(const BeamSection& section, const Vec3& p1_W, const Vec3& p2_W,
                                       const Vec3& z_ref_W, double xi_load, const Vec3& f_W, double xi_eval);

}  // namespace ferro::fem
