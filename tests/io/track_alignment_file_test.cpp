/// @file Tests of `geometry: {alignment: ...}` and `irregularities:` in the track model file
/// (docs/model-format.md, docs/geometry.md): a valid alignment builds the same tables as the C++ generator; the resolved echo
/// round-trips; --set reaches alignment keys; every bad input is reported with file:line:col, the
/// key, what was expected and what was found; `ferro check` exits with code 2 on it.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/run_ferro.h"
#include "io/track_model_file.h"
#include "small_track_model.h"
#include "track/alignment.h"
#include "track/irregularities.h"
#include "track/track_model.h"

namespace ferro::io {
namespace {

namespace fs = std::filesystem;

/* The small model of small_track_model.h with its straight geometry (line 3) replaced by a
   12 m alignment. Line numbers (used below): 3 alignment, 7 straight, 8 transition, 9 arc,
   11 cant ramp, 12 constant cant. Keep every line where it is (edits replace text in a line). */
std::string Base() {
  std::string small = testing::kSmallTrackModel;
  const std::string rest = small.substr(small.find("track_types:"));
  return "name: base\n"
         "geometry:\n"
         "  alignment:\n"
         "    rail_distance: 1.5\n"
         "    sample_spacing: 1.0\n"
         "    horizontal:\n"
         "      - {type: straight, length: 2}\n"
         "      - {type: transition, length: 4, shape: clothoid}\n"
         "      - {type: arc, length: 6, radius: 500}\n"
         "    cant:\n"
         "      - {from: 2, to: 6, start_mm: 0, end_mm: 8}\n"
         "      - {from: 6, to: 12, cant_mm: 8}\n" +
         rest;
}

using testing::Edit;
using testing::Errors;

struct Parsed {
  track::TrackSpec spec;
  Diagnostics diagnostics;
};

Parsed Parse(const std::string& yaml, const std::vector<schema::Override>& overrides = {}) {
  Parsed p;
  p.spec = ParseTrackModel(yaml, "test.yaml", ".", overrides, &p.diagnostics);
  return p;
}

TEST(TrackAlignmentFile, ValidAlignmentBuildsTheGeneratorsTablesAndATrack) {
  const Parsed p = Parse(Base());
  ASSERT_TRUE(Errors(p.diagnostics).empty()) << p.diagnostics.Format();
  ASSERT_TRUE(p.spec.geometry.from_alignment);
  const track::AlignmentSpec& a = p.spec.geometry.alignment;
  ASSERT_EQ(a.horizontal.size(), 3u);
  EXPECT_EQ(a.horizontal[2].radius, 500.0);
  ASSERT_EQ(a.cant.size(), 2u);
  EXPECT_DOUBLE_EQ(a.cant[0].end_value, 0.008);  // mm → m
  // The same tables as the C++ generator on the same spec, bit for bit.
  track::TrackGeometrySpec g;
  Diagnostics d;
  ASSERT_TRUE(track::MakeAlignmentTrackGeometry(a, &g, &d));
  ASSERT_EQ(g.right.samples.size(), p.spec.geometry.right.samples.size());
  for (size_t k = 0; k < g.right.samples.size(); ++k) {
    EXPECT_EQ(g.right.samples[k].p_W, p.spec.geometry.right.samples[k].p_W);
    EXPECT_EQ(g.left.samples[k].b_W, p.spec.geometry.left.samples[k].b_W);
  }
  // Element ends are samples: 0..12 every metre (ends at 2 and 6 coincide with the grid).
  EXPECT_EQ(g.right.samples.size(), 13u);
  // At the end the right rail is 8 mm above the left one (about the low rail).
  EXPECT_NEAR(g.right.samples.back().p_W.z() - g.left.samples.back().p_W.z(), 0.008, 1e-15);
  Diagnostics build;
  EXPECT_TRUE(track::TrackModel::Build(p.spec, &build).has_value()) << build.Format();
}

TEST(TrackAlignmentFile, ResolvedEchoRoundTripsAndSetReachesAlignmentKeys) {
  const Parsed p = Parse(Base());
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  const std::string text = FormatResolvedTrackModel(p.spec);
  EXPECT_NE(text.find("  alignment:\n"), std::string::npos) << text;
  EXPECT_NE(text.find("      - type: arc\n        length: 6\n        radius: 500\n"), std::string::npos) << text;
  EXPECT_NE(
      text.find("      - from: 2\n        to: 6\n        start_mm: 0\n        end_mm: 8\n        shape: linear\n"),
      std::string::npos)
      << text;
  const Parsed again = Parse(text);
  ASSERT_FALSE(again.diagnostics.has_errors()) << again.diagnostics.Format();
  EXPECT_EQ(FormatResolvedTrackModel(again.spec), text);
  ASSERT_EQ(again.spec.geometry.right.samples.size(), p.spec.geometry.right.samples.size());
  for (size_t k = 0; k < p.spec.geometry.right.samples.size(); ++k)
    EXPECT_EQ(again.spec.geometry.right.samples[k].p_W, p.spec.geometry.right.samples[k].p_W);
  // --set on an alignment key.
  const Parsed set = Parse(Base(), {{"geometry.alignment.horizontal[2].radius", "-800"}});
  ASSERT_FALSE(set.diagnostics.has_errors()) << set.diagnostics.Format();
  EXPECT_EQ(set.spec.geometry.alignment.horizontal[2].radius, -800.0);
  EXPECT_LT(set.spec.geometry.right.samples.back().p_W.y(), p.spec.geometry.right.samples.back().p_W.y());
  const Parsed bad = Parse(Base(), {{"geometry.alignment.horizontal[2].radious", "800"}});
  ASSERT_TRUE(bad.diagnostics.has_errors());
  EXPECT_NE(bad.diagnostics.Format().find("radious"), std::string::npos) << bad.diagnostics.Format();
}

struct BadCase {
  const char* what;
  const char* from;
  const char* to;
  const char* expect;  // a substring of one error line (file:line:col: error: key: message)
};

/* Each case's edit of `with` gives an error containing its expected text. */
template <size_t N>
void ExpectEachEditReported(const std::string& with, const BadCase (&cases)[N]) {
  for (const BadCase& c : cases) {
    const Parsed bad = Parse(Edit(with, c.from, c.to));
    bool found = false;
    for (const std::string& e : Errors(bad.diagnostics)) found = found || e.find(c.expect) != std::string::npos;
    EXPECT_TRUE(found) << c.what << ": expected an error containing\n  " << c.expect << "\ngot\n"
                       << bad.diagnostics.Format();
  }
}

TEST(TrackAlignmentFile, BadAlignmentsAreReportedWithLineKeyExpectedAndGot) {
  const BadCase cases[] = {
      {"station gap", "{type: arc, length: 6, radius: 500}", "{type: arc, length: 6, radius: 500, station: 6.5}",
       "test.yaml:9:9: error: geometry.alignment.horizontal[2].station: the element does not start where the "
       "previous one ends: a gap of 0.5 m; expected station = 6 m (the sum of the lengths before it), got 6.5"},
      {"station overlap", "{type: transition, length: 4, shape: clothoid}",
       "{type: transition, length: 4, shape: clothoid, station: 1.5}",
       "test.yaml:8:9: error: geometry.alignment.horizontal[1].station: the element does not start where the "
       "previous one ends: an overlap of 0.5 m"},
      {"zero radius", "radius: 500}", "radius: 0}",
       "test.yaml:9:40: error: geometry.alignment.horizontal[2].radius: expected a radius != 0 in m"},
      {"negative length", "{type: straight, length: 2}", "{type: straight, length: -2}",
       "test.yaml:7:34: error: geometry.alignment.horizontal[0].length: expected a length in m > 0, got '-2'"},
      {"unknown element type", "{type: straight, length: 2}", "{type: spiral, length: 2}",
       "test.yaml:7:16: error: geometry.alignment.horizontal[0].type: expected one of"},
      {"unknown shape", "shape: clothoid}", "shape: clothoidal}",
       "geometry.alignment.horizontal[1].shape: expected one of {linear, clothoid, bloss, cosine, sinusoidal}, got "
       "'clothoidal'; hint: did you mean 'clothoid'?"},
      {"curvature jump at a transition", "shape: clothoid}", "shape: clothoid, end_radius: 400}",
       "test.yaml:8:9: error: geometry.alignment.horizontal[1].end_radius: the transition does not join the next "
       "element continuously (a curvature jump where a transition is required); expected curvature 0.002 1/m "
       "(radius 500 m), got 0.0025 1/m (radius 400 m)"},
      {"cant beyond 200 mm", "{from: 6, to: 12, cant_mm: 8}",
       "{from: 6, to: 12, cant_mm: 8}\n      - {from: 12, to: 12.5, cant_mm: 1}",
       "test.yaml:13:9: error: geometry.alignment.cant[2]: the range is off the alignment"},
      {"cant too large", "start_mm: 0, end_mm: 8}\n      - {from: 6, to: 12, cant_mm: 8}",
       "start_mm: 0, end_mm: 8}\n      - {from: 6, to: 12, start_mm: 8, end_mm: 210}",
       "test.yaml:12:9: error: geometry.alignment.cant[1]: cant beyond the physical limit; expected |cant| <= 200 mm "
       "(EN 13803 absolute limit; 180 mm on lines with passenger traffic), got 210 mm"},
      {"cant ramp too steep", "end_mm: 8}\n      - {from: 6, to: 12, cant_mm: 8}",
       "end_mm: 12}\n      - {from: 6, to: 12, cant_mm: 12}",
       "test.yaml:11:9: error: geometry.alignment.cant[0]: the cant ramp is too steep: its steepest gradient (linear "
       "ramp) is 3 mm/m; expected <= 2.5 mm/m (EN 13803); hint: lengthen the ramp to at least 4.8 m"},
      {"cant jump", "cant_mm: 8}", "cant_mm: 9}",
       "test.yaml:12:9: error: geometry.alignment.cant[1]: the cant jumps from 8 mm to 9 mm at station 6 m"},
      {"cant ranges overlap", "{from: 6, to: 12, cant_mm: 8}", "{from: 5, to: 12, cant_mm: 8}",
       "test.yaml:12:9: error: geometry.alignment.cant[1].from: the range overlaps the previous one by 1 m"},
      {"constant and ramp keys together", "{from: 6, to: 12, cant_mm: 8}", "{from: 6, to: 12, cant_mm: 8, end_mm: 8}",
       "test.yaml:12:9: error: geometry.alignment.cant[1]: expected either 'cant_mm' (a constant value) or "
       "'start_mm' and 'end_mm' (a ramp), got both"},
      {"straight and alignment", "  alignment:\n", "  straight: {length: 12, rail_distance: 1.5}\n  alignment:\n",
       "geometry: expected exactly one of 'straight' (a generated straight track), 'alignment' (design data) or "
       "'rails' (tables per rail), got several"},
      {"vertical curve without grades", "    cant:\n", "    vertical: [{type: curve, length: 12}]\n    cant:\n",
       "geometry.alignment.vertical[0]: a vertical curve joins two grades"},
  };
  for (const BadCase& c : cases) {
    const Parsed p = Parse(Edit(Base(), c.from, c.to));
    const std::vector<std::string> errors = Errors(p.diagnostics);
    bool found = false;
    for (const std::string& e : errors) found = found || e.find(c.expect) != std::string::npos;
    EXPECT_TRUE(found) << c.what << ": expected an error containing\n  " << c.expect << "\ngot\n"
                       << p.diagnostics.Format();
  }
}

TEST(TrackAlignmentFile, IrregularitiesSectionIsParsedEchoedAndChecked) {
  const std::string with = Base() +
                           "irregularities:\n"
                           "  taper_length: 2\n"
                           "  synthetic:\n"
                           "    - {spectrum: fra, fra_class: 5, components: [vertical_profile, cross_level], "
                           "wavelength_min: 1, wavelength_max: 10, seed: 3, sample_spacing: 0.25, scale: 1}\n";
  const Parsed p = Parse(with);
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  const track::IrregularitySetSpec& irr = p.spec.irregularities;
  ASSERT_TRUE(irr.present);
  ASSERT_EQ(irr.synthetic.size(), 1u);
  EXPECT_EQ(irr.synthetic[0].fra_class, 5);
  EXPECT_EQ(irr.synthetic[0].seed, 3u);
  ASSERT_EQ(irr.synthetic[0].components.size(), 2u);
  EXPECT_EQ(irr.synthetic[0].components[1], track::IrregularityComponent::kCrossLevel);
  EXPECT_EQ(irr.taper_length, 2.0);
  const std::string text = FormatResolvedTrackModel(p.spec);
  EXPECT_NE(text.find("irregularities:\n  taper_length: 2\n  synthetic:\n    - spectrum: fra\n      fra_class: 5\n"
                      "      components: [vertical_profile, cross_level]\n      wavelength_min: 1\n"
                      "      wavelength_max: 10\n      seed: 3\n      sample_spacing: 0.25\n      scale: 1\n"),
            std::string::npos)
      << text;
  const Parsed again = Parse(text);
  ASSERT_FALSE(again.diagnostics.has_errors()) << again.diagnostics.Format();
  EXPECT_EQ(FormatResolvedTrackModel(again.spec), text);
  // The irregularities reach the mesh.
  Diagnostics d;
  const auto model = track::TrackModel::Build(p.spec, &d);
  ASSERT_TRUE(model.has_value()) << d.Format();
  track::TrackSpec smooth = p.spec;
  smooth.irregularities = {};
  const auto plain = track::TrackModel::Build(smooth, &d);
  ASSERT_TRUE(plain.has_value());
  const size_t mid = model->rail_nodes(track::RailSide::kLeft).size() / 2;
  const size_t node = static_cast<size_t>(model->rail_nodes(track::RailSide::kLeft)[mid].value);
  EXPECT_GT((model->mesh().node_p_W[node] - plain->mesh().node_p_W[node]).norm(), 1e-6);

  const BadCase cases[] = {
      {"unknown spectrum", "spectrum: fra, fra_class: 5", "spectrum: ffra",
       "test.yaml:49:18: error: irregularities.synthetic[0].spectrum: expected one of {fra, db_low, db_high}, got "
       "'ffra'; hint: did you mean 'fra'?"},
      {"FRA class 7", "fra_class: 5", "fra_class: 7",
       "irregularities.synthetic[0].fra_class: expected an integer within [1, 6], got '7'"},
      {"class with a DB spectrum", "spectrum: fra,", "spectrum: db_low,",
       "irregularities.synthetic[0].fra_class: 'fra_class' is not a key of a db_low record; it applies to {fra}"},
      {"samples too coarse", "sample_spacing: 0.25", "sample_spacing: 0.5",
       "irregularities.synthetic[0].sample_spacing: the samples must resolve the shortest wavelength; expected "
       "sample_spacing <= wavelength_min / 4 = 0.25 m, got 0.5"},
      {"empty band", "wavelength_max: 10", "wavelength_max: 0.5",
       "irregularities.synthetic[0].wavelength_max: expected wavelength_max > wavelength_min = 1 m, got 0.5"},
      {"unknown component", "cross_level]", "crosslevel]",
       "irregularities.synthetic[0].components[1]: expected one of {vertical_profile, alignment, cross_level, gauge}"},
      {"taper longer than half the track", "taper_length: 2", "taper_length: 7",
       "test.yaml:47:17: error: irregularities.taper_length: expected a taper length ≤ half the track length (6 m), "
       "got 7 m"},
      {"missing measured file", "  synthetic:\n",
       "  measured: [{component: gauge, file: no_such_file.txt}]\n  synthetic:\n",
       "test.yaml:48:39: error: irregularities.measured[0].file: expected an existing file, got 'no_such_file.txt'"},
  };
  ExpectEachEditReported(with, cases);
}

// sigma_D1_mm sets the scale so that the spectral σ of the vertical profile in D1 (3–25 m ∩ the
// spec's band) is the target; it is echoed as given, and it excludes scale (file:line:col, key).
TEST(TrackAlignmentFile, SigmaD1SetsTheScaleAndExcludesScale) {
  const std::string item =
      "    - {spectrum: fra, fra_class: 4, components: [vertical_profile, alignment], "
      "wavelength_min: 1, wavelength_max: 60, seed: 3, sample_spacing: 0.25, sigma_D1_mm: 1.5}\n";
  const std::string with = Base() + "irregularities:\n  taper_length: 2\n  synthetic:\n" + item;
  const Parsed p = Parse(with);
  ASSERT_FALSE(p.diagnostics.has_errors()) << p.diagnostics.Format();
  const track::SyntheticIrregularitySpec& s = p.spec.irregularities.synthetic.at(0);
  EXPECT_DOUBLE_EQ(s.sigma_d1, 1.5e-3);
  EXPECT_NEAR(track::IrregularityBandSigma(s, track::IrregularityComponent::kVerticalProfile, 3.0, 25.0), 1.5e-3,
              1e-12);
  EXPECT_LT(s.scale, 0.5);  // FRA 4 has 5.7 mm in D1
  const std::string text = FormatResolvedTrackModel(p.spec);
  EXPECT_NE(text.find("      sample_spacing: 0.25\n      sigma_D1_mm: 1.5\n"), std::string::npos) << text;
  const Parsed again = Parse(text);
  ASSERT_FALSE(again.diagnostics.has_errors()) << again.diagnostics.Format();
  EXPECT_EQ(again.spec.irregularities.synthetic.at(0).scale, s.scale);

  const size_t col = item.find("sigma_D1_mm: ") + 14;  // 1-based column of the value
  const std::string both = "test.yaml:49:" + std::to_string(col) +
                           ": error: irregularities.synthetic[0].sigma_D1_mm: sigma_D1_mm sets the scale; expected "
                           "either scale or sigma_D1_mm, got both";
  const BadCase cases[] = {
      {"both scale and sigma_D1_mm", "sigma_D1_mm: 1.5}", "sigma_D1_mm: 1.5, scale: 2}", both.c_str()},
      {"no wavelength in D1", "wavelength_min: 1, wavelength_max: 60", "wavelength_min: 30, wavelength_max: 60",
       "irregularities.synthetic[0].sigma_D1_mm: the band has no wavelength in D1; expected wavelength_min < 25 m "
       "and wavelength_max > 3 m, got [30, 60] m"},
      {"negative target", "sigma_D1_mm: 1.5", "sigma_D1_mm: -1", "irregularities.synthetic[0].sigma_D1_mm: expected"},
  };
  ExpectEachEditReported(with, cases);
}

TEST(TrackAlignmentFile, FerroCheckExitsWithCode2OnABadAlignmentAndAcceptsTheExample) {
  if (!fs::exists(test::Ferro())) GTEST_SKIP() << "the ferro program is not built (ninja ferro)";
  const fs::path dir = fs::path(FERRO_BINARY_DIR) / "track_alignment_file_test";
  fs::create_directories(dir);
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << Edit(Base(), "cant_mm: 8}", "cant_mm: 9}");
  const test::RunResult r = test::RunFerro("check " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:12:9: error: geometry.alignment.cant[1]: the cant jumps"), std::string::npos)
      << r.output;
  const test::RunResult ok =
      test::RunFerro("check " + std::string(FERRO_SOURCE_DIR) + "/examples/track-curve/track.yaml");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

}  // namespace
}  // namespace ferro::io
