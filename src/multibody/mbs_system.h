#pragma once
/// @file The multibody system in Cartesian coordinates (Nikravesh 1988, ch. 6–7, 11): rigid
/// bodies, kinematic joints and driving constraints, force elements, gravity and external
/// loads, and the augmented equations of motion.
///
/// Coordinates of body b (docs/style.md monogram notation, W = world, B = body frame at the cm),
/// read and written through the accessors of multibody/state_layout.h (Position(q, b),
/// EulerParameters(q, b), Velocity(v, b), AngularVelocity(v, b), …):
/// <pre>
///   q_b = [p_WB (3), Euler parameters of R_WB (4)]        (7 per body, State::q)
///   v_b = [v_WB  (3, in W), ω' = w_WB_B (3, in B)]       (6 per body, State::v)
/// </pre>
/// Equations of motion, augmented form with Lagrange multipliers λ and Baumgarte
/// stabilisation (Baumgarte 1972, Nikravesh §11.4):
/// <pre>
///   [ M  Dᵀ ] [ v̇ ]   [ h ]           M = diag(m I, J'),  h = [f_W; n' − ω' × J' ω']
///   [ D  0  ] [ λ  ] = [ γ − 2α Φ̇ − β² Φ ]   D = ∂Φ̇/∂v,  Φ̈ = D v̇ − γ
/// </pre>
/// solved by the Schur complement (D M⁻¹ Dᵀ) λ = D M⁻¹ h − γ_s, v̇ = M⁻¹ (h − Dᵀ λ), M being
/// block diagonal; D M⁻¹ Dᵀ is assembled block by block from the joints that share a body and
/// factored by Cholesky (it is positive definite when the constraints are independent, which
/// the model checks at build time). The constraint force on the bodies is −Dᵀλ.
///
/// Model (immutable), State (t, q, v) and Workspace (scratch, sized once) are kept apart: no
/// kernel allocates on the heap once the Workspace is made (docs/style.md §1, §7).

#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "common/eigen_types.h"
#include "multibody/euler_parameters.h"
#include "multibody/state_layout.h"

namespace ferro::multibody {

/// A frame F fixed on a body B: origin p_BF (m, in B) and axes R_BF (orthonormal).
struct BodyFrame {
  Vec3 p_BF{Vec3::Zero()};
  Mat3 R_BF{Mat3::Identity()};
};

/// A rigid body. Frame B has its origin at the centre of mass.
struct Body {
  std::string name{};
  SourceLocation where{};
  double mass{1.0};                    ///< m in kg, > 0.
  Mat3 I_Bcm_B{Mat3::Identity()};      ///< inertia at the cm in B, kg m², symmetric positive definite.
  Vec3 box_size{Vec3::Constant(0.2)};  ///< edge lengths of the box drawn in VTK (m), > 0.
};

/// A piecewise-linear table y(x) with x strictly increasing, extrapolated linearly beyond its
/// ends (from the end segments). An empty table means "not used".
struct Table {
  std::vector<double> x{};
  std::vector<double> y{};
  bool empty() const { return x.empty(); }
  /// y(x).
  double Eval(double x) const;
  /// ∫₀ˣ y(ξ) dξ (exact for the piecewise-linear function).
  double Integral(double x) const;
};

/// Prescribed motion of a driving constraint, relative to its value at t = 0:
/// g(t) = v t + ½ a t² + A sin(2π f t + φ) − A sin φ   (m or rad; SI).
struct Motion {
  double velocity{0.0};      ///< v in m/s or rad/s.
  double acceleration{0.0};  ///< a in m/s² or rad/s².
  double amplitude{0.0};     ///< A in m or rad.
  double frequency{0.0};     ///< f in Hz, ≥ 0.
  double phase{0.0};         ///< φ in rad.
  /// g, ġ, g̈ at time t.
  void Eval(double t, double* g, double* g_dot, double* g_ddot) const;
};

/// Kinematic joints and driving constraints (Nikravesh ch. 7). Each joint has a frame Fi on
/// body i and a frame Fj on body j (coincident in the assembled configuration); its axis is
/// the z axis of the frames.
enum class JointType {
  kSpherical,          ///< 3 equations: origins coincide.
  kRevolute,           ///< 5: spherical + z_i ∥ z_j (rotation about z only).
  kTranslational,      ///< 5: z_i ∥ z_j, no motion ⊥ z, no rotation about z (sliding along z).
  kCylindrical,        ///< 4: translational without the rotation lock (slide and turn about z).
  kUniversal,          ///< 4: spherical + x_i ⊥ y_j (the cross's arms are x_i and y_j).
  kFixed,              ///< 6: welded.
  kTranslationDriver,  ///< 1: z_iᵀ(p_Fj − p_Fi) = its initial value + g(t).
  kRotationDriver,     ///< 1: angle of x_j about z_i from x_i = its initial value + g(t).
};

/// The number of constraint equations of a joint type.
int NumEquations(JointType type);
/// "revolute", ... (the model-file spelling).
const char* JointTypeName(JointType type);

struct Joint {
  std::string name{};
  SourceLocation where{};
  JointType type{JointType::kSpherical};
  BodyIndex body_i{kGround};
  BodyIndex body_j{kGround};
  BodyFrame frame_i{};        ///< Fi on body i (in W for the ground).
  BodyFrame frame_j{};        ///< Fj on body j.
  Motion motion{};            ///< drivers only.
  double initial_value{0.0};  ///< drivers only: the driven coordinate at t = 0 (m or rad).
  int row{0};                 ///< first row in Φ (set by Model::Finalize).
};

/// Force elements. Every element reports its scalar force (N or N m), its stored energy (J)
/// and its dissipated power (W, ≥ 0) so that the energy balance can be checked.
enum class ForceType {
  /// Point-to-point spring–damper–actuator between p_Fi and p_Fj (Nikravesh §9.3):
  /// f = k (l − l0) + c l̇ + f_a, or the tables f_s(l − l0) and f_d(l̇); f > 0 pulls the
  /// points together (tension).
  kSpringDamper,
  /// Bushing: 6 axes of frame Fi; relative translation δ = R_WFiᵀ(p_Fj − p_Fi) and small
  /// relative rotation θ = log(R_FiFj); on body j: f = f0 − (K δ + C δ̇), t = −(K_r θ + C_r ω_rel),
  /// the opposite on body i, both at p_Fj (so Newton's third law holds exactly).
  kBushing,
  /// Linear springs k_1…k_n in series between two points, k = (Σ 1/k_i)⁻¹, with a damper c in
  /// parallel to the chain (a traction rod: two rubber bushings and the rod).
  kSeriesSpring,
  /// Bump stop: gap g = z_iᵀ(p_Fj − p_Fi) − g0 along the z axis of Fi; once |g| exceeds the
  /// clearance, f = k (|g| − clearance) or the table f(|g| − clearance), plus c ġ while in
  /// contact (never pulling); both sides, or only g > 0 / g < 0.
  kBumpStop,
};
const char* ForceTypeName(ForceType type);

struct ForceElement {
  std::string name{};
  SourceLocation where{};
  ForceType type{ForceType::kSpringDamper};
  BodyIndex body_i{kGround};
  BodyIndex body_j{kGround};
  BodyFrame frame_i{};
  BodyFrame frame_j{};
  double stiffness{0.0};          ///< k in N/m, ≥ 0 (spring-damper, bump stop).
  double damping{0.0};            ///< c in N s/m, ≥ 0.
  double free_length{0.0};        ///< l0 in m, ≥ 0 (spring-damper, series); g0 for bump stops.
  double actuator_force{0.0};     ///< f_a in N (spring-damper).
  Table force_table{};            ///< f_s(δ) (N vs m): replaces k when not empty (also bump stops).
  Table damping_table{};          ///< f_d(l̇) (N vs m/s): replaces c when not empty.
  Vec6 stiffness6{Vec6::Zero()};  ///< bushing [kx ky kz (N/m), krx kry krz (N m/rad)].
  Vec6 damping6{Vec6::Zero()};    ///< bushing [cx cy cz (N s/m), crx cry crz (N m s/rad)].
  Vec3 preload{Vec3::Zero()};     ///< bushing: force f0 on body j at δ = 0, in Fi (N), e.g. a spring's static load.
  std::vector<double> series_stiffness{};  ///< k_i in N/m, > 0 (series springs).
  double clearance{0.0};                   ///< bump stop clearance in m, ≥ 0.
  int side{0};                             ///< bump stop: 0 both, +1 only g > 0, −1 only g < 0.
};

/// External loads on each body, at its centre of mass, in W (e.g. contact forces supplied
/// by another module at the communication times).
struct ExternalLoads {
  std::vector<Vec3> f_W{};  ///< (n_bodies) force in N.
  std::vector<Vec3> t_W{};  ///< (n_bodies) torque about the cm in N m.
};

/// The positions and velocities of all bodies at time t.
struct State {
  double t{0.0};
  VecX q{};  ///< (7 n_bodies) [p_WB, e0 e1 e2 e3] per body.
  VecX v{};  ///< (6 n_bodies) [v_WB (W), w_WB_B (B)] per body.
  /// Auxiliary first-order states integrated with the bodies (Simulator::SetAuxiliaryStates;
  /// empty unless a user adds some, e.g. the rail masses of a rigid track under the wheels).
  VecX aux{};
};

/// What a force element does at a State.
struct ForceOutput {
  double force{0.0};             ///< scalar force (N), the bushing's |f|.
  double deflection{0.0};        ///< l − l0, gap excess, or the bushing's |δ| (m).
  double energy{0.0};            ///< stored energy (J).
  double dissipated_power{0.0};  ///< W, ≥ 0 for dampers.
  double actuator_power{0.0};    ///< power delivered by actuators (W).
  Vec3 f_W{Vec3::Zero()};        ///< force on body j (W), N.
  Vec3 t_W{Vec3::Zero()};        ///< torque on body j (W), N m (bushings).
  Vec3 p_i_W{Vec3::Zero()};      ///< attachment points (W), m, for drawing.
  Vec3 p_j_W{Vec3::Zero()};
};

/// A joint's reaction on body j at the joint point p_Fj, in W.
struct JointReaction {
  Vec3 f_W{Vec3::Zero()};  ///< N
  Vec3 t_W{Vec3::Zero()};  ///< N m, about p_Fj.
};

/// Energies of the system (J).
struct Energy {
  double kinetic{0.0};
  double gravity{0.0};  ///< −Σ m gᵀ p_WB
  double elastic{0.0};
  double total() const { return kinetic + gravity + elastic; }
};

class Model;
struct ModelSpec;

/// All scratch of the kernels, sized once by Model::MakeWorkspace().
struct Workspace {
  std::vector<Mat3> R_WB{};                       ///< (n_bodies)
  std::vector<Vec3> w_WB_B{};                     ///< (n_bodies)
  VecX h{};                                       ///< (6 n) applied + gyroscopic forces.
  VecX vdot{};                                    ///< (6 n) accelerations.
  VecX phi{};                                     ///< (m) Φ
  VecX phi_dot{};                                 ///< (m) Φ̇
  VecX gamma{};                                   ///< (m) γ (before stabilisation)
  VecX lambda{};                                  ///< (m) multipliers
  VecX rhs{};                                     ///< (m)
  std::vector<Eigen::Matrix<double, 6, 12>> D{};  ///< (n_joints) rows × [body i | body j]
  MatX schur{};                                   ///< (m × m) D M⁻¹ Dᵀ
  Eigen::LLT<MatX> llt{};
  std::vector<ForceOutput> forces{};  ///< (n_elements)
  bool freeze_motion{false};          ///< drivers held at g(t) with ġ = g̈ = 0 (statics).
};

/// The compiled multibody model.
class Model {
 public:
  std::vector<Body> bodies{};
  std::vector<Joint> joints{};
  std::vector<ForceElement> elements{};
  Vec3 gravity_W{0.0, 0.0, -9.81};  ///< m/s²
  double baumgarte_alpha{10.0};     ///< α in 1/s, ≥ 0
  double baumgarte_beta{10.0};      ///< β in 1/s, ≥ 0

  int num_bodies() const { return static_cast<int>(bodies.size()); }
  /// Size of State::q: kPositionsPerBody per body.
  int num_positions() const { return kPositionsPerBody * num_bodies(); }
  /// Size of State::v (and of v̇, h): kVelocitiesPerBody per body.
  int num_velocities() const { return kVelocitiesPerBody * num_bodies(); }
  int num_constraints() const { return num_constraints_; }
  int BodyByName(const std::string& name) const;  ///< −1 if none.

  /// Sets the rows of the joints and the per-body joint lists; call after filling the vectors.
  void Finalize();
  /// A workspace sized for this model.
  Workspace MakeWorkspace() const;
  /// A zero-velocity state with every body at the origin, unrotated.
  State MakeState() const;

  /// Compiles a model spec (multibody/model_spec.h), as a model file describes it:
  ///   - expands the subsystem instances (recursively; names "instance.name"), placing each
  ///     subsystem's frame, and puts every body, joint and element in the world;
  ///   - checks the names (unique, defined, `ground` reserved, subsystems defined and not
  ///     including themselves), inertia tensors (positive definite, triangle inequality),
  ///     orientations (orthonormal matrices, unit Euler parameters), axes (non-zero, a universal
  ///     joint's arms perpendicular) and tables (at least 2 rows, x strictly increasing);
  ///   - computes the body-fixed frames of joints and elements, the free lengths left out (the
  ///     distance as assembled) and the default drawing boxes;
  ///   - checks that the constraint Jacobian has full row rank (redundant joints are errors) and
  ///     assembles the configuration: Φ = 0 to 1e-10 m, then Φ̇ = 0.
  /// Every problem goes to `diagnostics` at the location the spec records for its key (the key
  /// path relative to its file). When `diagnostics` holds errors already (a reader's), the
  /// checks still run, so that a file's problems are listed at once, but nothing is assembled.
  /// @param initial receives the assembled State at t = 0.
  /// @returns the model, or nullopt if `diagnostics` holds any error.
  /// @throws Error if spec.files is empty or a pointer is null (API misuse).
  static std::optional<Model> Build(const ModelSpec& spec, Diagnostics* diagnostics, State* initial);

  /* Joint/body incidence: for body b, the (joint index, side 0 = i / 1 = j) pairs. */
  const std::vector<std::vector<std::pair<int, int>>>& body_joints() const { return body_joints_; }
  const std::vector<Mat3>& inverse_inertia() const { return J_inv_; }

 private:
  int num_constraints_{0};
  std::vector<std::vector<std::pair<int, int>>> body_joints_{};
  std::vector<Mat3> J_inv_{};
};

/// Rotation matrices and body-frame angular velocities of all bodies.
void CalcKinematics(const Model& model, const State& state, Workspace* ws);

/// Φ, Φ̇, γ and the Jacobian blocks D of every joint (needs CalcKinematics).
void CalcConstraints(const Model& model, const State& state, Workspace* ws);

/// Force elements, gravity, external loads and gyroscopic terms into ws->h and ws->forces
/// (needs CalcKinematics). `loads` may be null.
void CalcAppliedForces(const Model& model, const State& state, const ExternalLoads* loads, Workspace* ws);

/// Everything: kinematics, constraints, forces, multipliers and accelerations ws->vdot.
/// @throws NumericalError if D M⁻¹ Dᵀ is not positive definite (singular configuration).
void CalcAccelerations(const Model& model, const State& state, const ExternalLoads* loads, Workspace* ws);

/// dq/dt from v: ṗ = ½ Lᵀ ω' (7 n).
void CalcPositionDerivative(const Model& model, const State& state, Eigen::Ref<VecX> qdot);

/// Joint reactions from ws->lambda (after CalcAccelerations); `out` has n_joints entries.
void CalcJointReactions(const Model& model, const State& state, const Workspace& ws, std::vector<JointReaction>* out);

/// Energies (after CalcAppliedForces for the elastic part).
Energy CalcEnergy(const Model& model, const State& state, const Workspace& ws);

/// Power of the external loads (W).
double CalcExternalPower(const Model& model, const State& state, const ExternalLoads& loads, const Workspace& ws);

/// The dense Jacobian D (m × 6n) (after CalcConstraints).
MatX DenseJacobian(const Model& model, const Workspace& ws);

/// Sets the initial_value of every driving constraint from `state` (so that g(t) is the
/// motion relative to the assembled configuration).
void InitializeDriverValues(Model* model, const State& state);

/// Checks that the constraint Jacobian has full row rank at `state` (FullPivLU). Each joint
/// whose equations do not raise the rank of those before it is reported, at its location,
/// as redundant (or conflicting) with a hint. @returns true if full rank.
bool CheckConstraintRank(const Model& model, const State& state, Diagnostics* diagnostics);

/// Moves q and v onto the constraints at state->t (Gauss–Newton, minimum-norm corrections):
/// Φ(q) = 0 to `tolerance` (m), then Φ̇ = 0.
/// @throws NumericalError naming the worst joint if Φ = 0 cannot be reached (conflicting
/// constraints or an assembly far from consistent).
void AssembleConfiguration(const Model& model, State* state, double tolerance = 1e-12, int max_iterations = 50);

/// Moves positions q (7 n) by increments dx (6 n, the layout of v: δp_W in m, then θ' in rad
/// in the body frame): p_WB += δp_W, and the Euler parameters are rotated by θ' (exactly,
/// math::RotateInBodyFrame). Allocation-free.
void AddPositionIncrement(const Model& model, const Eigen::Ref<const VecX>& dx, VecX* q);

/// p_WF and R_WF of a frame on a body (or on the ground).
void FrameInWorld(const Model& model, const State& state, const Workspace& ws, BodyIndex b, const BodyFrame& frame,
                  Vec3* p_WF, Mat3* R_WF);

}  // namespace ferro::multibody
