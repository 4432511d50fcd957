#pragma once
/// @file The flexible-track model specification: everything the paper's Tables 1–12 hold,
/// plus the choices the paper leaves open, which are the user's (the sleeper mesh, rail inclination,
/// damping; docs/model-format.md). SI units throughout (m, kg, s, N, rad,
/// Pa). These structs are the model-file schema (docs/model-format.md is written from them);
/// io/ fills them from YAML and records where each element came from, so that the
/// preprocessor's semantic errors still cite the user's line.
///
/// Axes (docs/notation.md): x along the track, y lateral pointing left, z up. The right rail is
/// "rail 1" (the sleeper's start side), the left rail "rail 2" (the sleeper's end side).

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "common/eigen_types.h"
#include "track/alignment.h"
#include "track/irregularity_spec.h"

namespace ferro::track {

/// Rayleigh damping D = a_M·M + a_K·K. The paper writes C = αK + βM, i.e. its α is a_K and its
/// β is a_M; the model file names them unambiguously.
struct RayleighSpec {
  double mass_coefficient{0.0};       ///< a_M in 1/s, ≥ 0 (paper's β).
  double stiffness_coefficient{0.0};  ///< a_K in s, ≥ 0 (paper's α).
  SourceLocation where{};
};

/// Euler–Bernoulli beam cross-section and material (Tables 4/10 for rails, 7/12 for sleeper
/// segments). The naming follows the paper for a beam lying in the track plane:
/// `I_vertical` is the paper's "Iyy, xz plane" (bending in the vertical plane that contains the
/// beam axis), `I_lateral` the paper's "Izz, xy plane" (bending in the track plane), and
/// `J_torsion` the paper's "Ixx, yz plane" (Saint-Venant torsion constant).
struct BeamSectionSpec {
  double E{0.0};            ///< Young's modulus in Pa, > 0.
  double nu{0.0};           ///< Poisson's ratio, in [0, 0.5).
  double G{0.0};            ///< Shear (torsion) modulus in Pa, > 0.
  double A{0.0};            ///< Cross-section area in m², > 0.
  double I_vertical{0.0};   ///< Second moment for vertical bending in m⁴, > 0.
  double I_lateral{0.0};    ///< Second moment for lateral bending in m⁴, > 0.
  double J_torsion{0.0};    ///< Torsion constant in m⁴, > 0.
  double density{0.0};      ///< Mass density in kg/m³, ≥ 0.
  RayleighSpec rayleigh{};  ///< Per-element-type damping (used when damping.mode = per_element_type).
  SourceLocation where{};
};

/// A rail data type (Table 4/10).
struct RailTypeSpec {
  std::string name{};
  std::string code{};  ///< e.g. "UIC60" (informative).
  BeamSectionSpec section{};
  /// Rail inclination (cant of the rail on its seat) as tan of the angle, e.g. 1/20 = 0.05; the
  /// rail head leans toward the track centre. 0 = upright (the paper's implicit reading).
  double inclination{0.0};
  /// Height of the rail centroid above the pad (the pad acts this far below the rail's beam
  /// axis, through a rigid offset), in m, ≥ 0. 0 = pad at the centroid (a planar grid).
  double centroid_height_above_pad{0.0};
  SourceLocation where{};
};

/// Six-DOF spring–damper values in the track frame T at the element: translations along
/// x (longitudinal), y (lateral), z (vertical); rotations about x, y, z.
/// The model file may give the paper's "traction / rotational / torsional" triple instead;
/// io/ maps it with respect to the supported beam's own axis (rails along x, sleepers along y).
struct SpringDamper6Spec {
  Vec6 stiffness{Vec6::Zero()};  ///< (6) N/m for translations, N·m/rad for rotations; ≥ 0.
  Vec6 damping{Vec6::Zero()};    ///< (6) N·s/m for translations, N·m·s/rad for rotations; ≥ 0.
  SourceLocation where{};
};

/// One sleeper segment's section (start, middle or end of Table 7/12).
using SleeperSectionSpec = BeamSectionSpec;

/// Sleeper geometry (Table 7/12, paper Figure 12). The sleeper lies along y, from its start
/// (outside the right rail) to its end (outside the left rail):
///   start —B— [right rail seat] —— middle —— [left rail seat] —C— end,   A = B + d + C,
/// with d the distance between the rail seats, taken from the rail geometry.
struct SleeperGeometrySpec {
  std::string name{};
  double length{0.0};         ///< A in m, > 0.
  double rail_to_start{0.0};  ///< B in m, > 0.
  double rail_to_end{0.0};    ///< C in m, > 0.
  /// Nodes added inside each segment, evenly spaced (0 = the segment is one element). The
  /// sleeper always has nodes at both ends and at both rail seats; foundation springs act at
  /// every sleeper node, so these counts change the support (docs/model-format.md).
  int start_intermediate_nodes{0};
  int middle_intermediate_nodes{0};
  int end_intermediate_nodes{0};
  SleeperSectionSpec start{};
  SleeperSectionSpec middle{};
  SleeperSectionSpec end{};
  SourceLocation where{};
};

/// A sleepers data type (Table 5/10): spacing, rail mesh density, geometry and pads.
struct SleeperTypeSpec {
  std::string name{};
  double spacing{0.0};                 ///< Sleeper spacing a in m, > 0.
  int rail_nodes_between_sleepers{0};  ///< Intermediate rail nodes per bay, ≥ 0 (paper: 5).
  std::string geometry{};              ///< Name of a SleeperGeometrySpec.
  SpringDamper6Spec pad{};             ///< Rail pad, one per rail seat (rail node ↔ sleeper node).
  SourceLocation where{};
};

/// A foundations data type (Table 6/11): ballast, sub-ballast and subgrade lumped into one
/// 6-DOF spring–damper from each sleeper node to the ground.
struct FoundationTypeSpec {
  std::string name{};
  SpringDamper6Spec support{};
  SourceLocation where{};
};

/// A track type (Tables 2–3): a stretch of track of one construction.
struct TrackTypeSpec {
  std::string name{};
  double length{0.0};  ///< m, > 0.
  /// Refinement level r ≥ 1: every rail element of the base mesh (spacing / (n + 1)) is split
  /// into r elements. Sleeper meshes are set by SleeperGeometrySpec, not by r.
  int refinement_level{1};
  std::string rail{};        ///< Name of a RailTypeSpec.
  std::string sleepers{};    ///< Name of a SleeperTypeSpec.
  std::string foundation{};  ///< Name of a FoundationTypeSpec.
  /// Arc length of the first sleeper measured from the start of this track type, in m. Unset:
  /// the sleepers are centred in the track type (equal overhang at both ends).
  std::optional<double> first_sleeper{};
  SourceLocation where{};
};

/// One sample of a rail's geometry (Table 1): arc length, position of the rail's beam axis
/// (centroid line) in the world frame, and the rail frame (t tangent, n lateral pointing
/// left, b = t × n normal to the running plane).
struct RailGeometrySample {
  double s{0.0};
  Vec3 p_W{Vec3::Zero()};
  Vec3 t_W{Vec3::UnitX()};
  Vec3 n_W{Vec3::UnitY()};
  Vec3 b_W{Vec3::UnitZ()};
  SourceLocation where{};  ///< The CSV line.
};

/// The geometry of one rail: a table by arc length (Table 1), from a CSV file or generated.
struct RailGeometrySpec {
  std::vector<RailGeometrySample> samples{};  ///< Increasing s; at least 2.
  SourceLocation where{};
};

/// Geometry of the two rails. Generated straight, generated from an alignment, or read from
/// CSV files.
struct TrackGeometrySpec {
  RailGeometrySpec right{};  ///< Rail 1.
  RailGeometrySpec left{};   ///< Rail 2.
  /// The design data the tables were generated from (MakeAlignmentTrackGeometry), if any; kept
  /// for the resolved echo.
  bool from_alignment{false};
  AlignmentSpec alignment{};
  /// Largest gauge widening in the tables, m (≥ 0). The preprocessor accepts rail-seat
  /// distances up to this much larger than the sleeper's nominal A − B − C, keeping the sleeper
  /// length A (its overhangs B and C shrink by half the widening each).
  double max_gauge_widening{0.0};
  SourceLocation where{};
};

/// Which rail a load or an output refers to.
enum class RailSide { kRight, kLeft };

/// A static point load on a rail (anywhere along an element, applied as consistent nodal
/// forces through the beam shape functions).
struct StaticLoadSpec {
  std::string name{};
  RailSide rail{RailSide::kLeft};
  double s{0.0};                ///< Track arc length s in m (the s of the rail tables).
  Vec3 force_T{Vec3::Zero()};   ///< N, in the track frame at s (x along, y left, z up).
  Vec3 moment_T{Vec3::Zero()};  ///< N·m, in the track frame at s.
  SourceLocation where{};
};

/// How the track's damping matrix D is formed (paper §5).
enum class DampingMode {
  /// D = a_M·M + a_K·K with the complete M and K (springs included); the pad and foundation
  /// damping coefficients are then not used (io/ warns if they are non-zero).
  kGlobal,
  /// D = Σ_beams (a_M,e·M_e + a_K,e·K_e) with each beam type's own Rayleigh coefficients, plus
  /// the pads' and foundations' own damping coefficients (the paper's "with the exception of
  /// the spring-damper elements").
  kPerElementType,
};

/// Damping choice.
struct DampingSpec {
  DampingMode mode{DampingMode::kPerElementType};
  RayleighSpec global{};  ///< Used when mode = kGlobal.
  SourceLocation where{};
};

/// Constants and output parameters (Table 8).
struct ConstantsSpec {
  double gravity{9.81};                    ///< m/s², ≥ 0, acting along −z of the world frame.
  double deformation_scale_factor{100.0};  ///< For deformed-shape plots and VTK, > 0.
  SourceLocation where{};
};

/// Static analysis options.
struct StaticAnalysisSpec {
  bool include_gravity{true};  ///< Add the self-weight of rails and sleepers.
  SourceLocation where{};
};

// ---------------------------------------------------------------------------------------------
// Track dynamics: time integration, moving loads, outputs, modes and receptance.
// ---------------------------------------------------------------------------------------------

/// The Newmark-family scheme of the track's time integration (paper §5, eqs. 3–7).
enum class IntegrationScheme {
  /// Classical Newmark with the user's β and γ (default average acceleration β = 1/4, γ = 1/2).
  kNewmark,
  /// Hilber–Hughes–Taylor α ∈ [−1/3, 0]: β = (1 − α)²/4, γ = 1/2 − α (numerical damping of
  /// high frequencies, second order).
  kHht,
  /// Chung–Hulbert generalised-α from the spectral radius at infinite frequency ρ∞ ∈ [0, 1]:
  /// α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = 1/2 − α_m + α_f, β = (1 − α_m + α_f)²/4.
  kGeneralizedAlpha,
};

/// Time-integration settings (model file `dynamic_analysis.integrator`).
struct IntegratorSpec {
  IntegrationScheme scheme{IntegrationScheme::kNewmark};  ///< "newmark", "hht", "generalized_alpha".
  double time_step{1.0e-4};                               ///< Δt in s, > 0.
  double beta{0.25};                                      ///< Newmark β, in (0, 1/2] (scheme newmark only).
  double gamma{0.5};                                      ///< Newmark γ, in [1/2, 1] (scheme newmark only).
  double hht_alpha{-0.05};                                ///< HHT α, in [−1/3, 0] (scheme hht only).
  double rho_infinity{0.8};                               ///< ρ∞ in [0, 1] (scheme generalized_alpha only).
  double tol_displacement{1.0e-9};                        ///< ε_d in m, > 0: max |Δu| between two iterations.
  double tol_velocity{1.0e-6};                            ///< ε_v in m/s, > 0: max |Δu̇| between two iterations.
  int max_iterations{20};  ///< ≥ 2 (the first iteration is always checked by a second).
  SourceLocation where{};
};

/// A force moving along a rail at constant speed: s(t) = s0 + v·t, applied as consistent nodal
/// forces through the shape functions of the rail element under it.
struct MovingLoadSpec {
  std::string name{};
  RailSide rail{RailSide::kLeft};
  double s0{0.0};              ///< Arc length at t = 0 in m, in [0, track length].
  Vec3 force_T{Vec3::Zero()};  ///< N, in the track frame at s (x along, y left, z up).
  SourceLocation where{};
};

/// A rail point whose displacement and velocity are written as time histories.
struct RailOutputPointSpec {
  std::string name{};
  RailSide rail{RailSide::kLeft};
  double s{0.0};  ///< m, in [0, track length].
  SourceLocation where{};
};

/// A sleeper (the one nearest to s) whose pad and foundation forces are written.
struct SleeperOutputSpec {
  std::string name{};
  double s{0.0};  ///< m; the sleeper nearest to it is used.
  SourceLocation where{};
};

/// Initial state of a dynamic run.
enum class InitialState {
  /// Static equilibrium under gravity alone; the moving loads then start suddenly (transient).
  kStaticGravity,
  /// Static equilibrium under gravity and the moving loads at their t = 0 positions (no
  /// start-up transient for a load entering at constant speed; the default).
  kStaticGravityAndLoads,
};

/// The beam mass matrix of the track (model file `dynamic_analysis.mass_matrix`); see
/// fem::MassMatrixKind. It is used by every analysis that needs M (dynamics, modes, receptance).
enum class MassMatrixChoice {
  kConsistent,  ///< "consistent" (default): cubic-Hermite consistent mass.
  kLumped,      ///< "lumped": diagonal, ρAL/2 per node and ρ(Iy + Iz)L/2 on each rotation.
};

/// The `dynamic_analysis:` section of the model file.
struct DynamicAnalysisSpec {
  bool present{false};  ///< The section was given.
  IntegratorSpec integrator{};
  double duration{0.1};        ///< Simulated time T in s, > 0 (steps = round(T/Δt)).
  bool include_gravity{true};  ///< Self-weight of rails and sleepers in f.
  InitialState initial_state{InitialState::kStaticGravityAndLoads};
  MassMatrixChoice mass_matrix{MassMatrixChoice::kConsistent};  ///< "consistent" | "lumped".
  double speed{25.0};  ///< Speed v of all moving loads in m/s (file: speed_kmh), any sign.
  std::vector<MovingLoadSpec> moving_loads{};
  std::vector<RailOutputPointSpec> output_points{};
  std::vector<SleeperOutputSpec> output_sleepers{};
  int output_every{1};  ///< Write the CSV every n steps, ≥ 1.
  int vtk_every{0};     ///< Write a VTK frame every n steps (0: none), ≥ 0.
  SourceLocation where{};
};

/// The `modes:` section: lowest eigenpairs of K φ = ω² M φ.
struct ModalAnalysisSpec {
  bool present{false};   ///< The section was given.
  int num_modes{20};     ///< N ≥ 1 (and < n_dof).
  double shift_hz{0.0};  ///< Shift σ in Hz (eigenvalues nearest (2πσ)² are found), ≥ 0.
  int vtk_modes{6};      ///< Mode shapes written as VTK files, ≥ 0.
  SourceLocation where{};
};

/// The `receptance:` section: point receptance H(f) = u/F of a rail, by a direct complex solve
/// of (K − ω²M + iωD) u = F at each frequency.
struct ReceptanceSpec {
  bool present{false};       ///< The section was given.
  double f_min_hz{20.0};     ///< Lowest frequency in Hz, > 0.
  double f_max_hz{3000.0};   ///< Highest frequency in Hz, > f_min_hz.
  int num_frequencies{300};  ///< ≥ 2, logarithmically spaced.
  RailSide rail{RailSide::kLeft};
  /// Arc length near which to take the points (the sleeper nearest to it and the following
  /// mid-span), m. Unset: the middle of the track.
  std::optional<double> s{};
  SourceLocation where{};
};

/// The whole flexible-track model.
struct TrackSpec {
  std::string name{};
  std::string description{};
  ConstantsSpec constants{};
  TrackGeometrySpec geometry{};
  std::vector<TrackTypeSpec> track_types{};  ///< Consecutive along s, starting at s = 0.
  std::map<std::string, RailTypeSpec> rail_types{};
  std::map<std::string, SleeperTypeSpec> sleeper_types{};
  std::map<std::string, SleeperGeometrySpec> sleeper_geometries{};
  std::map<std::string, FoundationTypeSpec> foundation_types{};
  DampingSpec damping{};
  StaticAnalysisSpec static_analysis{};
  std::vector<StaticLoadSpec> static_loads{};
  DynamicAnalysisSpec dynamic_analysis{};  ///< Track dynamics; unused by the static analysis.
  ModalAnalysisSpec modes{};
  ReceptanceSpec receptance{};
  /// Rail irregularities added to the design geometry by the preprocessor
  /// (track/irregularities.h); empty by default.
  IrregularitySetSpec irregularities{};
  SourceLocation where{};  ///< The model file.
};

/// Generates the Table 1 data of a straight, level track along +x: the right rail at
/// y = −rail_distance/2, the left at +rail_distance/2, both at height z, samples every
/// `sample_spacing` m (0: the two ends only).
/// @throws ferro::Error if length ≤ 0, rail_distance ≤ 0, sample_spacing < 0 or more than 10⁶ samples.
TrackGeometrySpec MakeStraightTrackGeometry(double length, double rail_distance, double z = 0.0,
                                            double sample_spacing = 0.0);

}  // namespace ferro::track
