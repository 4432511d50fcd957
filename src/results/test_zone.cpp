#include "results/test_zone.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "results/json_file.h"

namespace ferro::results {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/* The summary.json an input names (see the header). */
fs::path SummaryOf(const std::string& input, const std::string& track) {
  const fs::path p(input);
  if (fs::is_regular_file(p)) return p;
  if (!fs::is_directory(p)) throw InputError(fmt::format("{}: error: test-zone: no such file or run folder\n", input));
  if (!track.empty()) {
    const fs::path s = p / track / "summary.json";
    if (!fs::is_regular_file(s))
      throw InputError(fmt::format("{}: error: test-zone: no {}/summary.json in this run folder\n", input, track));
    return s;
  }
  std::vector<fs::path> found;
  for (const char* t : {"rigid", "flexible"})
    if (fs::is_regular_file(p / t / "summary.json")) found.push_back(p / t / "summary.json");
  if (found.size() == 1) return found.front();
  if (found.size() > 1)
    throw InputError(
        fmt::format("{}: error: test-zone: the run folder has rigid and flexible results; expected "
                    "one; hint: --track rigid or --track flexible\n",
                    input));
  if (fs::is_regular_file(p / "summary.json")) return p / "summary.json";
  throw InputError(fmt::format("{}: error: test-zone: no summary.json here, nor in rigid/ or flexible/\n", input));
}

/* The value at `keys` of j as a number, NaN when absent or null. */
double NumberAt(const json& j, std::initializer_list<const char*> keys) {
  const json* v = &j;
  for (const char* k : keys) {
    if (!v->is_object() || !v->contains(k)) return kNaN;
    v = &(*v)[k];
  }
  return v->is_number() ? v->get<double>() : kNaN;
}

/* A quantity's section value and limit: the largest value and the smallest limit over `items`. */
struct SectionValue {
  double value{kNaN}, limit{kNaN};
};
SectionValue Largest(const json& items, std::initializer_list<const char*> value_keys,
                     std::initializer_list<const char*> limit_keys) {
  SectionValue out;
  if (!items.is_object()) return out;
  for (const auto& [name, item] : items.items()) {
    const double v = NumberAt(item, value_keys), l = NumberAt(item, limit_keys);
    if (std::isfinite(v) && !(out.value >= v)) out.value = v;
    if (std::isfinite(l) && !(out.limit <= l)) out.limit = l;
  }
  return out;
}

struct QuantityRule {
  const char* name;
  double k;
  SectionValue (*read)(const json& en);
};

const QuantityRule kRules[] = {
    {"Y_over_Q_2m", assessment::kTestZoneSafetyFactor,
     [](const json& en) {
       return Largest(MemberOrNull(en, "wheels"), {"Y_over_Q_2m", "max_abs"}, {"Y_over_Q_2m", "limit"});
     }},
    {"sum_Y_2m_N", assessment::kTestZoneSafetyFactor,
     [](const json& en) {
       return Largest(MemberOrNull(en, "axles"), {"sum_Y_2m_N", "max_abs"}, {"sum_Y_2m_N", "limit"});
     }},
    {"Q_max_N", assessment::kTestZoneSafetyFactor,
     [](const json& en) {
       return Largest(MemberOrNull(en, "wheels"), {"Q_max_N", "value"}, {"Q_max_N", "limit"});
     }},
    {"carbody_y_star_max_m_s2", assessment::kTestZoneRideFactor,
     [](const json& en) {
       return Largest(MemberOrNull(en, "carbody"), {"lateral_y_star", "max_abs_m_s2"},
                      {"lateral_y_star", "max_limit_m_s2"});
     }},
    {"carbody_z_star_max_m_s2", assessment::kTestZoneRideFactor,
     [](const json& en) {
       return Largest(MemberOrNull(en, "carbody"), {"vertical_z_star", "max_abs_m_s2"},
                      {"vertical_z_star", "max_limit_m_s2"});
     }},
    {"carbody_y_star_rms_m_s2", assessment::kTestZoneRideFactor,
     [](const json& en) {
       return Largest(MemberOrNull(en, "carbody"), {"lateral_y_star", "rms_m_s2"},
                      {"lateral_y_star", "rms_limit_m_s2"});
     }},
    {"carbody_z_star_rms_m_s2", assessment::kTestZoneRideFactor,
     [](const json& en) {
       return Largest(MemberOrNull(en, "carbody"), {"vertical_z_star", "rms_m_s2"},
                      {"vertical_z_star", "rms_limit_m_s2"});
     }},
};

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

TestZone AssessTestZone(const std::vector<std::string>& inputs, const std::string& track) {
  if (inputs.size() < 2)
    throw InputError(
        fmt::format("test-zone: error: expected at least 2 sections (run folders or summary.json "
                    "files), got {}\n",
                    inputs.size()));
  if (!track.empty() && track != "rigid" && track != "flexible")
    throw InputError(fmt::format("--track: error: expected rigid or flexible, got '{}'\n", track));
  TestZone zone;
  std::vector<std::vector<SectionValue>> values(std::size(kRules));
  for (const std::string& input : inputs) {
    const fs::path path = SummaryOf(input, track);
    const json s = ReadJsonFile(path.string(), "test-zone");
    const json& en = MemberOrNull(s, "en14363");
    if (!MemberOrNull(en, "evaluated").is_boolean() || !MemberOrNull(en, "evaluated").get<bool>())
      throw InputError(
          fmt::format("{}: error: test-zone: the run has no evaluated EN 14363 section (too short, or "
                      "written by an older ferro)\n",
                      path.string()));
    zone.sections.push_back(path.string());
    for (size_t q = 0; q < std::size(kRules); ++q) values[q].push_back(kRules[q].read(en));
  }
  for (size_t q = 0; q < std::size(kRules); ++q) {
    TestZoneQuantity tq;
    tq.name = kRules[q].name;
    double limit = kNaN;
    bool complete = true;
    for (const SectionValue& v : values[q]) {
      tq.values.push_back(v.value);
      complete = complete && std::isfinite(v.value);
      if (std::isfinite(v.limit) && !(limit <= v.limit)) limit = v.limit;
    }
    if (!complete) continue;  // not in every section (a vehicle without a car body): not estimated
    tq.estimate = assessment::EstimateTestZone(tq.values, kRules[q].k);
    tq.has_limit = std::isfinite(limit);
    tq.limit = limit;
    tq.pass = !tq.has_limit || tq.estimate.estimate <= limit;
    zone.all_pass = zone.all_pass && tq.pass;
    zone.quantities.push_back(tq);
  }
  return zone;
}

void WriteTestZone(const TestZone& zone, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(fmt::format("--out: error: cannot create the output directory '{}': {}\n", dir, ec.message()));
  json quantities = json::object();
  for (const TestZoneQuantity& q : zone.quantities)
    quantities[q.name] = {{"section_values", q.values},
                          {"sections", q.estimate.sections},
                          {"mean", q.estimate.mean},
                          {"std_dev", q.estimate.std_dev},
                          {"k", q.estimate.k},
                          {"estimate", q.estimate.estimate},
                          {"largest_section_value", q.estimate.largest},
                          {"limit", Num(q.limit)},
                          {"pass", q.has_limit ? json(q.pass) : json(nullptr)}};
  const json out = {
      {"method",
       "EN 14363 simplified statistical evaluation of a test zone: x_hat = mean + k s over the sections' "
       "values (k = 3 running safety and track loading, 2.2 ride; UNVERIFIED constants; docs/assessment.md "
       "section 5.5)"},
      {"sections", zone.sections},
      {"quantities", quantities},
      {"all_pass", zone.all_pass}};
  const std::string json_path = (fs::path(dir) / "test_zone.json").string();
  {
    std::ofstream file(json_path);
    file << out.dump(1) << "\n";
    FERRO_THROW_UNLESS(file.good(), fmt::format("cannot write '{}'", json_path));
  }
  const std::string csv_path = (fs::path(dir) / "test_zone.csv").string();
  std::FILE* f = std::fopen(csv_path.c_str(), "w");
  FERRO_THROW_UNLESS(f != nullptr, fmt::format("cannot write '{}'", csv_path));
  std::fprintf(f, "section");
  for (const TestZoneQuantity& q : zone.quantities) std::fprintf(f, ",%s", q.name.c_str());
  std::fputc('\n', f);
  for (size_t i = 0; i < zone.sections.size(); ++i) {
    std::fprintf(f, "\"%s\"", zone.sections[i].c_str());
    for (const TestZoneQuantity& q : zone.quantities) std::fprintf(f, ",%.9g", q.values[i]);
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  FERRO_THROW_UNLESS(std::fclose(f) == 0 && ok, fmt::format("cannot write '{}'", csv_path));
}

}  // namespace ferro::results
