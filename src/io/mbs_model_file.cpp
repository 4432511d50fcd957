#include "io/mbs_model_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "common/text.h"
#include "schema/schema.h"
#include "schema/yaml_util.h"

namespace ferro::io {
namespace {

namespace fs = std::filesystem;
namespace mb = ferro::multibody;
using schema::Archive;
using schema::NumbersField;
using Form = mb::OrientationSpec::Form;

const std::vector<std::pair<const char*, mb::JointType>> kJointTypes = {
    {"spherical", mb::JointType::kSpherical},
    {"revolute", mb::JointType::kRevolute},
    {"translational", mb::JointType::kTranslational},
    {"cylindrical", mb::JointType::kCylindrical},
    {"universal", mb::JointType::kUniversal},
    {"fixed", mb::JointType::kFixed},
    {"translation_driver", mb::JointType::kTranslationDriver},
    {"rotation_driver", mb::JointType::kRotationDriver}};

const std::vector<std::pair<const char*, mb::ForceType>> kElementTypes = {
    {"spring_damper", mb::ForceType::kSpringDamper},
    {"bushing", mb::ForceType::kBushing},
    {"series_spring", mb::ForceType::kSeriesSpring},
    {"bump_stop", mb::ForceType::kBumpStop}};

// clang-format off
// The schema declaration below is a table, one key per call with its fields on a line or two;
// clang-format (14 to 19) would put every designated field on a line of its own.
/* Three numbers: a position, velocity or direction in the file's frame. */
NumbersField Vector3(const char* key, Vec3* v, const char* unit, const char* doc, bool required = false) {
  return {.key = key, .values = v->data(), .count = 3, .unit = schema::SiUnit(unit), .required = required, .doc = doc};
}

/* An optional direction, point or box (absent: no value; see the spec). */
void OptionalVector3(Archive* a, const char* key, std::optional<Vec3>* v, const char* unit, schema::Range range,
                     const char* doc, const char* absent) {
  schema::OptionalValue(a, key, v, Vec3(Vec3::Zero()), [key, unit, range, doc](Archive* x, Vec3* value) {
    NumbersField f = Vector3(key, value, unit, doc);
    f.range = range;
    x->Numbers(f);
  }, absent);
}

void OptionalNumber(Archive* a, const char* key, std::optional<double>* v, const char* unit, const char* doc,
                    const char* absent) {
  schema::OptionalValue(a, key, v, 0.0, [key, unit, doc](Archive* x, double* value) {
    x->Number({.key = key, .value = value, .unit = schema::SiUnit(unit), .range = schema::AtLeast(0.0), .doc = doc});
  }, absent);
}

/* A list written only when it has items (and read as none when absent). */
void OptionalList(Archive* a, const schema::ListField& list, const char* absent = "none") {
  bool present = list.size() > 0;
  a->Optional({.key = list.key, .present = &present, .declare = [list](Archive* x) { x->List(list); }, .absent = absent});
}

/* A piecewise-linear table [[x, y], …]. */
void OptionalTable(Archive* a, const char* key, std::vector<std::array<double, 2>>* rows, const char* units,
                   const char* doc) {
  schema::ListField f = schema::ListOf(key, rows, [units](Archive* x, std::array<double, 2>* row) {
    x->Numbers({.key = "", .values = row->data(), .count = 2, .unit = schema::SiUnit(units)});
  }, doc);
  f.item_noun = "table row";
  OptionalList(a, f);
}

/* The forms of an orientation: exactly one of rpy_deg, rpy, matrix, euler_parameters. */
void DeclareOrientationForms(Archive* a, mb::OrientationSpec* o) {
  bool rpy_deg = false;  // read into roll_pitch_yaw (rad); echoed as rpy
  bool rpy = o->form == Form::kRollPitchYaw;
  bool matrix = o->form == Form::kMatrix;
  bool ep = o->form == Form::kEulerParameters;
  Vec3 degrees = o->roll_pitch_yaw;
  std::array<double, 9> rows{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows[static_cast<std::size_t>(3 * r + c)] = o->matrix(r, c);
  a->Optional({.key = "rpy_deg", .present = &rpy_deg, .declare = [&degrees](Archive* x) {
                 x->Numbers({.key = "rpy_deg", .values = degrees.data(), .count = 3, .unit = schema::kDegree,
                             .doc = "[roll, pitch, yaw]: R = Rz(yaw) Ry(pitch) Rx(roll)"});
               }});
  a->Optional({.key = "rpy", .present = &rpy, .declare = [o](Archive* x) {
                 x->Numbers({.key = "rpy", .values = o->roll_pitch_yaw.data(), .count = 3, .unit = schema::SiUnit("rad"),
                             .doc = "the same in radians"});
               }});
  a->Optional({.key = "matrix", .present = &matrix, .declare = [&rows](Archive* x) {
                 x->Numbers({.key = "matrix", .values = rows.data(), .count = 9,
                             .doc = "rows of R; its columns are the frame's axes (orthonormal within 1e-6, det +1)",
                             .columns = 3});
               }});
  a->Optional({.key = "euler_parameters", .present = &ep, .declare = [o](Archive* x) {
                 x->Numbers({.key = "euler_parameters", .values = o->euler_parameters.data(), .count = 4,
                             .doc = "[e0, e1, e2, e3], unit (within 1e-6)"});
               }});
  schema::ExactlyOne(a, {{"rpy_deg", &rpy_deg}, {"rpy", &rpy}, {"matrix", &matrix}, {"euler_parameters", &ep}});
  if (rpy_deg) o->roll_pitch_yaw = degrees;
  if (rpy_deg || rpy) o->form = Form::kRollPitchYaw;
  if (matrix) {
    o->form = Form::kMatrix;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) o->matrix(r, c) = rows[static_cast<std::size_t>(3 * r + c)];
  }
  if (ep) o->form = Form::kEulerParameters;
}

void DeclareOrientation(Archive* a, mb::OrientationSpec* o, const char* doc) {
  bool present = o->form != Form::kIdentity;
  a->Map({.key = "orientation", .declare = [o](Archive* m) { DeclareOrientationForms(m, o); }, .doc = doc,
          .present = &present, .flow_style = true});
}

void DeclareBody(Archive* a, mb::BodySpec* b) {
  a->Text({.key = "name", .value = &b->name, .required = true, .doc = "unique (`ground` is reserved for the fixed world)"});
  a->Number({.key = "mass", .value = &b->mass, .noun = "a mass", .unit = schema::SiUnit("kg"), .range = schema::Above(0.0),
             .required = true, .doc = "m", .usual = schema::AboveUpTo(0.0, 2e5),
             .usual_why = "heavier than a loaded freight wagon as one body: a mass in g?"});
  a->Numbers({.key = "inertia", .values = b->inertia.data(), .count = 3, .unit = schema::SiUnit("kg m²"),
              .required = true,
              .doc = "`[Ixx, Iyy, Izz]` or `{ixx, iyy, izz, ixy = 0, ixz = 0, iyz = 0}` at the centre of mass, in the "
                     "body frame; positive definite, I1 + I2 ≥ I3; `ixy` is the tensor's entry (−∫xy dm)",
              .components = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}, .required_components = 3});
  a->Numbers(Vector3("position", &b->position, "m", "the centre of mass"));
  DeclareOrientation(a, &b->orientation, "the body's axes (below); absent: the file's axes");
  a->Numbers(Vector3("velocity", &b->velocity, "m/s", "of the centre of mass, in the file's frame"));
  a->Numbers(Vector3("angular_velocity", &b->angular_velocity, "rad/s", "in the file's frame"));
  OptionalVector3(a, "box", &b->box, "m", schema::AtLeast(0.0), "edge lengths of the box drawn in VTK",
                  "the uniform box with these principal moments");
}

void DeclareMotion(Archive* a, mb::Motion* m) {
  a->Number({.key = "velocity", .value = &m->velocity, .unit = schema::SiUnit("m/s or rad/s"), .doc = "v"});
  a->Number({.key = "acceleration", .value = &m->acceleration, .unit = schema::SiUnit("m/s² or rad/s²"), .doc = "a"});
  a->Number({.key = "amplitude", .value = &m->amplitude, .unit = schema::SiUnit("m or rad"), .doc = "A"});
  a->Number({.key = "frequency_hz", .value = &m->frequency, .unit = schema::SiUnit("Hz"), .range = schema::AtLeast(0.0),
             .doc = "f"});
  a->Number({.key = "phase_deg", .value = &m->phase, .unit = schema::kDegree, .doc = "φ"});
}

/* The keys that depend on the joint's type. */
void DeclareJointKeys(Archive* a, mb::JointSpec* j, mb::JointType type) {
  using T = mb::JointType;
  if (type == T::kSpherical) return;
  if (type == T::kUniversal) {
    a->Numbers(Vector3("axis_i", &j->axis_i, "", "the cross's arm in body_i", true));
    a->Numbers(Vector3("axis_j", &j->axis_j, "", "the cross's arm in body_j, perpendicular to axis_i", true));
    return;
  }
  const bool driver = type == T::kTranslationDriver || type == T::kRotationDriver;
  a->Numbers(Vector3("axis", &j->axis, "",
                     type == T::kFixed ? "the z axis of the weld's frame (default: the file's axes)"
                     : driver          ? "the driven direction (translation_driver) or axis (rotation_driver)"
                                       : "the joint's z axis: the rotation axis (revolute, cylindrical), the sliding "
                                         "direction (translational, cylindrical)",
                     type != T::kFixed));
  OptionalVector3(a, "x_axis", &j->x_axis, "", schema::kAnyNumber,
                  "the reference direction of the joint's x axis (made ⊥ z); the rotation driver measures its angle from it",
                  "a perpendicular");
  if (driver)
    a->Map({.key = "motion", .declare = [j](Archive* m) { DeclareMotion(m, &j->motion); },
            .doc = "g(t) = v t + ½ a t² + A sin(2π f t + φ) − A sin φ in m or rad, relative to the assembled configuration",
            .flow_style = true});
}

void DeclareJoint(Archive* a, mb::JointSpec* j) {
  a->Text({.key = "name", .value = &j->name, .required = true, .doc = "unique"});
  schema::Choice<mb::JointType>(a, "type", &j->type, kJointTypes, "the keys of each type are below", true);
  a->Text({.key = "body_i", .value = &j->body_i, .required = true, .doc = "a body name or `ground`"});
  a->Text({.key = "body_j", .value = &j->body_j, .required = true, .doc = "another body name or `ground`"});
  a->Numbers(Vector3("at", &j->at, "m", "the joint point", true));
  schema::VariantOf(a, "type", j->type, kJointTypes, [j](mb::JointType t, Archive* x) { DeclareJointKeys(x, j, t); },
                    "joint");
}

/* Six bushing coefficients: a list or a map {x, y, z, rx, ry, rz}. */
NumbersField Six(const char* key, Vec6* v, const char* unit, bool required, const char* doc) {
  return {.key = key, .values = v->data(), .count = 6, .unit = schema::SiUnit(unit), .range = schema::AtLeast(0.0),
          .required = required, .doc = doc, .components = {"x", "y", "z", "rx", "ry", "rz"}};
}

/* The keys that depend on the element's type. */
void DeclareElementKeys(Archive* a, mb::ForceElementSpec* e, mb::ForceType type) {
  using T = mb::ForceType;
  switch (type) {
    case T::kSpringDamper:
    case T::kSeriesSpring:
      a->Numbers(Vector3("point_i", &e->point_i, "m", "attachment on body_i", true));
      a->Numbers(Vector3("point_j", &e->point_j, "m", "attachment on body_j", true));
      OptionalNumber(a, "free_length", &e->free_length, "m", "l0", "the assembled distance");
      if (type == T::kSeriesSpring) {
        schema::ListField k = schema::ListOf("stiffnesses", &e->stiffnesses, [](Archive* x, double* value) {
          x->Number({.key = "", .value = value, .unit = schema::SiUnit("N/m"), .range = schema::Above(0.0)});
        }, "[k1, k2, …] of the springs in series, at least one");
        k.item_noun = "stiffness";
        OptionalList(a, k, "required");
        OptionalNumber(a, "damping", &e->damping, "N s/m", "c, in parallel to the chain", "0");
        return;
      }
      OptionalNumber(a, "stiffness", &e->stiffness, "N/m", "k; or `force_table`", "0");
      OptionalTable(a, "force_table", &e->force_table, "m, N",
                    "[[deflection m, force N], …], the deflection increasing; replaces `stiffness`");
      OptionalNumber(a, "damping", &e->damping, "N s/m", "c; or `damping_table`", "0");
      OptionalTable(a, "damping_table", &e->damping_table, "m/s, N",
                    "[[velocity m/s, force N], …], the velocity increasing; replaces `damping`");
      a->Number({.key = "actuator_force", .value = &e->actuator_force, .unit = schema::SiUnit("N"),
                 .doc = "constant f_a, > 0 pulls the points together"});
      return;
    case T::kBushing:
      a->Numbers(Vector3("at", &e->at, "m", "the bushing's point", true));
      DeclareOrientation(a, &e->orientation, "the bushing's axes (as for bodies); absent: the file's axes");
      a->Numbers(Six("stiffness", &e->bushing_stiffness, "N/m, N m/rad", true, "[kx, ky, kz, krx, kry, krz] or a map of them"));
      a->Numbers(Six("damping", &e->bushing_damping, "N s/m, N m s/rad", false, "[cx, cy, cz, crx, cry, crz] or a map of them"));
      a->Numbers(Vector3("preload", &e->preload, "N",
                         "the force on body_j at zero deflection, in the bushing's axes (a spring's static load, so "
                         "that the model stands at rest as assembled)"));
      return;
    case T::kBumpStop:
      a->Numbers(Vector3("at", &e->at, "m", "the stop's point", true));
      a->Numbers(Vector3("axis", &e->axis, "", "the direction of travel, fixed in body_i", true));
      a->Number({.key = "clearance", .value = &e->clearance, .unit = schema::SiUnit("m"), .range = schema::AtLeast(0.0),
                 .doc = "free travel either side"});
      OptionalNumber(a, "stiffness", &e->stiffness, "N/m", "k beyond the clearance; or `force_table`", "—");
      OptionalTable(a, "force_table", &e->force_table, "m, N",
                    "[[deflection beyond the clearance m, force N], …]; replaces `stiffness`");
      OptionalNumber(a, "damping", &e->damping, "N s/m", "c, while in contact (never pulling)", "0");
      schema::Choice<int>(a, "side", &e->side, {{"both", 0}, {"positive", 1}, {"negative", -1}},
                          "which side stops: both, or only a positive / negative gap");
      return;
  }
}

void DeclareElement(Archive* a, mb::ForceElementSpec* e) {
  a->Text({.key = "name", .value = &e->name, .required = true, .doc = "unique"});
  schema::Choice<mb::ForceType>(a, "type", &e->type, kElementTypes, "the keys of each type are below", true);
  a->Text({.key = "body_i", .value = &e->body_i, .required = true, .doc = "a body name or `ground`"});
  a->Text({.key = "body_j", .value = &e->body_j, .required = true, .doc = "another body name or `ground`"});
  schema::VariantOf(a, "type", e->type, kElementTypes,
                    [e](mb::ForceType t, Archive* x) { DeclareElementKeys(x, e, t); }, "element");
}

void DeclareInstance(Archive* a, mb::InstanceSpec* s) {
  a->Text({.key = "name", .value = &s->name, .required = true, .doc = "its bodies, joints and elements are named `name.local_name`"});
  a->Text({.key = "subsystem", .value = &s->subsystem, .required = true, .doc = "a name under `subsystems`"});
  a->Numbers(Vector3("position", &s->position, "m", "the subsystem's frame in this file's frame"));
  DeclareOrientation(a, &s->orientation, "the subsystem's axes (as for bodies); absent: this file's axes");
}

/* The keys of every model file (assembly and subsystem files). */
void DeclareContent(Archive* a, mb::ModelFileSpec* f) {
  OptionalList(a, schema::ListOf("bodies", &f->bodies, DeclareBody, "rigid bodies; at least one in the whole model"));
  OptionalList(a, schema::ListOf("joints", &f->joints, DeclareJoint, "kinematic joints and driving constraints"));
  OptionalList(a, schema::ListOf("force_elements", &f->force_elements, DeclareElement,
                                 "spring–dampers, bushings, series springs, bump stops"));
  bool subsystems = !f->subsystems.empty();
  a->Optional({.key = "subsystems", .present = &subsystems, .declare = [f](Archive* x) {
                 schema::NamedMapsField n = schema::NamedMapsOf("subsystems", &f->subsystems, [](Archive* m, mb::SubsystemSpec* s) {
                   m->Text({.key = "file", .value = &s->file, .required = true, .doc = "relative to this file"});
                 }, "subsystem files by name: `{name: {file: path}}`");
                 n.item_noun = "subsystem";
                 x->NamedMaps(n);
               }, .absent = "none"});
  OptionalList(a, schema::ListOf("instances", &f->instances, DeclareInstance, "placed copies of subsystems"));
}

void DeclareSimulation(Archive* a, mb::SimulationSpec* s) {
  mb::SimulationConfig& c = s->config;
  a->Number({.key = "t_end", .value = &c.t_end, .noun = "an end time", .unit = schema::SiUnit("s"),
             .range = schema::AboveUpTo(0.0, 1e6), .doc = "end time"});
  a->Number({.key = "output_step", .value = &c.output_step, .noun = "an output step", .unit = schema::SiUnit("s"),
             .range = schema::AboveUpTo(0.0, 1e6), .doc = "communication interval (CSV rows, external-load updates)"});
  a->Check("output_step", [&c] {
    const double outputs = c.t_end / c.output_step;
    if (!(outputs > mb::kMaxOutputSamples)) return std::string();
    return fmt::format("too many output samples; expected t_end / output_step <= {:.0e}, got {}", mb::kMaxOutputSamples,
                       fmt::format("{:.6g}", outputs));
  });
  schema::Choice<mb::SimulationConfig::Method>(a, "method", &c.method,
                                               {{"adams", mb::SimulationConfig::Method::kAdams},
                                                {"bdf", mb::SimulationConfig::Method::kBdf}},
                                               "Adams–Moulton (non-stiff) or BDF (stiff)");
  a->Number({.key = "relative_tolerance", .value = &c.relative_tolerance, .range = schema::Above(0.0), .doc = "CVODE rtol"});
  a->Number({.key = "absolute_tolerance", .value = &c.absolute_tolerance, .unit = schema::SiUnit("m, m/s"),
             .range = schema::Above(0.0), .doc = "CVODE atol on positions and velocities"});
  a->Number({.key = "max_step", .value = &c.max_step, .unit = schema::SiUnit("s"), .range = schema::AtLeast(0.0),
             .doc = "largest internal step (0: no limit)"});
  int steps = static_cast<int>(c.max_steps_per_output);
  a->Integer({.key = "max_steps_per_output", .value = &steps, .min = 1, .doc = "CVODE steps allowed per output interval"});
  c.max_steps_per_output = steps;
  a->Number({.key = "baumgarte_alpha", .value = &s->baumgarte_alpha, .unit = schema::SiUnit("1/s"),
             .range = schema::AtLeast(0.0), .doc = "constraint stabilisation α"});
  a->Number({.key = "baumgarte_beta", .value = &s->baumgarte_beta, .unit = schema::SiUnit("1/s"),
             .range = schema::AtLeast(0.0), .doc = "constraint stabilisation β"});
  a->Bool({.key = "static_equilibrium", .value = &s->static_equilibrium,
           .doc = "solve the rest position before the run (velocities set to 0)"});
  a->Integer({.key = "vtk_every", .value = &s->vtk_every, .min = 0, .doc = "write VTK every N output steps (0: none)"});
}
// clang-format on

bool ReadText(const std::string& path, std::string* text) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;  // a folder opens as an empty stream
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

std::string Normal(const std::string& path) { return fs::path(path).lexically_normal().string(); }

/* The overrides of one file split into its own and those of the subsystem files it names:
   `subsystems.<name>.file.<rest>=v` is handed to subsystem <name>'s file as `<rest>=v` (so
   `subsystems.bogie.file.subsystems.box.file.<rest>` reaches a file the bogie file names). */
struct SplitOverrides {
  std::vector<schema::Override> own{};
  std::vector<std::pair<std::string, std::vector<schema::Override>>> by_subsystem{};
};

SplitOverrides SplitSubsystemOverrides(const std::vector<schema::Override>& overrides) {
  constexpr std::string_view kPrefix = "subsystems.";
  constexpr std::string_view kFile = ".file.";
  SplitOverrides out;
  for (const schema::Override& o : overrides) {
    const std::string& k = o.key_path;
    const std::size_t file_at =
        k.compare(0, kPrefix.size(), kPrefix) == 0 ? k.find(kFile, kPrefix.size()) : std::string::npos;
    if (file_at == std::string::npos || file_at == kPrefix.size()) {
      out.own.push_back(o);
      continue;
    }
    const std::string name = k.substr(kPrefix.size(), file_at - kPrefix.size());
    auto entry =
        std::find_if(out.by_subsystem.begin(), out.by_subsystem.end(), [&](const auto& e) { return e.first == name; });
    if (entry == out.by_subsystem.end()) entry = out.by_subsystem.insert(entry, {name, {}});
    entry->second.push_back(schema::Override{k.substr(file_at + kFile.size()), o.value});
  }
  return out;
}

/* Reports the subsystem overrides that reached no file: the name is not defined in file `f`,
   or no instance uses it (its file is never read). */
void ReportUnusedSubsystemOverrides(const mb::ModelFileSpec& file, const SplitOverrides& split,
                                    const std::vector<std::string>& delivered, Diagnostics* diagnostics) {
  std::vector<std::string> names;
  for (const auto& [name, sub] : file.subsystems) names.push_back(name);
  for (const auto& [name, overrides] : split.by_subsystem) {
    if (std::find(delivered.begin(), delivered.end(), name) != delivered.end()) continue;
    const std::string key = fmt::format("subsystems.{}.file.{}", name, overrides.front().key_path);
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      const auto match = ClosestMatch(name, names);
      diagnostics->Error(
          SourceLocation{schema::internal::kSetFile, 0, 0}, key,
          fmt::format("subsystem '{}' is not defined in {}; expected one of {}{}", name, file.file, JoinBraced(names),
                      match ? fmt::format("; hint: did you mean '{}'?", *match) : ""));
    } else {
      diagnostics->Error(SourceLocation{schema::internal::kSetFile, 0, 0}, key,
                         fmt::format("subsystem '{}' is used by no instance (its file is not read), or its file is "
                                     "already read under another subsystem name; set the value there",
                                     name));
    }
  }
}

/* Reads the subsystem files that the instances of file `f` use, each file once (by its path),
   and then theirs, applying `split.by_subsystem` to them. Names that are not defined are left to
   Model::Build to report. */
void LoadSubsystems(mb::ModelSpec* spec, std::size_t f, const std::string& base_dir, const SplitOverrides& split,
                    Diagnostics* diagnostics) {
  std::vector<std::string> delivered;  // subsystem names whose overrides reached their file
  std::vector<std::string> failed;     // reported once, not for every instance
  for (std::size_t k = 0; k < spec->files[f].instances.size(); ++k) {
    auto& subsystems = spec->files[f].subsystems;
    const std::string& wanted = spec->files[f].instances[k].subsystem;
    const auto s = std::find_if(subsystems.begin(), subsystems.end(), [&](const auto& e) { return e.first == wanted; });
    if (s == subsystems.end() || s->second.file_index >= 0 || s->second.file.empty() ||
        std::find(failed.begin(), failed.end(), wanted) != failed.end())
      continue;
    const std::size_t si = static_cast<std::size_t>(s - subsystems.begin());
    const std::string path = Normal((fs::path(base_dir) / s->second.file).string());
    int index = -1;
    for (std::size_t i = 0; i < spec->files.size(); ++i)
      if (Normal(spec->files[i].file) == path) index = static_cast<int>(i);
    if (index < 0) {
      const std::string key = fmt::format("subsystems.{}.file", wanted);
      std::string text;
      if (!ReadText(path, &text)) {
        std::error_code ec;
        diagnostics->Error(spec->files[f].sources.Where(key), key,
                           fmt::format("cannot read the subsystem file; expected a readable file, got '{}'{}", path,
                                       fs::is_directory(path, ec) ? " (a folder)" : ""));
        failed.push_back(wanted);
        continue;
      }
      mb::ModelFileSpec sub;
      sub.file = path;
      const auto given = std::find_if(split.by_subsystem.begin(), split.by_subsystem.end(),
                                      [&](const auto& e) { return e.first == wanted; });
      const SplitOverrides sub_split =
          SplitSubsystemOverrides(given == split.by_subsystem.end() ? std::vector<schema::Override>{} : given->second);
      if (given != split.by_subsystem.end()) delivered.push_back(wanted);
      if (!schema::ParseAndReadSchema(
              text, path, sub_split.own, [&sub](Archive* a) { DeclareMbsSubsystem(a, &sub); }, diagnostics,
              &sub.sources)) {
        failed.push_back(wanted);
        continue;
      }
      spec->files.push_back(std::move(sub));
      index = static_cast<int>(spec->files.size()) - 1;
      spec->files[f].subsystems[si].second.file_index = index;
      LoadSubsystems(spec, static_cast<std::size_t>(index), fs::path(path).parent_path().string(), sub_split,
                     diagnostics);
    } else {
      s->second.file_index = index;
    }
  }
  if (failed.empty()) ReportUnusedSubsystemOverrides(spec->files[f], split, delivered, diagnostics);
}

}  // namespace

void DeclareMbsSubsystem(Archive* a, mb::ModelFileSpec* file) { DeclareContent(a, file); }

void DeclareMbsModel(Archive* a, mb::ModelSpec* spec) {
  a->Numbers(Vector3("gravity", &spec->gravity_W, "m/s²", "g in the world (assembly file only)"));
  DeclareContent(a, &spec->files.front());
  a->Map({.key = "simulation",
          .declare = [spec](Archive* m) { DeclareSimulation(m, &spec->simulation); },
          .doc = "the integrator (CVODE) and the outputs (assembly file only)"});
}

std::string FormatResolvedMbsModel(const mb::Model& model, const mb::State& initial,
                                   const mb::SimulationSpec& simulation) {
  mb::ModelSpec resolved = mb::ResolvedSpec(model, initial, simulation);
  return schema::EchoSchema([&resolved](Archive* a) { DeclareMbsModel(a, &resolved); }) +
         fmt::format("# {} bodies, {} joints ({} constraint equations), {} force elements\n", model.num_bodies(),
                     model.joints.size(), model.num_constraints(), model.elements.size());
}

MbsSpec ParseMbsModel(const std::string& yaml_text, const std::string& virtual_path, const std::string& base_dir,
                      const std::vector<schema::Override>& overrides, Diagnostics* diagnostics) {
  MbsSpec out;
  mb::ModelSpec& spec = out.spec;
  spec.files.front().file = virtual_path;
  const SplitOverrides split = SplitSubsystemOverrides(overrides);
  if (!schema::ParseAndReadSchema(
          yaml_text, virtual_path, split.own, [&spec](Archive* a) { DeclareMbsModel(a, &spec); }, diagnostics,
          &spec.files.front().sources))
    return out;
  LoadSubsystems(&spec, 0, base_dir.empty() ? std::string(".") : base_dir, split, diagnostics);
  out.simulation = spec.simulation.config;
  out.static_equilibrium = spec.simulation.static_equilibrium;
  out.vtk_every = spec.simulation.vtk_every;
  std::optional<mb::Model> model = mb::Model::Build(spec, diagnostics, &out.initial);
  if (!model) return out;
  out.model = std::move(*model);
  out.resolved = FormatResolvedMbsModel(out.model, out.initial, spec.simulation);
  return out;
}

MbsSpec LoadMbsModel(const std::string& path, const std::vector<schema::Override>& overrides,
                     Diagnostics* diagnostics) {
  std::string text;
  if (!ReadText(path, &text)) {
    diagnostics->Error(SourceLocation{path, 0, 0}, "", "cannot read the model file");
    return {};
  }
  return ParseMbsModel(text, path, fs::path(path).parent_path().string(), overrides, diagnostics);
}

}  // namespace ferro::io
