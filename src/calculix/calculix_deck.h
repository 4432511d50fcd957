#pragma once
/// @file CalculiX (ccx 2.20) static decks of a fem::Mesh and the reader of ccx's nodal
/// displacements: the independent cross-check of Ferro's static track model (paper §7, where
/// the authors used ANSYS BEAM4). docs/calculix.md records every modelling choice and every ccx
/// trap below with the experiment that shows it.
///
/// How each Ferro element becomes ccx input (ccx 2.20 as packaged by Debian, calculix-ccx 2.20-1):
/// <pre>
///   beam (E, G, A, Iy, Iz, J, frame L)  → two U1 user elements in parallel on the same nodes:
///        part 1: SECTION=GENERAL  A/2, I11 = Iz, I12 = 0, I22 = 0, 1-direction Ly
///        part 2: SECTION=GENERAL  A/2, I11 = Iy, I12 = 0, I22 = 0, 1-direction Lz
///        (U1's I22 bending plane carries a sign error in ccx 2.20, so it is never used);
///        Timoshenko shear coefficient κ = 1e15·12·E·I11/(G'·A/2·L²), i.e. shear flexibility
///        Φ ≈ 1e-15: U1 is then Euler–Bernoulli to round-off;
///        torsion: U1 uses G'(I11 + I22) with G' = E/(2(1 + ν')); ν' = E(Iy + Iz)/(2GJ) − 1 when
///        that lies in [0, 0.45], else ν' is clamped there and a rotational spring of
///        (GJ − G'(Iy + Iz))/L about Lx between the two nodes (possibly negative) makes up GJ/L.
///   spring, translations k1..k3 along the columns of R_WS → SPRING1 (to ground) / SPRING2
///        elements with *ORIENTATION = R_WS, one per non-zero stiffness;
///   spring, rotations k4..k6 → ccx ignores SPRING1/2 on DOFs 4–6 silently, so each node that
///        needs one gets an auxiliary node Q with *EQUATION u_Q = θ_node; translational
///        SPRING1/SPRING2 on the Q nodes then act on the rotations exactly;
///   rigid offsets offset1_W / offset2_W → an auxiliary node P with *EQUATION
///        u_P = u + θ × r (the same small-rotation kinematics as fem::SpringElement);
///   nodal loads f (fx, fy, fz, mx, my, mz per node, W) → *CLOAD on DOFs 1–6;
///   gravity g_W → U1 refuses *DLOAD GRAV ("no body forces"), so the writer adds, per beam, the
///        closed-form consistent load of the uniform line load q = ρ·A·g_W:
///        F1 = F2 = q·L/2, M1 = (L²/12)·Lx × q, M2 = −M1 (nodal values exact for cubic beams).
/// </pre>
/// Node n of the mesh is ccx node n + 1; ccx's DOFs 1–6 are (ux, uy, uz, θx, θy, θz) in W.
///
/// Readback: ccx prints displacements with 7 significant digits only (.dat, 1p e13.6) and its
/// .frd holds neither U1 elements nor rotations. RunCalculix therefore runs twice: the first
/// pass gives u₁ (7 digits); the second pass adds, for every mesh node, plain nodes b fixed at
/// u₁ (written with 14 digits) and nodes d with *EQUATION u_d = u − u_b, so that ccx prints
/// u − u₁ with 7 digits of its own. u = u₁ + (u − u₁) then holds about 14 digits. Nodes b and d
/// carry no stiffness, so the second solve is the same problem.

#include <filesystem>
#include <optional>
#include <string>

#include "common/eigen_types.h"
#include "cosim/child_process.h"
#include "fem/mesh.h"

namespace ferro::calculix {

/// Writes a CalculiX static deck (one *STATIC step) for the mesh.
/// @param mesh         beams, sections and springs (fem/mesh.h conventions); damping and masses
///                     are not written (statics).
/// @param nodal_loads  (dim 6·n_nodes) nodal forces and moments (fx, fy, fz, mx, my, mz per node,
///                     W frame), N and N·m; written as *CLOAD where non-zero.
/// @param gravity_W    if set, the acceleration of gravity g_W in m/s² (e.g. (0, 0, −9.81)); the
///                     beams' self-weight is then added as closed-form consistent nodal loads
///                     computed here from ρ, A and the element lengths (not from Ferro's
///                     assembly); ccx's U1 has no body loads.
/// @param path         the .inp file to write (its stem is the ccx job name).
/// @throws ferro::Error if nodal_loads has the wrong size, an element refers to a missing node or
///         section, a section has E, G, A, Iy, Iz or J ≤ 0, a beam is degenerate (coincident
///         nodes, z_ref parallel to the axis), a spring frame R_WS is not orthonormal, or the
///         file cannot be written.
void WriteCalculixDeck(const fem::Mesh& mesh, const VecX& nodal_loads, const std::optional<Vec3>& gravity_W,
                       const std::string& path);

/// Options of RunCalculix.
struct CalculixRunOptions {
  std::string ccx{"ccx"};  ///< The ccx executable (looked up in PATH).
  /// Second pass that prints u − u₁ (see the file comment): about 14 significant digits instead
  /// of 7, for twice the run time.
  bool refine{true};
  int threads{1};  ///< OMP_NUM_THREADS for ccx, ≥ 1.
};

/// What RunCalculix measured besides the displacements.
struct CalculixRunReport {
  VecX u_first_pass{};              ///< (dim 6·n_nodes) the plain .dat values (7 digits).
  double seconds_first_pass{0.0};   ///< Wall time of the first ccx run, s.
  double seconds_second_pass{0.0};  ///< Wall time of the refinement run, s (0 if none).
  std::string warnings{};           ///< ccx's *WARNING lines, if any.
};

/// Runs ccx on a deck written by WriteCalculixDeck (in the deck's directory) and reads back the
/// six displacements of every mesh node.
/// @param deck_path  path of the .inp file.
/// @param u          (out, dim 6·n_nodes) (ux, uy, uz, θx, θy, θz) per node in W, m and rad.
/// @param message    (out) on failure, what went wrong (ccx missing, ccx's *ERROR lines, a
///                   missing node in the .dat) and which log to read.
/// @returns false on failure (u is then left unchanged).
bool RunCalculix(const std::string& deck_path, VecX* u, std::string* message, const CalculixRunOptions& options = {},
                 CalculixRunReport* report = nullptr);

/// Runs `ccx -i job` in the folder `dir` with OMP_NUM_THREADS = `threads` (no shell: any folder
/// name is safe) and waits for it; its standard output and error go to dir/job.log (replaced).
/// A ccx that cannot be started is reported as exit code 127 with an `*ERROR` line in the log
/// saying why, so that callers read every failure from the log the same way.
cosim::ChildExit RunCcxJob(const std::string& ccx, const std::filesystem::path& dir, const std::string& job,
                           int threads);

/// True if `ccx -v` runs and reports a version; `version` receives it (e.g. "2.20").
bool IsCalculixAvailable(const std::string& ccx = "ccx", std::string* version = nullptr);

}  // namespace ferro::calculix
