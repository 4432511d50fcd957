/// @file Tests of the flexible-track model file (io/track_model_file.h): the shipped example
/// gives exactly the numbers of the paper's Tables 9–12; the resolved echo round-trips; --set
/// overrides; and every error path, asserting the message text and the line (docs/style.md §6,
/// "Bad input").

#include "io/track_model_file.h"

#include <gtest/gtest.h>

#include "small_track_model.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace ferro::io {
namespace {

namespace fs = std::filesystem;
using track::RailSide;
using track::TrackSpec;

/* A small valid model. Its line numbers are used by the error tests below: keep every line
   where it is (edits replace text within a line). */
constexpr const char* kBase = testing::kSmallTrackModel;

using testing::Edit;
using testing::Errors;
using testing::Warnings;

struct Parsed {
  TrackSpec spec;
  Diagnostics diagnostics;
};

Parsed Parse(const std::string& yaml, const std::vector<schema::Override>& overrides = {},
             const std::string& base_dir = ".") {
  Parsed p;
  p.spec = ParseTrackModel(yaml, "test.yaml", base_dir, overrides, &p.diagnostics);
  return p;
}

/* Asserts that parsing gives exactly one error, with this text (which starts with file:line). */
void ExpectOnlyError(const std::string& yaml, const std::string& expected,
                     const std::vector<schema::Override>& overrides = {}, const std::string& base_dir = ".") {
  const Parsed p = Parse(yaml, overrides, base_dir);
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 1u) << p.diagnostics.Format();
  EXPECT_EQ(errors[0], expected);
}

/* The text of a file. */
std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/* The 1-based line of the first line of `text` that starts with `prefix`. */
int LineOf(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind(prefix, 0) == 0) return n;
  }
  return -1;
}

/* Field-by-field comparison of two specs, source locations aside. */
void ExpectSameSpec(const TrackSpec& a, const TrackSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.constants.gravity, b.constants.gravity);
  EXPECT_EQ(a.constants.deformation_scale_factor, b.constants.deformation_scale_factor);
  const auto same_rail = [](const track::RailGeometrySpec& x, const track::RailGeometrySpec& y) {
    ASSERT_EQ(x.samples.size(), y.samples.size());
    for (size_t i = 0; i < x.samples.size(); ++i) {
      EXPECT_EQ(x.samples[i].s, y.samples[i].s) << i;
      EXPECT_EQ(x.samples[i].p_W, y.samples[i].p_W) << i;
      EXPECT_EQ(x.samples[i].t_W, y.samples[i].t_W) << i;
      EXPECT_EQ(x.samples[i].n_W, y.samples[i].n_W) << i;
      EXPECT_EQ(x.samples[i].b_W, y.samples[i].b_W) << i;
    }
  };
  same_rail(a.geometry.right, b.geometry.right);
  same_rail(a.geometry.left, b.geometry.left);
  ASSERT_EQ(a.track_types.size(), b.track_types.size());
  for (size_t i = 0; i < a.track_types.size(); ++i) {
    const auto& x = a.track_types[i];
    const auto& y = b.track_types[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.refinement_level, y.refinement_level);
    EXPECT_EQ(x.rail, y.rail);
    EXPECT_EQ(x.sleepers, y.sleepers);
    EXPECT_EQ(x.foundation, y.foundation);
    EXPECT_EQ(x.first_sleeper, y.first_sleeper);
  }
  const auto same_section = [](const track::BeamSectionSpec& x, const track::BeamSectionSpec& y) {
    EXPECT_EQ(x.E, y.E);
    EXPECT_EQ(x.nu, y.nu);
    EXPECT_EQ(x.G, y.G);
    EXPECT_EQ(x.A, y.A);
    EXPECT_EQ(x.I_vertical, y.I_vertical);
    EXPECT_EQ(x.I_lateral, y.I_lateral);
    EXPECT_EQ(x.J_torsion, y.J_torsion);
    EXPECT_EQ(x.density, y.density);
    EXPECT_EQ(x.rayleigh.mass_coefficient, y.rayleigh.mass_coefficient);
    EXPECT_EQ(x.rayleigh.stiffness_coefficient, y.rayleigh.stiffness_coefficient);
  };
  ASSERT_EQ(a.rail_types.size(), b.rail_types.size());
  for (const auto& [name, x] : a.rail_types) {
    ASSERT_EQ(b.rail_types.count(name), 1u) << name;
    const auto& y = b.rail_types.at(name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.code, y.code);
    same_section(x.section, y.section);
    EXPECT_EQ(x.inclination, y.inclination);
    EXPECT_EQ(x.centroid_height_above_pad, y.centroid_height_above_pad);
  }
  ASSERT_EQ(a.sleeper_types.size(), b.sleeper_types.size());
  for (const auto& [name, x] : a.sleeper_types) {
    ASSERT_EQ(b.sleeper_types.count(name), 1u) << name;
    const auto& y = b.sleeper_types.at(name);
    EXPECT_EQ(x.spacing, y.spacing);
    EXPECT_EQ(x.rail_nodes_between_sleepers, y.rail_nodes_between_sleepers);
    EXPECT_EQ(x.geometry, y.geometry);
    EXPECT_EQ(x.pad.stiffness, y.pad.stiffness);
    EXPECT_EQ(x.pad.damping, y.pad.damping);
  }
  ASSERT_EQ(a.sleeper_geometries.size(), b.sleeper_geometries.size());
  for (const auto& [name, x] : a.sleeper_geometries) {
    ASSERT_EQ(b.sleeper_geometries.count(name), 1u) << name;
    const auto& y = b.sleeper_geometries.at(name);
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.rail_to_start, y.rail_to_start);
    EXPECT_EQ(x.rail_to_end, y.rail_to_end);
    EXPECT_EQ(x.start_intermediate_nodes, y.start_intermediate_nodes);
    EXPECT_EQ(x.middle_intermediate_nodes, y.middle_intermediate_nodes);
    EXPECT_EQ(x.end_intermediate_nodes, y.end_intermediate_nodes);
    same_section(x.start, y.start);
    same_section(x.middle, y.middle);
    same_section(x.end, y.end);
  }
  ASSERT_EQ(a.foundation_types.size(), b.foundation_types.size());
  for (const auto& [name, x] : a.foundation_types) {
    ASSERT_EQ(b.foundation_types.count(name), 1u) << name;
    EXPECT_EQ(x.support.stiffness, b.foundation_types.at(name).support.stiffness);
    EXPECT_EQ(x.support.damping, b.foundation_types.at(name).support.damping);
  }
  EXPECT_EQ(a.damping.mode, b.damping.mode);
  EXPECT_EQ(a.damping.global.mass_coefficient, b.damping.global.mass_coefficient);
  EXPECT_EQ(a.damping.global.stiffness_coefficient, b.damping.global.stiffness_coefficient);
  EXPECT_EQ(a.static_analysis.include_gravity, b.static_analysis.include_gravity);
  ASSERT_EQ(a.static_loads.size(), b.static_loads.size());
  for (size_t i = 0; i < a.static_loads.size(); ++i) {
    EXPECT_EQ(a.static_loads[i].name, b.static_loads[i].name);
    EXPECT_EQ(a.static_loads[i].rail, b.static_loads[i].rail);
    EXPECT_EQ(a.static_loads[i].s, b.static_loads[i].s);
    EXPECT_EQ(a.static_loads[i].force_T, b.static_loads[i].force_T);
    EXPECT_EQ(a.static_loads[i].moment_T, b.static_loads[i].moment_T);
  }
}

const std::string kExample = std::string(FERRO_EXAMPLES_DIR) + "/track-validation/track.yaml";
const std::string kCurvedExample = std::string(FERRO_EXAMPLES_DIR) + "/track-validation/curved-csv/track.yaml";

/* ======================================================================================== */
/* The shipped example.                                                                     */

TEST(TrackModelExample, ParsesWithThePaperTables9To12) {
  Diagnostics d;
  const TrackSpec spec = LoadTrackModel(kExample, {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_TRUE(d.items().empty()) << d.Format();  // no warnings either

  EXPECT_EQ(spec.name, "track-validation");
  // Table 8.
  EXPECT_EQ(spec.constants.gravity, 9.81);
  EXPECT_EQ(spec.constants.deformation_scale_factor, 100.0);
  // Table 1 (generated): straight, rails 1.5 m apart, 500 m, samples every 10 m.
  ASSERT_EQ(spec.geometry.right.samples.size(), 51u);
  ASSERT_EQ(spec.geometry.left.samples.size(), 51u);
  EXPECT_EQ(spec.geometry.right.samples.back().s, 500.0);
  EXPECT_EQ(spec.geometry.right.samples[3].p_W, Vec3(30.0, -0.75, 0.0));
  EXPECT_EQ(spec.geometry.left.samples[3].p_W, Vec3(30.0, 0.75, 0.0));
  // Table 9.
  ASSERT_EQ(spec.track_types.size(), 1u);
  const track::TrackTypeSpec& t = spec.track_types[0];
  EXPECT_EQ(t.name, "Track1");
  EXPECT_EQ(t.length, 500.0);
  EXPECT_EQ(t.refinement_level, 1);
  EXPECT_EQ(t.rail, "UIC60");
  EXPECT_EQ(t.sleepers, "Sleeper1");
  EXPECT_EQ(t.foundation, "Foundation1");
  EXPECT_FALSE(t.first_sleeper.has_value());
  // Table 10, rail.
  ASSERT_EQ(spec.rail_types.count("UIC60"), 1u);
  const track::RailTypeSpec& r = spec.rail_types.at("UIC60");
  EXPECT_EQ(r.code, "UIC60");
  EXPECT_EQ(r.section.E, 200e9);
  EXPECT_EQ(r.section.nu, 0.29);
  EXPECT_EQ(r.section.A, 7.686e-3);
  EXPECT_EQ(r.section.I_vertical, 0.03055e-3);
  EXPECT_EQ(r.section.I_lateral, 0.00513e-3);
  EXPECT_EQ(r.section.J_torsion, 0.04240e-3);
  EXPECT_EQ(r.section.density, 7806.0);
  EXPECT_EQ(r.section.G, 79.3e9);
  EXPECT_EQ(r.section.rayleigh.stiffness_coefficient, 0.6);  // the paper's α
  EXPECT_EQ(r.section.rayleigh.mass_coefficient, 0.1);       // the paper's β
  EXPECT_EQ(r.inclination, 0.0);
  EXPECT_EQ(r.centroid_height_above_pad, 0.0);
  // Table 10, sleepers and pads (rail along x: torsional → rx, rotational → ry, rz).
  ASSERT_EQ(spec.sleeper_types.count("Sleeper1"), 1u);
  const track::SleeperTypeSpec& s = spec.sleeper_types.at("Sleeper1");
  EXPECT_EQ(s.spacing, 0.6);
  EXPECT_EQ(s.rail_nodes_between_sleepers, 5);
  EXPECT_EQ(s.geometry, "A");
  Vec6 pad;
  pad << 85e6, 85e6, 85e6, 8500e6, 8500e6, 8500e6;
  EXPECT_EQ(s.pad.stiffness, pad);
  EXPECT_EQ(s.pad.damping, pad);
  // Table 11.
  ASSERT_EQ(spec.foundation_types.count("Foundation1"), 1u);
  Vec6 foundation;
  foundation << 4783539.0, 4783539.0, 4783539.0, 478353900.0, 478353900.0, 478353900.0;
  EXPECT_EQ(spec.foundation_types.at("Foundation1").support.stiffness, foundation);
  EXPECT_EQ(spec.foundation_types.at("Foundation1").support.damping, foundation);
  // Table 12.
  ASSERT_EQ(spec.sleeper_geometries.count("A"), 1u);
  const track::SleeperGeometrySpec& g = spec.sleeper_geometries.at("A");
  EXPECT_EQ(g.length, 2.250);
  EXPECT_EQ(g.rail_to_start, 0.378);
  EXPECT_EQ(g.rail_to_end, 0.372);
  EXPECT_EQ(g.start_intermediate_nodes, 0);
  EXPECT_EQ(g.middle_intermediate_nodes, 0);
  EXPECT_EQ(g.end_intermediate_nodes, 0);
  for (const track::SleeperSectionSpec* sec : {&g.start, &g.end}) {
    EXPECT_EQ(sec->E, 65e9);
    EXPECT_EQ(sec->nu, 0.15);
    EXPECT_EQ(sec->A, 70.3030e-3);
    EXPECT_EQ(sec->I_vertical, 0.9824e-3);
    EXPECT_EQ(sec->I_lateral, 1.3170e-3);
    EXPECT_EQ(sec->J_torsion, 0.3723e-3);
    EXPECT_EQ(sec->density, 2400.0);
    EXPECT_EQ(sec->G, 2.4e9);
  }
  EXPECT_EQ(g.middle.E, 65e9);
  EXPECT_EQ(g.middle.nu, 0.15);
  EXPECT_EQ(g.middle.A, 70.3030e-3);
  EXPECT_EQ(g.middle.I_vertical, 64.4063e-3);
  EXPECT_EQ(g.middle.I_lateral, 86.3438e-3);
  EXPECT_EQ(g.middle.J_torsion, 0.3723e-3);
  EXPECT_EQ(g.middle.density, 2400.0);
  EXPECT_EQ(g.middle.G, 2.2e9);
  // Damping, static analysis, the two 112.5 kN wheel loads.
  EXPECT_EQ(spec.damping.mode, track::DampingMode::kPerElementType);
  EXPECT_TRUE(spec.static_analysis.include_gravity);
  ASSERT_EQ(spec.static_loads.size(), 2u);
  EXPECT_EQ(spec.static_loads[0].name, "left_wheel");
  EXPECT_EQ(spec.static_loads[0].rail, RailSide::kLeft);
  EXPECT_EQ(spec.static_loads[1].rail, RailSide::kRight);
  for (const auto& load : spec.static_loads) {
    EXPECT_EQ(load.s, 250.0);
    EXPECT_EQ(load.force_T, Vec3(0.0, 0.0, -112500.0));
    EXPECT_EQ(load.moment_T, Vec3::Zero());
  }
}

TEST(TrackModelExample, EveryElementCitesItsLine) {
  Diagnostics d;
  const TrackSpec spec = LoadTrackModel(kExample, {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const std::string text = ReadText(kExample);
  EXPECT_EQ(spec.where.file, kExample);
  const auto expect_at = [&](const SourceLocation& where, const std::string& prefix) {
    EXPECT_EQ(where.file, kExample) << prefix;
    EXPECT_EQ(where.line, LineOf(text, prefix)) << prefix;
    EXPECT_GT(where.column, 0) << prefix;
  };
  expect_at(spec.rail_types.at("UIC60").where, "  UIC60:");
  expect_at(spec.rail_types.at("UIC60").section.rayleigh.where, "    rayleigh:");
  expect_at(spec.sleeper_types.at("Sleeper1").where, "  Sleeper1:");
  expect_at(spec.sleeper_types.at("Sleeper1").pad.where, "    pad:");
  expect_at(spec.sleeper_geometries.at("A").where, "  A:");
  expect_at(spec.sleeper_geometries.at("A").middle.where, "    middle:");
  expect_at(spec.foundation_types.at("Foundation1").where, "  Foundation1:");
  expect_at(spec.track_types[0].where, "  - {name: Track1");
  expect_at(spec.static_loads[1].where, "  - {name: right_wheel");
  expect_at(spec.geometry.where, "geometry:");
  expect_at(spec.geometry.right.samples[7].where, "  straight:");
  expect_at(spec.damping.where, "damping:");
  expect_at(spec.constants.where, "constants:");
}

/* Every shipped track model: its resolved echo reads back (from another folder) as the same spec,
   whose echo is the same text. Guards the echo written by the schema (schema/schema.h) against a
   layout that reads back differently, e.g. a default the echo leaves out or a unit converted twice. */
TEST(TrackModelExample, EveryShippedTrackModelEchoesAndReadsBackTheSame) {
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(FERRO_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".yaml" || LineOf(ReadText(entry.path().string()), "geometry:") < 0) continue;
    SCOPED_TRACE(entry.path().string());
    Diagnostics d;
    const TrackSpec spec = LoadTrackModel(entry.path().string(), {}, &d);
    ASSERT_FALSE(d.has_errors()) << d.Format();
    const std::string echo = FormatResolvedTrackModel(spec);
    Diagnostics d2;
    const TrackSpec again = ParseTrackModel(echo, "echo.yaml", "/", {}, &d2);
    ASSERT_FALSE(d2.has_errors()) << d2.Format() << echo;
    EXPECT_EQ(FormatResolvedTrackModel(again), echo);
    ExpectSameSpec(spec, again);
    EXPECT_EQ(again.geometry.from_alignment, spec.geometry.from_alignment);
    EXPECT_EQ(again.geometry.max_gauge_widening, spec.geometry.max_gauge_widening);
    const auto& a = spec.dynamic_analysis;
    const auto& b = again.dynamic_analysis;
    EXPECT_EQ(b.present, a.present);
    EXPECT_EQ(b.duration, a.duration);
    EXPECT_EQ(b.speed, a.speed);
    EXPECT_EQ(b.integrator.scheme, a.integrator.scheme);
    EXPECT_EQ(b.integrator.time_step, a.integrator.time_step);
    EXPECT_EQ(b.integrator.beta, a.integrator.beta);
    EXPECT_EQ(b.integrator.gamma, a.integrator.gamma);
    ASSERT_EQ(b.moving_loads.size(), a.moving_loads.size());
    for (size_t i = 0; i < a.moving_loads.size(); ++i) {
      EXPECT_EQ(b.moving_loads[i].s0, a.moving_loads[i].s0);
      EXPECT_EQ(b.moving_loads[i].force_T, a.moving_loads[i].force_T);
    }
    EXPECT_EQ(again.receptance.present, spec.receptance.present);
    EXPECT_EQ(again.receptance.s, spec.receptance.s);
    const auto& ia = spec.irregularities;
    const auto& ib = again.irregularities;
    EXPECT_EQ(ib.present, ia.present);
    EXPECT_EQ(ib.taper_length, ia.taper_length);
    ASSERT_EQ(ib.measured.size(), ia.measured.size());
    for (size_t i = 0; i < ia.measured.size(); ++i) {
      EXPECT_EQ(ib.measured[i].s, ia.measured[i].s);
      EXPECT_EQ(ib.measured[i].value, ia.measured[i].value);
    }
    ASSERT_EQ(ib.synthetic.size(), ia.synthetic.size());
    for (size_t i = 0; i < ia.synthetic.size(); ++i) {
      EXPECT_EQ(ib.synthetic[i].scale, ia.synthetic[i].scale);
      EXPECT_EQ(ib.synthetic[i].seed, ia.synthetic[i].seed);
      EXPECT_EQ(ib.synthetic[i].components, ia.synthetic[i].components);
      EXPECT_EQ(ib.synthetic[i].wavelength_max, ia.synthetic[i].wavelength_max);
    }
    ++compared;
  }
  EXPECT_GE(compared, 13);  // the track models shipped when this test was written
}

TEST(TrackModelExample, CurvedCsvExampleReadsBothRailTables) {
  Diagnostics d;
  const TrackSpec spec = LoadTrackModel(kCurvedExample, {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  ASSERT_EQ(spec.geometry.right.samples.size(), 31u);
  ASSERT_EQ(spec.geometry.left.samples.size(), 31u);
  EXPECT_EQ(spec.geometry.right.samples.back().s, 30.0);
  // The curve turns left: the end of the left rail has moved to +y, the tangent rotated.
  EXPECT_GT(spec.geometry.left.samples.back().p_W.y(), 2.0);
  EXPECT_GT(spec.geometry.left.samples.back().t_W.y(), 0.09);
  // Samples cite their CSV line: a comment line, the header, then the data from line 3.
  const track::RailGeometrySample& first = spec.geometry.right.samples[0];
  EXPECT_EQ(fs::path(first.where.file).filename(), "right_rail.csv");
  EXPECT_EQ(first.where.line, 3);
  EXPECT_EQ(spec.geometry.left.samples[30].where.line, 33);
  EXPECT_EQ(fs::path(spec.geometry.left.where.file).filename(), "left_rail.csv");
  EXPECT_EQ(spec.geometry.left.where.line, 0);
}

/* ======================================================================================== */
/* Defaults, forms and the resolved echo.                                                   */

TEST(TrackModelFile, BaseModelGetsTheDocumentedDefaults) {
  const Parsed p = Parse(kBase);
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  const TrackSpec& spec = p.spec;
  EXPECT_EQ(spec.description, "");
  EXPECT_EQ(spec.constants.gravity, 9.81);
  EXPECT_EQ(spec.constants.deformation_scale_factor, 100.0);
  EXPECT_EQ(spec.track_types[0].refinement_level, 1);
  EXPECT_EQ(spec.rail_types.at("R1").code, "R1");
  EXPECT_EQ(spec.rail_types.at("R1").section.rayleigh.mass_coefficient, 0.0);
  EXPECT_EQ(spec.rail_types.at("R1").inclination, 0.0);
  EXPECT_EQ(spec.foundation_types.at("F1").support.damping, Vec6::Zero());
  EXPECT_EQ(spec.damping.mode, track::DampingMode::kPerElementType);
  EXPECT_TRUE(spec.static_analysis.include_gravity);
  // sample_spacing 0 (default): the two ends only.
  ASSERT_EQ(spec.geometry.right.samples.size(), 2u);
  EXPECT_EQ(spec.geometry.right.samples[1].p_W, Vec3(12.0, -0.75, 0.0));
  EXPECT_EQ(spec.static_loads[0].moment_T, Vec3::Zero());
}

TEST(TrackModelFile, NameDefaultsToTheFileStem) {
  const Parsed p = Parse(Edit(kBase, "name: base", "# no name"));
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  EXPECT_EQ(p.spec.name, "test");
}

TEST(TrackModelFile, FoundationTripleMapsRotationalToRxRzAndTorsionalToRy) {
  const Parsed p = Parse(Edit(kBase, "{traction: 4783539, rotational: 478353900, torsional: 478353900}",
                              "{traction: 1, rotational: 2, torsional: 3}"));
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  Vec6 expected;
  expected << 1, 1, 1, 2, 3, 2;  // sleeper along y: torsion about y
  EXPECT_EQ(p.spec.foundation_types.at("F1").support.stiffness, expected);
}

TEST(TrackModelFile, PadTripleMapsTorsionalToRxAndRotationalToRyRz) {
  const Parsed p = Parse(Edit(kBase, "stiffness: {traction: 8.5e7, rotational: 8.5e9, torsional: 8.5e9}",
                              "stiffness: {traction: 1, rotational: 2, torsional: 3}"));
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  Vec6 expected;
  expected << 1, 1, 1, 3, 2, 2;  // rail along x: torsion about x
  EXPECT_EQ(p.spec.sleeper_types.at("S1").pad.stiffness, expected);
}

TEST(TrackModelFile, SixKeyFormIsTakenAsIs) {
  const Parsed p = Parse(Edit(kBase, "damping: {traction: 8.5e7, rotational: 8.5e9, torsional: 8.5e9}",
                              "damping: {x: 1, y: 2, z: 3, rx: 4, ry: 5, rz: 6}"));
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  Vec6 expected;
  expected << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(p.spec.sleeper_types.at("S1").pad.damping, expected);
}

TEST(TrackModelFile, InclinationAcceptsARatio) {
  for (const char* text : {"\"1:20\"", "1:20", "0.05"}) {
    const Parsed p = Parse(Edit(kBase, "    G: 7.93e10", std::string("    G: 7.93e10\n    inclination: ") + text));
    ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
    EXPECT_DOUBLE_EQ(p.spec.rail_types.at("R1").inclination, 0.05) << text;
  }
}

TEST(TrackModelFile, InlineRailRowsAreAccepted) {
  const std::string rails =
      "  rails:\n"
      "    right:\n"
      "      - [0, 0, -0.75, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
      "      - [12, 12, -0.75, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
      "    left: [[0, 0, 0.75, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [12, 12, 0.75, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]]";
  const Parsed p = Parse(Edit(kBase, "  straight: {length: 12.0, rail_distance: 1.5}", rails));
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  ASSERT_EQ(p.spec.geometry.left.samples.size(), 2u);
  EXPECT_EQ(p.spec.geometry.left.samples[1].p_W, Vec3(12, 0.75, 0));
  EXPECT_EQ(p.spec.geometry.right.samples[1].where.line, 6);
}

TEST(TrackModelFile, ResolvedEchoRoundTripsTheExample) {
  Diagnostics d;
  const TrackSpec spec = LoadTrackModel(kExample, {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const std::string text = FormatResolvedTrackModel(spec);
  EXPECT_NE(text.find("  straight: {length: 500, rail_distance: 1.5, height: 0, sample_spacing: 10}"),
            std::string::npos)
      << text;
  const Parsed again = Parse(text);
  ASSERT_FALSE(again.diagnostics.has_errors()) << again.diagnostics.Format() << text;
  EXPECT_TRUE(again.diagnostics.items().empty()) << again.diagnostics.Format();
  ExpectSameSpec(spec, again.spec);
  EXPECT_EQ(FormatResolvedTrackModel(again.spec), text);
}

TEST(TrackModelFile, ResolvedEchoRefersToTheCsvFilesByAbsolutePath) {
  Diagnostics d;
  const TrackSpec spec = LoadTrackModel(kCurvedExample, {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  const std::string text = FormatResolvedTrackModel(spec);
  const fs::path csv = fs::absolute(fs::path(kCurvedExample).parent_path() / "right_rail.csv");
  EXPECT_NE(text.find("    right: \"" + csv.lexically_normal().string() + "\"\n"), std::string::npos) << text;
  // Parsed from another folder: the absolute paths still find the tables.
  Diagnostics d2;
  const TrackSpec again = ParseTrackModel(text, "echo.yaml", "/", {}, &d2);
  ASSERT_FALSE(d2.has_errors()) << d2.Format() << text;
  ExpectSameSpec(spec, again);
}

TEST(TrackModelFile, ResolvedEchoWritesOtherGeometryInline) {
  Parsed p = Parse(kBase);
  ASSERT_FALSE(p.diagnostics.has_errors());
  // A geometry built in code that no generator reproduces: a kinked right rail.
  TrackSpec spec = p.spec;
  spec.geometry = track::MakeStraightTrackGeometry(12.0, 1.5, 0.0, 6.0);
  spec.geometry.right.samples[1].p_W.z() = 0.001;
  spec.rail_types.at("R1").code = "UIC 60: \"odd\" name";
  spec.description = "two\nlines";
  spec.damping.mode = track::DampingMode::kGlobal;
  spec.damping.global.stiffness_coefficient = 1e-4;
  spec.foundation_types.at("F1").support.damping.setZero();
  spec.sleeper_types.at("S1").pad.damping.setZero();
  spec.track_types[0].first_sleeper = 0.3;
  spec.static_loads[0].moment_T = Vec3(1.0, -2.0, 3.5);
  const std::string text = FormatResolvedTrackModel(spec);
  EXPECT_NE(text.find("      - [6, 6, -0.75, 0.001, 1, 0, 0, 0, 1, 0, 0, 0, 1]"), std::string::npos) << text;
  const Parsed again = Parse(text);
  ASSERT_FALSE(again.diagnostics.has_errors()) << again.diagnostics.Format() << text;
  ExpectSameSpec(spec, again.spec);
  EXPECT_EQ(FormatResolvedTrackModel(again.spec), text);
}

/* ======================================================================================== */
/* --set overrides.                                                                         */

TEST(TrackModelOverrides, SetExistingValues) {
  Diagnostics d;
  const TrackSpec spec =
      LoadTrackModel(kExample,
                     {{"rail_types.UIC60.E", "210e9"},
                      {"static_loads[0].s", "100"},
                      {"static_loads[1].force", "[0, 0, -1e5]"},
                      {"sleeper_geometries.A.mesh.middle_intermediate_nodes", "3"},
                      {"geometry.straight.length", "600"},
                      {"track_types[0].length", "600"},
                      {"damping", "{mode: global, stiffness_coefficient: 1e-4}"},
                      {"sleeper_types.Sleeper1.pad.damping", "{x: 0, y: 0, z: 0, rx: 0, ry: 0, rz: 0}"},
                      {"foundation_types.Foundation1.damping", "{traction: 0, rotational: 0, torsional: 0}"},
                      {"rail_types.UIC60.rayleigh", "{}"}},
                     &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_TRUE(d.items().empty()) << d.Format();
  EXPECT_EQ(spec.rail_types.at("UIC60").section.E, 210e9);
  EXPECT_EQ(spec.static_loads[0].s, 100.0);
  EXPECT_EQ(spec.static_loads[1].force_T, Vec3(0, 0, -1e5));
  EXPECT_EQ(spec.sleeper_geometries.at("A").middle_intermediate_nodes, 3);
  EXPECT_EQ(spec.geometry.right.samples.back().s, 600.0);
  EXPECT_EQ(spec.damping.mode, track::DampingMode::kGlobal);
  EXPECT_EQ(spec.damping.global.stiffness_coefficient, 1e-4);
}

TEST(TrackModelOverrides, CreateOptionalKeysAndAppendAListItem) {
  const Parsed p = Parse(kBase, {{"rail_types.R1.inclination", "1:40"},
                                 {"constants.gravity", "0"},
                                 {"static_loads[1]", "{rail: right, s: 6, force: [0, 0, -1e5]}"},
                                 {"static_loads[1].name", "second"}});
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  EXPECT_DOUBLE_EQ(p.spec.rail_types.at("R1").inclination, 1.0 / 40.0);
  EXPECT_EQ(p.spec.constants.gravity, 0.0);
  ASSERT_EQ(p.spec.static_loads.size(), 2u);
  EXPECT_EQ(p.spec.static_loads[1].name, "second");
  EXPECT_EQ(p.spec.static_loads[1].rail, RailSide::kRight);
  EXPECT_EQ(p.spec.static_loads[1].where.file, "<--set>");
}

TEST(TrackModelOverrides, ParseOverrideArgumentSplitsAtTheFirstEquals) {
  Diagnostics d;
  schema::Override o;
  ASSERT_TRUE(schema::ParseOverrideArgument("description=a=b", &o, &d));
  EXPECT_EQ(o.key_path, "description");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_FALSE(schema::ParseOverrideArgument("rail_types.UIC60.E", &o, &d));
  ASSERT_EQ(Errors(d).size(), 1u);
  EXPECT_EQ(Errors(d)[0],
            "<--set>: error: invalid override; expected key.path=value, e.g. "
            "rail_types.UIC60.E=210e9, got 'rail_types.UIC60.E'");
}

TEST(TrackModelOverrides, UnknownKeyIsAnErrorAtSet) {
  ExpectOnlyError(kBase, "<--set>: error: rail_types.R1: unknown key 'Ee' (did you mean 'E'?)",
                  {{"rail_types.R1.Ee", "1"}});
}

TEST(TrackModelOverrides, WrongValueIsAnErrorAtSet) {
  ExpectOnlyError(kBase,
                  "<--set>: error: rail_types.R1.E: expected a Young's modulus in Pa within [100000000, "
                  "10000000000000], got '-1'; hint: moduli are in Pa: 210 GPa is 2.1e11",
                  {{"rail_types.R1.E", "-1"}});
}

TEST(TrackModelOverrides, InvalidKeyPath) {
  ExpectOnlyError(kBase,
                  "<--set>: error: rail_types..E: invalid key path (empty key before '.'); "
                  "expected keys separated by '.' with optional [index], e.g. "
                  "static_loads[0].s, got 'rail_types..E'",
                  {{"rail_types..E", "1"}});
}

TEST(TrackModelOverrides, IndexOutOfRange) {
  ExpectOnlyError(kBase,
                  "<--set>: error: static_loads: index out of range; expected an index in "
                  "[0, 1] (1 appends an item), got 5",
                  {{"static_loads[5].s", "1"}});
}

TEST(TrackModelOverrides, DescendIntoAScalar) {
  ExpectOnlyError(kBase,
                  "<--set>: error: rail_types.R1.E: cannot set key 'x' here; expected a map, "
                  "got '2.0e11'",
                  {{"rail_types.R1.E.x", "1"}});
}

TEST(TrackModelOverrides, ValueSyntaxError) {
  const Parsed p = Parse(kBase, {{"static_loads[0].force", "[0, 0"}});
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 1u) << p.diagnostics.Format();
  EXPECT_EQ(errors[0].rfind("<--set>: error: static_loads[0].force: YAML syntax error in the value "
                            "'[0, 0': ",
                            0),
            0u)
      << errors[0];
}

/* ======================================================================================== */
/* Errors: syntax, keys, types.                                                             */

TEST(TrackModelErrors, YamlSyntaxErrorCitesLineAndColumn) {
  const Parsed p = Parse(Edit(kBase, "    E: 2.0e11", "    E: [2.0e11"));
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 1u) << p.diagnostics.Format();
  EXPECT_EQ(errors[0], "test.yaml:9:7: error: YAML syntax error: end of sequence flow not found");
}

TEST(TrackModelErrors, EmptyFile) {
  ExpectOnlyError("# nothing\n",
                  "test.yaml: error: the model file is empty; expected a map with the keys of "
                  "docs/model-format.md, got nothing");
}

TEST(TrackModelErrors, TopLevelNotAMap) {
  const Parsed p = Parse("- a\n- b\n");
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 1u) << p.diagnostics.Format();
  EXPECT_EQ(errors[0].rfind("test.yaml:1:1: error: expected a map with keys {name, description, ", 0), 0u) << errors[0];
}

TEST(TrackModelErrors, UnknownKeyWithDidYouMean) {
  ExpectOnlyError(Edit(kBase, "    density: 7806", "    density: 7806\n    rayleih: {}"),
                  "test.yaml:15:5: error: rail_types.R1: unknown key 'rayleih' (did you mean "
                  "'rayleigh'?)");
}

TEST(TrackModelErrors, UnknownKeyWithoutCloseMatchListsTheValidKeys) {
  ExpectOnlyError(Edit(kBase, "  straight: {length: 12.0, rail_distance: 1.5}",
                       "  straight: {length: 12.0, rail_distance: 1.5, curvature: 0}"),
                  "test.yaml:3:48: error: geometry.straight: unknown key 'curvature'; expected one "
                  "of {length, rail_distance, height, sample_spacing}");
}

TEST(TrackModelErrors, RenamedKeyIsUnknownAndTheRequiredOneMissing) {
  const Parsed p = Parse(Edit(kBase, "    Iyy: 3.055e-5", "    Iyz: 3.055e-5"));
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 2u) << p.diagnostics.Format();
  EXPECT_EQ(errors[0], "test.yaml:11:5: error: rail_types.R1: unknown key 'Iyz' (did you mean 'Iyy'?)");
  EXPECT_EQ(errors[1], "test.yaml:7:3: error: rail_types.R1: missing required key 'Iyy'");
}

TEST(TrackModelErrors, MissingRequiredKey) {
  ExpectOnlyError(Edit(kBase, "    G: 7.93e10", "    # G: missing"),
                  "test.yaml:7:3: error: rail_types.R1: missing required key 'G'");
}

TEST(TrackModelErrors, MissingRequiredKeyInAListItem) {
  ExpectOnlyError(Edit(kBase, "rail: R1, sleepers: S1, foundation: F1}", "rail: R1, foundation: F1}"),
                  "test.yaml:5:5: error: track_types[0]: missing required key 'sleepers'");
}

TEST(TrackModelErrors, MissingTopLevelSection) {
  const Parsed p = Parse(Edit(kBase, "foundation_types:\n  F1:\n", "foundation_typesX:\n  F1:\n"));
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 2u) << p.diagnostics.Format();
  EXPECT_EQ(errors[0],
            "test.yaml:32:1: error: unknown key 'foundation_typesX' (did you mean "
            "'foundation_types'?)");
  // A file-level problem is cited at the file's first line.
  EXPECT_EQ(errors[1], "test.yaml:1:1: error: missing required key 'foundation_types'");
}

TEST(TrackModelErrors, DuplicateKey) {
  ExpectOnlyError(Edit(kBase, "    nu: 0.29", "    nu: 0.29\n    E: 2.1e11"),
                  "test.yaml:10:5: error: rail_types.R1.E: duplicate key 'E'; expected each key "
                  "once, got a second definition (the first is at line 8); hint: remove one of "
                  "them");
}

TEST(TrackModelErrors, StringWhereNumberExpected) {
  ExpectOnlyError(Edit(kBase, "    E: 2.0e11", "    E: steel"),
                  "test.yaml:8:8: error: rail_types.R1.E: expected a Young's modulus in Pa within [100000000, "
                  "10000000000000], got 'steel'");
}

TEST(TrackModelErrors, QuotedNumberIsAString) {
  ExpectOnlyError(Edit(kBase, "    E: 2.0e11", "    E: \"2.0e11\""),
                  "test.yaml:8:8: error: rail_types.R1.E: expected a Young's modulus in Pa within [100000000, "
                  "10000000000000], got the "
                  "string \"2.0e11\"; hint: remove the quotes");
}

TEST(TrackModelErrors, NullWhereNumberExpected) {
  ExpectOnlyError(Edit(kBase, "    E: 2.0e11", "    E:"),
                  "test.yaml:8:5: error: rail_types.R1.E: expected a Young's modulus in Pa within [100000000, "
                  "10000000000000], got nothing "
                  "(null)");
}

TEST(TrackModelErrors, NonFiniteNumber) {
  ExpectOnlyError(Edit(kBase, "    E: 2.0e11", "    E: .inf"),
                  "test.yaml:8:8: error: rail_types.R1.E: expected a Young's modulus in Pa within [100000000, "
                  "10000000000000], got '.inf'");
}

TEST(TrackModelErrors, ScalarWhereMapExpected) {
  ExpectOnlyError(Edit(kBase,
                       "    pad:\n      stiffness: {traction: 8.5e7, rotational: 8.5e9, torsional: 8.5e9}\n      "
                       "damping: {traction: 8.5e7, rotational: 8.5e9, torsional: 8.5e9}",
                       "    pad: soft\n\n"),
                  "test.yaml:21:10: error: sleeper_types.S1.pad: expected a map with keys "
                  "{stiffness, damping}, got 'soft'");
}

TEST(TrackModelErrors, MapWhereListExpected) {
  ExpectOnlyError(Edit(kBase, "  - {name: w, rail: left, s: 6.0, force: [0, 0, -1.0e5]}",
                       "  {name: w, rail: left, s: 6.0, force: [0, 0, -1.0e5]}"),
                  "test.yaml:36:3: error: static_loads: expected a list of loads, got a map");
}

TEST(TrackModelErrors, IntegerExpected) {
  ExpectOnlyError(Edit(kBase, "rail_nodes_between_sleepers: 5", "rail_nodes_between_sleepers: 5.5"),
                  "test.yaml:19:34: error: sleeper_types.S1.rail_nodes_between_sleepers: expected an integer "
                  "within [0, 1000], got '5.5'");
}

TEST(TrackModelErrors, BoolExpected) {
  ExpectOnlyError(std::string(kBase) + "static_analysis: {include_gravity: yes}\n",
                  "test.yaml:37:36: error: static_analysis.include_gravity: expected true or "
                  "false, got 'yes'");
}

TEST(TrackModelErrors, TypeNamesMapIsEmpty) {
  ExpectOnlyError(
      Edit(
          kBase,
          "foundation_types:\n  F1:\n    stiffness: {traction: 4783539, rotational: 478353900, torsional: 478353900}\n",
          "foundation_types: {}\n\n\n"),
      "test.yaml:32:1: error: foundation_types: expected at least one foundation "
      "type, got none");
}

TEST(TrackModelErrors, NoTrackTypes) {
  ExpectOnlyError(Edit(kBase, "  - {name: T1, length: 12.0, rail: R1, sleepers: S1, foundation: F1}", ""),
                  "test.yaml:4:1: error: track_types: expected a list of at least one track type, got "
                  "nothing (null)");
}

TEST(TrackModelErrors, MixedSpringDamperForms) {
  ExpectOnlyError(Edit(kBase, "stiffness: {traction: 4783539, rotational: 478353900, torsional: 478353900}",
                       "stiffness: {traction: 4783539, rx: 1}"),
                  "test.yaml:34:5: error: foundation_types.F1.stiffness: mixes the two forms; "
                  "expected either {traction, rotational, torsional} or {x, y, z, rx, ry, rz}, got "
                  "{traction, rx}");
}

TEST(TrackModelErrors, SpringDamperWithNeitherForm) {
  ExpectOnlyError(
      Edit(kBase, "stiffness: {traction: 4783539, rotational: 478353900, torsional: 478353900}", "stiffness: {}"),
      "test.yaml:34:5: error: foundation_types.F1.stiffness: expected either {traction, "
      "rotational, torsional} or {x, y, z, rx, ry, rz}, got none of them");
}

TEST(TrackModelErrors, SixFormNeedsAllSix) {
  ExpectOnlyError(Edit(kBase, "damping: {traction: 8.5e7, rotational: 8.5e9, torsional: 8.5e9}",
                       "damping: {x: 1, y: 2, z: 3, rx: 4, ry: 5}"),
                  "test.yaml:23:7: error: sleeper_types.S1.pad.damping: missing required key 'rz'");
}

TEST(TrackModelErrors, GeometryNeedsExactlyOneForm) {
  ExpectOnlyError(Edit(kBase, "  straight: {length: 12.0, rail_distance: 1.5}",
                       "  straight: {length: 12.0, rail_distance: 1.5}\n  rails: {right: a.csv, left: b.csv}"),
                  "test.yaml:2:1: error: geometry: expected exactly one of 'straight' (a generated "
                  "straight track) or 'rails' (tables per rail), got both");
  ExpectOnlyError(Edit(kBase, "  straight: {length: 12.0, rail_distance: 1.5}", "  {}"),
                  "test.yaml:2:1: error: geometry: expected exactly one of 'straight' (a generated "
                  "straight track) or 'rails' (tables per rail), got neither");
}

TEST(TrackModelErrors, TooManyStraightSamples) {
  ExpectOnlyError(Edit(kBase, "rail_distance: 1.5}", "rail_distance: 1.5, sample_spacing: 1e-6}"),
                  "test.yaml:3:64: error: geometry.straight.sample_spacing: too many samples; "
                  "expected 0 (the two ends only) or a number >= length / 1e6 = 1.2e-05 m, got 1e-06");
}

TEST(TrackModelErrors, InclinationNotANumberOrRatio) {
  ExpectOnlyError(Edit(kBase, "    G: 7.93e10", "    G: 7.93e10\n    inclination: steep"),
                  "test.yaml:16:18: error: rail_types.R1.inclination: expected an inclination (tan of the "
                  "rail cant) within [0, 1) or a ratio such as \"1:20\", got 'steep'");
}

TEST(TrackModelErrors, AllProblemsOfAFileAreReportedAtOnce) {
  std::string yaml = Edit(kBase, "    E: 2.0e11", "    E: -1");
  yaml = Edit(yaml, "spacing: 0.6", "spacing: 0");
  yaml = Edit(yaml, "rail: left", "rail: middle");
  yaml = Edit(yaml, "foundation: F1}", "foundation: F2}");
  const Parsed p = Parse(yaml);
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 4u) << p.diagnostics.Format();
  EXPECT_EQ(p.diagnostics.error_count(), 4);
  EXPECT_NE(p.diagnostics.Format().find("test.yaml:8:8: error: rail_types.R1.E:"), std::string::npos);
  EXPECT_NE(p.diagnostics.Format().find("test.yaml:18:14: error: sleeper_types.S1.spacing:"), std::string::npos);
  EXPECT_NE(p.diagnostics.Format().find("test.yaml:36:21: error: static_loads[0].rail:"), std::string::npos);
  EXPECT_NE(p.diagnostics.Format().find("test.yaml:5:66: error: track_types[0].foundation:"), std::string::npos);
  EXPECT_THROW(p.diagnostics.ThrowIfErrors(), InputError);
}

/* ======================================================================================== */
/* Errors: out-of-range values, one per rule.                                               */

struct RangeCase {
  const char* from;
  const char* to;
  const char* expected;
};

class TrackModelRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(TrackModelRange, ValueOutOfRange) {
  ExpectOnlyError(Edit(kBase, GetParam().from, GetParam().to), GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    EveryRule, TrackModelRange,
    ::testing::Values(
        RangeCase{"    E: 2.0e11", "    E: 0",
                  "test.yaml:8:8: error: rail_types.R1.E: expected a Young's modulus in Pa within [100000000, "
                  "10000000000000], got '0'; hint: moduli are in Pa: 210 GPa is 2.1e11"},
        RangeCase{"    G: 7.93e10", "    G: -7.93e10",
                  "test.yaml:15:8: error: rail_types.R1.G: expected a shear modulus in Pa within [100000000, "
                  "10000000000000], got '-7.93e10'; hint: moduli are in Pa: 210 GPa is 2.1e11"},
        RangeCase{"    A: 7.686e-3", "    A: 0.0",
                  "test.yaml:10:8: error: rail_types.R1.A: expected an area in m² > 0, got '0.0'"},
        RangeCase{"    Iyy: 3.055e-5", "    Iyy: -1e-5",
                  "test.yaml:11:10: error: rail_types.R1.Iyy: expected a second moment in m⁴ > 0, got '-1e-5'"},
        RangeCase{"    Izz: 5.13e-6", "    Izz: 0",
                  "test.yaml:12:10: error: rail_types.R1.Izz: expected a second moment in m⁴ > 0, got '0'"},
        RangeCase{"    Ixx: 4.24e-5", "    Ixx: 0",
                  "test.yaml:13:10: error: rail_types.R1.Ixx: expected a torsion constant in m⁴ > 0, got '0'"},
        RangeCase{"    nu: 0.29", "    nu: 0.5",
                  "test.yaml:9:9: error: rail_types.R1.nu: expected a Poisson's ratio within [0, 0.5), got "
                  "'0.5'"},
        RangeCase{"    nu: 0.29", "    nu: -0.1",
                  "test.yaml:9:9: error: rail_types.R1.nu: expected a Poisson's ratio within [0, 0.5), got "
                  "'-0.1'"},
        RangeCase{
            "    density: 7806", "    density: -1",
            "test.yaml:14:14: error: rail_types.R1.density: expected a density in kg/m³ within [0, 25000], got '-1'"},
        RangeCase{"    G: 7.93e10", "    G: 7.93e10\n    rayleigh: {mass_coefficient: -0.1}",
                  "test.yaml:16:34: error: rail_types.R1.rayleigh.mass_coefficient: expected a coefficient "
                  "in 1/s ≥ 0, got '-0.1'"},
        RangeCase{"    G: 7.93e10", "    G: 7.93e10\n    centroid_height_above_pad: -0.08",
                  "test.yaml:16:32: error: rail_types.R1.centroid_height_above_pad: expected a height in m ≥ "
                  "0, got '-0.08'"},
        RangeCase{"    G: 7.93e10", "    G: 7.93e10\n    inclination: 1:0",
                  "test.yaml:16:18: error: rail_types.R1.inclination: expected an inclination (tan of the "
                  "rail cant) within [0, 1) or a ratio such as \"1:20\", got '1:0'"},
        RangeCase{"    spacing: 0.6", "    spacing: 0",
                  "test.yaml:18:14: error: sleeper_types.S1.spacing: expected a spacing in m > 0, got '0'"},
        RangeCase{"rail_nodes_between_sleepers: 5", "rail_nodes_between_sleepers: -1",
                  "test.yaml:19:34: error: sleeper_types.S1.rail_nodes_between_sleepers: expected an integer "
                  "within [0, 1000], got '-1'"},
        RangeCase{
            "length: 12.0, rail: R1", "length: 12.0, refinement_level: 0, rail: R1",
            "test.yaml:5:48: error: track_types[0].refinement_level: expected an integer within [1, 1000], got '0'"},
        RangeCase{"  - {name: T1, length: 12.0,", "  - {name: T1, length: -12.0,",
                  "test.yaml:5:24: error: track_types[0].length: expected a length in m > 0, got '-12.0'"},
        RangeCase{"length: 12.0, rail: R1", "length: 12.0, first_sleeper: 12.5, rail: R1",
                  "test.yaml:5:45: error: track_types[0].first_sleeper: expected a number >= 0 in "
                  "m and < the track type's length 12 m, got 12.5"},
        RangeCase{"  straight: {length: 12.0,", "  straight: {length: 0,",
                  "test.yaml:3:22: error: geometry.straight.length: expected a length in m > 0, got '0'"},
        RangeCase{"rail_distance: 1.5}", "rail_distance: -1.5}",
                  "test.yaml:3:43: error: geometry.straight.rail_distance: expected a distance in m > 0, got "
                  "'-1.5'"},
        RangeCase{"rail_distance: 1.5}", "rail_distance: 1.5, sample_spacing: -1}",
                  "test.yaml:3:64: error: geometry.straight.sample_spacing: expected a spacing in m ≥ 0, got "
                  "'-1'"},
        RangeCase{"    length: 2.25", "    length: 0",
                  "test.yaml:26:13: error: sleeper_geometries.A.length: expected a length in m > 0, got '0'"},
        RangeCase{"    length: 2.25", "    length: 0.7",
                  "test.yaml:26:13: error: sleeper_geometries.A.length: the rails do not fit; "
                  "expected length > rail_to_start + rail_to_end = 0.75 m, got 0.7"},
        RangeCase{"    rail_to_start: 0.378", "    rail_to_start: 0",
                  "test.yaml:27:20: error: sleeper_geometries.A.rail_to_start: expected a length in m > 0, "
                  "got '0'"},
        RangeCase{"    rail_to_end: 0.372", "    rail_to_end: -0.372",
                  "test.yaml:28:18: error: sleeper_geometries.A.rail_to_end: expected a length in m > 0, got "
                  "'-0.372'"},
        RangeCase{"    rail_to_end: 0.372", "    rail_to_end: 0.372\n    mesh: {middle_intermediate_nodes: -2}",
                  "test.yaml:29:39: error: sleeper_geometries.A.mesh.middle_intermediate_nodes: expected an "
                  "integer within [0, 1000], got '-2'"},
        RangeCase{"middle: {E: 6.5e10,", "middle: {E: 0,",
                  "test.yaml:30:17: error: sleeper_geometries.A.middle.E: expected a Young's modulus in Pa "
                  "within [100000000, 10000000000000], got '0'; hint: moduli are in Pa: 210 GPa is 2.1e11"},
        RangeCase{"end: {E: 6.5e10, nu: 0.15,", "end: {E: 6.5e10, nu: 0.55,",
                  "test.yaml:31:26: error: sleeper_geometries.A.end.nu: expected a Poisson's ratio within "
                  "[0, 0.5), got '0.55'"},
        RangeCase{"stiffness: {traction: 8.5e7, rotational: 8.5e9,", "stiffness: {traction: 8.5e7, rotational: -8.5e9,",
                  "test.yaml:22:48: error: sleeper_types.S1.pad.stiffness.rotational: expected a stiffness "
                  "in N·m/rad ≥ 0, got '-8.5e9'"},
        RangeCase{"stiffness: {traction: 8.5e7,", "stiffness: {traction: 0,",
                  "test.yaml:22:29: error: sleeper_types.S1.pad.stiffness.traction: expected a stiffness in "
                  "N/m > 0, got '0'; hint: the vertical stiffness carries the track; a zero value leaves it "
                  "unsupported"},
        RangeCase{"damping: {traction: 8.5e7,", "damping: {traction: -1,",
                  "test.yaml:23:27: error: sleeper_types.S1.pad.damping.traction: expected a damping in "
                  "N·s/m ≥ 0, got '-1'"},
        RangeCase{"damping: {traction: 8.5e7, rotational: 8.5e9, torsional: 8.5e9}",
                  "damping: {traction: 8.5e7, rotational: 8.5e9, torsional: -8.5e9}",
                  "test.yaml:23:64: error: sleeper_types.S1.pad.damping.torsional: expected a damping in "
                  "N·m·s/rad ≥ 0, got '-8.5e9'"},
        RangeCase{"stiffness: {traction: 4783539, rotational: 478353900, torsional: 478353900}",
                  "stiffness: {x: 1, y: 1, z: 0, rx: 1, ry: 1, rz: 1}",
                  "test.yaml:34:32: error: foundation_types.F1.stiffness.z: expected a stiffness in N/m > 0, "
                  "got '0'; hint: the vertical stiffness carries the track; a zero value leaves it "
                  "unsupported"},
        RangeCase{"stiffness: {traction: 4783539, rotational: 478353900, torsional: 478353900}",
                  "stiffness: {x: -1, y: 1, z: 1, rx: 1, ry: 1, rz: 1}",
                  "test.yaml:34:20: error: foundation_types.F1.stiffness.x: expected a stiffness in N/m ≥ 0, "
                  "got '-1'"},
        RangeCase{"name: base", "name: base\nconstants: {gravity: -9.81}",
                  "test.yaml:2:22: error: constants.gravity: expected an acceleration in m/s² within [0, 100], got "
                  "'-9.81'"},
        RangeCase{
            "name: base", "name: base\noutput: {deformation_scale_factor: 0}",
            "test.yaml:2:36: error: output.deformation_scale_factor: expected a scale factor within (0, 1000000], got "
            "'0'"},
        RangeCase{"name: base", "name: base\ndamping: {mode: global, stiffness_coefficient: -1}",
                  "test.yaml:2:48: error: damping.stiffness_coefficient: expected a coefficient in s ≥ 0, "
                  "got '-1'"}));

/* ======================================================================================== */
/* Errors: references, enums, lists, cross-checks.                                          */

TEST(TrackModelErrors, UndefinedRailType) {
  ExpectOnlyError(Edit(kBase, "rail: R1,", "rail: R2,"),
                  "test.yaml:5:36: error: track_types[0].rail: rail type 'R2' is not defined; "
                  "expected one of the rail_types {R1}, got 'R2'; hint: did you mean 'R1'?");
}

TEST(TrackModelErrors, UndefinedSleeperTypeFoundationTypeAndGeometry) {
  std::string yaml = Edit(kBase, "sleepers: S1,", "sleepers: Sleeper1,");
  yaml = Edit(yaml, "foundation: F1}", "foundation: Ballast}");
  yaml = Edit(yaml, "    geometry: A", "    geometry: a");
  const Parsed p = Parse(yaml);
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 3u) << p.diagnostics.Format();
  EXPECT_EQ(errors[0],
            "test.yaml:5:50: error: track_types[0].sleepers: sleeper type 'Sleeper1' is not "
            "defined; expected one of the sleeper_types {S1}, got 'Sleeper1'");
  EXPECT_EQ(errors[1],
            "test.yaml:5:72: error: track_types[0].foundation: foundation type 'Ballast' is not "
            "defined; expected one of the foundation_types {F1}, got 'Ballast'");
  EXPECT_EQ(errors[2],
            "test.yaml:20:15: error: sleeper_types.S1.geometry: sleeper geometry 'a' is not "
            "defined; expected one of the sleeper_geometries {A}, got 'a'; hint: did you mean 'A'?");
}

TEST(TrackModelErrors, RailSideNotLeftOrRight) {
  ExpectOnlyError(Edit(kBase, "rail: left", "rail: lft"),
                  "test.yaml:36:21: error: static_loads[0].rail: expected one of {left, right}, got "
                  "'lft'; hint: did you mean 'left'?");
}

TEST(TrackModelErrors, DampingModeNotKnown) {
  ExpectOnlyError(std::string(kBase) + "damping: {mode: globl}\n",
                  "test.yaml:37:17: error: damping.mode: expected one of {global, "
                  "per_element_type}, got 'globl'; hint: did you mean 'global'?");
}

TEST(TrackModelErrors, ForceNotAListOfThreeNumbers) {
  ExpectOnlyError(Edit(kBase, "force: [0, 0, -1.0e5]", "force: [0, -1.0e5]"),
                  "test.yaml:36:42: error: static_loads[0].force: expected a list of 3 numbers in N, got a "
                  "sequence of 2 items");
  ExpectOnlyError(Edit(kBase, "force: [0, 0, -1.0e5]", "force: [0, 0, down]"),
                  "test.yaml:36:49: error: static_loads[0].force[2]: expected a number in N, got "
                  "'down'");
  ExpectOnlyError(Edit(kBase, "force: [0, 0, -1.0e5]", "force: -1.0e5"),
                  "test.yaml:36:42: error: static_loads[0].force: expected a list of 3 numbers in N, got "
                  "'-1.0e5'");
}

TEST(TrackModelErrors, MomentNotAListOfThreeNumbers) {
  ExpectOnlyError(Edit(kBase, "force: [0, 0, -1.0e5]}", "force: [0, 0, -1.0e5], moment: {}}"),
                  "test.yaml:36:66: error: static_loads[0].moment: expected a list of 3 numbers in N·m, got "
                  "a map");
}

TEST(TrackModelErrors, StaticLoadOffTheTrack) {
  ExpectOnlyError(Edit(kBase, "s: 6.0,", "s: 12.5,"),
                  "test.yaml:36:30: error: static_loads[0].s: the load is off the track; expected "
                  "a number in [0, 12] in m (the track length), got 12.5");
  ExpectOnlyError(Edit(kBase, "s: 6.0,", "s: -0.1,"),
                  "test.yaml:36:30: error: static_loads[0].s: the load is off the track; expected "
                  "a number in [0, 12] in m (the track length), got -0.1");
}

TEST(TrackModelErrors, TrackTypesDoNotAddUpToTheGeometryLength) {
  ExpectOnlyError(Edit(kBase, "  - {name: T1, length: 12.0,", "  - {name: T1, length: 11.9999,"),
                  "test.yaml:4:1: error: track_types: the track types do not cover the geometry; "
                  "expected lengths adding up to the geometry's length 12 m (within 1e-06 m), got "
                  "11.9999 m; hint: change a track type's length or the geometry");
}

TEST(TrackModelErrors, TrackTypesWithinToleranceAreAccepted) {
  const Parsed p = Parse(Edit(kBase, "  - {name: T1, length: 12.0,", "  - {name: T1, length: 12.0000005,"));
  EXPECT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
}

TEST(TrackModelErrors, DuplicateTrackTypeName) {
  std::string yaml = Edit(kBase, "  - {name: T1, length: 12.0, rail: R1, sleepers: S1, foundation: F1}",
                          "  - {name: T1, length: 6.0, rail: R1, sleepers: S1, foundation: F1}\n"
                          "  - {name: T1, length: 6.0, rail: R1, sleepers: S1, foundation: F1}");
  ExpectOnlyError(yaml,
                  "test.yaml:6:12: error: track_types[1].name: duplicate track type name; "
                  "expected a name not used by track_types[0], got 'T1'");
}

TEST(TrackModelErrors, DuplicateLoadName) {
  ExpectOnlyError(std::string(kBase) + "  - {name: w, rail: right, s: 6.0, force: [0, 0, -1.0e5]}\n",
                  "test.yaml:37:12: error: static_loads[1].name: duplicate load name; expected a "
                  "name not used by static_loads[0], got 'w'");
}

TEST(TrackModelErrors, ModelFileUnreadable) {
  Diagnostics d;
  LoadTrackModel("/nonexistent/track.yaml", {}, &d);
  ASSERT_EQ(Errors(d).size(), 1u) << d.Format();
  EXPECT_EQ(Errors(d)[0],
            "/nonexistent/track.yaml: error: cannot read the model file; expected a readable "
            "YAML file, got '/nonexistent/track.yaml' (no such file)");
}

/* ======================================================================================== */
/* Warnings.                                                                                */

TEST(TrackModelWarnings, GlobalDampingMakesPadAndFoundationDampingUnused) {
  std::string yaml = Edit(kBase, "stiffness: {traction: 4783539, rotational: 478353900, torsional: 478353900}",
                          "stiffness: {traction: 4783539, rotational: 478353900, torsional: 478353900}\n"
                          "    damping: {traction: 1, rotational: 0, torsional: 0}");
  yaml += "damping: {mode: global, mass_coefficient: 0.1}\n";
  const Parsed p = Parse(yaml);
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  const std::vector<std::string> warnings = Warnings(p.diagnostics);
  ASSERT_EQ(warnings.size(), 2u) << p.diagnostics.Format();
  EXPECT_EQ(warnings[0],
            "test.yaml:21:5: warning: sleeper_types.S1.pad.damping: non-zero pad damping; "
            "damping.mode is global, so these values are unused");
  EXPECT_EQ(warnings[1],
            "test.yaml:33:3: warning: foundation_types.F1.damping: non-zero foundation damping; "
            "damping.mode is global, so these values are unused");
}

TEST(TrackModelWarnings, GlobalDampingMakesBeamRayleighUnused) {
  std::string yaml = Edit(kBase, "    G: 7.93e10", "    G: 7.93e10\n    rayleigh: {stiffness_coefficient: 0.6}");
  yaml = Edit(yaml, "damping: {traction: 8.5e7, rotational: 8.5e9, torsional: 8.5e9}",
              "damping: {traction: 0, rotational: 0, torsional: 0}");
  yaml += "damping: {mode: global}\n";
  const Parsed p = Parse(yaml);
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  const std::vector<std::string> warnings = Warnings(p.diagnostics);
  ASSERT_EQ(warnings.size(), 1u) << p.diagnostics.Format();
  EXPECT_EQ(warnings[0],
            "test.yaml:16:5: warning: rail_types.R1.rayleigh: non-zero per-element Rayleigh "
            "coefficients; damping.mode is global, so these values are unused");
}

TEST(TrackModelWarnings, PerElementModeMakesGlobalCoefficientsUnused) {
  const Parsed p = Parse(std::string(kBase) + "damping: {mode: per_element_type, stiffness_coefficient: 0.1}\n");
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  const std::vector<std::string> warnings = Warnings(p.diagnostics);
  ASSERT_EQ(warnings.size(), 1u) << p.diagnostics.Format();
  EXPECT_EQ(warnings[0],
            "test.yaml:37:1: warning: damping: damping.mode is per_element_type, so the global "
            "mass_coefficient and stiffness_coefficient are unused");
}

/* ======================================================================================== */
/* Errors in the rail geometry tables (CSV and inline).                                     */

/* A temporary folder holding the rail tables of one test. */
class TrackModelCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("ferro_io_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /* The table of a straight rail at y along +x, samples every `spacing` m from 0 to `length`. */
  static std::string StraightTable(double y, double length = 12.0, double spacing = 6.0) {
    std::string text = "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n";
    for (double s = 0.0; s <= length + 1e-9; s += spacing) {
      text += fmt_row(s, y);
    }
    return text;
  }
  static std::string fmt_row(double s, double y) {
    std::ostringstream o;
    o << s << "," << s << "," << y << ",0,1,0,0,0,1,0,0,0,1\n";
    return o.str();
  }

  void Write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  /* kBase with the geometry read from r.csv and l.csv in the folder. */
  static std::string Model() {
    return Edit(kBase, "  straight: {length: 12.0, rail_distance: 1.5}", "  rails: {right: r.csv, left: l.csv}");
  }

  std::string csv(const std::string& name) const { return (dir_ / name).lexically_normal().string(); }

  fs::path dir_;
};

TEST_F(TrackModelCsv, ValidTablesAreRead) {
  Write("r.csv", StraightTable(-0.75));
  Write("l.csv", "# comment line\n\n" + StraightTable(0.75));
  const Parsed p = Parse(Model(), {}, dir_.string());
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  ASSERT_EQ(p.spec.geometry.left.samples.size(), 3u);
  EXPECT_EQ(p.spec.geometry.left.samples[2].where.line, 6);
  EXPECT_EQ(p.spec.geometry.left.samples[2].where.file, csv("l.csv"));
}

TEST_F(TrackModelCsv, UnreadableFile) {
  Write("r.csv", StraightTable(-0.75));
  ExpectOnlyError(Model(),
                  "test.yaml:3:31: error: geometry.rails.left: cannot read the CSV file (no such "
                  "file); expected a readable CSV file, got '" +
                      csv("l.csv") + "'; hint: relative paths are resolved against the model file's folder",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, RaggedLine) {
  Write("r.csv", StraightTable(-0.75));
  Write("l.csv",
        "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,0.75,0,1,0,0,0,1,0,0,0,1\n"
        "12,12,0.75,0,1,0,0,0,1,0,0,1\n");
  ExpectOnlyError(Model(),
                  csv("l.csv") +
                      ":3:1: error: geometry.rails.left: wrong number of columns; "
                      "expected 13 (as in the header 's,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz'), got 12",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, NonNumericCell) {
  Write("r.csv", StraightTable(-0.75));
  Write("l.csv",
        "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,0.75,0,1,0,0,0,1,0,0,0,1\n"
        "12,12,0.75, x ,1,0,0,0,1,0,0,0,1\n");
  ExpectOnlyError(Model(),
                  csv("l.csv") +
                      ":3:13: error: geometry.rails.left: column 'Z': expected a finite "
                      "number, got 'x'",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, WrongHeader) {
  Write("r.csv", "s,x,y,z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,-0.75,0,1,0,0,0,1,0,0,0,1\n");
  Write("l.csv", StraightTable(0.75));
  ExpectOnlyError(Model(),
                  csv("r.csv") +
                      ":1:1: error: geometry.rails.right: unexpected CSV header; "
                      "expected 's,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz', got "
                      "'s,x,y,z,tx,ty,tz,nx,ny,nz,bx,by,bz'",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, TooFewSamples) {
  Write("r.csv", "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,-0.75,0,1,0,0,0,1,0,0,0,1\n");
  Write("l.csv", StraightTable(0.75));
  ExpectOnlyError(Model(), "test.yaml:3:18: error: geometry.rails.right: expected at least 2 samples, got 1", {},
                  dir_.string());
}

TEST_F(TrackModelCsv, NonIncreasingS) {
  Write("r.csv",
        "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,-0.75,0,1,0,0,0,1,0,0,0,1\n"
        "6,6,-0.75,0,1,0,0,0,1,0,0,0,1\n6,6,-0.75,0,1,0,0,0,1,0,0,0,1\n"
        "12,12,-0.75,0,1,0,0,0,1,0,0,0,1\n");
  Write("l.csv", StraightTable(0.75));
  ExpectOnlyError(Model(),
                  csv("r.csv") +
                      ":4: error: geometry.rails.right: s must increase from sample to "
                      "sample; expected s > 6 m (the previous sample), got s = 6",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, FirstSampleNotAtZero) {
  Write("r.csv",
        "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n1,0,-0.75,0,1,0,0,0,1,0,0,0,1\n"
        "12,12,-0.75,0,1,0,0,0,1,0,0,0,1\n");
  Write("l.csv", StraightTable(0.75));
  ExpectOnlyError(Model(),
                  csv("r.csv") +
                      ":2: error: geometry.rails.right: the first sample must be at the "
                      "start of the track; expected s = 0 m, got s = 1",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, TangentNotUnit) {
  Write("r.csv", StraightTable(-0.75));
  Write("l.csv",
        "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,0.75,0,1.00001,0,0,0,1,0,0,0,1\n"
        "12,12,0.75,0,1,0,0,0,1,0,0,0,1\n");
  ExpectOnlyError(Model(),
                  csv("l.csv") +
                      ":2: error: geometry.rails.left: t is not a unit vector; expected "
                      "|t| = 1 within 1e-06, got |t| = 1.00001",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, UnitWithinToleranceIsAccepted) {
  Write("r.csv", StraightTable(-0.75));
  Write("l.csv",
        "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,0.75,0,1.0000005,0,0,0,1,0,0,0,1\n"
        "12,12,0.75,0,1,0,0,0,1,0,0,0,1\n");
  const Parsed p = Parse(Model(), {}, dir_.string());
  EXPECT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
}

TEST_F(TrackModelCsv, NormalAndBinormalNotOrthogonal) {
  Write("r.csv", StraightTable(-0.75));
  // n tilted by 0.01 rad towards b: unit, orthogonal to t, but n·b = sin(0.01).
  Write("l.csv",
        "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,0.75,0,1,0,0,0,1,0,0,0,1\n"
        "12,12,0.75,0,1,0,0,0,0.9999500004166653,0.009999833334166664,0,0,1\n");
  ExpectOnlyError(Model(),
                  csv("l.csv") +
                      ":3: error: geometry.rails.left: n and b are not orthogonal; "
                      "expected n·b = 0 within 1e-06, got 0.009999833334166664",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, LeftHandedFrame) {
  Write("r.csv",
        "s,X,Y,Z,tx,ty,tz,nx,ny,nz,bx,by,bz\n0,0,-0.75,0,1,0,0,0,-1,0,0,0,1\n"
        "12,12,-0.75,0,1,0,0,0,1,0,0,0,1\n");
  Write("l.csv", StraightTable(0.75));
  ExpectOnlyError(Model(),
                  csv("r.csv") +
                      ":2: error: geometry.rails.right: the frame (t, n, b) is "
                      "left-handed; expected b = t × n, got b = −(t × n); hint: n "
                      "points to the left of the direction of travel, b up",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, RailsEndAtDifferentS) {
  Write("r.csv", StraightTable(-0.75));
  Write("l.csv", StraightTable(0.75, 18.0));
  const Parsed p = Parse(Model(), {}, dir_.string());
  const std::vector<std::string> errors = Errors(p.diagnostics);
  ASSERT_EQ(errors.size(), 1u) << p.diagnostics.Format();
  EXPECT_EQ(errors[0], csv("l.csv") +
                           ":5: error: geometry.rails.left: the rails end at different s; "
                           "expected the right rail's last s = 12 m (within 1e-06 m), got s = 18");
}

TEST_F(TrackModelCsv, TrackTypesMustCoverTheTables) {
  Write("r.csv", StraightTable(-0.75, 18.0));
  Write("l.csv", StraightTable(0.75, 18.0));
  ExpectOnlyError(Model(),
                  "test.yaml:4:1: error: track_types: the track types do not cover the geometry; "
                  "expected lengths adding up to the geometry's length 18 m (within 1e-06 m), got "
                  "12 m; hint: change a track type's length or the geometry",
                  {}, dir_.string());
}

TEST_F(TrackModelCsv, GeometryFromTheTestDataFolder) {
  // Shipped fixture (tests/data/io/README.md): the same two rails, resolved against base_dir.
  const Parsed p = Parse(
      Edit(Model(), "{right: r.csv, left: l.csv}", "{right: straight_12m_right.csv, left: straight_12m_left.csv}"), {},
      std::string(FERRO_TEST_DATA_DIR) + "/io");
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  EXPECT_EQ(p.spec.geometry.right.samples.size(), 3u);
  EXPECT_EQ(p.spec.geometry.left.samples[1].p_W, Vec3(6.0, 0.75, 0.0));
}

TEST(TrackModelErrors, InlineRowWithTooFewNumbers) {
  const std::string rails =
      "  rails:\n"
      "    right: [[0, 0, -0.75, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [12, 12, -0.75, 0, 1, 0, 0]]\n"
      "    left: [[0, 0, 0.75, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [12, 12, 0.75, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]]";
  ExpectOnlyError(Edit(kBase, "  straight: {length: 12.0, rail_distance: 1.5}", rails),
                  "test.yaml:4:58: error: geometry.rails.right[1]: expected a row of 13 numbers [s, "
                  "X, Y, Z, tx, ty, tz, nx, ny, nz, bx, by, bz], got a sequence of 7 items");
}

TEST(TrackModelErrors, RailNeitherFileNorRows) {
  ExpectOnlyError(
      Edit(kBase, "  straight: {length: 12.0, rail_distance: 1.5}",
           "  rails: {right: {file: r.csv}, left: " + std::string(FERRO_TEST_DATA_DIR) + "/io/straight_12m_left.csv}"),
      "test.yaml:3:18: error: geometry.rails.right: expected a CSV file name or a list "
      "of rows [s, X, Y, Z, tx, ty, tz, nx, ny, nz, bx, by, bz], got a map");
}

/* ======================================================================================== */
/* The straight generator (track/track_spec.h).                                             */

TEST(MakeStraightTrackGeometry, SamplesEverySpacingAndAtTheEnd) {
  const track::TrackGeometrySpec g = track::MakeStraightTrackGeometry(25.0, 1.5, 0.2, 10.0);
  ASSERT_EQ(g.right.samples.size(), 4u);
  EXPECT_EQ(g.right.samples[2].s, 20.0);
  EXPECT_EQ(g.right.samples[3].s, 25.0);  // the last interval is shorter
  EXPECT_EQ(g.right.samples[3].p_W, Vec3(25.0, -0.75, 0.2));
  EXPECT_EQ(g.left.samples[3].p_W, Vec3(25.0, 0.75, 0.2));
  EXPECT_EQ(g.left.samples[1].t_W, Vec3::UnitX());
  EXPECT_EQ(g.left.samples[1].n_W, Vec3::UnitY());
  EXPECT_EQ(g.left.samples[1].b_W, Vec3::UnitZ());
  EXPECT_EQ(track::MakeStraightTrackGeometry(500.0, 1.5, 0.0, 10.0).right.samples.size(), 51u);
  EXPECT_EQ(track::MakeStraightTrackGeometry(5.0, 1.5).right.samples.size(), 2u);
}

TEST(MakeStraightTrackGeometry, RejectsBadArguments) {
  EXPECT_THROW(track::MakeStraightTrackGeometry(0.0, 1.5), Error);
  EXPECT_THROW(track::MakeStraightTrackGeometry(10.0, -1.5), Error);
  EXPECT_THROW(track::MakeStraightTrackGeometry(10.0, 1.5, 0.0, -1.0), Error);
  EXPECT_THROW(track::MakeStraightTrackGeometry(10.0, 1.5, 0.0, 1e-9), Error);
}

}  // namespace
}  // namespace ferro::io
