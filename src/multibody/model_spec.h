#pragma once
/// @file The multibody model specification: what a model file holds (docs/model-format.md,
/// "Multibody model files"), before it is compiled by Model::Build. SI units throughout (m, kg,
/// s, N, rad). io/ fills these structs from YAML (one declared schema, io/mbs_model_file.cpp)
/// and records where every key was written, so that the errors Build finds still cite the
/// user's line; a spec can as well be written in code.
///
/// Frames (docs/notation.md): every position, point and axis of a file is written in the frame
/// S of that file (the world W for the assembly file; the subsystem's own frame for a subsystem
/// file) at the assembled configuration. A subsystem instance places S in the frame of the file
/// that names it: p_P = p_PS + R_PS p_S. Build computes the body-fixed frames.
///
/// <pre>
///   ModelSpec ─ files[0]  the assembly file: bodies, joints, force_elements, subsystems, instances
///             ├ files[k]  the subsystem files the instances use (each file once)
///             ├ gravity_W
///             └ simulation (integrator and output settings)
/// </pre>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostics.h"
#include "common/eigen_types.h"
#include "multibody/euler_parameters.h"
#include "multibody/mbs_simulator.h"
#include "multibody/mbs_system.h"

namespace ferro::multibody {

/// The name of the fixed world in body references.
inline constexpr const char* kGroundName = "ground";

/// The orientation R_PF of a frame F in its parent frame P, in one of the forms a file may use.
struct OrientationSpec {
  enum class Form { kIdentity, kRollPitchYaw, kMatrix, kEulerParameters };
  Form form{Form::kIdentity};
  Vec3 roll_pitch_yaw{Vec3::Zero()};  ///< [roll, pitch, yaw] in rad: R = Rz(yaw) Ry(pitch) Rx(roll).
  /// Columns are F's axes in P: orthonormal and right-handed within kOrthonormalTolerance.
  Mat3 matrix{Mat3::Identity()};
  Vec4 euler_parameters{1.0, 0.0, 0.0, 0.0};  ///< [e0, e1, e2, e3], unit within kOrthonormalTolerance.
};

/// Tolerance on the orthonormality of a rotation matrix and the norm of Euler parameters given in
/// a spec (|RᵀR − I|, det; |‖p‖ − 1|): about the rounding of hand-written 7-digit values.
inline constexpr double kOrthonormalTolerance = 1e-6;

/// A rigid body; frame B has its origin at the centre of mass.
struct BodySpec {
  std::string name{};  ///< unique in its file; not "ground".
  double mass{1.0};    ///< m in kg, > 0.
  /// [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg m² at the centre of mass in B; Ixy is the tensor's
  /// entry (−∫xy dm). Symmetric positive definite, principal moments with I1 + I2 ≥ I3.
  std::array<double, 6> inertia{1.0, 1.0, 1.0, 0.0, 0.0, 0.0};
  Vec3 position{Vec3::Zero()};          ///< p_SBcm in m, in S.
  OrientationSpec orientation{};        ///< R_SB.
  Vec3 velocity{Vec3::Zero()};          ///< v_SBcm in m/s, in S.
  Vec3 angular_velocity{Vec3::Zero()};  ///< w_SB in rad/s, in S.
  /// Edge lengths of the box drawn in VTK (m, ≥ 0); absent: the box of uniform density with
  /// these principal moments.
  std::optional<Vec3> box{};
};

/// A joint or driving constraint between body_i and body_j at the point `at`. Its frame F has
/// the z axis `axis` and the x axis `x_axis` made orthogonal to it (a perpendicular of Build's
/// choice if absent); a universal joint's frame has x = axis_i, y = axis_j.
struct JointSpec {
  std::string name{};
  JointType type{JointType::kSpherical};
  std::string body_i{};  ///< a body of this file, "instance.body" of an instance, or "ground".
  std::string body_j{};
  Vec3 at{Vec3::Zero()};  ///< p_SF in m, in S.
  /// z of F in S (any length > 0): the rotation axis, sliding direction or driven direction.
  /// Needed by every type but spherical, universal and fixed (whose default is S's z axis).
  Vec3 axis{Vec3::UnitZ()};
  std::optional<Vec3> x_axis{};  ///< reference direction of F's x axis in S (rotation drivers measure from it).
  Vec3 axis_i{Vec3::UnitX()};    ///< universal: the cross's arm in body_i, in S.
  Vec3 axis_j{Vec3::UnitY()};    ///< universal: the cross's arm in body_j, ⊥ axis_i.
  Motion motion{};               ///< drivers: g(t), relative to the assembled configuration.
};

/// A force element between body_i and body_j (mbs_system.h, ForceType). Which members apply
/// depends on the type, as in the model file.
struct ForceElementSpec {
  std::string name{};
  ForceType type{ForceType::kSpringDamper};
  std::string body_i{};
  std::string body_j{};
  Vec3 point_i{Vec3::Zero()};  ///< spring_damper, series_spring: p_SFi in m, in S.
  Vec3 point_j{Vec3::Zero()};  ///< p_SFj.
  /// l0 in m, ≥ 0 (spring_damper, series_spring); absent: |p_Fj − p_Fi| as assembled.
  std::optional<double> free_length{};
  /// k in N/m, ≥ 0 (spring_damper, bump_stop). A spring_damper takes it or a force table.
  std::optional<double> stiffness{};
  /// c in N s/m, ≥ 0 (spring_damper, series_spring, bump_stop). A spring_damper takes it or a
  /// damping table.
  std::optional<double> damping{};
  double actuator_force{0.0};  ///< f_a in N (spring_damper).
  /// Rows [deflection m, force N] with the deflection strictly increasing (≥ 2 rows); empty:
  /// not given. A bump stop's deflection is counted beyond its clearance.
  std::vector<std::array<double, 2>> force_table{};
  std::vector<std::array<double, 2>> damping_table{};  ///< rows [velocity m/s, force N] (spring_damper).
  std::vector<double> stiffnesses{};                   ///< series_spring: k_i in N/m, > 0, at least one.
  Vec3 at{Vec3::Zero()};                               ///< bushing, bump_stop: p_SF in m, in S.
  OrientationSpec orientation{};                       ///< bushing: its axes R_SF.
  Vec6 bushing_stiffness{Vec6::Zero()};                ///< [kx ky kz (N/m), krx kry krz (N m/rad)], ≥ 0.
  Vec6 bushing_damping{Vec6::Zero()};                  ///< [cx cy cz (N s/m), crx cry crz (N m s/rad)], ≥ 0.
  Vec3 preload{Vec3::Zero()};                          ///< bushing: f0 on body_j at zero deflection, in F (N).
  Vec3 axis{Vec3::UnitZ()};                            ///< bump_stop: the direction of travel in S (fixed in body_i).
  double clearance{0.0};                               ///< bump_stop: m, ≥ 0.
  int side{0};                                         ///< bump_stop: 0 both, +1 only g > 0, −1 only g < 0.
};

/// A subsystem file named in `subsystems:`.
struct SubsystemSpec {
  std::string file{};  ///< as written (relative to the folder of the file that names it).
  int file_index{-1};  ///< its ModelFileSpec in ModelSpec::files; −1: not loaded (the reader said why).
};

/// A placed copy of a subsystem: its bodies, joints and elements are named "name.local_name".
struct InstanceSpec {
  std::string name{};
  std::string subsystem{};        ///< a name under `subsystems:` of the same file.
  Vec3 position{Vec3::Zero()};    ///< p_PS in m: the subsystem's frame S in the frame P of this file.
  OrientationSpec orientation{};  ///< R_PS.
};

/// One model file, in its own frame S.
struct ModelFileSpec {
  std::string file{};  ///< path, for messages.
  std::vector<BodySpec> bodies{};
  std::vector<JointSpec> joints{};
  std::vector<ForceElementSpec> force_elements{};
  std::vector<std::pair<std::string, SubsystemSpec>> subsystems{};  ///< name → file, in file order.
  std::vector<InstanceSpec> instances{};
  /// Where each key was written ("bodies[2].inertia", key paths relative to this file); Build
  /// cites these locations (the file's first line if a key is not recorded).
  SourceMap sources{};
};

/// Integrator and output settings of the assembly file.
struct SimulationSpec {
  SimulationConfig config{};       ///< t_end, output_step, method, tolerances (mbs_simulator.h).
  double baumgarte_alpha{10.0};    ///< α in 1/s, ≥ 0.
  double baumgarte_beta{10.0};     ///< β in 1/s, ≥ 0.
  bool static_equilibrium{false};  ///< solve the rest position before the run.
  int vtk_every{1};                ///< write VTK every N output steps (0 = none).
};

/// A whole model: the assembly file, the subsystem files it uses, gravity and the settings.
struct ModelSpec {
  std::vector<ModelFileSpec> files{ModelFileSpec{}};  ///< [0] the assembly file.
  Vec3 gravity_W{0.0, 0.0, -9.81};                    ///< m/s², in W.
  SimulationSpec simulation{};
};

/// The compiled model as a spec that Build compiles back into the same model: one file (the
/// subsystem instances expanded, their names "instance.name"), every position, point and axis in
/// the world at `state`, every orientation as a matrix, every free length given. `simulation`
/// is copied.
ModelSpec ResolvedSpec(const Model& model, const State& state, const SimulationSpec& simulation);

}  // namespace ferro::multibody
