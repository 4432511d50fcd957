/// @file Tests of the model-file helpers (schema/yaml_util.h): locations, overrides on the tree,
/// did-you-mean, strict numbers, and YAML-safe formatting.

#include "schema/yaml_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ferro::schema::internal {
namespace {

TEST(YamlUtil, TreeKeepsOneBasedLocationsAndQuoting) {
  Diagnostics d;
  YamlNode root;
  ASSERT_TRUE(ParseYaml("a: 1\nb:\n  c: \"2\"\n  d: [x, 'y']\ne:\n", "f.yaml", &d, &root));
  ASSERT_TRUE(root.is_map());
  ASSERT_EQ(root.keys, (std::vector<std::string>{"a", "b", "e"}));
  EXPECT_EQ(root.key_where[1].line, 2);
  EXPECT_EQ(root.key_where[1].column, 1);
  const YamlNode& b = root.values[1];
  const YamlNode& c = b.values[b.FindKey("c")];
  EXPECT_TRUE(c.quoted);
  EXPECT_EQ(c.where.line, 3);
  EXPECT_EQ(c.where.column, 6);
  const YamlNode& dd = b.values[b.FindKey("d")];
  ASSERT_TRUE(dd.is_sequence());
  EXPECT_FALSE(dd.items[0].quoted);
  EXPECT_TRUE(dd.items[1].quoted);
  EXPECT_EQ(dd.items[1].where.column, 10);
  // A null value is located at its key.
  EXPECT_TRUE(root.values[2].is_null());
  EXPECT_EQ(root.values[2].where.line, 5);
  EXPECT_EQ(root.values[2].where.column, 1);
}

TEST(YamlUtil, KeyPaths) {
  std::vector<KeyPathStep> steps;
  std::string why;
  ASSERT_TRUE(ParseKeyPath("static_loads[0].force[2]", &steps, &why)) << why;
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[0].key, "static_loads");
  EXPECT_EQ(steps[1].index, 0);
  EXPECT_EQ(steps[2].key, "force");
  EXPECT_EQ(steps[3].index, 2);
  for (const char* bad : {"", ".a", "a.", "a..b", "[0]", "a[x]", "a[-1]", "a[1", "a]", "a[0]b"}) {
    EXPECT_FALSE(ParseKeyPath(bad, &steps, &why)) << bad;
  }
}

TEST(YamlUtil, OverrideCreatesKeysLocatedAtSet) {
  Diagnostics d;
  YamlNode root;
  ASSERT_TRUE(ParseYaml("a: {b: 1}\nlist: [1]\n", "f.yaml", &d, &root));
  ASSERT_TRUE(ApplyOverride("a.b", "2", &root, &d));
  ASSERT_TRUE(ApplyOverride("a.new.deep", "[1, 2]", &root, &d));
  ASSERT_TRUE(ApplyOverride("list[1]", "{x: 1}", &root, &d));
  EXPECT_FALSE(d.has_errors()) << d.Format();
  const YamlNode& a = root.values[0];
  EXPECT_EQ(a.values[0].scalar, "2");
  EXPECT_EQ(a.values[0].where.file, kSetFile);
  EXPECT_EQ(a.values[0].where.line, 0);
  EXPECT_EQ(a.key_where[0].file, "f.yaml");  // the key itself is still the file's
  const YamlNode& created = a.values[a.FindKey("new")];
  EXPECT_EQ(a.key_where[a.FindKey("new")].file, kSetFile);
  ASSERT_TRUE(created.is_map());
  EXPECT_EQ(created.values[0].items.size(), 2u);
  EXPECT_EQ(created.values[0].items[1].where.file, kSetFile);
  EXPECT_EQ(root.values[1].items.size(), 2u);
}

TEST(YamlUtil, DidYouMean) {
  EXPECT_EQ(EditDistance("rail_profil", "rail_profile"), 1);
  EXPECT_EQ(EditDistance("rial", "rail"), 1);  // a transposition is one edit
  EXPECT_EQ(EditDistance("E", "e"), 0);
  const std::vector<std::string> keys = {"E", "nu", "A", "Iyy", "Izz", "density", "rayleigh"};
  EXPECT_EQ(ClosestMatch("densty", keys).value_or(""), "density");
  EXPECT_EQ(ClosestMatch("e", keys).value_or(""), "E");
  EXPECT_EQ(ClosestMatch("Iyz", keys).value_or(""), "Iyy");
  EXPECT_FALSE(ClosestMatch("X", keys).has_value());          // one letter: only a case change
  EXPECT_FALSE(ClosestMatch("curvature", keys).has_value());  // nothing close
}

TEST(YamlUtil, StrictNumbers) {
  EXPECT_EQ(ParseFiniteDouble("200.0e9").value_or(0), 200e9);
  EXPECT_EQ(ParseFiniteDouble("+1.5").value_or(0), 1.5);
  EXPECT_EQ(ParseFiniteDouble("-0.75").value_or(0), -0.75);
  for (const char* bad : {"", "abc", "1,5", "1e", "0x10", "inf", "-inf", ".inf", "nan", "1.5 m", "+"}) {
    EXPECT_FALSE(ParseFiniteDouble(bad).has_value()) << bad;
  }
  EXPECT_EQ(ParseInteger("5").value_or(-1), 5);
  EXPECT_EQ(ParseInteger("+5").value_or(-1), 5);
  EXPECT_FALSE(ParseInteger("5.0").has_value());
  EXPECT_FALSE(ParseInteger("5e0").has_value());
}

TEST(YamlUtil, FormattedNumbersReadBackExactly) {
  for (const double v : {0.0, -0.0, 9.81, 200e9, 7.686e-3, 0.03055e-3, 4783539.0, 1.0 / 3.0, -112500.0, 1e-300,
                         std::numeric_limits<double>::max()}) {
    const std::string text = FormatDouble(v);
    ASSERT_TRUE(ParseFiniteDouble(text).has_value()) << text;
    EXPECT_EQ(*ParseFiniteDouble(text), v) << text;
    EXPECT_EQ(std::signbit(*ParseFiniteDouble(text)), std::signbit(v)) << text;
  }
}

TEST(YamlUtil, FormattedStringsReadBackExactly) {
  EXPECT_EQ(FormatYamlString("UIC60"), "UIC60");
  EXPECT_EQ(FormatYamlString("true"), "\"true\"");
  EXPECT_EQ(FormatYamlString("Foundation 1"), "\"Foundation 1\"");
  for (const std::string s : {"UIC60", "", "true", "Null", "60", "a: b", "x #y", "two\nlines", "quote\"back\\slash",
                              "-lead", "tab\there", "/abs/path.csv"}) {
    Diagnostics d;
    YamlNode root;
    ASSERT_TRUE(ParseYaml("k: " + FormatYamlString(s) + "\n", "f", &d, &root)) << s;
    ASSERT_TRUE(root.is_map()) << s;
    ASSERT_TRUE(root.values[0].is_scalar()) << s << " -> " << FormatYamlString(s);
    EXPECT_EQ(root.values[0].scalar, s);
  }
}

}  // namespace
}  // namespace ferro::schema::internal
