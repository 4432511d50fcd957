/// @file Tests of the multibody model file (io/mbs_model_file.h): a valid model gives the
/// bodies, frames and settings written; orientations and inertia in each form; subsystems placed
/// twice; --set overrides; the echo of a spec reads back as the same spec; the shipped examples
/// load; and every error path (undefined body, non-positive-definite inertia, non-orthonormal
/// frame, redundant joints, undefined, unreadable or self-including subsystem, keys of another
/// type, orientation forms, tables, wrong types, unknown keys) with its message and its
/// file:line (docs/style.md §6).

#include "io/mbs_model_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "../common/tolerance.h"

namespace ferro::io {
namespace {

namespace fs = std::filesystem;
namespace mb = ferro::multibody;

constexpr const char* kBase = R"(gravity: [0, 0, -9.81]
bodies:
  - name: arm
    mass: 2.0
    inertia: [0.1, 0.2, 0.25]
    position: [0.5, 0, 0]
  - name: bob
    mass: 1.0
    inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}
    position: [1.0, 0, 0]
    orientation: {rpy_deg: [0, 0, 90]}
joints:
  - name: pivot
    type: revolute
    body_i: ground
    body_j: arm
    at: [0, 0, 0]
    axis: [0, 1, 0]
force_elements:
  - name: spring
    type: spring_damper
    body_i: arm
    body_j: bob
    point_i: [0.5, 0, 0]
    point_j: [1.0, 0, 0]
    stiffness: 100
simulation:
  t_end: 2.0
  output_step: 0.01
)";

/* The 1-based line of the first line of `text` containing `needle`. */
int LineOf(const std::string& text, const std::string& needle) {
  const size_t pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

/* Parses `text` and returns every message (empty if none). */
std::string Errors(const std::string& text, const std::vector<schema::Override>& overrides = {}) {
  Diagnostics d;
  ParseMbsModel(text, "model.yaml", "", overrides, &d);
  return d.Format();
}

/* Expects one message containing `needle`, located at the line of `at` in `text`. */
void ExpectError(const std::string& text, const std::string& at, const std::string& needle) {
  const std::string errors = Errors(text);
  EXPECT_NE(errors.find(needle), std::string::npos) << errors;
  const std::string prefix = "model.yaml:" + std::to_string(LineOf(text, at)) + ":";
  EXPECT_NE(errors.find(prefix), std::string::npos) << "expected at " << prefix << "\n" << errors;
}

TEST(MbsModelFile, BaseModelGivesTheBodiesFramesAndSettings) {
  Diagnostics d;
  const MbsSpec spec = ParseMbsModel(kBase, "model.yaml", "", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  ASSERT_EQ(spec.model.num_bodies(), 2);
  EXPECT_EQ(spec.model.num_constraints(), 5);
  EXPECT_EQ(spec.model.bodies[1].name, "bob");
  EXPECT_DOUBLE_EQ(spec.simulation.t_end, 2.0);
  constexpr double kTol = 1e-12;
  /* The joint frame on the arm sits at the pivot, 0.5 m behind the arm's cm. */
  EXPECT_NEAR((spec.model.joints[0].frame_j.p_BF - Vec3(-0.5, 0, 0)).norm(), 0.0, kTol * ferro::test::TolScale());
  /* The bob's yaw of 90°: its x axis is the world y. */
  const Mat3 R = mb::RotationFromEulerParameters(spec.initial.q.segment<4>(10));
  EXPECT_NEAR((R.col(0) - Vec3::UnitY()).norm(), 0.0, kTol * ferro::test::TolScale());
  /* The free length defaults to the assembled distance, 0.5 m. */
  EXPECT_NEAR(spec.model.elements[0].free_length, 0.5, kTol * ferro::test::TolScale());
  EXPECT_NE(spec.resolved.find("t_end: 2"), std::string::npos) << spec.resolved;
}

/* The resolved echo is itself a model file: reading it back gives the same model (the
   vehicle: subsystems expanded, preloads, tables, series springs, bump stops). */
TEST(MbsModelFile, ResolvedEchoReadsBackToTheSameModel) {
  Diagnostics d;
  const MbsSpec a = LoadMbsModel(std::string(FERRO_EXAMPLES_DIR) + "/mbs-bogie/vehicle.yaml", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const MbsSpec b = ParseMbsModel(a.resolved, "resolved.yaml", "", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format() << a.resolved.substr(0, 2000);
  ASSERT_EQ(a.model.num_bodies(), b.model.num_bodies());
  ASSERT_EQ(a.model.joints.size(), b.model.joints.size());
  ASSERT_EQ(a.model.elements.size(), b.model.elements.size());
  constexpr double kTol = 1e-12;  // shortest round-trip number text; frames recomputed
  const double t = kTol * ferro::test::TolScale();
  EXPECT_LE((a.initial.q - b.initial.q).cwiseAbs().maxCoeff(), t);
  EXPECT_LE((a.initial.v - b.initial.v).cwiseAbs().maxCoeff(), t);
  for (size_t k = 0; k < a.model.joints.size(); ++k) {
    EXPECT_EQ(a.model.joints[k].name, b.model.joints[k].name);
    EXPECT_LE((a.model.joints[k].frame_j.p_BF - b.model.joints[k].frame_j.p_BF).norm(), t);
    EXPECT_LE((a.model.joints[k].frame_i.R_BF - b.model.joints[k].frame_i.R_BF).norm(), t);
  }
  for (size_t k = 0; k < a.model.elements.size(); ++k) {
    const auto& x = a.model.elements[k];
    const auto& y = b.model.elements[k];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.type, y.type);
    EXPECT_LE((x.frame_i.p_BF - y.frame_i.p_BF).norm() + (x.frame_j.p_BF - y.frame_j.p_BF).norm(), t) << x.name;
    EXPECT_LE((x.stiffness6 - y.stiffness6).norm() + (x.preload - y.preload).norm(), t) << x.name;
    EXPECT_EQ(x.series_stiffness, y.series_stiffness) << x.name;
    EXPECT_EQ(x.force_table.y, y.force_table.y) << x.name;
    EXPECT_EQ(x.damping_table.x, y.damping_table.x) << x.name;
    EXPECT_NEAR(x.free_length, y.free_length, t) << x.name;
  }
}

TEST(MbsModelFile, SetOverridesApplyBeforeReading) {
  Diagnostics d;
  const MbsSpec spec =
      ParseMbsModel(kBase, "model.yaml", "", {{"bodies[1].mass", "3.5"}, {"simulation.method", "bdf"}}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_DOUBLE_EQ(spec.model.bodies[1].mass, 3.5);
  EXPECT_EQ(spec.simulation.method, mb::SimulationConfig::Method::kBdf);
  const std::string errors = Errors(kBase, {{"bodies[1].mas", "3.5"}});
  EXPECT_NE(errors.find("<--set>"), std::string::npos) << errors;
  EXPECT_NE(errors.find("did you mean 'mass'"), std::string::npos) << errors;
}

TEST(MbsModelFile, OrientationAsMatrixAndEulerParameters) {
  const std::string m =
      Replace(kBase, "orientation: {rpy_deg: [0, 0, 90]}", "orientation: {matrix: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}");
  const std::string e = Replace(kBase, "orientation: {rpy_deg: [0, 0, 90]}",
                                "orientation: {euler_parameters: [0.70710678118654752, 0, 0, 0.70710678118654752]}");
  for (const std::string& text : {m, e}) {
    Diagnostics d;
    const MbsSpec spec = ParseMbsModel(text, "model.yaml", "", {}, &d);
    ASSERT_FALSE(d.has_errors()) << d.Format();
    const Mat3 R = mb::RotationFromEulerParameters(spec.initial.q.segment<4>(10));
    EXPECT_NEAR((R.col(0) - Vec3::UnitY()).norm(), 0.0, 1e-12 * ferro::test::TolScale());
  }
}

TEST(MbsModelFileErrors, JointNamingAnUndefinedBody) {
  const std::string text = Replace(kBase, "body_j: arm", "body_j: amr");
  ExpectError(text, "body_j: amr", "joints[0].body_j: body 'amr' is not defined; hint: did you mean 'arm'?");
}

TEST(MbsModelFileErrors, ElementNamingAnUndefinedBody) {
  const std::string text = Replace(kBase, "body_j: bob", "body_j: rotor");
  ExpectError(text, "body_j: rotor", "force_elements[0].body_j: body 'rotor' is not defined");
}

TEST(MbsModelFileErrors, NonPositiveDefiniteInertia) {
  const std::string text = Replace(kBase, "inertia: [0.1, 0.2, 0.25]", "inertia: [0.1, -0.2, 0.25]");
  ExpectError(text, "inertia: [0.1, -0.2", "bodies[0].inertia: expected a symmetric positive-definite inertia tensor");
  const std::string tri = Replace(kBase, "inertia: [0.1, 0.2, 0.25]", "inertia: [0.1, 0.1, 0.5]");
  ExpectError(tri, "inertia: [0.1, 0.1, 0.5]", "triangle inequality");
}

TEST(MbsModelFileErrors, NonOrthonormalFrame) {
  const std::string text = Replace(kBase, "orientation: {rpy_deg: [0, 0, 90]}",
                                   "orientation: {matrix: [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]}");
  ExpectError(text, "matrix:", "bodies[1].orientation.matrix: expected an orthonormal right-handed rotation matrix");
}

TEST(MbsModelFileErrors, RedundantJoint) {
  const std::string text = Replace(kBase, "force_elements:", R"(  - name: pivot_twice
    type: revolute
    body_i: ground
    body_j: arm
    at: [0, 0, 0]
    axis: [0, 1, 0]
force_elements:)");
  ExpectError(text, "- name: pivot_twice",
              "joints.pivot_twice: 5 of the 5 equations of this revolute joint repeat constraints");
}

TEST(MbsModelFileErrors, SubsystemUsedButNotDefined) {
  const std::string text = Replace(kBase, "joints:", R"(subsystems:
  bogie: {file: bogie.yaml}
instances:
  - {name: front, subsystem: bogei}
joints:)");
  ExpectError(
      text, "subsystem: bogei",
      "instances[0].subsystem: subsystem 'bogei' is not defined; expected one of {bogie}; hint: did you mean 'bogie'?");
}

TEST(MbsModelFileErrors, WrongTypesAndUnknownKeys) {
  ExpectError(Replace(kBase, "mass: 2.0", "mass: heavy"), "mass: heavy",
              "bodies[0].mass: expected a mass in kg > 0, got 'heavy'");
  ExpectError(Replace(kBase, "mass: 2.0", "mass: -2.0"), "mass: -2.0",
              "bodies[0].mass: expected a mass in kg > 0, got '-2.0'");
  ExpectError(Replace(kBase, "type: revolute", "type: revolut"), "type: revolut", "hint: did you mean 'revolute'?");
  ExpectError(Replace(kBase, "stiffness: 100", "stifness: 100"), "stifness: 100",
              "unknown key 'stifness' (did you mean 'stiffness'?)");
  ExpectError(Replace(kBase, "axis: [0, 1, 0]", "axis: [0, 1]"), "axis: [0, 1]",
              "joints[0].axis: expected a list of 3 numbers");
  ExpectError(Replace(kBase, "    axis: [0, 1, 0]\n", ""), "- name: pivot", "missing required key 'axis'");
}

TEST(MbsModelFileErrors, AllProblemsAreListedAtOnce) {
  const std::string text = Replace(Replace(kBase, "mass: 2.0", "mass: 0"), "body_j: bob", "body_j: nobody");
  Diagnostics d;
  ParseMbsModel(text, "model.yaml", "", {}, &d);
  EXPECT_EQ(d.error_count(), 2) << d.Format();
}

TEST(MbsModelFileErrors, KeysOfAnotherElementOrJointType) {
  ExpectError(Replace(kBase, "stiffness: 100", "stiffness: 100\n    stiffnesses: [1e6]"), "stiffnesses: [1e6]",
              "force_elements[0].stiffnesses: 'stiffnesses' is not a key of a spring_damper element; it applies to "
              "{series_spring}");
  ExpectError(Replace(kBase, "axis: [0, 1, 0]", "axis: [0, 1, 0]\n    axis_i: [1, 0, 0]"), "axis_i: [1, 0, 0]",
              "joints[0].axis_i: 'axis_i' is not a key of a revolute joint; it applies to {universal}");
  ExpectError(Replace(kBase, "axis: [0, 1, 0]", "axis: [0, 1, 0]\n    motion: {velocity: 1}"), "motion: {velocity: 1}",
              "joints[0].motion: 'motion' is not a key of a revolute joint; it applies to {translation_driver, "
              "rotation_driver}");
}

TEST(MbsModelFileErrors, OrientationFormsTablesAndSeriesSprings) {
  ExpectError(
      Replace(kBase, "orientation: {rpy_deg: [0, 0, 90]}", "orientation: {rpy_deg: [0, 0, 90], rpy: [0, 0, 1]}"),
      "orientation: {rpy_deg",
      "bodies[1].orientation: expected exactly one of {rpy_deg, rpy, matrix, "
      "euler_parameters}, got {rpy_deg, rpy}");
  ExpectError(Replace(kBase, "orientation: {rpy_deg: [0, 0, 90]}", "orientation: {euler_parameters: [1, 0, 0, 0.1]}"),
              "euler_parameters:", "bodies[1].orientation.euler_parameters: expected unit Euler parameters");
  const std::string table = Replace(kBase, "stiffness: 100", "force_table: [[0, 0], [0.1, 10],\n      [0.05, 20]]");
  ExpectError(table, "[0.05, 20]",
              "force_elements[0].force_table[2]: expected the first column to increase strictly, "
              "got 0.05 after 0.1");
  ExpectError(Replace(kBase, "stiffness: 100", "stiffness: 100\n    force_table: [[0, 0], [1, 5]]"),
              "force_table:", "force_elements[0].force_table: give either 'stiffness' or 'force_table', not both");
  ExpectError(Replace(kBase, "type: spring_damper", "type: series_spring"), "- name: spring",
              "force_elements[0].stiffness: 'stiffness' is not a key of a series_spring element");
  ExpectError(Replace(Replace(kBase, "type: spring_damper", "type: series_spring"), "stiffness: 100", "damping: 3"),
              "- name: spring", "force_elements[0].stiffnesses: expected a list of stiffnesses > 0 in N/m, got none");
  ExpectError(Replace(kBase, "type: revolute", "type: universal"), "- name: pivot",
              "joints[0].axis: 'axis' is not a key of a universal joint; it applies to");
}

TEST(MbsModelFile, InertiaAndBushingCoefficientsAsMaps) {
  const std::string text =
      Replace(Replace(kBase, "inertia: [0.1, 0.2, 0.25]", "inertia: {ixx: 0.1, iyy: 0.2, izz: 0.25, ixy: 0.01}"),
              "force_elements:\n", R"(force_elements:
  - {name: mount, type: bushing, body_i: ground, body_j: bob, at: [1, 0, 0], stiffness: {z: 5e5, rz: 10}, damping: [1, 2, 3, 4, 5, 6]}
)");
  Diagnostics d;
  const MbsSpec spec = ParseMbsModel(text, "model.yaml", "", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_EQ(spec.model.bodies[0].I_Bcm_B(0, 1), 0.01);
  EXPECT_EQ(spec.model.bodies[0].I_Bcm_B(1, 0), 0.01);
  ASSERT_EQ(spec.model.elements[0].type, mb::ForceType::kBushing);
  EXPECT_EQ(spec.model.elements[0].stiffness6, (Vec6() << 0, 0, 5e5, 0, 0, 10).finished());
  EXPECT_EQ(spec.model.elements[0].damping6, (Vec6() << 1, 2, 3, 4, 5, 6).finished());
  ExpectError(Replace(kBase, "inertia: [0.1, 0.2, 0.25]", "inertia: {ixx: 0.1, iyy: 0.2}"), "inertia: {ixx",
              "bodies[0].inertia: missing required key 'izz'");
}

/* The echo of a spec as read is a model file that reads back as the same spec (not the
   resolved model: subsystems and instances stay as written). */
TEST(MbsModelFile, EchoOfTheSpecReadsBackAsTheSameSpec) {
  Diagnostics d;
  const MbsSpec a = LoadMbsModel(std::string(FERRO_EXAMPLES_DIR) + "/mbs-slider-crank/slider_crank.yaml", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  mb::ModelSpec copy = a.spec;
  const std::string echo = schema::EchoSchema([&](schema::Archive* x) { DeclareMbsModel(x, &copy); });
  const MbsSpec b = ParseMbsModel(echo, "echo.yaml", "", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format() << echo;
  const auto& x = a.spec.files[0];
  const auto& y = b.spec.files[0];
  ASSERT_EQ(x.bodies.size(), y.bodies.size());
  for (size_t k = 0; k < x.bodies.size(); ++k) {
    EXPECT_EQ(x.bodies[k].position, y.bodies[k].position);
    EXPECT_EQ(x.bodies[k].orientation.roll_pitch_yaw, y.bodies[k].orientation.roll_pitch_yaw);
    EXPECT_EQ(x.bodies[k].box.has_value(), y.bodies[k].box.has_value());
  }
  ASSERT_EQ(x.joints.size(), y.joints.size());
  EXPECT_EQ(x.joints[2].axis_j, y.joints[2].axis_j);
  EXPECT_EQ(x.joints[4].motion.velocity, y.joints[4].motion.velocity);
  EXPECT_EQ(x.force_elements[0].free_length.has_value(), y.force_elements[0].free_length.has_value());
  EXPECT_EQ(a.resolved, b.resolved);
}

fs::path WriteFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

TEST(MbsSubsystems, OneDefinitionPlacedTwiceWithAttachingElements) {
  const fs::path dir = fs::temp_directory_path() / "ferro_mbs_subsystem_test";
  fs::remove_all(dir);
  WriteFile(dir / "parts" / "wheel.yaml", R"(bodies:
  - {name: hub, mass: 5, inertia: [0.2, 0.3, 0.2], position: [0.1, 0, 0]}
joints:
  - {name: axle, type: revolute, body_i: ground, body_j: hub, at: [0, 0, 0], axis: [0, 1, 0]}
)");
  const fs::path main = WriteFile(dir / "car.yaml", R"(subsystems:
  wheel: {file: parts/wheel.yaml}
instances:
  - {name: left, subsystem: wheel, position: [0, 1, 0]}
  - {name: right, subsystem: wheel, position: [0, -1, 0], orientation: {rpy_deg: [0, 0, 180]}}
force_elements:
  - {name: tie, type: spring_damper, body_i: left.hub, body_j: right.hub, point_i: [0.1, 1, 0], point_j: [-0.1, -1, 0], stiffness: 10}
)");
  Diagnostics d;
  const MbsSpec spec = LoadMbsModel(main.string(), {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  ASSERT_EQ(spec.model.num_bodies(), 2);
  EXPECT_EQ(spec.model.bodies[0].name, "left.hub");
  EXPECT_EQ(spec.model.bodies[1].name, "right.hub");
  EXPECT_EQ(spec.model.joints[1].name, "right.axle");
  constexpr double kTol = 1e-12;
  EXPECT_NEAR((spec.initial.q.segment<3>(0) - Vec3(0.1, 1, 0)).norm(), 0.0, kTol * ferro::test::TolScale());
  EXPECT_NEAR((spec.initial.q.segment<3>(7) - Vec3(-0.1, -1, 0)).norm(), 0.0, kTol * ferro::test::TolScale());
  /* The right instance is turned by 180°: its joint axis is −y in the world. */
  EXPECT_NEAR((spec.model.joints[1].frame_i.R_BF.col(2) - Vec3(0, -1, 0)).norm(), 0.0, kTol * ferro::test::TolScale());
  /* An error inside the subsystem file cites that file. */
  WriteFile(dir / "parts" / "wheel.yaml",
            "bodies:\n  - {name: hub, mass: 5, inertia: [0.2, 0.3, 0.2], positon: [0, 0, 0]}\n");
  Diagnostics d2;
  LoadMbsModel(main.string(), {}, &d2);
  EXPECT_NE(d2.Format().find("wheel.yaml:2:"), std::string::npos) << d2.Format();
  EXPECT_NE(d2.Format().find("did you mean 'position'"), std::string::npos) << d2.Format();
  /* A file that cannot be read is reported at its `file:` key, once for both instances. */
  fs::remove(dir / "parts" / "wheel.yaml");
  Diagnostics d3;
  LoadMbsModel(main.string(), {}, &d3);
  EXPECT_EQ(d3.error_count(), 1) << d3.Format();
  EXPECT_NE(d3.Format().find("car.yaml:2:17: error: subsystems.wheel.file: cannot read the subsystem file"),
            std::string::npos)
      << d3.Format();
  /* A subsystem that includes itself, through another file. */
  WriteFile(dir / "parts" / "wheel.yaml",
            "subsystems: {car: {file: ../car.yaml}}\ninstances:\n  - {name: again, subsystem: car}\n"
            "bodies:\n  - {name: hub, mass: 5, inertia: [0.2, 0.3, 0.2]}\n");
  Diagnostics d4;
  LoadMbsModel(main.string(), {}, &d4);
  EXPECT_NE(d4.Format().find("wheel.yaml:3:30: error: instances[0].subsystem: subsystem 'car' ("), std::string::npos)
      << d4.Format();
  EXPECT_EQ(d4.error_count(), 1) << d4.Format();  // once for both instances; nothing more about their bodies
}

/* `--set subsystems.<name>.file.<rest>=v` changes a value of the subsystem file (for every
   instance of it), nested files are reached through their own `subsystems.<name>.file.`, and an
   override that reaches no file is an error at "<--set>". */
TEST(MbsSubsystems, OverridesReachSubsystemFiles) {
  const fs::path dir = fs::temp_directory_path() / "ferro_mbs_subsystem_override_test";
  fs::remove_all(dir);
  WriteFile(dir / "parts" / "hub.yaml", "bodies:\n  - {name: cap, mass: 1, inertia: [0.1, 0.1, 0.1]}\n");
  WriteFile(dir / "parts" / "wheel.yaml", R"(subsystems:
  hub: {file: hub.yaml}
instances:
  - {name: h, subsystem: hub, position: [0, 0.5, 0]}
bodies:
  - {name: rim, mass: 5, inertia: [0.2, 0.3, 0.2]}
)");
  const fs::path main = WriteFile(dir / "car.yaml", R"(subsystems:
  wheel: {file: parts/wheel.yaml}
instances:
  - {name: left, subsystem: wheel, position: [0, 1, 0]}
  - {name: right, subsystem: wheel, position: [0, -1, 0]}
)");
  Diagnostics d;
  const MbsSpec spec = LoadMbsModel(main.string(),
                                    {{"subsystems.wheel.file.bodies[0].mass", "7.5"},
                                     {"subsystems.wheel.file.subsystems.hub.file.bodies[0].mass", "2.25"}},
                                    &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  ASSERT_EQ(spec.model.num_bodies(), 4);
  for (const auto& body : spec.model.bodies) {
    const bool is_rim = body.name.ends_with(".rim");
    EXPECT_EQ(body.mass, is_rim ? 7.5 : 2.25) << body.name;
  }
  Diagnostics unknown;
  LoadMbsModel(main.string(), {{"subsystems.wheeel.file.bodies[0].mass", "7.5"}}, &unknown);
  EXPECT_NE(unknown.Format().find("<--set>: error: subsystems.wheeel.file.bodies[0].mass: subsystem 'wheeel' is not "
                                  "defined in"),
            std::string::npos)
      << unknown.Format();
  EXPECT_NE(unknown.Format().find("did you mean 'wheel'?"), std::string::npos) << unknown.Format();
  Diagnostics bad_value;
  LoadMbsModel(main.string(), {{"subsystems.wheel.file.bodies[0].mass", "-1"}}, &bad_value);
  EXPECT_NE(bad_value.Format().find("<--set>"), std::string::npos) << bad_value.Format();
  EXPECT_NE(bad_value.Format().find("bodies[0].mass"), std::string::npos) << bad_value.Format();
}

TEST(MbsExamples, ShippedExamplesLoad) {
  for (const char* f : {"mbs-pendulum/pendulum.yaml", "mbs-slider-crank/slider_crank.yaml", "mbs-bogie/vehicle.yaml"}) {
    Diagnostics d;
    const MbsSpec spec = LoadMbsModel(std::string(FERRO_EXAMPLES_DIR) + "/" + f, {}, &d);
    EXPECT_FALSE(d.has_errors()) << f << "\n" << d.Format();
    EXPECT_GT(spec.model.num_bodies(), 0) << f;
  }
  Diagnostics d;
  const MbsSpec car = LoadMbsModel(std::string(FERRO_EXAMPLES_DIR) + "/mbs-bogie/vehicle.yaml", {}, &d);
  EXPECT_EQ(car.model.num_bodies(), 15);
  EXPECT_EQ(car.model.joints.size(), 8u);
  EXPECT_EQ(car.model.elements.size(), 74u);
}

/* The example car carries its static loads as bushing preloads: displaced 20 mm down and 5 mm
   sideways, the static solve must bring the carbody back to its assembled position (the
   preloads were computed by hand in make_vehicle.py from the masses). */
TEST(MbsExamples, VehiclePreloadsMakeTheAssembledConfigurationTheRestPosition) {
  Diagnostics d;
  const MbsSpec car = LoadMbsModel(std::string(FERRO_EXAMPLES_DIR) + "/mbs-bogie/vehicle.yaml", {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  mb::State s = car.initial;
  s.q[1] += 0.005;
  s.q[2] -= 0.02;
  const mb::StaticResult r = mb::SolveStaticEquilibrium(car.model, nullptr, mb::StaticConfig{}, &s);
  ASSERT_TRUE(r.converged) << r.residual;
  /* The preloads are rounded to 0.1 N on ~4e4–6e4 N loads over stiffnesses >= 2e5 N/m. */
  constexpr double kTol = 1e-5;  // m
  EXPECT_NEAR(s.q[1], 0.0, kTol * ferro::test::TolScale());
  EXPECT_NEAR(s.q[2], 1.8, kTol * ferro::test::TolScale());
}

}  // namespace
}  // namespace ferro::io
