// The contact case file: the shipped examples load; bad input is reported with file, line and
// key (unknown keys with a did-you-mean hint, bad numbers and enums, missing profiles, bad
// profile files, a wheelset that cannot be seated); --set overrides.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/diagnostics.h"
#include "io/contact_case_file.h"

namespace ferro::io {
namespace {

std::string Examples() { return std::string(FERRO_EXAMPLES_DIR); }
std::string Profiles() { return std::string(FERRO_SOURCE_DIR) + "/data/profiles"; }

std::string Case(const std::string& extra_contact = "", const std::string& wheel_extra = "") {
  return "wheelset:\n"
         "  back_to_back_mm: 1360\n"
         "  wheels:\n"
         "    left: {profile: S1002.csv, nominal_radius_mm: 460" +
         wheel_extra +
         "}\n"
         "track:\n"
         "  gauge_mm: 1435\n"
         "  rails:\n"
         "    left: {profile: 60E1.csv, inclination: \"1:40\"}\n"
         "contact:\n"
         "  friction: 0.3\n" +
         extra_contact;
}

TEST(ContactCaseFile, ShippedExamplesLoad) {
  for (const char* f :
       {"/contact-manchester-a22/case.yaml", "/contact-manchester-a22/case_simpack.yaml",
        "/contact-en15302/a_a_a_920_920.yaml", "/contact-en15302/a_a_a_920_918.yaml", "/contact-en15302/a_b_a.yaml"}) {
    Diagnostics d;
    const ContactCaseSpec s = LoadContactCase(Examples() + f, {}, &d);
    EXPECT_FALSE(d.has_errors()) << f << "\n" << d.Format();
    EXPECT_GT(s.setup.wheel[1].y.size(), 100u) << f;
  }
}

TEST(ContactCaseFile, EchoOfEveryShippedCaseReadsBackAsTheSameCase) {
  for (const char* f : {"/contact-manchester-a22/case.yaml", "/contact-en15302/a_b_a.yaml",
                        "/alfa-pendular/contact.yaml", "/manchester-vehicle1/contact.yaml"}) {
    SCOPED_TRACE(f);
    Diagnostics d;
    const ContactCaseSpec first = LoadContactCase(Examples() + f, {}, &d);
    ASSERT_FALSE(d.has_errors()) << d.Format();
    const std::string echo = FormatResolvedContactCase(first);
    const ContactCaseSpec second = ParseContactCase(echo, "echo.yaml", "", {}, &d);
    ASSERT_FALSE(d.has_errors()) << d.Format() << echo;
    EXPECT_EQ(FormatResolvedContactCase(second), echo);
    EXPECT_EQ(second.setup.back_to_back, first.setup.back_to_back);
    EXPECT_EQ(second.setup.rail_inclination, first.setup.rail_inclination);
    EXPECT_EQ(second.setup.wheel[1].y, first.setup.wheel[1].y);
    EXPECT_EQ(second.parameters.friction, first.parameters.friction);
    EXPECT_EQ(second.parameters.creep_model, first.parameters.creep_model);
  }
}

TEST(ContactCaseFile, RightSideDefaultsToTheLeftAndInclinationIsARatio) {
  Diagnostics d;
  const ContactCaseSpec s = ParseContactCase(Case(), "case.yaml", Profiles(), {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_EQ(s.setup.wheel[0].y.size(), s.setup.wheel[1].y.size());
  EXPECT_NEAR(s.setup.rail_inclination, std::atan(1.0 / 40.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.setup.back_to_back, 1.360);
  EXPECT_NE(FormatResolvedContactCase(s).find("inclination: \"1:40\""), std::string::npos);
}

TEST(ContactCaseFile, UnknownKeyHasLineAndHint) {
  Diagnostics d;
  ParseContactCase(Case("  creep_modl: polach\n"), "case.yaml", Profiles(), {}, &d);
  EXPECT_NE(d.Format().find("case.yaml:11:3: error: contact: unknown key 'creep_modl' (did you mean 'creep_model'?)"),
            std::string::npos)
      << d.Format();
}

TEST(ContactCaseFile, BadEnumAndNumberCiteTheirLine) {
  Diagnostics d;
  ParseContactCase(Case("  creep_model: fastsimm\n  restitution: 1.5\n"), "case.yaml", Profiles(), {}, &d);
  const std::string m = d.Format();
  EXPECT_NE(m.find("case.yaml:11:16: error: contact.creep_model: expected one of {kalker_linear, shen_hedrick_elkins, "
                   "polach, fastsim}, got 'fastsimm'; hint: did you mean 'fastsim'?"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("case.yaml:12:16: error: contact.restitution: expected a coefficient within (0, 1], got '1.5'"),
            std::string::npos)
      << m;
}

TEST(ContactCaseFile, NormalModelAndItsParametersAreReadAndChecked) {
  Diagnostics d;
  const ContactCaseSpec s =
      ParseContactCase(Case("  normal_model: kik_piotrowski\n  kik_piotrowski: {epsilon: 0.5, strips: 24}\n"),
                       "case.yaml", Profiles(), {}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_EQ(s.parameters.normal_model, contact::NormalModel::kKikPiotrowski);
  EXPECT_DOUBLE_EQ(s.parameters.kik_piotrowski.epsilon, 0.5);
  EXPECT_EQ(s.parameters.kik_piotrowski.strips, 24);
  Diagnostics bad;
  ParseContactCase(Case("  normal_model: herz\n  kik_piotrowski: {epsilon: 0, strips: 200}\n"), "case.yaml", Profiles(),
                   {}, &bad);
  const std::string m = bad.Format();
  EXPECT_NE(m.find("case.yaml:11:17: error: contact.normal_model: expected one of {hertz, kik_piotrowski}, got 'herz'"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("case.yaml:12:29: error: contact.kik_piotrowski.epsilon: expected a factor within (0, 1], got '0'"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("contact.kik_piotrowski.strips"), std::string::npos) << m;
}

TEST(ContactCaseFile, MissingProfileFileIsReportedAtItsKey) {
  Diagnostics d;
  ParseContactCase(Case(), "case.yaml", "/no/such/dir", {}, &d);
  EXPECT_NE(d.Format().find("case.yaml:4:21: error: wheelset.wheels.left.profile: expected an existing file, got "
                            "'S1002.csv' (resolved to '/no/such/dir/S1002.csv')"),
            std::string::npos)
      << d.Format();
}

TEST(ContactCaseFile, BadProfileFileCitesTheProfileLine) {
  const auto dir = std::filesystem::temp_directory_path() / "ferro_contact_case_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "S1002.csv") << "y_mm,z_mm\n-70,-9\n-60,-20\n-50,-25\n-50,-25\n-40,-10\n0,0\n";
  std::filesystem::copy_file(Profiles() + "/60E1.csv", dir / "60E1.csv",
                             std::filesystem::copy_options::overwrite_existing);
  Diagnostics d;
  ParseContactCase(Case(), "case.yaml", dir.string(), {}, &d);
  EXPECT_NE(d.Format().find("S1002.csv:5:1: warning: profile: point 4 duplicates the point before it"),
            std::string::npos)
      << d.Format();
  std::ofstream(dir / "S1002.csv") << "y_mm,z_mm\n-70,-9\n-60,-20\n";
  Diagnostics d2;
  ParseContactCase(Case(), "case.yaml", dir.string(), {}, &d2);
  EXPECT_NE(d2.Format().find("error: wheel profile: too few points; expected at least 5, got 2"), std::string::npos)
      << d2.Format();
}

TEST(ContactCaseFile, SetOverridesAreAppliedAndLocated) {
  Diagnostics d;
  const ContactCaseSpec s = ParseContactCase(Case(), "case.yaml", Profiles(),
                                             {{"track.gauge_mm", "1437"}, {"contact.creep_model", "polach"}}, &d);
  ASSERT_FALSE(d.has_errors()) << d.Format();
  EXPECT_DOUBLE_EQ(s.setup.gauge, 1.437);
  EXPECT_EQ(s.parameters.creep_model, contact::CreepModel::kPolach);
  Diagnostics d2;
  ParseContactCase(Case(), "case.yaml", Profiles(), {{"track.gauge", "1.437"}}, &d2);
  EXPECT_NE(d2.Format().find("<--set>"), std::string::npos) << d2.Format();
  EXPECT_NE(d2.Format().find("track: unknown key 'gauge'; expected one of {gauge_mm, gauge_depth_mm, rails}"),
            std::string::npos)
      << d2.Format();
}

TEST(ContactCaseFile, StepsTooSmallForTheirRangeAreRefusedAtTheirKey) {
  // Each is inside its own key's range, but the count it asks for is not: before, a conicity
  // step of 1e-12 mm overflowed an int in the Δr writer and a sweep step of 1e-9 mm gave 0 steps.
  const std::string sweep =
      "sweep:\n"
      "  wheel_load: 10000\n"
      "  speed: 2\n"
      "  lateral_mm: {from: 0, to: 10, step: 1e-9}\n";
  const std::string conicity =
      "conicity:\n"
      "  lateral_range_mm: 10\n"
      "  lateral_step_mm: 1e-12\n"
      "  amplitudes_mm: {from: 3, to: 1, step: 1e-9}\n";
  Diagnostics d;
  ParseContactCase(Case() + sweep + conicity, "case.yaml", Profiles(), {{"contact.fastsim.nx", "100000"}}, &d);
  const std::string m = d.Format();
  EXPECT_NE(m.find("case.yaml:14:39: error: sweep.lateral_mm.step: expected at most 100000 sweep steps, got 1e+10 "
                   "(10 mm in steps of 1e-09 mm); make the step larger"),
            std::string::npos)
      << m;
  EXPECT_NE(
      m.find("case.yaml:17:20: error: conicity.lateral_step_mm: expected at most 100000 Δr(y) points on each side"),
      std::string::npos)
      << m;
  EXPECT_NE(m.find("conicity.amplitudes_mm.from: expected from <= to (1 mm), got 3 mm"), std::string::npos) << m;
  EXPECT_NE(m.find("contact.fastsim.nx: expected an integer"), std::string::npos) << m;
  // The limits are not below what a user needs: the EN 15302 amplitudes (0.1 mm) and a fine Δr.
  Diagnostics ok;
  ParseContactCase(Case() +
                       "conicity: {lateral_range_mm: 15, lateral_step_mm: 0.001, amplitudes_mm: {from: 0.1, to: 10, "
                       "step: 0.01}}\n",
                   "case.yaml", Profiles(), {}, &ok);
  EXPECT_FALSE(ok.has_errors()) << ok.Format();
}

TEST(ContactCaseFile, MissingSectionsAreReported) {
  Diagnostics d;
  ParseContactCase("contact: {friction: 0.3}\n", "case.yaml", Profiles(), {}, &d);
  EXPECT_NE(d.Format().find("missing required key 'wheelset'"), std::string::npos) << d.Format();
  EXPECT_NE(d.Format().find("missing required key 'track'"), std::string::npos) << d.Format();
}

}  // namespace
}  // namespace ferro::io
