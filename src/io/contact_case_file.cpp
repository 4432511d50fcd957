#include "io/contact_case_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"
#include "contact/profile_reader.h"
#include "schema/schema.h"
#include "schema/yaml_util.h"

namespace ferro::io {
namespace {

namespace fs = std::filesystem;
using schema::Archive;
using schema::MapField;
using schema::NumberField;
using schema::TextField;

constexpr auto kMm = schema::kMillimetre;
const schema::Unit kNone = schema::kNoUnit;

const std::vector<std::pair<const char*, std::string>> kFormats = {
    {"auto", "auto"}, {"csv", "csv"}, {"en15302", "en15302"}, {"simpack", "simpack"}};

/* "1:40" → atan(1/40). The echo writes the ratio back as "1:N" (N rounded to 1e-6). */
bool ParseRatio(const std::string& t, double* angle) {
  const auto colon = t.find(':');
  if (colon == std::string::npos) return false;
  const auto a = schema::internal::ParseFiniteDouble(t.substr(0, colon)),
             b = schema::internal::ParseFiniteDouble(t.substr(colon + 1));
  if (!a || !b || !(*a > 0) || !(*b > 0)) return false;
  *angle = std::atan(*a / *b);
  return true;
}
std::string FormatRatio(double angle) {
  return angle == 0.0
             ? std::string("0")
             : fmt::format("\"1:{}\"", schema::internal::FormatDouble(std::round(1.0 / std::tan(angle) * 1e6) / 1e6));
}

/* flange_back_mm: auto → NaN (the profile's first point). */
bool ParseAuto(const std::string& t, double* x) {
  if (t != "auto") return false;
  *x = std::numeric_limits<double>::quiet_NaN();
  return true;
}
std::string FormatAuto(double x) { return std::isnan(x) ? std::string("auto") : std::string(); }

// The most steps a range swept in a case may take: each is a contact solution (a sweep step or
// a Δr point) or a conicity integration, so a tiny step in a legal range is refused here rather
// than overflowing a count or running for days.
constexpr double kMaxSweepSteps = 1e5;
constexpr double kMaxDeltaRPoints = 1e5;  // on each side of the centre: 30 mm at 0.3 µm
constexpr double kMaxAmplitudes = 1e4;

/* "" if `span` (m) in steps of `step` (m) takes at most `max_steps` steps, else the message. */
std::string CheckStepCount(double span, double step, double max_steps, const char* what) {
  const double steps = span / step;
  if (steps <= max_steps) return std::string();
  return fmt::format("expected at most {:.0f} {}, got {:.3g} ({:.6g} mm in steps of {:.3g} mm); make the step larger",
                     max_steps, what, steps, span * 1e3, step * 1e3);
}

// clang-format off
// The schema declaration below is a table, one key per call with its fields on a line or two;
// clang-format (14 to 19) would put every designated field on a line of its own.
void DeclareProfileRef(Archive* a, ContactCaseSpec::ProfileRef* r, const std::string* base_dir) {
  a->Text({.key = "profile", .value = &r->path, .required = true, .doc = "the profile file (formats: docs/contact.md)",
           .file_base_dir = base_dir});
  std::vector<std::string> formats;
  for (const auto& f : kFormats) formats.push_back(f.first);
  a->Text({.key = "format", .value = &r->format, .doc = "`auto`: by extension (.csv, .dat, .prw/.prr)",
           .choices = formats});
  a->Bool({.key = "mirror_y", .value = &r->mirror_y, .doc = "y → −y after the format's own conversion"});
  a->Number({.key = "smoothing_mm", .value = &r->smoothing, .noun = "a length", .unit = kMm, .range = schema::Within(0.0, 5.0),
             .doc = "Gaussian smoothing length (measured profiles); the left entry's value is used for both"});
}

void DeclareWheel(Archive* a, ContactCaseSpec* spec, int side, const std::string* base_dir) {
  DeclareProfileRef(a, &spec->wheel_refs[side], base_dir);
  a->Number({.key = "nominal_radius_mm", .value = &spec->setup.nominal_radius[side], .noun = "a radius", .unit = kMm,
             .range = schema::Above(0.0), .doc = "r0 at the tape circle", .usual = schema::Within(250.0, 650.0),
             .usual_why = "railway wheels are 0.5 to 1.3 m in diameter: a diameter given as the radius?"});
  a->Number({.key = "flange_back_mm", .value = &spec->setup.flange_back[side], .noun = "a position", .unit = kMm,
             .range = schema::Within(-200.0, 0.0), .doc = "y of the flange back in the profile frame (tape circle 70 mm from it for EN 13715 wheels)",
             .parse_alternative = ParseAuto, .format_alternative = FormatAuto,
             .alternative_doc = "or `auto` (the profile's first point)"});
  a->Number({.key = "tape_circle_y_mm", .value = &spec->wheel_refs[side].tape_circle_y, .noun = "a position", .unit = kMm,
             .range = schema::Within(-200.0, 200.0), .doc = "y of the tape circle in the file (e.g. 70 for a wheel measured from its flange back): the profile is shifted to put it at the origin of the profile frame, where r0 applies at z = 0"});
}

void DeclareRail(Archive* a, ContactCaseSpec* spec, int side, const std::string* base_dir) {
  DeclareProfileRef(a, &spec->rail_refs[side], base_dir);
  a->Number({.key = "inclination", .value = &spec->rail_refs[side].inclination, .noun = "an angle",
             .unit = schema::SiUnit("rad"), .range = {-0.2, 0.2, true, true}, .doc = "rotation of the rail profile (head towards the track centre); 0 for files already inclined; the same for both rails",
             .parse_alternative = ParseRatio, .format_alternative = FormatRatio,
             .alternative_doc = "or a ratio such as \"1:40\""});
}

/* `left` and `right`; the right side, if absent, is the left one. */
void DeclarePair(Archive* a, bool* right_given, const std::function<void(Archive*, int)>& side) {
  a->Map({.key = "left", .declare = [side](Archive* m) { side(m, 0); }, .required = true, .doc = "the left side"});
  a->Map({.key = "right", .declare = [side](Archive* m) { side(m, 1); }, .doc = "the right side (absent: as the left)",
          .present = right_given});
}

/* Moduli of wheel and rail materials (steels ~2.1e11 Pa): outside this range the value is in the
   wrong unit, not a material (200 Pa made a 10 kN wheel sink until the sweep failed, exit 1). */
constexpr schema::Range kPlausibleModulus{1e9, 1e13, false, false};

void DeclareMaterial(Archive* a, contact::ElasticMaterial* m) {
  a->Number({.key = "E", .value = &m->youngs_modulus, .noun = "a modulus", .unit = schema::SiUnit("Pa"),
             .range = kPlausibleModulus, .doc = "Young's modulus", .hint = "moduli are in Pa: 210 GPa is 2.1e11",
             .usual = schema::Within(1.9e11, 2.2e11), .usual_why = "wheels and rails are steel, about 2.1e11 Pa"});
  a->Number({.key = "nu", .value = &m->poisson_ratio, .noun = "a ratio", .range = schema::Within(0.0, 0.4999),
             .doc = "Poisson's ratio"});
}

void DeclareContact(Archive* a, contact::ContactModelParameters* p, bool* rail_material_given) {
  a->Map({.key = "wheel_material", .declare = [p](Archive* m) { DeclareMaterial(m, &p->wheel_material); },
          .doc = "elastic constants of the wheel"});
  a->Map({.key = "rail_material", .declare = [p](Archive* m) { DeclareMaterial(m, &p->rail_material); },
          .doc = "of the rail (absent: as the wheel)", .present = rail_material_given});
  schema::Choice<contact::NormalDampingLaw>(
      a, "normal_damping", &p->normal.law,
      {{"none", contact::NormalDampingLaw::kNone}, {"lankarani_nikravesh", contact::NormalDampingLaw::kLankaraniNikravesh},
       {"hunt_crossley", contact::NormalDampingLaw::kHuntCrossley}, {"flores", contact::NormalDampingLaw::kFlores},
       {"gonthier", contact::NormalDampingLaw::kGonthier}},
      "the hysteresis damping of the Hertz contact (docs/contact.md)");
  a->Number({.key = "restitution", .value = &p->normal.restitution, .noun = "a coefficient",
             .range = schema::AboveUpTo(0.0, 1.0), .doc = "coefficient of restitution e"});
  a->Number({.key = "min_impact_velocity", .value = &p->normal.min_impact_velocity, .noun = "a velocity",
             .unit = schema::SiUnit("m/s"), .range = schema::Above(0.0),
             .doc = "floor of δ̇⁻ (a rolling contact never impacts: with 0.01 m/s a contact that appears at a creeping approach speed gets an unbounded damping coefficient; docs/cosim.md §2)"});
  schema::Choice<contact::NormalModel>(
      a, "normal_model", &p->normal_model,
      {{"hertz", contact::NormalModel::kHertz}, {"kik_piotrowski", contact::NormalModel::kKikPiotrowski}},
      "the normal contact law: Hertz's ellipse at the deepest point, or the non-elliptic Kik–Piotrowski patch of the profiles' interpenetration, loaded at its pressure centre (docs/contact.md §3a)");
  a->Map({.key = "kik_piotrowski", .declare = [p](Archive* m) {
            m->Number({.key = "epsilon", .value = &p->kik_piotrowski.epsilon, .noun = "a factor",
                       .range = schema::AboveUpTo(0.0, 1.0),
                       .doc = "virtual penetration ε δ that bounds the patch (0.55 after Piotrowski & Kik 2008; 0.5 is exact for a circular Hertz contact)"});
            m->Integer({.key = "strips", .value = &p->kik_piotrowski.strips, .min = 4,
                        .max = contact::kMaxKikPiotrowskiStrips, .doc = "strips across the patch"});
          },
          .doc = "parameters of normal_model kik_piotrowski"});
  schema::Choice<contact::CreepModel>(
      a, "creep_model", &p->creep_model,
      {{"kalker_linear", contact::CreepModel::kKalkerLinear}, {"shen_hedrick_elkins", contact::CreepModel::kShenHedrickElkins},
       {"polach", contact::CreepModel::kPolach}, {"fastsim", contact::CreepModel::kFastsim}},
      "the tangential contact law (docs/contact.md)");
  a->Number({.key = "friction", .value = &p->friction, .noun = "a coefficient", .range = schema::Within(0.0, 10.0),
             .doc = "μ (μ0 for Polach)", .usual = schema::Within(0.05, 0.6),
             .usual_why = "wheel–rail adhesion runs from about 0.05 (wet leaves) to 0.5 (dry, clean)"});
  a->Map({.key = "polach", .declare = [p](Archive* m) {
            m->Number({.key = "k_a", .value = &p->polach.k_a, .noun = "a factor", .range = schema::AboveUpTo(0.0, 1.0),
                       .doc = "reduction in the adhesion area"});
            m->Number({.key = "k_s", .value = &p->polach.k_s, .noun = "a factor", .range = schema::AboveUpTo(0.0, 1.0),
                       .doc = "reduction in the slip area"});
            m->Number({.key = "A", .value = &p->polach.A, .noun = "a ratio", .range = schema::AboveUpTo(0.0, 1.0),
                       .doc = "μ∞/μ0"});
            m->Number({.key = "B", .value = &p->polach.B, .noun = "a rate", .unit = schema::SiUnit("s/m"),
                       .range = schema::AtLeast(0.0), .doc = "friction decrease with the slip velocity"});
            m->Bool({.key = "spin", .value = &p->polach.spin, .doc = "include spin (Polach 2005's extension)"});
          },
          .doc = "Polach's parameters (dry defaults, UNVERIFIED)"});
  a->Map({.key = "fastsim", .declare = [p](Archive* m) {
            // At most 1000 × 1000 cells: FASTSIM's cost is nx·ny per contact evaluation.
            m->Integer({.key = "nx", .value = &p->fastsim.nx, .min = 2, .max = 1000, .doc = "strips along x"});
            m->Integer({.key = "ny", .value = &p->fastsim.ny, .min = 2, .max = 1000, .doc = "strips along y"});
          },
          .doc = "FASTSIM's discretisation"});
}

void DeclareSweep(Archive* a, ContactSweepSpec* s) {
  a->Number({.key = "wheel_load", .value = &s->wheel_load, .noun = "a load", .unit = schema::SiUnit("N"),
             .range = schema::Above(0.0), .doc = "vertical load per wheel"});
  a->Number({.key = "speed", .value = &s->speed, .noun = "a speed", .unit = schema::SiUnit("m/s"),
             .range = schema::Above(0.0), .doc = "rolling speed"});
  a->Map({.key = "lateral_mm", .declare = [s](Archive* m) {
            m->Number({.key = "from", .value = &s->lateral_from, .noun = "a shift", .unit = kMm,
                       .range = schema::Within(-200.0, 200.0), .doc = "first lateral shift of the wheelset"});
            m->Number({.key = "to", .value = &s->lateral_to, .noun = "a shift", .unit = kMm,
                       .range = schema::Within(-200.0, 200.0), .doc = "last, ≥ from"});
            m->Number({.key = "step", .value = &s->lateral_step, .noun = "a step", .unit = kMm,
                       .range = schema::AboveUpTo(0.0, 50.0), .doc = "step"});
            m->Check("to", [s] { return s->lateral_to < s->lateral_from ? std::string("expected to >= from") : std::string(); });
            m->Check("step", [s] {
              return CheckStepCount(s->lateral_to - s->lateral_from, s->lateral_step, kMaxSweepSteps, "sweep steps");
            });
          },
          .doc = "the lateral shifts swept"});
  a->Map({.key = "yaw_mrad", .declare = [s](Archive* m) {
            m->Number({.key = "from", .value = &s->yaw_from, .noun = "a yaw", .unit = schema::kMilliradian,
                       .range = schema::Within(-200.0, 200.0), .doc = "yaw at the first shift"});
            m->Number({.key = "to", .value = &s->yaw_to, .noun = "a yaw", .unit = schema::kMilliradian,
                       .range = schema::Within(-200.0, 200.0), .doc = "at the last, linear in between"});
          },
          .doc = "the wheelset's yaw over the sweep"});
}

void DeclareConicity(Archive* a, ConicitySpec* c) {
  a->Number({.key = "lateral_range_mm", .value = &c->lateral_range, .noun = "a range", .unit = kMm,
             .range = schema::AboveUpTo(0.0, 30.0), .doc = "Δr(y) is computed on ±range"});
  a->Number({.key = "lateral_step_mm", .value = &c->lateral_step, .noun = "a step", .unit = kMm,
             .range = schema::AboveUpTo(0.0, 5.0), .doc = "step of Δr(y)"});
  a->Check("lateral_step_mm", [c] {
    return CheckStepCount(c->lateral_range, c->lateral_step, kMaxDeltaRPoints, "Δr(y) points on each side");
  });
  a->Map({.key = "amplitudes_mm", .declare = [c](Archive* m) {
            m->Number({.key = "from", .value = &c->amplitude_from, .noun = "an amplitude", .unit = kMm,
                       .range = schema::AboveUpTo(0.0, 30.0), .doc = "first amplitude of the equivalent conicity"});
            m->Number({.key = "to", .value = &c->amplitude_to, .noun = "an amplitude", .unit = kMm,
                       .range = schema::AboveUpTo(0.0, 30.0), .doc = "last, ≤ lateral_range_mm"});
            m->Number({.key = "step", .value = &c->amplitude_step, .noun = "a step", .unit = kMm,
                       .range = schema::AboveUpTo(0.0, 30.0), .doc = "step"});
            m->Check("to", [c] {
              return c->amplitude_to > c->lateral_range
                         ? fmt::format("expected an amplitude <= lateral_range_mm ({} mm), got {} mm",
                                       schema::internal::FormatDouble(c->lateral_range * 1e3),
                                       schema::internal::FormatDouble(c->amplitude_to * 1e3))
                         : std::string();
            });
            m->Check("from", [c] {
              return c->amplitude_from > c->amplitude_to
                         ? fmt::format("expected from <= to ({:.6g} mm), got {:.6g} mm", c->amplitude_to * 1e3,
                                       c->amplitude_from * 1e3)
                         : std::string();
            });
            m->Check("step", [c] {
              return CheckStepCount(c->amplitude_to - c->amplitude_from, c->amplitude_step, kMaxAmplitudes, "amplitudes");
            });
          },
          .doc = "the amplitudes of EN 15302's equivalent conicity"});
}

// clang-format on
/* Loads one profile file named in the case; its problems are cited at the `profile` key. */
void LoadProfile(const ContactCaseSpec::ProfileRef& ref, contact::ProfileKind kind, const SourceLocation& where,
                 contact::ProfilePoints* points, Diagnostics* d) {
  contact::ProfileReadOptions o;
  o.kind = kind;
  o.mirror_y = ref.mirror_y;
  o.referenced_from = where;
  for (size_t f = 0; f < kFormats.size(); ++f)
    if (kFormats[f].first == ref.format) o.format = static_cast<contact::ProfileFormat>(f);
  if (auto pts = contact::ReadProfileFile(ref.path, o, d)) {
    *points = *pts;
    for (double& y : points->y) y -= ref.tape_circle_y;
  }
}
// clang-format off

}  // namespace

void DeclareContactCase(schema::Archive* a, ContactCaseSpec* spec, const std::string* base_dir) {
  a->Map({.key = "wheelset", .declare = [=](Archive* m) {
            m->Number({.key = "back_to_back_mm", .value = &spec->setup.back_to_back, .noun = "a distance", .unit = kMm,
                       .range = schema::Above(0.0), .required = true, .doc = "flange-back distance"});
            m->Map({.key = "wheels", .declare = [=](Archive* w) {
                      DeclarePair(w, &spec->right_wheel_given, [=](Archive* x, int i) { DeclareWheel(x, spec, i, base_dir); });
                    },
                    .required = true, .doc = "the wheel profiles"});
          },
          .required = true, .doc = "the wheelset"});
  a->Map({.key = "track", .declare = [=](Archive* m) {
            m->Number({.key = "gauge_mm", .value = &spec->setup.gauge, .noun = "a gauge", .unit = kMm,
                       .range = schema::Above(0.0), .required = true, .doc = "distance between the gauge points"});
            m->Number({.key = "gauge_depth_mm", .value = &spec->setup.gauge_depth, .noun = "a depth", .unit = kMm,
                       .range = schema::AboveUpTo(0.0, 50.0), .doc = "gauge point below the top of rail"});
            m->Map({.key = "rails", .declare = [=](Archive* r) {
                      DeclarePair(r, &spec->right_rail_given, [=](Archive* x, int i) { DeclareRail(x, spec, i, base_dir); });
                    },
                    .required = true, .doc = "the rail profiles"});
          },
          .required = true, .doc = "the rails"});
  a->Map({.key = "contact", .declare = [=](Archive* m) { DeclareContact(m, &spec->parameters, &spec->rail_material_given); },
          .doc = "materials and contact laws"});
  a->Map({.key = "sweep", .declare = [=](Archive* m) { DeclareSweep(m, &spec->sweep); },
          .doc = "`ferro contact`: the wheelset shifted across the rails"});
  a->Map({.key = "conicity", .declare = [=](Archive* m) { DeclareConicity(m, &spec->conicity); },
          .doc = "`ferro conicity`: EN 15302 equivalent conicity"});
}
// clang-format on

std::vector<double> ContactSweepSpec::Lateral() const {
  std::vector<double> out;
  const int n = static_cast<int>(std::floor((lateral_to - lateral_from) / lateral_step + 1e-9));
  for (int k = 0; k <= n; ++k) out.push_back(lateral_from + k * lateral_step);
  return out;
}

double ContactSweepSpec::YawAt(int step, int n_steps) const {
  return n_steps <= 1 ? yaw_from : yaw_from + (yaw_to - yaw_from) * step / (n_steps - 1);
}

ContactCaseSpec ParseContactCase(const std::string& yaml_text, const std::string& virtual_path,
                                 const std::string& base_dir, const std::vector<schema::Override>& overrides,
                                 Diagnostics* diagnostics) {
  ContactCaseSpec spec;
  spec.file = virtual_path;
  const std::string base = base_dir.empty() ? std::string(".") : base_dir;
  schema::SourceMap sources;
  if (!schema::ParseAndReadSchema(
          yaml_text, virtual_path, overrides, [&](Archive* a) { DeclareContactCase(a, &spec, &base); }, diagnostics,
          &sources))
    return spec;
  auto& setup = spec.setup;
  if (!spec.right_wheel_given) {
    spec.wheel_refs[1] = spec.wheel_refs[0];
    setup.nominal_radius[1] = setup.nominal_radius[0];
    setup.flange_back[1] = setup.flange_back[0];
  }
  if (!spec.right_rail_given) spec.rail_refs[1] = spec.rail_refs[0];
  if (!spec.rail_material_given) spec.parameters.rail_material = spec.parameters.wheel_material;
  if (std::abs(spec.rail_refs[0].inclination - spec.rail_refs[1].inclination) > 1e-15)
    diagnostics->Error(sources.Where("track.rails.right.inclination"), "track.rails.right.inclination",
                       "expected the same inclination as the left rail (one inclination per track)");
  setup.rail_inclination = spec.rail_refs[0].inclination;
  setup.wheel_options.smoothing_length = spec.wheel_refs[0].smoothing;
  setup.rail_options.smoothing_length = spec.rail_refs[0].smoothing;
  if (diagnostics->has_errors()) return spec;
  for (int i = 0; i < 2; ++i) {
    const std::string side = i == 0 ? "left" : "right";
    const bool wheel_own = i == 0 || spec.right_wheel_given, rail_own = i == 0 || spec.right_rail_given;
    LoadProfile(spec.wheel_refs[i], contact::ProfileKind::kWheel,
                sources.Where("wheelset.wheels." + std::string(wheel_own ? side : "left") + ".profile"),
                &setup.wheel[i], diagnostics);
    LoadProfile(spec.rail_refs[i], contact::ProfileKind::kRail,
                sources.Where("track.rails." + std::string(rail_own ? side : "left") + ".profile"), &setup.rail[i],
                diagnostics);
  }
  return spec;
}

ContactCaseSpec LoadContactCase(const std::string& path, const std::vector<schema::Override>& overrides,
                                Diagnostics* diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics->Error({path, 0, 0}, "",
                       fmt::format("cannot read the case file '{}'; expected a readable YAML file", path));
    return {};
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseContactCase(text.str(), path, fs::path(path).parent_path().string(), overrides, diagnostics);
}

std::string FormatResolvedContactCase(const ContactCaseSpec& spec) {
  ContactCaseSpec copy = spec;
  copy.right_wheel_given = copy.right_rail_given = copy.rail_material_given = true;  // write both sides
  const std::string no_base;
  return "# Resolved contact case (defaults included)\n" +
         schema::EchoSchema([&](Archive* a) { DeclareContactCase(a, &copy, &no_base); });
}

}  // namespace ferro::io
