// The declared-schema archives (schema/schema.h) on a small spec of their own: what the reader
// accepts and reports, the exact unit conversions, the echo reading back as the same spec, the
// generated key reference, and `--set` overrides handed on to subsystem files.

#include "schema/schema.h"

#include <array>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "schema/override.h"

namespace ferro::schema {
namespace {

enum class Method { kAdams, kBdf };

struct Inner {
  double stiffness{2.0e6};
  bool enabled{true};
};

struct Toy {
  std::string name{};
  double speed{25.0};  // m/s, written in km/h
  double offset{0.0};  // m, written in mm
  int steps{10};
  Method method{Method::kAdams};
  std::vector<std::string> tags{"a"};
  std::vector<double> loads{};
  Inner inner{};
  std::vector<std::pair<std::string, Inner>> parts{};
  std::string subsystem_file{};
  std::vector<Override> subsystem_overrides{};
};

void DeclareToy(Archive* a, Toy* t) {
  a->Text({.key = "name", .value = &t->name, .required = true, .doc = "the name"});
  a->Number({.key = "speed_kmh",
             .value = &t->speed,
             .noun = "a speed",
             .unit = kKmPerHour,
             .range = AboveUpTo(0.0, 600.0),
             .doc = "running speed"});
  a->Number({.key = "offset_mm",
             .value = &t->offset,
             .noun = "an offset",
             .unit = kMillimetre,
             .range = Within(-100.0, 100.0),
             .doc = "lateral offset"});
  a->Integer({.key = "steps", .value = &t->steps, .min = 1, .max = 100, .doc = "steps"});
  Choice<Method>(a, "method", &t->method, {{"adams", Method::kAdams}, {"bdf", Method::kBdf}}, "the method");
  ListField tags = ListOf(
      "tags", &t->tags, [](Archive* i, std::string* s) { i->Text({.key = "", .value = s}); }, "tags");
  tags.scalar_is_one_item = true;
  tags.item_noun = "tag";
  a->List(tags);
  a->List(ListOf(
      "loads", &t->loads,
      [](Archive* i, double* x) {
        i->Number({.key = "", .value = x, .noun = "a load", .unit = SiUnit("N"), .range = Above(0.0)});
      },
      "loads"));
  a->Map({.key = "inner",
          .declare =
              [t](Archive* m) {
                m->Number({.key = "stiffness",
                           .value = &t->inner.stiffness,
                           .noun = "a stiffness",
                           .unit = SiUnit("N/m"),
                           .range = Above(0.0),
                           .doc = "k"});
              },
          .doc = "an optional part",
          .present = &t->inner.enabled,
          .absent_word = "none"});
  a->NamedMaps(NamedMapsOf(
      "parts", &t->parts,
      [](Archive* m, Inner* in) {
        m->Number({.key = "stiffness",
                   .value = &in->stiffness,
                   .noun = "a stiffness",
                   .unit = SiUnit("N/m"),
                   .range = Above(0.0)});
        m->Bool({.key = "enabled", .value = &in->enabled});
      },
      "named parts"));
  a->Text({.key = "part",
           .value = &t->subsystem_file,
           .doc = "a subsystem",
           .subsystem_overrides = &t->subsystem_overrides,
           .echo_when_empty = false});
  a->Check("steps",
           [t] { return t->steps == 13 ? std::string("expected a lucky number of steps, got 13") : std::string(); });
}

struct Read {
  Toy toy;
  Diagnostics d;
  SourceMap sources;
};

Read ReadToy(const std::string& yaml, const std::vector<Override>& overrides = {}) {
  Read r;
  ParseAndReadSchema(
      yaml, "toy.yaml", overrides, [&](Archive* a) { DeclareToy(a, &r.toy); }, &r.d, &r.sources);
  return r;
}

TEST(Schema, ReadsEveryKindAndConvertsUnitsExactlyAsWritten) {
  const Read r = ReadToy(
      "name: t\nspeed_kmh: 140\noffset_mm: 91.05\nsteps: 7\nmethod: bdf\ntags: [x, y]\n"
      "loads: [1, 2.5]\ninner: {stiffness: 3e6}\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  EXPECT_EQ(r.toy.speed, 140.0 / 3.6);    // bit-exact: divided by 3.6 (140 · (1/3.6) differs)
  EXPECT_EQ(r.toy.offset, 1e-3 * 91.05);  // bit-exact (91.05 / 1e3 differs)
  EXPECT_EQ(r.toy.steps, 7);
  EXPECT_EQ(r.toy.method, Method::kBdf);
  EXPECT_EQ(r.toy.tags, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(r.toy.loads, (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(r.toy.inner.stiffness, 3e6);
  EXPECT_TRUE(r.toy.inner.enabled);
}

TEST(Schema, DefaultsStayWhenKeysAreAbsentAndAWordCanStandForAnAbsentMap) {
  const Read r = ReadToy("name: t\ntags: one\ninner: none\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  EXPECT_EQ(r.toy.speed, 25.0);
  EXPECT_EQ(r.toy.steps, 10);
  EXPECT_EQ(r.toy.tags, (std::vector<std::string>{"one"}));  // a scalar is a list of one
  EXPECT_FALSE(r.toy.inner.enabled);
}

TEST(Schema, EveryProblemIsReportedWithLineKeyExpectedAndGot) {
  const Read r = ReadToy("speed_kmh: 700\noffset_mm: 91.05x\nsteps: 2.5\nmethod: bfd\nstepz: 3\ninner: [1]\n");
  const std::string all = r.d.Format();
  EXPECT_EQ(r.d.error_count(), 7) << all;
  EXPECT_NE(all.find("toy.yaml:1:12: error: speed_kmh: expected a speed in km/h within (0, 600], got '700'"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("toy.yaml:2:12: error: offset_mm: expected an offset in mm within [-100, 100], got '91.05x'"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("steps: expected an integer within [1, 100], got '2.5'"), std::string::npos) << all;
  EXPECT_NE(all.find("method: expected one of {adams, bdf}, got 'bfd'; hint: did you mean 'bdf'?"), std::string::npos)
      << all;
  EXPECT_NE(all.find("toy.yaml:5:1: error: unknown key 'stepz' (did you mean 'steps'?)"), std::string::npos) << all;
  EXPECT_NE(all.find("inner: expected a map with keys {stiffness} or 'none', got"), std::string::npos) << all;
  EXPECT_NE(all.find("missing required key 'name'"), std::string::npos) << all;
}

TEST(Schema, CrossKeyChecksRunOnlyOnGivenKeys) {
  EXPECT_NE(ReadToy("name: t\nsteps: 13\n").d.Format().find("toy.yaml:2:8: error: steps: expected a lucky number"),
            std::string::npos);
  EXPECT_FALSE(ReadToy("name: t\nsteps: 12\n").d.has_errors());
}

TEST(Schema, EchoReadsBackAsTheSameSpec) {
  const Read first = ReadToy(
      "name: 'a: b'\nspeed_kmh: 123.4\noffset_mm: -0.3\nmethod: bdf\ntags: [x]\nloads: [5]\n"
      "inner: none\n");
  ASSERT_FALSE(first.d.has_errors()) << first.d.Format();
  Toy copy = first.toy;
  const std::string echo = EchoSchema([&](Archive* a) { DeclareToy(a, &copy); });
  EXPECT_NE(echo.find("speed_kmh: 123.4\n"), std::string::npos) << echo;
  EXPECT_NE(echo.find("inner: none\n"), std::string::npos) << echo;
  const Read second = ReadToy(echo);
  ASSERT_FALSE(second.d.has_errors()) << second.d.Format() << "\n" << echo;
  EXPECT_EQ(second.toy.name, "a: b");
  EXPECT_EQ(second.toy.speed, first.toy.speed);
  EXPECT_EQ(second.toy.offset, first.toy.offset);
  EXPECT_EQ(second.toy.method, first.toy.method);
  EXPECT_EQ(second.toy.loads, first.toy.loads);
  EXPECT_FALSE(second.toy.inner.enabled);
}

TEST(Schema, OverridesApplyAndThoseIntoASubsystemAreHandedOn) {
  const Read r =
      ReadToy("name: t\npart: p.yaml\n", {{"speed_kmh", "36"}, {"part.bodies[0].mass", "5"}, {"part", "q.yaml"}});
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  EXPECT_EQ(r.toy.speed, 10.0);
  EXPECT_EQ(r.toy.subsystem_file, "q.yaml");
  ASSERT_EQ(r.toy.subsystem_overrides.size(), 1u);
  EXPECT_EQ(r.toy.subsystem_overrides[0].key_path, "bodies[0].mass");
  EXPECT_EQ(r.toy.subsystem_overrides[0].value, "5");
  const Read bad = ReadToy("name: t\n", {{"speed_kmh", "0"}});
  EXPECT_NE(bad.d.Format().find("<--set>"), std::string::npos) << bad.d.Format();
}

TEST(Schema, NamedMapsKeepTheirOrderAndEchoBack) {
  Read r = ReadToy("name: t\nparts:\n  B: {stiffness: 1}\n  A: {enabled: false}\n", {{"parts.B.stiffness", "7"}});
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  ASSERT_EQ(r.toy.parts.size(), 2u);
  EXPECT_EQ(r.toy.parts[0].first, "B");
  EXPECT_EQ(r.toy.parts[0].second.stiffness, 7.0);
  EXPECT_FALSE(r.toy.parts[1].second.enabled);
  EXPECT_EQ(r.toy.parts[1].second.stiffness, 2.0e6);
  const std::string echo = EchoSchema([&](Archive* a) { DeclareToy(a, &r.toy); });
  EXPECT_NE(echo.find("parts:\n  B:\n    stiffness: 7\n    enabled: true\n  A:\n"), std::string::npos) << echo;
  const std::string typo = ReadToy("name: t\nparts: {B: {stifness: 1}}\n").d.Format();
  EXPECT_NE(typo.find("toy.yaml:2:13: error: parts.B: unknown key 'stifness' (did you mean 'stiffness'?)"),
            std::string::npos)
      << typo;
}

TEST(Schema, SourcesLocateKeysAndFallBackToTheirParent) {
  const Read r = ReadToy("name: t\ninner:\n  stiffness: 5\nloads: [1, 2]\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  EXPECT_EQ(r.sources.Where("inner.stiffness").line, 3);
  EXPECT_EQ(r.sources.Where("loads[1]").column, 12);
  EXPECT_EQ(r.sources.Where("inner.not_a_key").line, 2);
  EXPECT_EQ(r.sources.Where("absent", {"f", 9, 1}).line, 9);
}

TEST(Schema, KeyReferenceListsEveryKeyWithTypeDefaultAndRange) {
  Toy toy;
  const std::string doc = DocumentSchema("Toy file", [&](Archive* a) { DeclareToy(a, &toy); });
  EXPECT_NE(doc.find("| `speed_kmh` | number, km/h, (0, 600] | 90 | running speed |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| `name` | text | required | the name |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| `method` | one of `adams`, `bdf` | `adams` | the method |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| `stiffness` | number, N/m, > 0 | 2000000 | k |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| `tags` | list of tag (text) | `[a]` | tags |"), std::string::npos) << doc;
}

/* A second toy for the number lists, optional keys, keys by type and flow-style maps. */
enum class Shape { kCircle, kBox, kDot };

struct Part {
  Shape shape{Shape::kCircle};
  double radius{1.0};                   // circle
  std::array<double, 3> size{1, 1, 1};  // box: [x, y, z] or {x, y, z}
  std::optional<double> fillet{};       // box
};

struct Toy2 {
  std::array<double, 3> at{0.0, 0.0, 0.0};          // m
  std::array<double, 6> inertia{1, 1, 1, 0, 0, 0};  // [Ixx, Iyy, Izz] or {ixx, …, iyz}
  std::array<double, 4> grid{1, 0, 0, 1};           // 2 rows of 2
  std::array<double, 2> angles{0.0, 0.0};           // rad, written in degrees
  std::optional<double> length{};
  bool a_given{false}, b_given{false};
  double a{0.0}, b{0.0};
  std::vector<Part> parts{};
};

void DeclarePart(Archive* a, Part* p) {
  Choice<Shape>(a, "shape", &p->shape, {{"circle", Shape::kCircle}, {"box", Shape::kBox}, {"dot", Shape::kDot}},
                "the shape", true);
  VariantOf(
      a, "shape", p->shape, {{"circle", Shape::kCircle}, {"box", Shape::kBox}, {"dot", Shape::kDot}},
      [p](Shape s, Archive* x) {
        if (s == Shape::kCircle) x->Number({.key = "radius", .value = &p->radius, .range = Above(0.0), .doc = "r"});
        if (s == Shape::kBox) {
          x->Numbers({.key = "size",
                      .values = p->size.data(),
                      .count = 3,
                      .unit = SiUnit("m"),
                      .doc = "edges",
                      .components = {"x", "y", "z"}});
          OptionalValue(
              x, "fillet", &p->fillet, 0.0,
              [](Archive* y, double* v) { y->Number({.key = "fillet", .value = v, .doc = "rounded edges"}); }, "sharp");
        }
      },
      "part");
}

void DeclareToy2(Archive* a, Toy2* t) {
  a->Numbers({.key = "at", .values = t->at.data(), .count = 3, .unit = SiUnit("m"), .doc = "a point"});
  a->Numbers({.key = "inertia",
              .values = t->inertia.data(),
              .count = 3,
              .unit = SiUnit("kg m²"),
              .range = AtLeast(0.0),
              .doc = "moments",
              .components = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"},
              .required_components = 3});
  a->Numbers({.key = "grid", .values = t->grid.data(), .count = 4, .doc = "a 2×2 matrix", .columns = 2});
  a->Map({.key = "flow",
          .declare =
              [t](Archive* m) {
                m->Numbers(
                    {.key = "angles_deg", .values = t->angles.data(), .count = 2, .unit = kDegree, .doc = "angles"});
              },
          .doc = "a one-line map",
          .flow_style = true});
  OptionalValue(
      a, "length", &t->length, 0.0,
      [](Archive* x, double* v) {
        x->Number({.key = "length", .value = v, .unit = SiUnit("m"), .range = AtLeast(0.0), .doc = "l"});
      },
      "computed");
  a->Optional(
      {.key = "a", .present = &t->a_given, .declare = [t](Archive* x) { x->Number({.key = "a", .value = &t->a}); }});
  a->Optional(
      {.key = "b", .present = &t->b_given, .declare = [t](Archive* x) { x->Number({.key = "b", .value = &t->b}); }});
  ExactlyOne(a, {{"a", &t->a_given}, {"b", &t->b_given}});
  a->List(ListOf("parts", &t->parts, DeclarePart, "parts"));
}

struct Read2 {
  Toy2 toy;
  Diagnostics d;
  SourceMap sources;
};

Read2 ReadToy2(const std::string& yaml) {
  Read2 r;
  ParseAndReadSchema(
      yaml, "toy2.yaml", {}, [&](Archive* a) { DeclareToy2(a, &r.toy); }, &r.d, &r.sources);
  return r;
}

TEST(SchemaNumbers, ListsRowsAndComponentMapsReadWithTheirUnits) {
  const Read2 r = ReadToy2(
      "at: [1, 2.5, -3]\ninertia: {ixx: 4, iyy: 5, izz: 6, ixz: 0.5}\ngrid: [[1, 2], [3, 4]]\n"
      "flow: {angles_deg: [90, 180]}\na: 1\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  EXPECT_EQ(r.toy.at, (std::array<double, 3>{1.0, 2.5, -3.0}));
  EXPECT_EQ(r.toy.inertia, (std::array<double, 6>{4, 5, 6, 0, 0.5, 0}));
  EXPECT_EQ(r.toy.grid, (std::array<double, 4>{1, 2, 3, 4}));     // row-major
  EXPECT_EQ(r.toy.angles[0], 90.0 * (std::numbers::pi / 180.0));  // bit-exact: x · (π/180)
  EXPECT_EQ(r.toy.angles[1], std::numbers::pi);
  const Read2 list = ReadToy2("inertia: [7, 8, 9]\na: 1\n");
  ASSERT_FALSE(list.d.has_errors()) << list.d.Format();
  EXPECT_EQ(list.toy.inertia, (std::array<double, 6>{7, 8, 9, 0, 0, 0}));
}

TEST(SchemaNumbers, EveryShapeErrorNamesTheKeyOrTheItem) {
  const Read2 r = ReadToy2("at: [1, 2]\ninertia: [1, -2, 3]\ngrid: [[1, 2], [3]]\nflow: {angles_deg: [1, x]}\na: 1\n");
  const std::string all = r.d.Format();
  EXPECT_EQ(r.d.error_count(), 4) << all;
  EXPECT_NE(all.find("toy2.yaml:1:5: error: at: expected a list of 3 numbers in m, got a sequence of 2 items"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("toy2.yaml:2:14: error: inertia[1]: expected a number in kg m² ≥ 0, got '-2'"), std::string::npos)
      << all;
  EXPECT_NE(all.find("toy2.yaml:3:16: error: grid[1]: expected a list of 2 numbers, got a sequence of 1 item"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("flow.angles_deg[1]: expected a number in deg, got 'x'"), std::string::npos) << all;
  const std::string map = ReadToy2("inertia: {ixx: 1, iyy: 1, izzz: 1}\na: 1\n").d.Format();
  EXPECT_NE(map.find("toy2.yaml:1:1: error: inertia: missing required key 'izz'"), std::string::npos) << map;
  EXPECT_NE(map.find("unknown key 'izzz' (did you mean 'izz'?)"), std::string::npos) << map;
  const std::string neither = ReadToy2("inertia: heavy\na: 1\n").d.Format();
  EXPECT_NE(
      neither.find("inertia: expected a list of 3 numbers in kg m² ≥ 0 or a map with keys {ixx, iyy, izz, ixy, ixz, "
                   "iyz}, got 'heavy'"),
      std::string::npos)
      << neither;
}

TEST(SchemaOptional, AbsentKeysStayAbsentAndExactlyOneOfTwoIsChecked) {
  const Read2 r = ReadToy2("a: 2\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  EXPECT_FALSE(r.toy.length.has_value());
  EXPECT_TRUE(r.toy.a_given);
  EXPECT_FALSE(r.toy.b_given);
  const Read2 l = ReadToy2("length: 3\nb: 1\n");
  ASSERT_FALSE(l.d.has_errors()) << l.d.Format();
  ASSERT_TRUE(l.toy.length.has_value());
  EXPECT_EQ(*l.toy.length, 3.0);
  EXPECT_NE(
      ReadToy2("at: [0, 0, 0]\n").d.Format().find("toy2.yaml:1:1: error: expected exactly one of {a, b}, got none"),
      std::string::npos);
  EXPECT_NE(ReadToy2("a: 1\nb: 2\n").d.Format().find("expected exactly one of {a, b}, got {a, b}"), std::string::npos);
  EXPECT_NE(ReadToy2("a: 1\nlength: -1\n").d.Format().find("length: expected a number in m ≥ 0, got '-1'"),
            std::string::npos);
}

TEST(SchemaVariant, EachChoiceReadsItsOwnKeysAndNamesTheOwnersOfOthers) {
  const Read2 r = ReadToy2(
      "a: 1\nparts:\n  - {shape: box, size: {x: 2, z: 3}, fillet: 0.1}\n  - {shape: circle, radius: 4}\n"
      "  - {shape: dot}\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  ASSERT_EQ(r.toy.parts.size(), 3u);
  EXPECT_EQ(r.toy.parts[0].size, (std::array<double, 3>{2, 1, 3}));
  EXPECT_EQ(r.toy.parts[0].fillet, 0.1);
  EXPECT_EQ(r.toy.parts[1].radius, 4.0);
  const Read2 bad = ReadToy2(
      "a: 1\nparts:\n  - {shape: circle, radius: 1, size: [1, 1, 1]}\n  - {shape: dot, fillet: 1}\n"
      "  - {shape: blob, radius: 1}\n  - {shape: box, radus: 1}\n");
  const std::string all = bad.d.Format();
  EXPECT_EQ(bad.d.error_count(), 4) << all;
  EXPECT_NE(all.find("toy2.yaml:3:32: error: parts[0].size: 'size' is not a key of a circle part; it applies to {box}"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("parts[1].fillet: 'fillet' is not a key of a dot part; it applies to {box}"), std::string::npos)
      << all;
  // An unknown choice is reported once, by the discriminator; its keys are not read.
  EXPECT_NE(all.find("parts[2].shape: expected one of {circle, box, dot}, got 'blob'"), std::string::npos) << all;
  EXPECT_NE(all.find("parts[3]: unknown key 'radus' (did you mean 'radius'?)"), std::string::npos) << all;
}

TEST(SchemaVariant, EchoWritesTheChosenKeysAndReadsBack) {
  Read2 r = ReadToy2(
      "at: [0.1, 0, 0]\ninertia: [1, 2, 3]\nflow: {angles_deg: [45, 0]}\nb: 5\nparts:\n"
      "  - {shape: box, size: [1, 2, 3]}\n  - {shape: circle, radius: 0.5}\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.Format();
  const std::string echo = EchoSchema([&](Archive* a) { DeclareToy2(a, &r.toy); });
  EXPECT_NE(echo.find("inertia: {ixx: 1, iyy: 2, izz: 3, ixy: 0, ixz: 0, iyz: 0}\n"), std::string::npos) << echo;
  EXPECT_NE(echo.find("grid: [[1, 0], [0, 1]]\n"), std::string::npos) << echo;
  EXPECT_NE(echo.find("flow: {angles_deg: [45, 0]}\n"), std::string::npos) << echo;
  EXPECT_EQ(echo.find("length"), std::string::npos) << echo;  // absent optional keys are left out
  EXPECT_EQ(echo.find("\na:"), std::string::npos) << echo;
  EXPECT_NE(echo.find("  - shape: box\n    size: [1, 2, 3]\n  - shape: circle\n    radius: 0.5\n"), std::string::npos)
      << echo;
  const Read2 back = ReadToy2(echo);
  ASSERT_FALSE(back.d.has_errors()) << back.d.Format() << echo;
  EXPECT_EQ(back.toy.angles, r.toy.angles);
  EXPECT_EQ(back.toy.inertia, r.toy.inertia);
  EXPECT_EQ(back.toy.parts[0].size, r.toy.parts[0].size);
  EXPECT_EQ(back.toy.b, 5.0);
}

TEST(SchemaVariant, KeyReferenceGroupsChoicesByTheirKeys) {
  Toy2 toy;
  const std::string doc = DocumentSchema("Toy2", [&](Archive* a) { DeclareToy2(a, &toy); });
  EXPECT_NE(
      doc.find("| `inertia` | list of 3 numbers or map {ixx, iyy, izz, ixy, ixz, iyz}, kg m², ≥ 0 | `{ixx: 1, iyy: 1, "
               "izz: 1, ixy: 0, ixz: 0, iyz: 0}` | moments |"),
      std::string::npos)
      << doc;
  EXPECT_NE(doc.find("| `grid` | 2 rows of 2 numbers | `[[1, 0], [0, 1]]` | a 2×2 matrix |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| `length` | number, m, ≥ 0 | computed | l |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("**`parts[] (shape: circle)`**"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| `fillet` | number | sharp | rounded edges |"), std::string::npos) << doc;
  EXPECT_EQ(doc.find("(shape: dot)"), std::string::npos) << doc;  // no keys of its own
}

/* The additions the track model file uses: a hint, a table inline, warnings, locations, named maps
   in a std::map with a minimum count (and an optional key read as absent by its flag). */
struct Extra {
  double gap{0.0};
  bool has_gap{false};
  double k{1.0};
  double v[3]{0.0, 0.0, 0.0};
  std::vector<std::vector<double>> rows{};
  std::vector<SourceLocation> row_where{};
  std::string file{};
  std::map<std::string, Inner> parts{};
  SourceLocation where{}, k_where{};
};

void DeclareExtra(Archive* a, Extra* e) {
  a->Optional({.key = "gap", .present = &e->has_gap, .declare = [e](Archive* x) {
                 x->Number({.key = "gap", .value = &e->gap, .unit = SiUnit("m"), .doc = "optional"});
               }});
  a->Number({.key = "k", .value = &e->k, .range = Above(0.0), .hint = "k carries the load"});
  a->Warn("k", [e] { return e->k > 10.0 ? std::string("large k") : std::string(); });
  a->Locate("k", &e->k_where);
  a->Numbers({.key = "v", .values = e->v, .count = 3, .unit = SiUnit("N"), .doc = "a vector"});
  static const std::vector<std::string> kColumns = {"a", "b"};
  a->Table({.key = "table", .columns = &kColumns, .rows = &e->rows, .row_where = &e->row_where, .file = &e->file});
  NamedMapsField parts = NamedMapsOf(
      "parts", &e->parts, [](Archive* m, Inner* in) { m->Number({.key = "stiffness", .value = &in->stiffness}); },
      "parts");
  parts.min_entries = 1;
  a->NamedMaps(parts);
  a->Map({.key = "at", .declare = [e](Archive* m) { m->Locate("", &e->where); }});
}

TEST(Schema, HintsTablesWarningsLocationsAndNamedMapsInAStdMap) {
  Extra e;
  Diagnostics d;
  ParseAndReadSchema(
      "k: 20\nv: [1, 2, 3]\ntable: [[1, 2], [3, 4]]\nparts: {b: {stiffness: 2}, a: {}}\nat: {}\n", "x.yaml", {},
      [&](Archive* a) { DeclareExtra(a, &e); }, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_FALSE(e.has_gap);
  EXPECT_NE(d.Format().find("x.yaml:1:4: warning: k: large k"), std::string::npos) << d.Format();
  EXPECT_EQ(e.k_where.line, 1);
  EXPECT_EQ(e.where.line, 5);
  EXPECT_EQ(e.v[2], 3.0);
  ASSERT_EQ(e.rows.size(), 2u);
  EXPECT_EQ(e.rows[1][0], 3.0);
  EXPECT_EQ(e.row_where[1].column, 17);
  EXPECT_EQ(e.parts.begin()->first, "a");  // sorted
  const std::string echo = EchoSchema([&](Archive* a) { DeclareExtra(a, &e); });
  EXPECT_EQ(echo.find("gap"), std::string::npos) << echo;  // absent optional key
  EXPECT_NE(echo.find("v: [1, 2, 3]\ntable:\n  - [1, 2]\n  - [3, 4]\n"), std::string::npos) << echo;
  Extra bad;
  Diagnostics b;
  ParseAndReadSchema(
      "gap: 1\nk: 0\nv: [1, 2]\ntable: [[1], [1, x]]\nparts: {}\n", "x.yaml", {},
      [&](Archive* a) { DeclareExtra(a, &bad); }, &b);
  EXPECT_TRUE(bad.has_gap);
  const std::string all = b.Format();
  EXPECT_NE(all.find("x.yaml:2:4: error: k: expected a number > 0, got '0'; hint: k carries the load"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("x.yaml:3:4: error: v: expected a list of 3 numbers in N, got a sequence of 2 items"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("x.yaml:4:9: error: table[0]: expected a row of 2 numbers [a, b], got a sequence of 1 item"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("x.yaml:4:18: error: table[1][1]: expected a number, got 'x'"), std::string::npos) << all;
  EXPECT_NE(all.find("x.yaml:5:1: error: parts: expected at least one entry, got none"), std::string::npos) << all;
}

}  // namespace
}  // namespace ferro::schema
