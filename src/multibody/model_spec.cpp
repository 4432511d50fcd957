// Model::Build: a ModelSpec (model_spec.h) compiled into the Model and its assembled initial
// State, and ResolvedSpec, its inverse.

#include "multibody/model_spec.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "common/error.h"
#include "common/text.h"
#include "math/rotation.h"
#include "multibody/state_layout.h"

namespace ferro::multibody {
namespace {

/* Subsystems may contain subsystems, to this depth (a guard against cycles). */
constexpr int kMaxSubsystemDepth = 8;
/* Position tolerance of the assembly, m. */
constexpr double kAssemblyTolerance = 1e-10;

std::string Index(const std::string& path, std::size_t i) { return fmt::format("{}[{}]", path, i); }
std::string Child(const std::string& path, const std::string& key) { return path + "." + key; }

/* "; hint: did you mean 'x'?" for a likely typo of one of `names`, or "". */
std::string DidYouMean(const std::string& word, const std::vector<std::string>& names) {
  const auto close = ClosestMatch(word, names);
  return close ? fmt::format("; hint: did you mean '{}'?", *close) : std::string();
}

/* A rigid placement of a file's frame S in the world: p_W = p_WS + R_WS p_S. */
struct Placement {
  Vec3 p_WS{Vec3::Zero()};
  Mat3 R_WS{Mat3::Identity()};
  Vec3 Point(const Vec3& p_S) const { return p_WS + R_WS * p_S; }
  Vec3 Vector(const Vec3& u_S) const { return R_WS * u_S; }
  Placement Then(const Placement& inner) const { return {Point(inner.p_WS), R_WS * inner.R_WS}; }
};

/* A reference to a body by its full name, resolved once every body is known. */
struct BodyRef {
  std::string name{};
  std::string path{};
  SourceLocation where{};
};

/* Bodies, joints and elements in world coordinates, before the names are resolved. */
struct BodyDraft {
  Body body{};
  Vec3 p_WB{Vec3::Zero()};
  Mat3 R_WB{Mat3::Identity()};
  Vec3 v_W{Vec3::Zero()};
  Vec3 w_W{Vec3::Zero()};
};
/* The two ends of a joint or element: the bodies named and the frames Fi, Fj in the world. */
struct Ends {
  BodyRef i{}, j{};
  Vec3 p_WFi{Vec3::Zero()}, p_WFj{Vec3::Zero()};
  Mat3 R_WFi{Mat3::Identity()}, R_WFj{Mat3::Identity()};
};
struct JointDraft : Ends {
  Joint joint{};
};
struct ElementDraft : Ends {
  ForceElement element{};
  bool free_length_given{false};
};

/* The expansion of a spec into drafts: one walk over the files, instances placed recursively. */
class Compiler {
 public:
  Compiler(const ModelSpec& spec, Diagnostics* diagnostics) : spec_(spec), d_(diagnostics) {}

  std::vector<BodyDraft> bodies;
  std::vector<JointDraft> joints;
  std::vector<ElementDraft> elements;
  /* "instance." of the instances not expanded (their problem is reported): names inside them
     are not reported again as undefined. */
  std::vector<std::string> unexpanded;

  /* File `f` placed by X, its names prefixed: its bodies, then its instances (recursively),
     then its joints and elements (the order of the bodies, joints and elements in the model). */
  void Expand(int f, const std::string& prefix, const Placement& X, std::vector<int>* stack) {
    const ModelFileSpec& file = spec_.files[static_cast<std::size_t>(f)];
    for (std::size_t k = 0; k < file.bodies.size(); ++k) AddBody(file, k, prefix, X);
    for (std::size_t k = 0; k < file.instances.size(); ++k) AddInstance(file, k, prefix, X, stack);
    for (std::size_t k = 0; k < file.joints.size(); ++k) AddJoint(file, k, prefix, X);
    for (std::size_t k = 0; k < file.force_elements.size(); ++k) AddElement(file, k, prefix, X);
  }

 private:
  /* Reports a problem of a file once, however many instances of the file there are. */
  void Error(const ModelFileSpec& file, const std::string& path, const std::string& message) {
    if (!reported_.insert(file.file + '\n' + path + '\n' + message).second) return;
    d_->Error(Where(file, path), path, message);
  }
  static SourceLocation Where(const ModelFileSpec& file, const std::string& path) {
    return file.sources.Where(path, SourceLocation{file.file, 1, 1});
  }

  /* R_PF of an orientation, checked (orthonormal, unit). Reports and returns false if not. */
  bool Rotation(const ModelFileSpec& file, const std::string& path, const OrientationSpec& o, Mat3* R) {
    switch (o.form) {
      case OrientationSpec::Form::kIdentity: *R = Mat3::Identity(); return true;
      case OrientationSpec::Form::kRollPitchYaw:
        *R = RotationFromRollPitchYaw(o.roll_pitch_yaw[0], o.roll_pitch_yaw[1], o.roll_pitch_yaw[2]);
        return true;
      case OrientationSpec::Form::kEulerParameters: {
        const Vec4& p = o.euler_parameters;
        if (std::abs(p.norm() - 1.0) > kOrthonormalTolerance) {
          Error(file, Child(path, "euler_parameters"),
                fmt::format("expected unit Euler parameters (e0² + e1² + e2² + e3² = 1), got norm {:.9g}", p.norm()));
          return false;
        }
        *R = RotationFromEulerParameters(p);
        return true;
      }
      case OrientationSpec::Form::kMatrix: {
        const Mat3& M = o.matrix;
        const double err = (M.transpose() * M - Mat3::Identity()).cwiseAbs().maxCoeff();
        if (err > kOrthonormalTolerance || M.determinant() < 0.0) {
          Error(file, Child(path, "matrix"),
                fmt::format("expected an orthonormal right-handed rotation matrix (|RᵀR − I| <= {:g}, det = +1), "
                            "got |RᵀR − I| = {:.3g}, det = {:.6g}; hint: the columns are the frame's axes in the "
                            "parent frame",
                            kOrthonormalTolerance, err, M.determinant()));
          return false;
        }
        *R = M;
        return true;
      }
    }
    return false;
  }

  /* A direction, normalised; reports a zero vector. */
  bool Axis(const ModelFileSpec& file, const std::string& path, const Vec3& v, Vec3* out) {
    if (v.norm() < 1e-12) {
      Error(file, path, "expected a non-zero direction vector, got [0, 0, 0]");
      return false;
    }
    *out = v.normalized();
    return true;
  }

  BodyRef Ref(const ModelFileSpec& file, const std::string& path, const std::string& name, const std::string& prefix) {
    return BodyRef{name.empty() || name == kGroundName ? name : prefix + name, path, Where(file, path)};
  }

  void AddBody(const ModelFileSpec& file, std::size_t k, const std::string& prefix, const Placement& X) {
    const BodySpec& s = file.bodies[k];
    const std::string path = Index("bodies", k);
    BodyDraft d;
    d.body.where = Where(file, path);
    if (!s.name.empty()) {
      if (s.name == kGroundName)
        Error(file, Child(path, "name"), "'ground' is reserved for the fixed world; hint: rename the body");
      d.body.name = prefix + s.name;
    }
    d.body.mass = s.mass;
    const auto& v = s.inertia;
    Mat3 I;
    I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    Eigen::SelfAdjointEigenSolver<Mat3> es(I);
    const Vec3 ev = es.eigenvalues();
    if (!(ev.minCoeff() > 0.0)) {
      Error(file, Child(path, "inertia"),
            fmt::format("expected a symmetric positive-definite inertia tensor at the centre of mass, got "
                        "principal moments {:.6g}, {:.6g}, {:.6g} kg m²; hint: products of inertia are "
                        "ixy = −∫xy dm (the tensor's off-diagonal entries)",
                        ev[0], ev[1], ev[2]));
    } else if (ev[0] + ev[1] < ev[2] * (1.0 - 1e-9)) {
      Error(file, Child(path, "inertia"),
            fmt::format("expected principal moments that satisfy the triangle inequality (no real body "
                        "has I1 + I2 < I3), got {:.6g}, {:.6g}, {:.6g} kg m²",
                        ev[0], ev[1], ev[2]));
    } else {
      d.body.I_Bcm_B = I;
    }
    Mat3 R = Mat3::Identity();
    Rotation(file, Child(path, "orientation"), s.orientation, &R);
    if (s.box) {
      d.body.box_size = *s.box;
    } else {
      /* The box of uniform density with these principal moments. */
      const Vec3 Id = d.body.I_Bcm_B.diagonal();
      const double c = 6.0 / d.body.mass;
      d.body.box_size = Vec3(std::sqrt(std::max(1e-6, c * (Id[1] + Id[2] - Id[0]))),
                             std::sqrt(std::max(1e-6, c * (Id[0] + Id[2] - Id[1]))),
                             std::sqrt(std::max(1e-6, c * (Id[0] + Id[1] - Id[2]))));
    }
    d.p_WB = X.Point(s.position);
    d.R_WB = X.R_WS * R;
    d.v_W = X.Vector(s.velocity);
    d.w_W = X.Vector(s.angular_velocity);
    bodies.push_back(d);
  }

  void AddInstance(const ModelFileSpec& file, std::size_t k, const std::string& prefix, const Placement& X,
                   std::vector<int>* stack) {
    const InstanceSpec& s = file.instances[k];
    const std::string path = Index("instances", k);
    if (s.name.empty() || s.subsystem.empty()) return;  // the reader reported it
    const auto skip = [&] { unexpanded.push_back(prefix + s.name + "."); };
    std::vector<std::string> names;
    const SubsystemSpec* sub = nullptr;
    for (const auto& [name, spec] : file.subsystems) {
      names.push_back(name);
      if (name == s.subsystem) sub = &spec;
    }
    if (sub == nullptr) {
      Error(
          file, Child(path, "subsystem"),
          fmt::format("subsystem '{}' is not defined; expected one of {}{}", s.subsystem,
                      names.empty() ? std::string("the names under 'subsystems:' (there are none)") : JoinBraced(names),
                      DidYouMean(s.subsystem, names)));
      skip();
      return;
    }
    if (sub->file_index < 0 || sub->file_index >= static_cast<int>(spec_.files.size())) {
      skip();  // not loaded: the reader said why
      return;
    }
    const std::string& sub_file = spec_.files[static_cast<std::size_t>(sub->file_index)].file;
    if (static_cast<int>(stack->size()) > kMaxSubsystemDepth ||
        std::find(stack->begin(), stack->end(), sub->file_index) != stack->end()) {
      Error(file, Child(path, "subsystem"),
            fmt::format("subsystem '{}' ({}) includes itself (directly or through other subsystems)", s.subsystem,
                        sub_file));
      skip();
      return;
    }
    Placement local;
    local.p_WS = s.position;
    Rotation(file, Child(path, "orientation"), s.orientation, &local.R_WS);
    stack->push_back(sub->file_index);
    Expand(sub->file_index, prefix + s.name + ".", X.Then(local), stack);
    stack->pop_back();
  }

  void AddJoint(const ModelFileSpec& file, std::size_t k, const std::string& prefix, const Placement& X) {
    const JointSpec& s = file.joints[k];
    const std::string path = Index("joints", k);
    JointDraft d;
    d.joint.where = Where(file, path);
    if (!s.name.empty()) d.joint.name = prefix + s.name;
    d.joint.type = s.type;
    d.i = Ref(file, Child(path, "body_i"), s.body_i, prefix);
    d.j = Ref(file, Child(path, "body_j"), s.body_j, prefix);
    Mat3 R = Mat3::Identity();
    if (s.type == JointType::kUniversal) {
      Vec3 ai, aj;
      const bool has_i = Axis(file, Child(path, "axis_i"), s.axis_i, &ai);
      const bool has_j = Axis(file, Child(path, "axis_j"), s.axis_j, &aj);
      if (!has_i || !has_j) return;
      if (std::abs(ai.dot(aj)) > kOrthonormalTolerance) {
        Error(file, Child(path, "axis_j"),
              fmt::format("expected the arms of the cross to be perpendicular, got axis_i · axis_j = {:.6g}",
                          ai.dot(aj)));
        return;
      }
      R.col(0) = ai;
      R.col(1) = aj;
      R.col(2) = ai.cross(aj);
    } else if (s.type != JointType::kSpherical) {
      Vec3 axis;
      if (!Axis(file, Child(path, "axis"), s.axis, &axis)) return;
      std::optional<Vec3> x_hint;
      Vec3 xh;
      if (s.x_axis && Axis(file, Child(path, "x_axis"), *s.x_axis, &xh)) x_hint = xh;
      R = math::FrameWithZAxis(axis, x_hint);
    }
    d.joint.motion = s.motion;
    d.p_WFi = X.Point(s.at);
    d.p_WFj = d.p_WFi;
    d.R_WFi = X.R_WS * R;
    d.R_WFj = d.R_WFi;
    joints.push_back(d);
  }

  /* A table, checked: at least 2 rows, the first column strictly increasing. */
  bool ToTable(const ModelFileSpec& file, const std::string& path, const std::vector<std::array<double, 2>>& rows,
               Table* out) {
    if (rows.empty()) return true;
    if (rows.size() < 2) {
      Error(file, path, fmt::format("expected a table of at least 2 rows [x, f], got {} row", rows.size()));
      return false;
    }
    Table t;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (r > 0 && !(rows[r][0] > t.x.back())) {
        Error(file, Index(path, r),
              fmt::format("expected the first column to increase strictly, got {} after {}", rows[r][0], t.x.back()));
        return false;
      }
      t.x.push_back(rows[r][0]);
      t.y.push_back(rows[r][1]);
    }
    *out = t;
    return true;
  }

  void AddElement(const ModelFileSpec& file, std::size_t k, const std::string& prefix, const Placement& X) {
    const ForceElementSpec& s = file.force_elements[k];
    const std::string path = Index("force_elements", k);
    ElementDraft d;
    ForceElement& e = d.element;
    e.where = Where(file, path);
    if (!s.name.empty()) e.name = prefix + s.name;
    e.type = s.type;
    d.i = Ref(file, Child(path, "body_i"), s.body_i, prefix);
    d.j = Ref(file, Child(path, "body_j"), s.body_j, prefix);
    Vec3 pi = Vec3::Zero(), pj = Vec3::Zero();
    Mat3 R = Mat3::Identity();
    switch (s.type) {
      case ForceType::kSpringDamper:
      case ForceType::kSeriesSpring:
        pi = s.point_i;
        pj = s.point_j;
        d.free_length_given = s.free_length.has_value();
        e.free_length = s.free_length.value_or(0.0);
        e.damping = s.damping.value_or(0.0);
        if (s.type == ForceType::kSpringDamper) {
          e.stiffness = s.stiffness.value_or(0.0);
          e.actuator_force = s.actuator_force;
          ToTable(file, Child(path, "force_table"), s.force_table, &e.force_table);
          ToTable(file, Child(path, "damping_table"), s.damping_table, &e.damping_table);
          if (s.stiffness && !s.force_table.empty())
            Error(file, Child(path, "force_table"), "give either 'stiffness' or 'force_table', not both");
          if (s.damping && !s.damping_table.empty())
            Error(file, Child(path, "damping_table"), "give either 'damping' or 'damping_table', not both");
        } else {
          if (s.stiffnesses.empty())
            Error(file, Child(path, "stiffnesses"), "expected a list of stiffnesses > 0 in N/m, got none");
          e.series_stiffness = s.stiffnesses;
        }
        break;
      case ForceType::kBushing:
        pi = s.at;
        pj = pi;
        Rotation(file, Child(path, "orientation"), s.orientation, &R);
        e.stiffness6 = s.bushing_stiffness;
        e.damping6 = s.bushing_damping;
        e.preload = s.preload;
        break;
      case ForceType::kBumpStop: {
        pi = s.at;
        pj = pi;
        Vec3 axis = Vec3::UnitZ();
        Axis(file, Child(path, "axis"), s.axis, &axis);
        R = math::FrameWithZAxis(axis);
        e.clearance = s.clearance;
        e.stiffness = s.stiffness.value_or(0.0);
        ToTable(file, Child(path, "force_table"), s.force_table, &e.force_table);
        if (!s.stiffness && s.force_table.empty()) Error(file, path, "a bump stop needs 'stiffness' or 'force_table'");
        e.damping = s.damping.value_or(0.0);
        e.side = s.side;
        break;
      }
    }
    d.p_WFi = X.Point(pi);
    d.p_WFj = X.Point(pj);
    d.R_WFi = X.R_WS * R;
    d.R_WFj = d.R_WFi;
    elements.push_back(d);
  }

  const ModelSpec& spec_;
  Diagnostics* d_;
  std::set<std::string> reported_;
};

/* Resolves a body name to an index (kGround for "ground"); reports undefined names. */
bool Resolve(const BodyRef& ref, const std::map<std::string, int>& index, const std::vector<std::string>& names,
             const std::vector<std::string>& unexpanded, Diagnostics* diagnostics, BodyIndex* out) {
  if (ref.name.empty()) return false;
  if (ref.name == kGroundName) {
    *out = kGround;
    return true;
  }
  const auto it = index.find(ref.name);
  const auto inside = [&ref](const std::string& prefix) { return ref.name.rfind(prefix, 0) == 0; };
  if (it == index.end() && std::any_of(unexpanded.begin(), unexpanded.end(), inside)) return false;
  if (it == index.end()) {
    std::string hint = DidYouMean(ref.name, names);
    if (hint.empty())
      hint =
          "; hint: define it under 'bodies:' (or use 'ground'); bodies of a subsystem instance are named instance.body";
    diagnostics->Error(ref.where, ref.path, fmt::format("body '{}' is not defined{}", ref.name, hint));
    return false;
  }
  *out = BodyIndex{it->second};
  return true;
}

BodyFrame OnBody(const std::vector<BodyDraft>& bodies, BodyIndex b, const Vec3& p_WF, const Mat3& R_WF) {
  if (b.is_ground()) return BodyFrame{p_WF, R_WF};
  const BodyDraft& d = bodies[static_cast<std::size_t>(b.value)];
  return BodyFrame{d.R_WB.transpose() * (p_WF - d.p_WB), d.R_WB.transpose() * R_WF};
}

/* Both ends of a joint or element resolved to two different bodies, and its frames fixed on
   them. Returns false (after reporting) if they are not. */
template <typename Item>
bool Attach(const Ends& ends, const char* what, const std::vector<BodyDraft>& bodies,
            const std::map<std::string, int>& index, const std::vector<std::string>& names,
            const std::vector<std::string>& unexpanded, Diagnostics* diagnostics, Item* item) {
  BodyIndex bi, bj;
  const bool ok_i = Resolve(ends.i, index, names, unexpanded, diagnostics, &bi);
  const bool ok_j = Resolve(ends.j, index, names, unexpanded, diagnostics, &bj);
  if (!ok_i || !ok_j) return false;
  if (bi == bj) {
    diagnostics->Error(ends.j.where, ends.j.path,
                       fmt::format("a {} must connect two different bodies, got '{}' twice", what, ends.j.name));
    return false;
  }
  item->body_i = bi;
  item->body_j = bj;
  item->frame_i = OnBody(bodies, bi, ends.p_WFi, ends.R_WFi);
  item->frame_j = OnBody(bodies, bj, ends.p_WFj, ends.R_WFj);
  return true;
}

/* Reports names given twice in a list of joints or elements. */
template <typename Draft, typename Item>
void CheckUnique(const std::vector<Draft>& drafts, Item Draft::*item, const char* what, Diagnostics* diagnostics) {
  std::map<std::string, int> seen;
  for (const Draft& d : drafts) {
    const auto& x = d.*item;
    if (!x.name.empty() && !seen.emplace(x.name, x.where.line).second)
      diagnostics->Error(x.where, what, fmt::format("'{}' is defined twice (first at line {})", x.name, seen[x.name]));
  }
}

}  // namespace

std::optional<Model> Model::Build(const ModelSpec& spec, Diagnostics* diagnostics, State* initial) {
  FERRO_THROW_UNLESS(!spec.files.empty() && diagnostics != nullptr && initial != nullptr,
                     "expected a spec with its assembly file (files[0]), a Diagnostics and a State to fill");
  const ModelFileSpec& main = spec.files.front();
  Compiler c(spec, diagnostics);
  std::vector<int> stack{0};
  c.Expand(0, "", Placement{}, &stack);

  /* Names: unique bodies, joints and elements. */
  std::map<std::string, int> index;
  std::vector<std::string> names;
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    const Body& body = c.bodies[b].body;
    if (body.name.empty()) continue;
    if (!index.emplace(body.name, static_cast<int>(b)).second) {
      diagnostics->Error(body.where, "bodies",
                         fmt::format("body '{}' is defined twice (first at line {})", body.name,
                                     c.bodies[static_cast<std::size_t>(index[body.name])].body.where.line));
    }
    names.push_back(body.name);
  }
  if (c.bodies.empty() && !diagnostics->has_errors())
    diagnostics->Error(SourceLocation{main.file, 1, 1}, "bodies", "expected at least one body, got none");
  CheckUnique(c.joints, &JointDraft::joint, "joints", diagnostics);
  CheckUnique(c.elements, &ElementDraft::element, "force_elements", diagnostics);

  Model model;
  for (const BodyDraft& d : c.bodies) model.bodies.push_back(d.body);
  for (JointDraft& d : c.joints)
    if (Attach(d, "joint", c.bodies, index, names, c.unexpanded, diagnostics, &d.joint))
      model.joints.push_back(d.joint);
  for (ElementDraft& d : c.elements) {
    if (!Attach(d, "force element", c.bodies, index, names, c.unexpanded, diagnostics, &d.element)) continue;
    if ((d.element.type == ForceType::kSpringDamper || d.element.type == ForceType::kSeriesSpring) &&
        !d.free_length_given)
      d.element.free_length = (d.p_WFj - d.p_WFi).norm();  // unloaded as assembled
    model.elements.push_back(d.element);
  }
  model.gravity_W = spec.gravity_W;
  model.baumgarte_alpha = spec.simulation.baumgarte_alpha;
  model.baumgarte_beta = spec.simulation.baumgarte_beta;
  if (diagnostics->has_errors()) return std::nullopt;

  model.Finalize();
  State state = model.MakeState();
  for (int k = 0; k < model.num_bodies(); ++k) {
    const BodyIndex b{k};
    const BodyDraft& d = c.bodies[static_cast<std::size_t>(k)];
    Position(state.q, b) = d.p_WB;
    EulerParameters(state.q, b) = EulerParametersFromRotation(d.R_WB);
    Velocity(state.v, b) = d.v_W;
    AngularVelocity(state.v, b) = d.R_WB.transpose() * d.w_W;
  }
  if (!CheckConstraintRank(model, state, diagnostics)) return std::nullopt;
  InitializeDriverValues(&model, state);
  try {
    AssembleConfiguration(model, &state, kAssemblyTolerance);
  } catch (const NumericalError& e) {
    diagnostics->Error(SourceLocation{main.file, 0, 0}, "joints", e.what());
    return std::nullopt;
  }
  *initial = state;
  return model;
}

ModelSpec ResolvedSpec(const Model& model, const State& state, const SimulationSpec& simulation) {
  Workspace ws = model.MakeWorkspace();
  CalcKinematics(model, state, &ws);
  auto name_of = [&](BodyIndex b) {
    return b.is_ground() ? std::string(kGroundName) : model.bodies[static_cast<std::size_t>(b.value)].name;
  };
  auto copy_ends = [&name_of](const auto& item, auto* s) {
    s->name = item.name;
    s->type = item.type;
    s->body_i = name_of(item.body_i);
    s->body_j = name_of(item.body_j);
  };
  auto matrix = [](const Mat3& R) {
    OrientationSpec o;
    o.form = OrientationSpec::Form::kMatrix;
    o.matrix = R;
    return o;
  };
  auto rows = [](const Table& t) {
    std::vector<std::array<double, 2>> out;
    for (std::size_t k = 0; k < t.x.size(); ++k) out.push_back({t.x[k], t.y[k]});
    return out;
  };
  ModelSpec spec;
  spec.gravity_W = model.gravity_W;
  spec.simulation = simulation;
  spec.simulation.baumgarte_alpha = model.baumgarte_alpha;
  spec.simulation.baumgarte_beta = model.baumgarte_beta;
  ModelFileSpec& file = spec.files.front();
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[static_cast<std::size_t>(b)];
    const Mat3& I = body.I_Bcm_B;
    BodySpec s;
    s.name = body.name;
    s.mass = body.mass;
    s.inertia = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
    s.position = Position(state.q, BodyIndex{b});
    s.orientation = matrix(ws.R_WB[static_cast<std::size_t>(b)]);
    s.velocity = Velocity(state.v, BodyIndex{b});
    s.angular_velocity = ws.R_WB[static_cast<std::size_t>(b)] * AngularVelocity(state.v, BodyIndex{b});
    s.box = body.box_size;
    file.bodies.push_back(s);
  }
  for (const Joint& j : model.joints) {
    Vec3 p;
    Mat3 R;
    FrameInWorld(model, state, ws, j.body_i, j.frame_i, &p, &R);
    JointSpec s;
    copy_ends(j, &s);
    s.at = p;
    if (j.type == JointType::kUniversal) {
      s.axis_i = R.col(0);
      s.axis_j = R.col(1);
    } else if (j.type != JointType::kSpherical) {
      s.axis = R.col(2);
      s.x_axis = R.col(0);
    }
    s.motion = j.motion;
    file.joints.push_back(s);
  }
  for (const ForceElement& e : model.elements) {
    Vec3 p_i, p_j;
    Mat3 R_i, R_j;
    FrameInWorld(model, state, ws, e.body_i, e.frame_i, &p_i, &R_i);
    FrameInWorld(model, state, ws, e.body_j, e.frame_j, &p_j, &R_j);
    ForceElementSpec s;
    copy_ends(e, &s);
    switch (e.type) {
      case ForceType::kSpringDamper:
      case ForceType::kSeriesSpring:
        s.point_i = p_i;
        s.point_j = p_j;
        s.free_length = e.free_length;
        s.damping = e.damping;
        s.stiffnesses = e.series_stiffness;
        if (e.type == ForceType::kSpringDamper) {
          if (e.force_table.empty()) s.stiffness = e.stiffness;
          s.force_table = rows(e.force_table);
          if (!e.damping_table.empty()) s.damping.reset();
          s.damping_table = rows(e.damping_table);
          s.actuator_force = e.actuator_force;
        }
        break;
      case ForceType::kBushing:
        s.at = p_j;
        s.orientation = matrix(R_i);
        s.bushing_stiffness = e.stiffness6;
        s.bushing_damping = e.damping6;
        s.preload = e.preload;
        break;
      case ForceType::kBumpStop:
        s.at = p_j;
        s.axis = R_i.col(2);
        s.clearance = e.clearance;
        if (e.force_table.empty()) s.stiffness = e.stiffness;
        s.force_table = rows(e.force_table);
        s.damping = e.damping;
        s.side = e.side;
        break;
    }
    file.force_elements.push_back(s);
  }
  return spec;
}

}  // namespace ferro::multibody
