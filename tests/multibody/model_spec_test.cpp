// Model::Build on specs written in code (multibody/model_spec.h): subsystem instances expanded
// with their names and placements, body-fixed frames of joints and elements, free lengths and
// drawing boxes left out, and the problems a spec can have (redundant joint, unknown body,
// reserved or repeated name, inertia, rotation, subsystem cycle), each reported with its key
// path and the location the spec records for it; ResolvedSpec builds back the same model.

#include "multibody/model_spec.h"

#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "../common/tolerance.h"

namespace ferro::multibody {
namespace {

/* Rounding of the frame products (a few operations on unit vectors). */
constexpr double kTol = 1e-14;

BodySpec MakeBody(const std::string& name, const Vec3& position) {
  BodySpec b;
  b.name = name;
  b.mass = 2.0;
  b.inertia = {0.1, 0.2, 0.25, 0.0, 0.0, 0.0};
  b.position = position;
  return b;
}

JointSpec Revolute(const std::string& name, const std::string& i, const std::string& j, const Vec3& at,
                   const Vec3& axis) {
  JointSpec s;
  s.name = name;
  s.type = JointType::kRevolute;
  s.body_i = i;
  s.body_j = j;
  s.at = at;
  s.axis = axis;
  return s;
}

/* A pendulum link (subsystem file "link.yaml": a body 0.5 m along x from its pivot at the
   origin of S) placed twice by the assembly file, turned by 90° about z the second time, with
   a spring between the two links' tips. */
ModelSpec TwoLinks() {
  ModelSpec spec;
  ModelFileSpec& main = spec.files[0];
  main.file = "model.yaml";
  main.subsystems = {{"link", SubsystemSpec{"link.yaml", 1}}};
  InstanceSpec left{"left", "link", Vec3(0, 1, 0), {}};
  InstanceSpec turned{"turned", "link", Vec3(0, -1, 0), {}};
  turned.orientation.form = OrientationSpec::Form::kRollPitchYaw;
  turned.orientation.roll_pitch_yaw = Vec3(0, 0, std::numbers::pi / 2);
  main.instances = {left, turned};
  ForceElementSpec spring;
  spring.name = "tie";
  spring.body_i = "left.arm";
  spring.body_j = "turned.arm";
  spring.point_i = Vec3(1, 1, 0);
  spring.point_j = Vec3(0, 0, 0);
  spring.stiffness = 10.0;
  main.force_elements = {spring};
  ModelFileSpec link;
  link.file = "link.yaml";
  link.bodies = {MakeBody("arm", Vec3(0.5, 0, 0))};
  link.joints = {Revolute("pivot", kGroundName, "arm", Vec3::Zero(), Vec3(0, 0, 2))};
  spec.files.push_back(link);
  return spec;
}

std::optional<Model> Build(const ModelSpec& spec, Diagnostics* d, State* s) { return Model::Build(spec, d, s); }

/* Every problem Build reports for a spec that must not build. */
std::string Problems(const ModelSpec& spec) {
  Diagnostics d;
  State s;
  EXPECT_FALSE(Build(spec, &d, &s).has_value());
  return d.Format();
}

TEST(ModelBuild, InstancesAreNamedAndPlacedAndFramesAreBodyFixed) {
  Diagnostics d;
  State s;
  const std::optional<Model> m = Build(TwoLinks(), &d, &s);
  ASSERT_TRUE(m.has_value()) << d.Format();
  ASSERT_EQ(m->num_bodies(), 2);
  EXPECT_EQ(m->bodies[0].name, "left.arm");
  EXPECT_EQ(m->bodies[1].name, "turned.arm");
  EXPECT_EQ(m->joints[1].name, "turned.pivot");
  EXPECT_EQ(m->elements[0].name, "tie");
  const double t = kTol * test::TolScale();
  /* The turned link's arm points along +y from its pivot at (0, -1, 0). */
  EXPECT_LE((s.q.segment<3>(7) - Vec3(0, -0.5, 0)).norm(), t);
  /* Its pivot frame sits 0.5 m behind the arm's centre of mass, its axis (normalised) is z. */
  EXPECT_LE((m->joints[1].frame_j.p_BF - Vec3(-0.5, 0, 0)).norm(), t);
  EXPECT_LE((m->joints[1].frame_i.R_BF.col(2) - Vec3::UnitZ()).norm(), t);
  EXPECT_LE((m->joints[1].frame_i.p_BF - Vec3(0, -1, 0)).norm(), t);  // on the ground: in W
  /* The spring's free length is its assembled length |(0,0,0) − (1,1,0)|, its ends body-fixed. */
  EXPECT_NEAR(m->elements[0].free_length, std::sqrt(2.0), t);
  EXPECT_LE((m->elements[0].frame_i.p_BF - Vec3(0.5, 0, 0)).norm(), t);
  /* No box given: the uniform box with the principal moments 0.1, 0.2, 0.25 kg m² of 2 kg. */
  EXPECT_NEAR(m->bodies[0].box_size.x(), std::sqrt(3.0 * (0.2 + 0.25 - 0.1)), t);
}

TEST(ModelBuild, RedundantJointIsReportedAtItsLocation) {
  ModelSpec spec = TwoLinks();
  ModelFileSpec& link = spec.files[1];
  link.joints.push_back(Revolute("pivot_twice", kGroundName, "arm", Vec3::Zero(), Vec3::UnitZ()));
  link.sources.Record("joints[1]", {"link.yaml", 12, 5});
  const std::string all = Problems(spec);
  EXPECT_NE(all.find("link.yaml:12:5: error: joints.left.pivot_twice: 5 of the 5 equations of this revolute joint "
                     "repeat constraints"),
            std::string::npos)
      << all;
}

TEST(ModelBuild, UnknownBodyIsReportedWithItsKeyPathLocationAndHint) {
  ModelSpec spec = TwoLinks();
  spec.files[0].force_elements[0].body_j = "turned.amr";
  spec.files[0].sources.Record("force_elements[0].body_j", {"model.yaml", 9, 42});
  spec.files[1].joints[0].body_j = "nothing";
  const std::string all = Problems(spec);
  EXPECT_NE(
      all.find("model.yaml:9:42: error: force_elements[0].body_j: body 'turned.amr' is not defined; hint: did you "
               "mean 'turned.arm'?"),
      std::string::npos)
      << all;
  /* A key with no recorded location is reported at its file's first line. */
  EXPECT_NE(all.find("link.yaml:1:1: error: joints[0].body_j: body 'left.nothing' is not defined; hint: define it"),
            std::string::npos)
      << all;
}

TEST(ModelBuild, EveryProblemOfTheSpecIsListed) {
  ModelSpec spec = TwoLinks();
  ModelFileSpec& main = spec.files[0];
  main.bodies = {MakeBody(kGroundName, Vec3::Zero()), MakeBody("box", Vec3::Zero()), MakeBody("box", Vec3::Zero())};
  main.bodies[1].inertia = {0.1, 0.1, 0.5, 0, 0, 0};
  main.bodies[2].orientation.form = OrientationSpec::Form::kMatrix;
  main.bodies[2].orientation.matrix(0, 1) = 0.1;
  main.instances.push_back(InstanceSpec{"third", "lnik", Vec3::Zero(), {}});
  spec.files[1].subsystems = {{"again", SubsystemSpec{"link.yaml", 1}}};
  spec.files[1].instances = {InstanceSpec{"loop", "again", Vec3::Zero(), {}}};
  const std::string all = Problems(spec);
  for (const char* needle :
       {"bodies[0].name: 'ground' is reserved for the fixed world",
        "bodies[1].inertia: expected principal moments that satisfy the triangle inequality",
        "bodies[2].orientation.matrix: expected an orthonormal right-handed rotation matrix",
        "bodies: body 'box' is defined twice",
        "instances[2].subsystem: subsystem 'lnik' is not defined; expected one of {link}; hint: did you mean 'link'?",
        "link.yaml:1:1: error: instances[0].subsystem: subsystem 'again' (link.yaml) includes itself"})
    EXPECT_NE(all.find(needle), std::string::npos) << needle << "\n" << all;
  EXPECT_EQ(all.find("includes itself", all.find("includes itself") + 1), std::string::npos) << "reported once\n"
                                                                                             << all;
}

TEST(ModelBuild, ResolvedSpecBuildsTheSameModel) {
  Diagnostics d;
  State s;
  const std::optional<Model> a = Build(TwoLinks(), &d, &s);
  ASSERT_TRUE(a.has_value()) << d.Format();
  const ModelSpec resolved = ResolvedSpec(*a, s, SimulationSpec{});
  ASSERT_EQ(resolved.files.size(), 1u);  // instances expanded
  State s2;
  const std::optional<Model> b = Build(resolved, &d, &s2);
  ASSERT_TRUE(b.has_value()) << d.Format();
  const double t = kTol * test::TolScale();
  EXPECT_LE((s.q - s2.q).cwiseAbs().maxCoeff(), t);
  ASSERT_EQ(a->joints.size(), b->joints.size());
  for (std::size_t k = 0; k < a->joints.size(); ++k) {
    EXPECT_EQ(a->joints[k].name, b->joints[k].name);
    EXPECT_LE((a->joints[k].frame_j.p_BF - b->joints[k].frame_j.p_BF).norm(), t);
    EXPECT_LE((a->joints[k].frame_i.R_BF - b->joints[k].frame_i.R_BF).norm(), t);
  }
  EXPECT_EQ(a->elements[0].free_length, b->elements[0].free_length);
  EXPECT_EQ(a->bodies[1].box_size, b->bodies[1].box_size);
}

}  // namespace
}  // namespace ferro::multibody
