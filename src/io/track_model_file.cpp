#include "io/track_model_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"
#include "io/irregularity_file.h"
#include "schema/yaml_util.h"
#include "track/alignment.h"
#include "track/irregularities.h"

namespace ferro::io {
namespace {

using schema::Archive;
using schema::ListField;
using schema::NumberField;
using schema::Range;
using schema::internal::FormatDouble;
using schema::internal::JoinKeyPath;
using track::RailGeometrySample;
using track::RailGeometrySpec;

/* Tolerance on lengths compared with each other (sum of track types vs geometry, rail ends),
   and on the unit length and orthogonality of the rail frames (t, n, b): the brief's 1e-6,
   about the rounding of a hand-written 7-digit table. */
constexpr double kLengthTolerance = 1e-6;  // m
constexpr double kFrameTolerance = 1e-6;   // dimensionless

/* At most this many frame problems are listed per rail (a wrong CSV repeats them per line). */
constexpr int kMaxSampleErrorsPerRail = 20;

const std::vector<std::string> kCsvColumns = {"s", "X", "Y", "Z", "tx", "ty", "tz", "nx", "ny", "nz", "bx", "by", "bz"};

/* Units of the file that are not SI (the conversions the hand-written reader did, bit for bit). */
constexpr double kPi = 3.14159265358979323846;
constexpr schema::Unit kDegree{"deg", kPi, 180.0, 180.0 / kPi};
constexpr schema::Unit kPermille{"‰", 1e-3, 1.0, 1e3};
schema::Unit Si(const char* name) { return schema::SiUnit(name); }
constexpr Range kBelowOne{0.0, 1.0, false, true};  // [0, 1)
constexpr Range kPoisson{0.0, 0.5, false, true};   // [0, 0.5)

/* Sizes a file may ask for: beyond them the mesh or the analysis does not fit in memory or time
   (each bound is far above the paper's models: 5 nodes per bay, 300 frequencies, 30 modes). */
constexpr long long kMaxNodesPerSegment = 1000;
constexpr long long kMaxModes = 1000;
constexpr long long kMaxFrequencies = 100000;
constexpr double kMaxTrackNodes = 2e6;
constexpr double kMaxFrequencyHz =
    1e5;  // a beam model of a track means nothing far above 10 kHz  // 12e6 DOFs: several GB for K, M and the factorisation
/* Moduli of the materials of a track (timber ~1e10 Pa, concrete ~4e10, steel 2.1e11): outside this
   range the value is in the wrong unit, not a material. */
constexpr Range kPlausibleModulus{1e8, 1e13, false, false};
constexpr const char* kModulusHint = "moduli are in Pa: 210 GPa is 2.1e11";
constexpr const char* kVerticalHint = "the vertical stiffness carries the track; a zero value leaves it unsupported";

int ErrorCount(const Diagnostics* d) { return d != nullptr ? d->error_count() : 0; }

/* "a:b" (b > 0) as a / b when that is within [0, 1); the echo writes the number. */
bool ParseRatio(const std::string& text, double* tan) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) return false;
  const auto a = schema::internal::ParseFiniteDouble(text.substr(0, colon));
  const auto b = schema::internal::ParseFiniteDouble(text.substr(colon + 1));
  if (!a || !b || !(*b > 0.0) || !(*a / *b >= 0.0 && *a / *b < 1.0)) return false;
  *tan = *a / *b;
  return true;
}

const std::vector<std::pair<const char*, track::RailSide>> kRailSides = {{"left", track::RailSide::kLeft},
                                                                         {"right", track::RailSide::kRight}};
const std::vector<std::pair<const char*, track::TransitionShape>> kShapes = {
    {"linear", track::TransitionShape::kLinear},
    {"clothoid", track::TransitionShape::kLinear},
    {"bloss", track::TransitionShape::kBloss},
    {"cosine", track::TransitionShape::kCosine},
    {"sinusoidal", track::TransitionShape::kSinusoidal}};
const std::vector<std::pair<const char*, track::IrregularityComponent>> kComponents = {
    {"vertical_profile", track::IrregularityComponent::kVerticalProfile},
    {"alignment", track::IrregularityComponent::kAlignment},
    {"cross_level", track::IrregularityComponent::kCrossLevel},
    {"gauge", track::IrregularityComponent::kGauge}};

/* A list whose items are declared by `item(a, &list, i)` (for defaults and checks that need the
   index or the items before). */
template <typename T, typename F>
ListField Items(const char* key, std::vector<T>* list, F item, const char* noun, const char* doc) {
  ListField f = schema::ListOf(
      key, list, [](Archive*, T*) {}, doc);
  f.item = [list, item](std::size_t i, Archive* a) { item(a, list, i); };
  f.item_noun = noun;
  return f;
}

/* The item's name (default `<prefix><i>`), which must differ from the names before it in `list`
   (`list_path`, for the message). */
template <typename T>
void DeclareName(Archive* a, std::vector<T>* list, std::size_t i, const char* prefix, const char* what,
                 const std::string& list_path, const char* doc, bool required = false) {
  T* item = &(*list)[i];
  if (item->name.empty() && !required) item->name = fmt::format("{}{}", prefix, i);
  a->Text({.key = "name", .value = &item->name, .required = required, .doc = doc});
  a->Check("name", [list, i, what, list_path] {
    for (std::size_t j = 0; j < i; ++j)
      if ((*list)[j].name == (*list)[i].name)
        return fmt::format("duplicate {} name; expected a name not used by {}[{}], got '{}'", what, list_path, j,
                           (*list)[i].name);
    return std::string();
  });
}

/* A value whose check needs other keys: reported at the key if the file has it, else at the map. */
void CheckValue(Archive* a, const char* key, bool given, const std::function<std::string()>& check) {
  a->Check(given ? key : "", check);
}

/* A number the file may leave out: `*present` says whether it has it; the echo writes it only
   then (a flag holding the spec's form for the echo may start true). */
void OptionalNumber(Archive* a, const NumberField& f, bool* present, const char* absent = "—") {
  a->Optional({.key = f.key, .present = present, .declare = [&f](Archive* x) { x->Number(f); }, .absent = absent});
}

/* ---------------------------------------------------------------------------------------- */
/* Beams and spring–dampers.                                                                 */

// clang-format off
// The schema declaration below is a table, one key per call with its fields on a line or two;
// clang-format (14 to 19) would put every designated field on a line of its own.
void DeclareRayleigh(Archive* a, track::RayleighSpec* r) {
  a->Locate("", &r->where);
  a->Number({.key = "mass_coefficient", .value = &r->mass_coefficient, .noun = "a coefficient", .unit = Si("1/s"),
             .range = schema::AtLeast(0.0), .doc = "a_M, the paper's **β** (multiplies M)"});
  a->Number({.key = "stiffness_coefficient", .value = &r->stiffness_coefficient, .noun = "a coefficient",
             .unit = Si("s"), .range = schema::AtLeast(0.0),
             .doc = "a_K, the paper's **α** (multiplies K; the paper writes C = αK + βM)"});
}

/* E, nu, A, Iyy, Izz, Ixx, density, G, rayleigh: of a rail type or a sleeper segment. */
void DeclareSection(Archive* a, track::BeamSectionSpec* s) {
  a->Locate("", &s->where);
  s->rayleigh.where = s->where;
  a->Number({.key = "E", .value = &s->E, .noun = "a Young's modulus", .unit = Si("Pa"), .range = kPlausibleModulus,
             .required = true, .doc = "Young's modulus (timber ~1e10, concrete ~4e10, steel 2.1e11)",
             .hint = kModulusHint});
  a->Number({.key = "nu", .value = &s->nu, .noun = "a Poisson's ratio", .range = kPoisson, .required = true,
             .doc = "Poisson's ratio"});
  a->Number({.key = "A", .value = &s->A, .noun = "an area", .unit = Si("m²"), .range = schema::Above(0.0),
             .required = true, .doc = "cross-section area"});
  a->Number({.key = "Iyy", .value = &s->I_vertical, .noun = "a second moment", .unit = Si("m⁴"),
             .range = schema::Above(0.0), .required = true,
             .doc = "second moment \"in the xz plane\": **vertical** bending (`I_vertical`)"});
  a->Number({.key = "Izz", .value = &s->I_lateral, .noun = "a second moment", .unit = Si("m⁴"),
             .range = schema::Above(0.0), .required = true,
             .doc = "second moment \"in the xy plane\": **lateral** bending, in the track plane (`I_lateral`)"});
  a->Number({.key = "Ixx", .value = &s->J_torsion, .noun = "a torsion constant", .unit = Si("m⁴"),
             .range = schema::Above(0.0), .required = true,
             .doc = "\"in the yz plane\": Saint-Venant **torsion** constant (`J_torsion`)"});
  a->Number({.key = "density", .value = &s->density, .noun = "a density", .unit = Si("kg/m³"),
             .range = schema::Within(0.0, 25000.0), .required = true,
             .doc = "mass density (the paper prints 7.806e-3 for UIC60; read 7806)"});
  a->Number({.key = "G", .value = &s->G, .noun = "a shear modulus", .unit = Si("Pa"), .range = kPlausibleModulus,
             .required = true, .doc = "shear (torsion) modulus", .hint = kModulusHint});
  a->Map({.key = "rayleigh", .declare = [s](Archive* m) { DeclareRayleigh(m, &s->rayleigh); },
          .doc = "per-element-type Rayleigh damping D_e = a_M·M_e + a_K·K_e (used when `damping.mode` is "
                 "`per_element_type`)", .flow_style = true});
}

/* Which beam a spring–damper supports: it decides what "rotational" and "torsional" mean. */
enum class Supported { kRail, kSleeper };

/* One 6-vector of a pad or foundation, in either form (not mixed):
     {traction, rotational, torsional}  (the paper's; echoed in the other form), or
     {x, y, z, rx, ry, rz}              (track frame). */
void DeclareSix(Archive* a, Vec6* v, Supported supported, bool stiffness) {
  static const char* const kTriple[] = {"traction", "rotational", "torsional"};
  static const char* const kSix[] = {"x", "y", "z", "rx", "ry", "rz"};
  const schema::Unit translation = Si(stiffness ? "N/m" : "N·s/m");
  const schema::Unit rotation = Si(stiffness ? "N·m/rad" : "N·m·s/rad");
  /* The vertical (z) translational stiffness carries the track: it must be > 0. */
  const Range vertical = stiffness ? schema::Above(0.0) : schema::AtLeast(0.0);
  const char* noun = stiffness ? "a stiffness" : "a damping";
  double triple[3] = {0.0, 0.0, 0.0};
  bool has_triple[3] = {false, false, false};
  bool has_six[6] = {true, true, true, true, true, true};
  Vec6 six = *v;
  static const char* const kTripleDoc[] = {
      "the paper's form: the three translations",
      "the paper's form: the two bending rotations of the supported beam (pads: ry, rz; foundations: rx, rz)",
      "the paper's form: the rotation about the supported beam's axis (pads: rx; foundations: ry)"};
  for (int i = 0; i < 3; ++i)
    OptionalNumber(a, {.key = kTriple[i], .value = &triple[i], .noun = noun, .unit = i == 0 ? translation : rotation,
               .range = i == 0 ? vertical : schema::AtLeast(0.0), .doc = kTripleDoc[i],
                    .hint = i == 0 && stiffness ? kVerticalHint : ""},
                   &has_triple[i]);
  static const char* const kSixDoc[] = {"the track-frame form (all six): along the track", "… lateral (left)",
                                        "… vertical", "… about x", "… about y", "… about z"};
  for (int i = 0; i < 6; ++i)
    OptionalNumber(a, {.key = kSix[i], .value = &six[i], .noun = noun, .unit = i < 3 ? translation : rotation,
               .range = i == 2 ? vertical : schema::AtLeast(0.0), .doc = kSixDoc[i],
                    .hint = i == 2 && stiffness ? kVerticalHint : ""},
                   &has_six[i]);
  a->Check("", [&] {
    std::vector<std::string> triple_given, six_given;
    for (int i = 0; i < 3; ++i)
      if (has_triple[i]) triple_given.emplace_back(kTriple[i]);
    for (int i = 0; i < 6; ++i)
      if (has_six[i]) six_given.emplace_back(kSix[i]);
    const std::string forms = "{traction, rotational, torsional} or {x, y, z, rx, ry, rz}";
    if (!triple_given.empty() && !six_given.empty()) {
      triple_given.insert(triple_given.end(), six_given.begin(), six_given.end());
      return fmt::format("mixes the two forms; expected either {}, got {}", forms, schema::internal::JoinBraced(triple_given));
    }
    if (triple_given.empty() && six_given.empty()) return fmt::format("expected either {}, got none of them", forms);
    const bool is_triple = !triple_given.empty();
    for (int i = 0; i < (is_triple ? 3 : 6); ++i) {
      const char* key = is_triple ? kTriple[i] : kSix[i];
      const auto& given = is_triple ? triple_given : six_given;
      if (std::find(given.begin(), given.end(), key) == given.end())
        return fmt::format("missing required key '{}'", key);
    }
    return std::string();
  });
  if (!(has_triple[0] || has_triple[1] || has_triple[2])) {
    *v = six;
  } else if (supported == Supported::kRail) {
    /* Rails lie along x: torsion is about x, bending about y and z. */
    *v << triple[0], triple[0], triple[0], triple[2], triple[1], triple[1];
  } else {
    /* Sleepers lie along y: torsion is about y, bending about x and z. */
    *v << triple[0], triple[0], triple[0], triple[1], triple[2], triple[1];
  }
}

void DeclareSpringDamper(Archive* a, track::SpringDamper6Spec* sd, Supported supported) {
  a->Locate("", &sd->where);
  a->Map({.key = "stiffness", .declare = [sd, supported](Archive* m) { DeclareSix(m, &sd->stiffness, supported, true); },
          .required = true, .doc = "N/m and N·m/rad, in one of the two forms", .flow_style = true});
  a->Map({.key = "damping", .declare = [sd, supported](Archive* m) { DeclareSix(m, &sd->damping, supported, false); },
          .doc = "N·s/m and N·m·s/rad, in one of the two forms; default zero", .flow_style = true});
}

/* ---------------------------------------------------------------------------------------- */
/* Data types (named maps).                                                                  */

void DeclareRailType(Archive* a, track::RailTypeSpec* r) {
  a->Locate("", &r->where);
  a->Text({.key = "code", .value = &r->code, .doc = "rail code, e.g. `UIC60` (informative); default: the type's name"});
  DeclareSection(a, &r->section);
  a->Number({.key = "inclination", .value = &r->inclination, .noun = "an inclination (tan of the rail cant)",
             .range = kBelowOne,
             .doc = "rail inclination (cant of the rail on its seat) as tan of the angle (`\"1:20\"` = 0.05); 0 = "
                    "upright (the paper). It tilts the rail's section axes (the head leans toward the track "
                    "centre); the pad's axes and offset stay in the track frame",
             .parse_alternative = ParseRatio, .alternative_doc = "or a ratio such as \"1:20\""});
  a->Number({.key = "centroid_height_above_pad", .value = &r->centroid_height_above_pad, .noun = "a height",
             .unit = Si("m"), .range = schema::AtLeast(0.0),
             .doc = "the pad acts this far below the rail's beam axis (rigid offset); 0 = planar grid (the paper)"});
}

void DeclareSleeperType(Archive* a, track::SleeperTypeSpec* t) {
  a->Locate("", &t->where);
  a->Number({.key = "spacing", .value = &t->spacing, .noun = "a spacing", .unit = Si("m"), .range = schema::Above(0.0),
             .required = true, .doc = "sleeper spacing a (\"sleepers distance\")", .usual = schema::Within(0.45, 0.85),
             .usual_why = "sleepers are laid about 0.6 m apart; a spacing in mm would be a thousand times more"});
  a->Integer({.key = "rail_nodes_between_sleepers", .value = &t->rail_nodes_between_sleepers, .min = 0,
              .max = kMaxNodesPerSegment, .required = true, .doc = "n: intermediate rail nodes per bay (the paper's 5 gives 6 elements of 0.1 m)"});
  a->Text({.key = "geometry", .value = &t->geometry, .required = true, .doc = "a `sleeper_geometries` name"});
  a->Map({.key = "pad", .declare = [t](Archive* m) { DeclareSpringDamper(m, &t->pad, Supported::kRail); },
          .required = true, .doc = "the rail pad, one at each rail seat (rail node ↔ sleeper node)"});
}

void DeclareSleeperGeometry(Archive* a, track::SleeperGeometrySpec* g) {
  a->Locate("", &g->where);
  a->Number({.key = "length", .value = &g->length, .noun = "a length", .unit = Si("m"), .range = schema::Above(0.0),
             .required = true, .doc = "A, sleeper length (> B + C)"});
  a->Number({.key = "rail_to_start", .value = &g->rail_to_start, .noun = "a length", .unit = Si("m"),
             .range = schema::Above(0.0), .required = true, .doc = "B, right rail seat to sleeper start"});
  a->Number({.key = "rail_to_end", .value = &g->rail_to_end, .noun = "a length", .unit = Si("m"),
             .range = schema::Above(0.0), .required = true, .doc = "C, left rail seat to sleeper end"});
  a->Check("length", [g] {
    if (!(g->length > 0.0 && g->rail_to_start > 0.0 && g->rail_to_end > 0.0)) return std::string();  // reported
    if (g->rail_to_start + g->rail_to_end < g->length) return std::string();
    return fmt::format("the rails do not fit; expected length > rail_to_start + rail_to_end = {} m, got {}",
                       FormatDouble(g->rail_to_start + g->rail_to_end), FormatDouble(g->length));
  });
  a->Map({.key = "mesh",
          .declare =
              [g](Archive* m) {
                m->Integer({.key = "start_intermediate_nodes", .value = &g->start_intermediate_nodes, .min = 0,
                            .max = kMaxNodesPerSegment,
                            .doc = "nodes added inside the start segment, evenly spaced"});
                m->Integer({.key = "middle_intermediate_nodes", .value = &g->middle_intermediate_nodes, .min = 0,
                            .max = kMaxNodesPerSegment,
                            .doc = "… inside the middle segment"});
                m->Integer({.key = "end_intermediate_nodes", .value = &g->end_intermediate_nodes, .min = 0,
                            .max = kMaxNodesPerSegment,
                            .doc = "… inside the end segment"});
              },
          .doc = "the sleeper's mesh", .flow_style = true});
  const std::pair<const char*, track::SleeperSectionSpec*> sections[] = {
      {"start", &g->start}, {"middle", &g->middle}, {"end", &g->end}};
  for (const auto& key_section : sections)  // (no structured binding: clang before 16 cannot capture one)
    a->Map({.key = key_section.first,
            .declare = [section = key_section.second](Archive* m) { DeclareSection(m, section); },
            .required = true,
            .doc = "the segment's section (for a beam along y: `Iyy` vertical bending, `Izz` bending in the track "
                   "plane, `Ixx` torsion)", .flow_style = true});
}

void DeclareFoundationType(Archive* a, track::FoundationTypeSpec* f) {
  a->Locate("", &f->where);
  DeclareSpringDamper(a, &f->support, Supported::kSleeper);
}

/* ---------------------------------------------------------------------------------------- */
/* Geometry: straight, rails, alignment.                                                     */

// clang-format on
/* Checks a rail's samples: at least 2, first at s = 0, s increasing, (t, n, b) orthonormal and
   right-handed. */
void ValidateRailSamples(Diagnostics* d, const std::string& path, const SourceLocation& owner,
                         const RailGeometrySpec& rail) {
  if (rail.samples.size() < 2) {
    d->Error(owner, path, fmt::format("expected at least 2 samples, got {}", rail.samples.size()));
    return;
  }
  int errors = 0;
  const auto report = [&](const SourceLocation& where, const std::string& message) {
    ++errors;
    if (errors <= kMaxSampleErrorsPerRail) d->Error(where, path, message);
    if (errors == kMaxSampleErrorsPerRail + 1)
      d->Error(where, path, "further problems in this rail's samples are not reported");
  };
  if (std::abs(rail.samples.front().s) > kLengthTolerance) {
    report(rail.samples.front().where,
           fmt::format("the first sample must be at the start of the track; expected s = 0 m, got s = {}",
                       FormatDouble(rail.samples.front().s)));
  }
  const std::string tol = FormatDouble(kFrameTolerance);
  for (size_t i = 0; i < rail.samples.size(); ++i) {
    const RailGeometrySample& p = rail.samples[i];
    if (i > 0 && !(p.s > rail.samples[i - 1].s)) {
      report(p.where, fmt::format("s must increase from sample to sample; expected s > {} m (the previous sample), "
                                  "got s = {}",
                                  FormatDouble(rail.samples[i - 1].s), FormatDouble(p.s)));
    }
    const std::pair<const char*, const Vec3*> vectors[] = {{"t", &p.t_W}, {"n", &p.n_W}, {"b", &p.b_W}};
    bool orthonormal = true;
    for (const auto& [name, v] : vectors) {
      const double norm = v->norm();
      if (std::abs(norm - 1.0) > kFrameTolerance) {
        report(p.where, fmt::format("{} is not a unit vector; expected |{}| = 1 within {}, got |{}| = {}", name, name,
                                    tol, name, FormatDouble(norm)));
        orthonormal = false;
      }
    }
    const std::tuple<const char*, const char*, double> pairs[] = {
        {"t", "n", p.t_W.dot(p.n_W)}, {"t", "b", p.t_W.dot(p.b_W)}, {"n", "b", p.n_W.dot(p.b_W)}};
    for (const auto& [a, b, dot] : pairs) {
      if (std::abs(dot) > kFrameTolerance) {
        report(p.where, fmt::format("{} and {} are not orthogonal; expected {}·{} = 0 within {}, got {}", a, b, a, b,
                                    tol, FormatDouble(dot)));
        orthonormal = false;
      }
    }
    if (orthonormal && p.t_W.cross(p.n_W).dot(p.b_W) < 0.0) {
      report(p.where,
             "the frame (t, n, b) is left-handed; expected b = t × n, got b = −(t × n); "
             "hint: n points to the left of the direction of travel, b up");
    }
  }
}
// clang-format off

void DeclareStraight(Archive* a, TrackFileSpec* fs, Diagnostics* d) {
  TrackFileSpec::Straight* st = &fs->straight;
  const int errors_before = ErrorCount(d);
  SourceLocation where;
  a->Locate("", &where);
  a->Number({.key = "length", .value = &st->length, .noun = "a length", .unit = Si("m"), .range = schema::Above(0.0),
             .required = true, .doc = "track length L"});
  a->Number({.key = "rail_distance", .value = &st->rail_distance, .noun = "a distance", .unit = Si("m"),
             .range = schema::Above(0.0), .required = true,
             .doc = "between the two rails' beam axes; right rail at y = −d/2, left at +d/2 (the validation case: 1.5)"});
  a->Number({.key = "height", .value = &st->height, .noun = "a height", .unit = Si("m"),
             .doc = "height z of both rails' beam axes"});
  a->Number({.key = "sample_spacing", .value = &st->sample_spacing, .noun = "a spacing", .unit = Si("m"),
             .range = schema::AtLeast(0.0),
             .doc = "samples at s = 0, Δ, 2Δ, … and at L; 0: the two ends only (exact for a straight line)"});
  a->Check("sample_spacing", [st] {
    if (!(st->sample_spacing > 0.0 && st->length > 0.0 && st->length / st->sample_spacing > 1e6)) return std::string();
    return fmt::format("too many samples; expected 0 (the two ends only) or a number >= length / 1e6 = {} m, got {}",
                       FormatDouble(st->length / 1e6), FormatDouble(st->sample_spacing));
  });
  /* The tables: t = +x, n = +y, b = +z at every sample. */
  a->Check("", [=] {
    if (ErrorCount(d) != errors_before) return std::string();
    track::TrackGeometrySpec* g = &fs->spec.geometry;
    const SourceLocation geometry_where = g->where;
    try {
      *g = track::MakeStraightTrackGeometry(st->length, st->rail_distance, st->height, st->sample_spacing);
    } catch (const ferro::Error& e) {
      return std::string(e.what());
    }
    g->where = geometry_where;
    g->right.where = g->left.where = where;
    for (auto& p : g->right.samples) p.where = where;
    for (auto& p : g->left.samples) p.where = where;
    fs->geometry_length = st->length;
    return std::string();
  });
}

void DeclareRails(Archive* a, TrackFileSpec* fs, const std::string* base_dir, Diagnostics* d) {
  const std::pair<const char*, TrackFileSpec::RailTable*> rails[] = {{"right", &fs->right}, {"left", &fs->left}};
  bool read[2] = {false, false};
  for (int k = 0; k < 2; ++k) {
    const int before = ErrorCount(d);
    TrackFileSpec::RailTable* t = rails[k].second;
    a->Table({.key = rails[k].first, .columns = &kCsvColumns, .rows = &t->rows, .row_where = &t->row_where,
              .file = &t->file, .base_dir = base_dir, .required = true,
              .doc = k == 0 ? "the right rail (rail 1)" : "the left rail (rail 2)"});
    read[k] = ErrorCount(d) == before;
  }
  schema::AfterRead(a, [fs, d, read0 = read[0], read1 = read[1]] {
    track::TrackGeometrySpec* g = &fs->spec.geometry;
    const std::tuple<const char*, TrackFileSpec::RailTable*, RailGeometrySpec*, bool> sides[] = {
        {"right", &fs->right, &g->right, read0}, {"left", &fs->left, &g->left, read1}};
    bool usable = true;
    for (const auto& [key, table, rail, ok] : sides) {
      usable = usable && ok;
      if (!ok) continue;
      const std::string path = JoinKeyPath("geometry.rails", key);
      const SourceLocation owner = fs->sources.Where(path);
      rail->samples.clear();
      for (std::size_t i = 0; i < table->rows.size(); ++i) {
        const std::vector<double>& r = table->rows[i];
        rail->samples.push_back({.s = r[0], .p_W = Vec3(r[1], r[2], r[3]), .t_W = Vec3(r[4], r[5], r[6]),
                                 .n_W = Vec3(r[7], r[8], r[9]), .b_W = Vec3(r[10], r[11], r[12]),
                                 .where = table->row_where[i]});
      }
      rail->where = table->file.empty() ? owner : SourceLocation{table->file, 0, 0};
      const int before = ErrorCount(d);
      ValidateRailSamples(d, path, owner, *rail);
      usable = usable && ErrorCount(d) == before;
    }
    if (!usable) return;
    const double length = g->right.samples.back().s;
    const RailGeometrySample& left_end = g->left.samples.back();
    if (std::abs(left_end.s - length) > kLengthTolerance) {
      d->Error(left_end.where, "geometry.rails.left",
               fmt::format("the rails end at different s; expected the right rail's last s = {} m (within {} m), got "
                           "s = {}",
                           FormatDouble(length), FormatDouble(kLengthTolerance), FormatDouble(left_end.s)));
      return;
    }
    fs->geometry_length = length;
  });
}

void DeclareHorizontal(Archive* a, std::vector<track::HorizontalElementSpec>* list, std::size_t i) {
  using Kind = track::HorizontalElementSpec::Kind;
  static const std::vector<std::pair<const char*, Kind>> kKinds = {
      {"straight", Kind::kStraight}, {"arc", Kind::kArc}, {"transition", Kind::kTransition}};
  track::HorizontalElementSpec* e = &(*list)[i];
  a->Locate("", &e->where);
  schema::Choice<Kind>(a, "type", &e->kind, kKinds, "the element", true);
  a->Number({.key = "length", .value = &e->length, .noun = "a length", .unit = Si("m"), .range = schema::Above(0.0),
             .required = true, .doc = "along s"});
  schema::VariantOf(a, "type", e->kind, kKinds, [e](Kind kind, Archive* x) {
    if (kind == Kind::kArc) {
      x->Number({.key = "radius", .value = &e->radius, .noun = "a radius", .unit = Si("m"), .required = true,
                 .doc = "≠ 0: > 0 turns left, < 0 right"});
      x->Check("radius", [e] {
        return e->radius != 0.0 ? std::string()
                                : std::string("expected a radius != 0 in m (> 0 turns left, < 0 right), got 0; hint: "
                                              "use type: straight");
      });
    }
    if (kind != Kind::kTransition) return;
    schema::Choice(x, "shape", &e->shape, kShapes, "the curvature law (geometry.md §1.2); `clothoid` = `linear`");
    OptionalNumber(x, {.key = "start_radius", .value = &e->start_radius, .noun = "a radius", .unit = Si("m"),
                       .doc = "the radius stated at the start (0 = straight), checked against the previous element (a "
                              "curvature jump where a transition is required is an error); unset: taken from it"},
                   &e->has_start_radius);
    OptionalNumber(x, {.key = "end_radius", .value = &e->end_radius, .noun = "a radius", .unit = Si("m"),
                       .doc = "as `start_radius`, at the end"},
                   &e->has_end_radius);
  }, "horizontal element");
  OptionalNumber(a, {.key = "station", .value = &e->station, .noun = "a station", .unit = Si("m"),
                     .range = schema::AtLeast(0.0),
                     .doc = "the s where the element starts; must equal the sum of the lengths before it (1e-6 m); "
                            "unset: not checked"},
                 &e->has_station);
}

void DeclareVertical(Archive* a, std::vector<track::VerticalElementSpec>* list, std::size_t i) {
  using Kind = track::VerticalElementSpec::Kind;
  static const std::vector<std::pair<const char*, Kind>> kKinds = {{"grade", Kind::kGrade}, {"curve", Kind::kCurve}};
  track::VerticalElementSpec* e = &(*list)[i];
  a->Locate("", &e->where);
  schema::Choice<Kind>(a, "type", &e->kind, kKinds,
                       "a grade, or a vertical curve joining the grades before and after it (gradient linear in s)", true);
  a->Number({.key = "length", .value = &e->length, .noun = "a length", .unit = Si("m"), .range = schema::Above(0.0),
             .required = true, .doc = "along s"});
  schema::VariantOf(a, "type", e->kind, kKinds, [e](Kind kind, Archive* x) {
    if (kind == Kind::kGrade)
      x->Number({.key = "gradient_permille", .value = &e->gradient, .noun = "a gradient", .unit = kPermille,
                 .range = schema::Within(-100.0, 100.0), .required = true, .doc = "rise per horizontal distance"});
  }, "vertical element");
  OptionalNumber(a, {.key = "station", .value = &e->station, .noun = "a station", .unit = Si("m"),
                     .range = schema::AtLeast(0.0), .doc = "checked as the horizontal elements' station"},
                 &e->has_station);
}

/* A station range of cant or gauge widening: {from, to, <value_key>} (constant) or {from, to,
   start_mm, end_mm, shape} (ramp). */
void DeclareRange(Archive* a, track::ProfileRangeSpec* r, const char* value_key, const Range& value_range) {
  a->Locate("", &r->where);
  a->Number({.key = "from", .value = &r->from, .noun = "a station", .unit = Si("m"), .required = true,
             .doc = "station where the range starts"});
  a->Number({.key = "to", .value = &r->to, .noun = "a station", .unit = Si("m"), .required = true,
             .doc = "station where it ends, > from"});
  bool constant = !r->ramp, has_start = r->ramp, has_end = r->ramp, has_shape = r->ramp;
  OptionalNumber(a, {.key = value_key, .value = &r->start_value, .noun = "a value", .unit = schema::kMillimetre,
                     .range = value_range, .doc = "a constant value over the range, or:"},
                 &constant);
  OptionalNumber(a, {.key = "start_mm", .value = &r->start_value, .noun = "a value", .unit = schema::kMillimetre,
                     .range = value_range, .doc = "a ramp from this value …"},
                 &has_start);
  OptionalNumber(a, {.key = "end_mm", .value = &r->end_value, .noun = "a value", .unit = schema::kMillimetre,
                     .range = value_range, .doc = "… to this one …"},
                 &has_end);
  a->Optional({.key = "shape", .present = &has_shape, .declare = [r](Archive* x) {
                 schema::Choice(x, "shape", &r->shape, kShapes, "… with this law (ramps only; default `linear`)");
               }});
  a->Check("", [&, value_key] {
    const bool ramp = has_start || has_end;
    if (constant == ramp)
      return fmt::format("expected either '{}' (a constant value) or 'start_mm' and 'end_mm' (a ramp), got {}", value_key,
                         constant ? "both" : "neither");
    if (ramp && !(has_start && has_end)) return fmt::format("missing required key '{}'", has_start ? "end_mm" : "start_mm");
    return std::string();
  });
  a->Check("shape", [&, value_key] {
    return constant ? fmt::format("a constant range has no shape; expected 'start_mm' and 'end_mm' with it, got '{}'",
                                  value_key)
                    : std::string();
  });
  r->ramp = has_start || has_end;
  if (!r->ramp) r->end_value = r->start_value;
}

void DeclareAlignment(Archive* a, TrackFileSpec* fs, Diagnostics* d) {
  track::TrackGeometrySpec* g = &fs->spec.geometry;
  track::AlignmentSpec* al = &g->alignment;
  const int errors_before = ErrorCount(d);
  a->Locate("", &al->where);
  a->Map({.key = "start",
          .declare =
              [al](Archive* m) {
                m->Number({.key = "x", .value = &al->start_position_W.x(), .unit = Si("m"), .doc = "centreline at s = 0"});
                m->Number({.key = "y", .value = &al->start_position_W.y(), .unit = Si("m"), .doc = "centreline at s = 0"});
                m->Number({.key = "z", .value = &al->start_position_W.z(), .unit = Si("m"), .doc = "centreline at s = 0"});
                m->Number({.key = "heading_deg", .value = &al->start_heading, .noun = "a heading", .unit = kDegree,
                           .range = schema::Within(-360.0, 360.0), .doc = "from +x, positive to the left"});
              },
          .doc = "centreline position and heading at s = 0", .flow_style = true});
  a->Number({.key = "rail_distance", .value = &al->rail_distance, .noun = "a distance", .unit = Si("m"),
             .range = schema::Above(0.0),
             .doc = "distance e between the two rails' beam axes; also the cant reference: φ = asin(D/e)"});
  a->Number({.key = "sample_spacing", .value = &al->sample_spacing, .noun = "a spacing", .unit = Si("m"),
             .range = schema::Above(0.0),
             .doc = "spacing of the Table 1 samples (≥ length/10⁶); every element and range end is a sample too"});
  schema::Choice<track::CantRotation>(
      a, "cant_rotation", &al->cant_rotation,
      {{"low_rail", track::CantRotation::kLowRail}, {"centreline", track::CantRotation::kCentreline}},
      "axis of the cant rotation: the low rail keeps its position (practice), or the centreline does");
  ListField horizontal = Items("horizontal", &al->horizontal, DeclareHorizontal, "horizontal element",
                               "consecutive from s = 0; their lengths give the track length");
  horizontal.required = true;
  horizontal.min_items = 1;
  a->List(horizontal);
  a->List(Items("vertical", &al->vertical, DeclareVertical, "vertical element",
                "grades and vertical curves, lengths adding up to the horizontal length; none: level"));
  ListField cant = schema::ListOf("cant", &al->cant, [](Archive* m, track::ProfileRangeSpec* r) {
    DeclareRange(m, r, "cant_mm", schema::kAnyNumber);
  }, "cant D(s), sorted ranges within [0, track length]; D > 0 raises the right rail; none: 0");
  cant.item_noun = "station range";
  a->List(cant);
  ListField widening = schema::ListOf("gauge_widening", &al->gauge_widening, [](Archive* m, track::ProfileRangeSpec* r) {
    DeclareRange(m, r, "widening_mm", schema::AtLeast(0.0));
  }, "gauge widening w(s) (0 .. 30 mm), sorted ranges; each rail moves w/2 outwards; none: 0");
  widening.item_noun = "station range";
  a->List(widening);
  /* The two rails' tables (s, X, Y, Z, t, n, b) with one common s, the centreline arc length. */
  schema::AfterRead(a, [fs, g, al, d, errors_before] {
    if (ErrorCount(d) != errors_before || !track::MakeAlignmentTrackGeometry(*al, g, d)) return;
    fs->geometry_length = g->right.samples.back().s;
  });
}

void DeclareGeometry(Archive* a, TrackFileSpec* fs, const std::string* base_dir, Diagnostics* d) {
  track::TrackGeometrySpec* g = &fs->spec.geometry;
  a->Locate("", &g->where);
  /* Exactly one form: the others are not read when it is not so. */
  SourceLocation at[3];
  a->Locate("straight", &at[0]);
  a->Locate("rails", &at[1]);
  a->Locate("alignment", &at[2]);
  const bool has[3] = {!at[0].file.empty(), !at[1].file.empty(), !at[2].file.empty()};
  const int given = int(has[0]) + int(has[1]) + int(has[2]);
  const bool ignore = given != 1;
  a->Map({.key = "straight", .declare = [fs, d](Archive* m) { DeclareStraight(m, fs, d); },
          .doc = "a generated straight, level track along +x (`track::MakeStraightTrackGeometry`)",
          .present = &fs->has_straight, .flow_style = true, .ignore = &ignore});
  a->Map({.key = "rails", .declare = [fs, base_dir, d](Archive* m) { DeclareRails(m, fs, base_dir, d); },
          .doc = "one table per rail (§ Rail geometry CSV)", .present = &fs->has_rails, .ignore = &ignore});
  a->Map({.key = "alignment", .declare = [fs, d](Archive* m) { DeclareAlignment(m, fs, d); },
          .doc = "design data: horizontal and vertical elements, cant, gauge widening", .present = &g->from_alignment,
          .ignore = &ignore});
  a->Check("", [given, has] {
    if (given == 1) return std::string();
    // The wording of the first case predates 'alignment' (tests/io/track_model_file_test.cpp).
    if (!has[2])
      return fmt::format("expected exactly one of 'straight' (a generated straight track) or 'rails' (tables per "
                         "rail), got {}",
                         has[0] ? "both" : "neither");
    return fmt::format("expected exactly one of 'straight' (a generated straight track), 'alignment' (design data) or "
                       "'rails' (tables per rail), got {}",
                       given == 0 ? "none" : "several");
  });
}

/* ---------------------------------------------------------------------------------------- */
/* Track types, loads, damping.                                                              */

void DeclareTrackType(Archive* a, std::vector<track::TrackTypeSpec>* list, std::size_t i) {
  track::TrackTypeSpec* t = &(*list)[i];
  a->Locate("", &t->where);
  DeclareName(a, list, i, "", "track type", "track_types", "track type name (Table 2), unique", true);
  a->Number({.key = "length", .value = &t->length, .noun = "a length", .unit = Si("m"), .range = schema::Above(0.0),
             .required = true, .doc = "length of this segment (Table 2)"});
  a->Integer({.key = "refinement_level", .value = &t->refinement_level, .min = 1, .max = kMaxNodesPerSegment,
              .doc = "r: every rail element of the base mesh (spacing/(n + 1)) is split into r (Table 2)"});
  a->Text({.key = "rail", .value = &t->rail, .required = true, .doc = "a `rail_types` name (Table 3)"});
  a->Text({.key = "sleepers", .value = &t->sleepers, .required = true, .doc = "a `sleeper_types` name (Table 3)"});
  a->Text({.key = "foundation", .value = &t->foundation, .required = true, .doc = "a `foundation_types` name (Table 3)"});
  schema::OptionalValue(a, "first_sleeper", &t->first_sleeper, 0.0, [](Archive* x, double* first) {
    x->Number({.key = "first_sleeper", .value = first, .noun = "a position", .unit = Si("m"),
               .range = schema::AtLeast(0.0), .doc = "position of the first sleeper from the start of the segment, < `length`"});
  }, "sleepers centred in the segment");
  a->Check("first_sleeper", [t] {
    if (!(t->length > 0.0 && t->first_sleeper && *t->first_sleeper >= t->length)) return std::string();
    return fmt::format("expected a number >= 0 in m and < the track type's length {} m, got {}", FormatDouble(t->length),
                       FormatDouble(*t->first_sleeper));
  });
}

/* The load or output's rail. */
void DeclareRail(Archive* a, track::RailSide* rail, bool required, const char* doc) {
  schema::Choice<track::RailSide>(a, "rail", rail, kRailSides, doc, required);
}

/* A force [fx, fy, fz] (or moment) in the track frame. */
schema::NumbersField Vector3(const char* key, Vec3* v, const char* unit, bool required, const char* doc) {
  return {.key = key, .values = v->data(), .count = 3, .unit = Si(unit), .required = required, .doc = doc};
}

void DeclareStaticLoad(Archive* a, std::vector<track::StaticLoadSpec>* list, std::size_t i) {
  track::StaticLoadSpec* l = &(*list)[i];
  a->Locate("", &l->where);
  DeclareName(a, list, i, "load", "load", "static_loads", "name in outputs, unique; default `load<i>`");
  DeclareRail(a, &l->rail, true, "the rail loaded");
  a->Number({.key = "s", .value = &l->s, .noun = "an arc length", .unit = Si("m"), .required = true,
             .doc = "arc length of the load, in [0, track length]"});
  a->Numbers(Vector3("force", &l->force_T, "N", true,
                  "[f_x, f_y, f_z] in the track frame at s (x along, y left, z up); a downward wheel load is "
                  "`[0, 0, -112500]`"));
  a->Numbers(Vector3("moment", &l->moment_T, "N·m", false, "moment in the track frame at s"));
}

void DeclareDamping(Archive* a, track::DampingSpec* d) {
  a->Locate("", &d->where);
  d->global.where = d->where;
  schema::Choice<track::DampingMode>(
      a, "mode", &d->mode,
      {{"global", track::DampingMode::kGlobal}, {"per_element_type", track::DampingMode::kPerElementType}},
      "`per_element_type`: D = Σ beams (a_M,e M_e + a_K,e K_e) with each beam type's `rayleigh`, plus the pads' and "
      "foundations' dampers. `global`: D = a_M M + a_K K with the complete M and K");
  a->Number({.key = "mass_coefficient", .value = &d->global.mass_coefficient, .noun = "a coefficient", .unit = Si("1/s"),
             .range = schema::AtLeast(0.0), .doc = "a_M of `global` mode"});
  a->Number({.key = "stiffness_coefficient", .value = &d->global.stiffness_coefficient, .noun = "a coefficient",
             .unit = Si("s"), .range = schema::AtLeast(0.0), .doc = "a_K of `global` mode"});
}

/* ---------------------------------------------------------------------------------------- */
/* Track dynamics: dynamic_analysis, modes, receptance.                                      */

void DeclareIntegrator(Archive* a, track::IntegratorSpec* in) {
  using Scheme = track::IntegrationScheme;
  a->Locate("", &in->where);
  schema::Choice<Scheme>(a, "scheme", &in->scheme,
                         {{"newmark", Scheme::kNewmark}, {"hht", Scheme::kHht}, {"generalized_alpha", Scheme::kGeneralizedAlpha}},
                         "Newmark family, paper eqs. 3–7");
  a->Number({.key = "time_step", .value = &in->time_step, .noun = "a time step", .unit = Si("s"),
             .range = schema::AboveUpTo(0.0, 0.01), .doc = "Δt; K_eff is factorised once for it",
             .hint = "1e-4 s resolves the track up to ~1 kHz"});
  /* Keys that the chosen scheme ignores are warned, not silently dropped (a warning, not an
     error, so that --set can switch the scheme of a file that sets beta and gamma). */
  const auto own = [a, in](const char* key, Scheme scheme, const char* scheme_name) {
    a->Warn(key, [in, scheme, scheme_name] {
      if (in->scheme == scheme) return std::string();
      return fmt::format("ignored: not used by scheme '{}' (only by scheme '{}'); the scheme sets its own beta and gamma",
                         in->scheme == Scheme::kNewmark ? "newmark" : in->scheme == Scheme::kHht ? "hht" : "generalized_alpha",
                         scheme_name);
    });
  };
  bool newmark = in->scheme == Scheme::kNewmark, newmark_gamma = newmark, hht = in->scheme == Scheme::kHht,
       alpha = in->scheme == Scheme::kGeneralizedAlpha;
  OptionalNumber(a, {.key = "beta", .value = &in->beta, .noun = "a Newmark β", .range = schema::AboveUpTo(0.0, 0.5),
                     .doc = "`newmark` only"},
                 &newmark, "0.25");
  own("beta", Scheme::kNewmark, "newmark");
  OptionalNumber(a, {.key = "gamma", .value = &in->gamma, .noun = "a Newmark γ", .range = schema::Within(0.5, 1.0),
                     .doc = "`newmark` only"},
                 &newmark_gamma, "0.5");
  own("gamma", Scheme::kNewmark, "newmark");
  OptionalNumber(a, {.key = "hht_alpha", .value = &in->hht_alpha, .noun = "an HHT α",
                     .range = schema::Within(-1.0 / 3.0, 0.0), .doc = "`hht` only: β = (1−α)²/4, γ = ½ − α"},
                 &hht, "-0.05");
  own("hht_alpha", Scheme::kHht, "hht");
  OptionalNumber(a, {.key = "rho_infinity", .value = &in->rho_infinity, .noun = "a spectral radius ρ∞",
                     .range = schema::Within(0.0, 1.0), .doc = "`generalized_alpha` only (Chung–Hulbert)"},
                 &alpha, "0.8");
  own("rho_infinity", Scheme::kGeneralizedAlpha, "generalized_alpha");
  a->Number({.key = "tol_displacement", .value = &in->tol_displacement, .noun = "a tolerance", .unit = Si("m"),
             .range = schema::Above(0.0), .doc = "ε_d: max |Δu| between two predictor–corrector iterations"});
  a->Number({.key = "tol_velocity", .value = &in->tol_velocity, .noun = "a tolerance", .unit = Si("m/s"),
             .range = schema::Above(0.0), .doc = "ε_v: max |Δu̇|"});
  a->Integer({.key = "max_iterations", .value = &in->max_iterations, .min = 1, .max = 1000,
              .doc = "beyond it the run stops with t, step, worst DOF and a hint (exit code 1)"});
}

void DeclareMovingLoad(Archive* a, std::vector<track::MovingLoadSpec>* list, std::size_t i) {
  track::MovingLoadSpec* l = &(*list)[i];
  a->Locate("", &l->where);
  DeclareName(a, list, i, "load", "load", "dynamic_analysis.moving_loads",
              "column prefix in history.csv, unique; default `load<i>`");
  DeclareRail(a, &l->rail, true, "the rail loaded");
  a->Number({.key = "s0", .value = &l->s0, .noun = "an arc length", .unit = Si("m"), .required = true,
             .doc = "position at t = 0; s0 + v·duration must stay in [0, track length] too (an error otherwise)"});
  a->Numbers(Vector3("force", &l->force_T, "N", true,
                  "[fx, fy, fz] in the track frame (x along, y left, z up), e.g. [0, 0, −112500] for a 22.5 t axle's "
                  "wheel; lateral components allowed"));
}

void DeclareOutputs(Archive* a, track::DynamicAnalysisSpec* d) {
  a->Integer({.key = "every", .value = &d->output_every, .min = 1, .doc = "a history.csv row every n steps"});
  a->Integer({.key = "vtk_every", .value = &d->vtk_every, .min = 0,
              .doc = "a VTK frame every n steps (0: none), with track.pvd"});
  a->List(Items("points", &d->output_points, [](Archive* m, std::vector<track::RailOutputPointSpec>* list, std::size_t i) {
    track::RailOutputPointSpec* p = &(*list)[i];
    m->Locate("", &p->where);
    if (p->name.empty()) p->name = fmt::format("point{}", i);
    m->Text({.key = "name", .value = &p->name, .doc = "column prefix; default `point<i>`"});
    DeclareRail(m, &p->rail, true, "the rail");
    m->Number({.key = "s", .value = &p->s, .noun = "an arc length", .unit = Si("m"), .required = true,
               .doc = "in [0, track length]"});
  }, "point", "rail deflection, lateral displacement, vertical velocity and slope at these points"));
  a->List(Items("sleepers", &d->output_sleepers, [](Archive* m, std::vector<track::SleeperOutputSpec>* list, std::size_t i) {
    track::SleeperOutputSpec* p = &(*list)[i];
    m->Locate("", &p->where);
    if (p->name.empty()) p->name = fmt::format("sleeper{}", i);
    m->Text({.key = "name", .value = &p->name, .doc = "column prefix; default `sleeper<i>`"});
    m->Number({.key = "s", .value = &p->s, .noun = "an arc length", .unit = Si("m"), .required = true,
               .doc = "the sleeper nearest s"});
  }, "sleeper", "pad forces (both rails) and foundation force of the sleepers nearest these s"));
}

void DeclareDynamicAnalysis(Archive* a, track::DynamicAnalysisSpec* d) {
  a->Locate("", &d->where);
  d->integrator.where = d->where;
  a->Number({.key = "duration", .value = &d->duration, .noun = "a duration", .unit = Si("s"), .range = schema::Above(0.0),
             .doc = "simulated time; steps = round(duration / time_step) (≤ 1e8)"});
  a->Number({.key = "speed_kmh", .value = &d->speed, .noun = "a speed", .unit = schema::kKmPerHour,
             .range = schema::Within(-600.0, 600.0), .doc = "speed of all moving loads, any sign: s(t) = s0 + v t"});
  a->Bool({.key = "include_gravity", .value = &d->include_gravity, .doc = "self-weight of rails and sleepers in f"});
  schema::Choice<track::InitialState>(
      a, "initial_state", &d->initial_state,
      {{"static_gravity", track::InitialState::kStaticGravity},
       {"static_gravity_and_loads", track::InitialState::kStaticGravityAndLoads}},
      "static equilibrium under gravity alone (the loads then start suddenly) or under gravity and the loads at s0 "
      "(no start-up transient)");
  schema::Choice<track::MassMatrixChoice>(
      a, "mass_matrix", &d->mass_matrix,
      {{"consistent", track::MassMatrixChoice::kConsistent}, {"lumped", track::MassMatrixChoice::kLumped}},
      "consistent (cubic Hermite) beam mass, or lumped: ρAL/2 on each translation and ρ(Iy + Iz)L/2 on each rotation "
      "of a beam's nodes (the CalculiX cross-check uses it; it changes short, sudden responses by several %)");
  a->Map({.key = "integrator", .declare = [d](Archive* m) { DeclareIntegrator(m, &d->integrator); },
          .doc = "the time integration", .flow_style = true});
  a->List(Items("moving_loads", &d->moving_loads, DeclareMovingLoad, "moving load",
                "forces moving along a rail at the speed"));
  a->Map({.key = "outputs", .declare = [d](Archive* m) { DeclareOutputs(m, d); }, .doc = "time histories"});
  a->Check("duration", [d] {
    const double steps = d->duration / d->integrator.time_step;
    if (!(steps > 1e8)) return std::string();
    return fmt::format("too many time steps; expected duration / time_step <= 1e8, got {}", FormatDouble(steps));
  });
}

void DeclareModes(Archive* a, track::ModalAnalysisSpec* m) {
  a->Locate("", &m->where);
  a->Integer({.key = "num_modes", .value = &m->num_modes, .min = 1, .max = kMaxModes, .doc = "eigenpairs of K φ = ω² M φ (< n_dof − 1)"});
  a->Number({.key = "shift_hz", .value = &m->shift_hz, .noun = "a frequency", .unit = Si("Hz"),
             .range = schema::Within(0.0, kMaxFrequencyHz), .doc = "the modes nearest this frequency (0: the lowest)"});
  a->Integer({.key = "vtk_modes", .value = &m->vtk_modes, .min = 0, .max = kMaxModes, .doc = "mode shapes written as vtk/mode_NNN.vtk"});
}

void DeclareReceptance(Archive* a, track::ReceptanceSpec* r) {
  a->Locate("", &r->where);
  a->Number({.key = "f_min_hz", .value = &r->f_min_hz, .noun = "a frequency", .unit = Si("Hz"),
             .range = schema::AboveUpTo(0.0, kMaxFrequencyHz), .doc = "lowest frequency (log-spaced range)"});
  a->Number({.key = "f_max_hz", .value = &r->f_max_hz, .noun = "a frequency", .unit = Si("Hz"),
             .range = schema::AboveUpTo(0.0, kMaxFrequencyHz), .doc = "highest frequency, > `f_min_hz`"});
  a->Integer({.key = "num_frequencies", .value = &r->num_frequencies, .min = 2, .max = kMaxFrequencies,
              .doc = "one sparse complex LU per frequency: use a 30–60 m track"});
  DeclareRail(a, &r->rail, false, "the rail");
  schema::OptionalValue(a, "s", &r->s, 0.0, [](Archive* x, double* s) {
    x->Number({.key = "s", .value = s, .noun = "an arc length", .unit = Si("m"),
               .doc = "in [0, length]: the sleeper nearest s and the following mid-span are the two points"});
  }, "the middle of the track");
  a->Check("f_max_hz", [r] {
    if (r->f_max_hz > r->f_min_hz) return std::string();
    return fmt::format("expected a number > f_min_hz = {} Hz, got {}", FormatDouble(r->f_min_hz), FormatDouble(r->f_max_hz));
  });
}

/* ---------------------------------------------------------------------------------------- */
/* Irregularities.                                                                           */

void DeclareMeasured(Archive* a, track::MeasuredIrregularitySpec* rec, const std::string* base_dir, Diagnostics* d) {
  a->Locate("", &rec->where);
  schema::Choice(a, "component", &rec->component, kComponents, "EN 13848-1 component", true);
  a->Text({.key = "file", .value = &rec->file, .required = true,
           .doc = "distance–value table with units in its header (§ Irregularity files)", .file_base_dir = base_dir});
  a->Number({.key = "s_offset", .value = &rec->s_offset, .noun = "an offset", .unit = Si("m"),
             .doc = "added to the file's distances"});
  a->Number({.key = "scale", .value = &rec->scale, .noun = "a scale", .doc = "multiplies the values"});
  SourceLocation file_where;
  a->Locate("file", &file_where);
  schema::AfterRead(a, [rec, d, file_where] {
    if (!rec->file.empty()) ReadMeasuredIrregularity(rec->file, file_where, rec, d);
  });
}

void DeclareSynthetic(Archive* a, std::vector<track::SyntheticIrregularitySpec>* list, std::size_t i) {
  using Spectrum = track::IrregularitySpectrum;
  track::SyntheticIrregularitySpec* rec = &(*list)[i];
  a->Locate("", &rec->where);
  static const std::vector<std::pair<const char*, Spectrum>> kSpectra = {
      {"fra", Spectrum::kFra}, {"db_low", Spectrum::kDbLow}, {"db_high", Spectrum::kDbHigh}};
  schema::Choice<Spectrum>(a, "spectrum", &rec->spectrum, kSpectra, "spectral density (geometry.md §3)", true);
  schema::VariantOf(a, "spectrum", rec->spectrum, kSpectra, [rec](Spectrum spectrum, Archive* x) {
    if (spectrum == Spectrum::kFra)
      x->Integer({.key = "fra_class", .value = &rec->fra_class, .min = 1, .max = 6, .doc = "FRA track class"});
  }, "record");
  ListField components = Items("components", &rec->components,
                               [](Archive* m, std::vector<track::IrregularityComponent>* cs, std::size_t k) {
    schema::Choice(m, "", &(*cs)[k], kComponents, "", true);
    m->Check("", [cs, k] {
      for (std::size_t j = 0; j < k; ++j)
        if ((*cs)[j] == (*cs)[k]) return std::string("duplicate component; expected each once, got it again");
      return std::string();
    });
  }, "component", "each once");
  components.required = true;
  components.min_items = 1;
  a->List(components);
  bool has_max = true, has_spacing = true;
  a->Number({.key = "wavelength_min", .value = &rec->wavelength_min, .noun = "a wavelength", .unit = Si("m"),
             .range = schema::Above(0.0), .doc = "the band's shortest wavelength"});
  OptionalNumber(a, {.key = "wavelength_max", .value = &rec->wavelength_max, .noun = "a wavelength", .unit = Si("m"),
                     .range = schema::Above(0.0), .doc = "the band's longest wavelength, > `wavelength_min`"},
                 &has_max, "120");
  CheckValue(a, "wavelength_max", has_max, [rec] {
    if (rec->wavelength_max > rec->wavelength_min) return std::string();
    return fmt::format("expected wavelength_max > wavelength_min = {} m, got {}", FormatDouble(rec->wavelength_min),
                       FormatDouble(rec->wavelength_max));
  });
  int seed = static_cast<int>(rec->seed);
  a->Integer({.key = "seed", .value = &seed, .min = 0, .doc = "the realisation (same seed, same track)"});
  rec->seed = static_cast<std::uint64_t>(seed);
  OptionalNumber(a, {.key = "sample_spacing", .value = &rec->sample_spacing, .noun = "a spacing", .unit = Si("m"),
                     .range = schema::Above(0.0), .doc = "≤ wavelength_min / 4"},
                 &has_spacing, "0.25");
  CheckValue(a, "sample_spacing", has_spacing, [rec] {
    if (!(rec->sample_spacing > 0.25 * rec->wavelength_min)) return std::string();
    return fmt::format("the samples must resolve the shortest wavelength; expected sample_spacing <= wavelength_min / "
                       "4 = {} m, got {}",
                       FormatDouble(0.25 * rec->wavelength_min), FormatDouble(rec->sample_spacing));
  });
  bool has_sigma = rec->sigma_d1 > 0.0, has_scale = !has_sigma;
  OptionalNumber(a, {.key = "scale", .value = &rec->scale, .noun = "a scale", .doc = "multiplies the values"}, &has_scale,
                 "1");
  OptionalNumber(a, {.key = "sigma_D1_mm", .value = &rec->sigma_d1, .noun = "a standard deviation", .unit = schema::kMillimetre,
             .range = schema::Above(0.0),
             .doc = "target standard deviation of the **vertical profile** in the EN 13848-1 band D1 (λ 3–25 m, "
                    "intersected with `wavelength_min`–`wavelength_max`, which must overlap it): the scale is set so "
                    "that the spectrum's σ_D1 of the vertical profile equals it, and that one scale multiplies every "
                    "listed component (`vertical_profile` need not be listed). An error together with `scale`. "
                    "Classes and values: geometry.md §3.8. Echoed as given"},
                 &has_sigma);
  a->Check("sigma_D1_mm", [rec, &has_scale] {
    if (has_scale) return std::string("sigma_D1_mm sets the scale; expected either scale or sigma_D1_mm, got both");
    // The σ of the vertical profile in D1 at scale 1; the band is the spec's ∩ 3–25 m.
    track::SyntheticIrregularitySpec unit = *rec;
    unit.scale = 1.0;
    const double sigma_unit =
        rec->wavelength_max > rec->wavelength_min
            ? track::IrregularityBandSigma(unit, track::IrregularityComponent::kVerticalProfile, track::kBandD1Min,
                                           track::kBandD1Max)
            : 0.0;
    if (!(sigma_unit > 0.0))
      return fmt::format("the band has no wavelength in D1; expected wavelength_min < {} m and wavelength_max > {} m, "
                         "got [{}, {}] m",
                         FormatDouble(track::kBandD1Max), FormatDouble(track::kBandD1Min),
                         FormatDouble(rec->wavelength_min), FormatDouble(rec->wavelength_max));
    if (rec->sigma_d1 > 0.0) rec->scale = rec->sigma_d1 / sigma_unit;
    return std::string();
  });
}

void DeclareIrregularities(Archive* a, track::IrregularitySetSpec* irr, const std::string* base_dir, Diagnostics* d) {
  a->Locate("", &irr->where);
  a->Number({.key = "taper_length", .value = &irr->taper_length, .noun = "a length", .unit = Si("m"),
             .range = schema::AtLeast(0.0),
             .doc = "the irregularities fade in over this length from the start and out at the end"});
  ListField measured = schema::ListOf("measured", &irr->measured, [base_dir, d](Archive* m, track::MeasuredIrregularitySpec* rec) {
    DeclareMeasured(m, rec, base_dir, d);
  }, "measured records");
  ListField synthetic = Items("synthetic", &irr->synthetic, DeclareSynthetic, "record",
                              "synthetic records (one realisation of a spectrum each)");
  bool has_measured = !irr->measured.empty(), has_synthetic = !irr->synthetic.empty();
  for (auto field_present : {std::pair{&measured, &has_measured}, std::pair{&synthetic, &has_synthetic}}) {
    ListField* f = field_present.first;  // (not a structured binding: clang before 16 cannot capture one)
    bool* present = field_present.second;
    f->item_noun = "record";
    f->min_items = 1;
    a->Optional({.key = f->key, .present = present, .declare = [f](Archive* x) { x->List(*f); }, .absent = "none"});
  }
  a->Check("", [&] {
    return has_measured || has_synthetic ? std::string()
                                         : std::string("expected 'measured' and/or 'synthetic' records, got neither");
  });
}

}  // namespace

/* ---------------------------------------------------------------------------------------- */
/* The file.                                                                                 */

void DeclareTrackModel(Archive* a, TrackFileSpec* file, const std::string* base_dir, Diagnostics* diagnostics) {
  track::TrackSpec* s = &file->spec;
  a->Text({.key = "name", .value = &s->name, .doc = "model name, used in outputs; default: the file name without extension"});
  a->Text({.key = "description", .value = &s->description, .doc = "free text", .allow_empty = true});
  a->Map({.key = "constants",
          .declare =
              [s](Archive* m) {
                m->Locate("", &s->constants.where);
                m->Number({.key = "gravity", .value = &s->constants.gravity, .noun = "an acceleration",
                           .unit = Si("m/s²"), .range = schema::Within(0.0, 100.0),
                           .doc = "gravitational acceleration, along −z of W"});
              },
          .doc = "track constants (Table 8)", .flow_style = true});
  a->Map({.key = "output",
          .declare =
              [s](Archive* m) {
                m->Number({.key = "deformation_scale_factor", .value = &s->constants.deformation_scale_factor,
                           .noun = "a scale factor", .range = schema::AboveUpTo(0.0, 1e6),
                           .doc = "scale of the displacements in deformed-shape plots and VTK files (the paper's "
                                  "\"deformation scalar factor\")"});
              },
          .doc = "output parameters (Table 8)", .flow_style = true});
  a->Map({.key = "geometry", .declare = [file, base_dir, diagnostics](Archive* m) { DeclareGeometry(m, file, base_dir, diagnostics); },
          .required = true, .doc = "rail geometry (Table 1): exactly one of `straight`, `rails`, `alignment`"});
  ListField types = Items("track_types", &s->track_types, DeclareTrackType, "track type",
                          "track segments, consecutive along s from s = 0 (Tables 2–3); their lengths add up to the "
                          "geometry's length within 1e-6 m");
  types.required = true;
  types.min_items = 1;
  a->List(types);
  schema::NamedMapsField rails = schema::NamedMapsOf("rail_types", &s->rail_types, DeclareRailType, "rail data types (Tables 4 and 10)");
  schema::NamedMapsField sleepers = schema::NamedMapsOf("sleeper_types", &s->sleeper_types, DeclareSleeperType,
                                                        "sleeper data types and pads (Tables 5 and 10)");
  schema::NamedMapsField geometries = schema::NamedMapsOf(
      "sleeper_geometries", &s->sleeper_geometries, DeclareSleeperGeometry,
      "sleeper geometries (Tables 7 and 12, paper Figure 12): start —B— [right rail seat] —— middle —— [left rail seat] "
      "—C— end");
  schema::NamedMapsField foundations = schema::NamedMapsOf(
      "foundation_types", &s->foundation_types, DeclareFoundationType,
      "foundation data types (Tables 6 and 11): a spring–damper from each sleeper node to the ground");
  const std::pair<schema::NamedMapsField*, const char*> named[] = {
      {&rails, "rail type"}, {&sleepers, "sleeper type"}, {&geometries, "sleeper geometry"}, {&foundations, "foundation type"}};
  for (const auto& [f, noun] : named) {
    f->item_noun = noun;
    f->required = true;
    f->min_entries = 1;
    a->NamedMaps(*f);
  }
  a->Map({.key = "damping", .declare = [s](Archive* m) { DeclareDamping(m, &s->damping); },
          .doc = "how the damping matrix is formed (paper §5)", .flow_style = true});
  a->Map({.key = "static_analysis",
          .declare =
              [s](Archive* m) {
                m->Locate("", &s->static_analysis.where);
                m->Bool({.key = "include_gravity", .value = &s->static_analysis.include_gravity,
                         .doc = "add the self-weight of rails and sleepers"});
              },
          .doc = "static analysis options (paper §7)", .flow_style = true});
  a->List(Items("static_loads", &s->static_loads, DeclareStaticLoad, "load",
                "point loads on the rails, applied as consistent nodal forces"));
  a->Map({.key = "dynamic_analysis", .declare = [s](Archive* m) { DeclareDynamicAnalysis(m, &s->dynamic_analysis); },
          .doc = "`ferro track-dynamic`", .present = &s->dynamic_analysis.present});
  a->Map({.key = "modes", .declare = [s](Archive* m) { DeclareModes(m, &s->modes); },
          .doc = "`ferro track-modes`: lowest eigenpairs", .present = &s->modes.present, .flow_style = true});
  a->Map({.key = "receptance", .declare = [s](Archive* m) { DeclareReceptance(m, &s->receptance); },
          .doc = "`ferro track-receptance`: point receptance of a rail", .present = &s->receptance.present, .flow_style = true});
  a->Map({.key = "irregularities",
          .declare = [s, base_dir, diagnostics](Archive* m) { DeclareIrregularities(m, &s->irregularities, base_dir, diagnostics); },
          .doc = "added to the design geometry of the rails (and sleepers) by the FE preprocessor; at least one of "
                 "`measured`, `synthetic`",
          .present = &s->irregularities.present});
}
// clang-format on

namespace {

/* Checks across sections, once everything is read, at the line of the key concerned. */
void CrossCheck(const TrackFileSpec& file, std::size_t first_item, Diagnostics* d) {
  const track::TrackSpec& spec = file.spec;
  const auto at = [&](const std::string& path) { return file.sources.Where(path, spec.where); };
  bool types_ok = true;
  for (std::size_t k = first_item; k < d->items().size(); ++k)
    types_ok = types_ok && !(d->items()[k].severity == Diagnostic::Severity::kError &&
                             d->items()[k].key_path.rfind("track_types", 0) == 0);
  /* Every name refers to an entry (of the tables that were read at all). */
  const auto reference = [&](const std::string& path, const std::string& name, const char* kind, const char* table,
                             const auto& entries) {
    if (name.empty() || entries.empty() || entries.count(name) != 0) return;
    std::vector<std::string> names;
    for (const auto& entry : entries) names.push_back(entry.first);
    std::string message = fmt::format("{} '{}' is not defined; expected one of the {} {}, got '{}'", kind, name, table,
                                      schema::internal::JoinBraced(names), name);
    if (const auto match = schema::internal::ClosestMatch(name, names))
      message += fmt::format("; hint: did you mean '{}'?", *match);
    d->Error(at(path), path, message);
  };
  double types_length = 0.0;
  for (std::size_t i = 0; i < spec.track_types.size(); ++i) {
    const track::TrackTypeSpec& t = spec.track_types[i];
    const std::string path = fmt::format("track_types[{}]", i);
    reference(path + ".rail", t.rail, "rail type", "rail_types", spec.rail_types);
    reference(path + ".sleepers", t.sleepers, "sleeper type", "sleeper_types", spec.sleeper_types);
    reference(path + ".foundation", t.foundation, "foundation type", "foundation_types", spec.foundation_types);
    types_length += t.length;
  }
  for (const auto& [name, t] : spec.sleeper_types)
    reference(fmt::format("sleeper_types.{}.geometry", name), t.geometry, "sleeper geometry", "sleeper_geometries",
              spec.sleeper_geometries);
  /* The track types cover the geometry; loads and outputs are on the track. */
  if (file.geometry_length && types_ok && std::abs(*file.geometry_length - types_length) > kLengthTolerance) {
    d->Error(
        at("track_types"), "track_types",
        fmt::format("the track types do not cover the geometry; expected lengths adding up to the geometry's "
                    "length {} m (within {} m), got {} m; hint: change a track type's length or the geometry",
                    FormatDouble(*file.geometry_length), FormatDouble(kLengthTolerance), FormatDouble(types_length)));
  }
  const std::optional<double> total = file.geometry_length ? file.geometry_length
                                      : types_ok           ? std::optional<double>(types_length)
                                                           : std::nullopt;
  const auto on_track = [&](const std::string& path, double s, const char* what) {
    if (!total || (s >= 0.0 && s <= *total)) return;
    d->Error(at(path), path,
             fmt::format("{}off the track; expected a number in [0, {}] in m (the track length), got {}", what,
                         FormatDouble(*total), FormatDouble(s)));
  };
  /* The mesh size, estimated in floating point so that no count overflows: each track type has
     length / spacing bays of (n + 1)·r rail elements on each of two rails and one sleeper. */
  double nodes = 0.0;
  for (std::size_t i = 0; i < spec.track_types.size(); ++i) {
    const track::TrackTypeSpec& t = spec.track_types[i];
    const auto sleepers = spec.sleeper_types.find(t.sleepers);
    if (sleepers == spec.sleeper_types.end() || !(sleepers->second.spacing > 0.0)) continue;
    const track::SleeperTypeSpec& st = sleepers->second;
    const auto g = spec.sleeper_geometries.find(st.geometry);
    const double sleeper_nodes = g == spec.sleeper_geometries.end()
                                     ? 4.0
                                     : 4.0 + g->second.start_intermediate_nodes + g->second.middle_intermediate_nodes +
                                           g->second.end_intermediate_nodes;
    const double bays = t.length / st.spacing;
    const double type_nodes =
        bays * (2.0 * (st.rail_nodes_between_sleepers + 1.0) * std::max(t.refinement_level, 1) + sleeper_nodes);
    nodes += type_nodes;
    if (nodes > kMaxTrackNodes) {
      const std::string path = fmt::format("track_types[{}]", i);
      d->Error(at(path), path,
               fmt::format("the mesh is too large; expected at most {:.0e} nodes in the whole track, got about {:.3g} "
                           "({} m of sleeper type '{}': spacing {} m, {} rail nodes between sleepers, refinement level "
                           "{}); hint: check sleeper_types.{}.spacing (in m) and the node counts",
                           kMaxTrackNodes, nodes, FormatDouble(t.length), st.name.empty() ? t.sleepers : st.name,
                           FormatDouble(st.spacing), st.rail_nodes_between_sleepers, t.refinement_level, t.sleepers));
      break;
    }
  }
  for (std::size_t i = 0; i < spec.static_loads.size(); ++i)
    on_track(fmt::format("static_loads[{}].s", i), spec.static_loads[i].s, "the load is ");
  const track::DynamicAnalysisSpec& dyn = spec.dynamic_analysis;
  for (std::size_t i = 0; i < dyn.moving_loads.size(); ++i)
    on_track(fmt::format("dynamic_analysis.moving_loads[{}].s0", i), dyn.moving_loads[i].s0, "");
  /* A load that leaves the track during the run has no deflection to report: the file is wrong
     (too long a duration or too high a speed), not the run. */
  if (total && dyn.present)
    for (std::size_t i = 0; i < dyn.moving_loads.size(); ++i) {
      const track::MovingLoadSpec& l = dyn.moving_loads[i];
      const double s_end = l.s0 + dyn.speed * dyn.duration;
      if (!(l.s0 >= 0.0 && l.s0 <= *total) || (s_end >= 0.0 && s_end <= *total)) continue;
      const double t_leave = ((dyn.speed > 0.0 ? *total : 0.0) - l.s0) / dyn.speed;
      const std::string path = "dynamic_analysis.duration";
      d->Error(
          at(path), path,
          fmt::format("moving load '{}' leaves the track at t = {} s; expected every load on the track until the "
                      "end, s0 + v·duration in [0, {}] m, got {} m; hint: a duration <= {} s, or another s0 or "
                      "speed_kmh",
                      l.name, FormatDouble(t_leave), FormatDouble(*total), FormatDouble(s_end), FormatDouble(t_leave)));
    }
  for (std::size_t i = 0; i < dyn.output_points.size(); ++i)
    on_track(fmt::format("dynamic_analysis.outputs.points[{}].s", i), dyn.output_points[i].s, "");
  for (std::size_t i = 0; i < dyn.output_sleepers.size(); ++i)
    on_track(fmt::format("dynamic_analysis.outputs.sleepers[{}].s", i), dyn.output_sleepers[i].s, "");
  if (spec.receptance.s) on_track("receptance.s", *spec.receptance.s, "");
  if (total && spec.irregularities.present && 2.0 * spec.irregularities.taper_length > *total)
    d->Error(at("irregularities.taper_length"), "irregularities.taper_length",
             fmt::format("expected a taper length ≤ half the track length ({} m), got {} m", FormatDouble(*total / 2.0),
                         FormatDouble(spec.irregularities.taper_length)));

  /* Pad, foundation and beam damping values are unused when damping.mode is global. */
  if (spec.damping.mode == track::DampingMode::kGlobal) {
    const std::string why = "damping.mode is global, so these values are unused";
    for (const auto& [name, t] : spec.sleeper_types)
      if (!t.pad.damping.isZero(0.0))
        d->Warning(t.pad.where, fmt::format("sleeper_types.{}.pad.damping", name), "non-zero pad damping; " + why);
    for (const auto& [name, f] : spec.foundation_types)
      if (!f.support.damping.isZero(0.0))
        d->Warning(f.support.where, fmt::format("foundation_types.{}.damping", name),
                   "non-zero foundation damping; " + why);
    const auto beam = [&](const track::BeamSectionSpec& s, const std::string& path) {
      if (s.rayleigh.mass_coefficient != 0.0 || s.rayleigh.stiffness_coefficient != 0.0)
        d->Warning(s.rayleigh.where, path + ".rayleigh", "non-zero per-element Rayleigh coefficients; " + why);
    };
    for (const auto& [name, r] : spec.rail_types) beam(r.section, "rail_types." + name);
    for (const auto& [name, g] : spec.sleeper_geometries) {
      beam(g.start, "sleeper_geometries." + name + ".start");
      beam(g.middle, "sleeper_geometries." + name + ".middle");
      beam(g.end, "sleeper_geometries." + name + ".end");
    }
  } else if (spec.damping.global.mass_coefficient != 0.0 || spec.damping.global.stiffness_coefficient != 0.0) {
    d->Warning(spec.damping.where, "damping",
               "damping.mode is per_element_type, so the global mass_coefficient and stiffness_coefficient are unused");
  }
}

/* The parameters of MakeStraightTrackGeometry that reproduce `g` exactly, if any. */
bool StraightParameters(const track::TrackGeometrySpec& g, TrackFileSpec::Straight* out) {
  const auto& r = g.right.samples;
  const auto& l = g.left.samples;
  if (r.size() < 2 || l.size() != r.size()) return false;
  out->length = r.back().s;
  out->rail_distance = l.front().p_W.y() - r.front().p_W.y();
  out->height = r.front().p_W.z();
  out->sample_spacing = r.size() > 2 ? r[1].s : 0.0;
  const auto same = [](const RailGeometrySpec& a, const RailGeometrySpec& b) {
    if (a.samples.size() != b.samples.size()) return false;
    for (size_t i = 0; i < a.samples.size(); ++i) {
      const RailGeometrySample &x = a.samples[i], &y = b.samples[i];
      if (!(x.s == y.s && x.p_W == y.p_W && x.t_W == y.t_W && x.n_W == y.n_W && x.b_W == y.b_W)) return false;
    }
    return true;
  };
  try {
    const track::TrackGeometrySpec made =
        track::MakeStraightTrackGeometry(out->length, out->rail_distance, out->height, out->sample_spacing);
    return same(made.right, g.right) && same(made.left, g.left);
  } catch (const ferro::Error&) {
    return false;
  }
}

/* A rail's table for the echo: the CSV file it was read from, else its samples as rows. */
TrackFileSpec::RailTable TableOf(const RailGeometrySpec& rail) {
  TrackFileSpec::RailTable t;
  if (rail.where.line == 0 && !rail.where.file.empty()) {
    t.file = rail.where.file;
    return t;
  }
  for (const RailGeometrySample& p : rail.samples)
    t.rows.push_back({p.s, p.p_W.x(), p.p_W.y(), p.p_W.z(), p.t_W.x(), p.t_W.y(), p.t_W.z(), p.n_W.x(), p.n_W.y(),
                      p.n_W.z(), p.b_W.x(), p.b_W.y(), p.b_W.z()});
  return t;
}

}  // namespace

track::TrackSpec ParseTrackModel(const std::string& yaml_text, const std::string& virtual_path,
                                 const std::string& base_dir, const std::vector<schema::Override>& overrides,
                                 Diagnostics* diagnostics) {
  FERRO_THROW_UNLESS(diagnostics != nullptr, "ParseTrackModel: diagnostics must not be null");
  TrackFileSpec file;
  track::TrackSpec& spec = file.spec;
  spec.where = {virtual_path, 0, 0};
  spec.name = std::filesystem::path(virtual_path).stem().string();
  spec.constants.where = spec.damping.where = spec.static_analysis.where = spec.where;
  const std::size_t first_item = diagnostics->items().size();
  if (!schema::ParseAndReadSchema(
          yaml_text, virtual_path, overrides, [&](Archive* a) { DeclareTrackModel(a, &file, &base_dir, diagnostics); },
          diagnostics, &file.sources))
    return spec;
  /* The data types know their names; a rail's code defaults to it. */
  for (auto& [name, r] : spec.rail_types) {
    r.name = name;
    if (r.code.empty()) r.code = name;
  }
  for (auto& [name, t] : spec.sleeper_types) t.name = name;
  for (auto& [name, g] : spec.sleeper_geometries) g.name = name;
  for (auto& [name, f] : spec.foundation_types) f.name = name;
  CrossCheck(file, first_item, diagnostics);
  return spec;
}

track::TrackSpec LoadTrackModel(const std::string& path, const std::vector<schema::Override>& overrides,
                                Diagnostics* diagnostics) {
  FERRO_THROW_UNLESS(diagnostics != nullptr, "LoadTrackModel: diagnostics must not be null");
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path, ec) || !in) {
    diagnostics->Error({path, 0, 0}, "",
                       fmt::format("cannot read the model file; expected a readable YAML file, got '{}' ({})", path,
                                   std::filesystem::exists(path, ec) ? "not a readable file" : "no such file"));
    track::TrackSpec spec;
    spec.where = {path, 0, 0};
    return spec;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseTrackModel(text.str(), path, std::filesystem::path(path).parent_path().string(), overrides, diagnostics);
}

std::string FormatResolvedTrackModel(const track::TrackSpec& spec) {
  TrackFileSpec file;
  file.spec = spec;
  if (!spec.geometry.from_alignment) {
    file.has_straight = StraightParameters(spec.geometry, &file.straight);
    file.has_rails = !file.has_straight;
    if (file.has_rails) {
      file.right = TableOf(spec.geometry.right);
      file.left = TableOf(spec.geometry.left);
    }
  }
  for (track::MeasuredIrregularitySpec& m : file.spec.irregularities.measured) {
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(m.file, ec);
    if (!ec) m.file = abs.lexically_normal().string();
  }
  const std::string no_base;
  return "# Resolved track model: every key with its value, defaults included (SI units; keys\n"
         "# in docs/model-format.md). Pads and foundations are written in the six-key form in\n"
         "# the track frame: x along, y left, z up; rx, ry, rz the rotations about them.\n" +
         schema::EchoSchema([&](Archive* a) { DeclareTrackModel(a, &file, &no_base, nullptr); });
}

}  // namespace ferro::io
