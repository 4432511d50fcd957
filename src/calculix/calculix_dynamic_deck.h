#pragma once
/// @file CalculiX (ccx 2.20) direct time integration of a fem::Mesh, for the channel-by-channel
/// cross-check of Ferro's track dynamics (docs/sections/validation_track_dynamics_ccx.md).
///
/// Why not the static writer's U1 beams (calculix/calculix_deck.h): ccx 2.20 refuses every *DYNAMIC
/// step on U1 elements. dynamics.f forces a nonlinear step (iperturb = 2) and sets nener = 1, so
/// ikin = 1 and resultsmech_u1 stops ("no initial strains allowed for this user element", exit
/// 201), with or without density, NLGEOM=NO or PERTURBATION. This writer therefore uses no beam
/// element at all; every piece is exact and linear:
///  - each mesh node n becomes two plain ccx nodes, T(n) = n + 1 whose translations are
///    (ux, uy, uz) and R(n) = N + n + 1 whose translations stand for (θx, θy, θz) (a ccx node
///    without a rotational element has no rotational DOFs);
///  - stiffness: K = Σ_m k_m c_m c_mᵀ over "deformation modes" m, each a linear functional
///    q_m = c_m·u of the nodal DOFs. A beam (frame Lx, Ly, Lz, length L) has six:
///      axial   Lx·(u_b − u_a)                          k = EA/L
///      torsion Lx·(θ_b − θ_a)                          k = GJ/L
///      Lx–Ly   Lz·(θ_a + θ_b) − 2 Ly·(u_b − u_a)/L      k = 3EIz/L
///              Lz·(θ_a − θ_b)                          k = EIz/L
///      Lx–Lz   Ly·(θ_a + θ_b) + 2 Lz·(u_b − u_a)/L      k = 3EIy/L
///              Ly·(θ_a − θ_b)                          k = EIy/L
///    (with the end rotations relative to the chord, a_i, the bending energy
///    (EI/L)(2a₁² + 2a₁a₂ + 2a₂²) = ½(3EI/L)(a₁ + a₂)² + ½(EI/L)(a₁ − a₂)²: exact cubic
///    Euler–Bernoulli); a spring has one mode per non-zero k_i, s_i·(u_P2 − u_P1) with
///    u_P = u + θ × offset (translations) or s_i·(θ2 − θ1) (rotations). Each mode is DOF 1 of
///    its own auxiliary node Q, tied by *EQUATION u_Q,1 − c_m·u = 0 and carrying a SPRING1 of
///    stiffness k_m; Q's DOFs 2, 3 are fixed by *BOUNDARY. One zero-stiffness mode x₁ + x₂ + x₃
///    per T and R node puts all their DOF pairs into ccx's matrix structure (without it the
///    MASS blocks stop ccx: "add_sm_ei: coefficient should be 0");
///  - mass: *MASS elements on T(n) (translations) and R(n) (rotary inertia) with the values of
///    fem::CalcLumpedNodalMasses (Ferro's MassMatrixKind::kLumped);
///  - no damping (the springs' dampers and Rayleigh coefficients are not written);
///  - loads: one *AMPLITUDE per loaded DOF sampled at every step time t_k = kΔt, so ccx's linear
///    interpolation is exact at the increments;
///  - *DYNAMIC,DIRECT,ALPHA=0. with the fixed increment Δt: ccx's α-method with α = 0 is Newmark
///    average acceleration, β = (1 − α)²/4 = 1/4, γ = 1/2 − α = 1/2. The start is at rest.

#include <string>
#include <utility>
#include <vector>

#include "common/eigen_types.h"
#include "fem/mesh.h"

namespace ferro::calculix {

/// One deformation mode: q = Σ coef·u[dof] (global Ferro DOFs), energy ½ k q².
struct CalculixMode {
  std::vector<std::pair<int, double>> terms{};
  double k{0.0};
};

/// The modes of every beam then every spring (zero stiffness components omitted).
/// Σ k c cᵀ equals the assembled K of the mesh (tested).
std::vector<CalculixMode> CalcCalculixModes(const fem::Mesh& mesh);

/// A direct-integration case.
struct CalculixDynamicCase {
  double dt{1.0e-4};  ///< Fixed increment, s.
  int num_steps{0};   ///< Increments; the step time is num_steps·dt.
  /// (num_steps + 1) nodal load vectors (dim n_dof, N and N·m, W) at t_k = k·dt. loads[0] must be
  /// zero for the start at rest to be in equilibrium in both codes (ccx's initial acceleration
  /// then is zero too).
  std::vector<VecX> loads{};
  std::vector<int> print_nodes{};  ///< Mesh nodes printed at every increment.
};

/// Writes the deck. @throws ferro::Error on inconsistent sizes or a file that cannot be written.
void WriteCalculixDynamicDeck(const fem::Mesh& mesh, const CalculixDynamicCase& c, const std::string& path);

/// Histories read back from the .dat (7 significant digits, ccx's `1p e13.6`).
struct CalculixDynamicResult {
  /// (num_steps) per increment k = 1..num_steps: (ux, uy, uz, θx, θy, θz) of each print node.
  std::vector<VecX> u{};
  double seconds{0.0};  ///< Wall time of the ccx run.
};

/// Runs `ccx` on a deck written by WriteCalculixDynamicDeck (the .inp path) and reads it back.
/// Returns false with *message (ccx's output tail) on failure.
bool RunCalculixDynamic(const std::string& deck_path, const CalculixDynamicCase& c, CalculixDynamicResult* result,
                        std::string* message, const std::string& ccx = "ccx");

}  // namespace ferro::calculix
