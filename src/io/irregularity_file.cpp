#include "io/irregularity_file.h"

#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "schema/csv_table.h"

namespace ferro::io {
namespace {

constexpr const char* kKey = "irregularities.measured.file";
constexpr const char* kExpectedHeader =
    "a header 'distance_<unit>,value_<unit>' with distance unit m or km and value unit mm, m, um or µm "
    "(e.g. 'distance_m,value_mm')";

struct Unit {
  std::string_view name;
  double to_si;
};
constexpr Unit kDistanceUnits[] = {{"m", 1.0}, {"km", 1.0e3}};
constexpr Unit kValueUnits[] = {{"mm", 1.0e-3},
                                {"m", 1.0},
                                {"um", 1.0e-6},
                                {"\xC2\xB5m", 1.0e-6} /* µ MICRO SIGN */,
                                {"\xCE\xBCm", 1.0e-6} /* μ GREEK MU */};

/* Parses "<prefix>_<unit>"; returns the factor to SI or 0 with `message` set. */
double ParseUnitColumn(const std::string& column, std::string_view prefix, const Unit* units, size_t n_units,
                       std::string* message) {
  const std::string what = std::string(prefix) == "distance" ? "first" : "second";
  if (column.rfind(std::string(prefix), 0) != 0) {
    *message = fmt::format("the {} column must be the {} with its unit; expected {}, got '{}'", what, prefix,
                           kExpectedHeader, column);
    return 0.0;
  }
  const std::string_view rest = std::string_view(column).substr(prefix.size());
  if (rest.empty() || rest.front() != '_' || rest.size() == 1) {
    *message = fmt::format("the {} column states no unit; expected {}, got '{}'", what, kExpectedHeader, column);
    return 0.0;
  }
  const std::string_view unit = rest.substr(1);
  std::string known;
  for (size_t i = 0; i < n_units; ++i) {
    if (units[i].name == unit) return units[i].to_si;
    if (units[i].name.front() == '\xC2' || units[i].name.front() == '\xCE') continue;  // listed once as µm
    known += (known.empty() ? "" : ", ") + std::string(units[i].name);
  }
  if (std::string(prefix) == "value") known += ", µm";
  *message =
      fmt::format("unknown {} unit '{}'; expected one of {}, got '{}'", prefix, std::string(unit), known, column);
  return 0.0;
}

}  // namespace

/* A deviation of the rail from its design position beyond this is a wrong unit or a wrong file:
   the EN 13848-5 limits of the worst track class are tens of millimetres. */
constexpr double kMaxIrregularity = 0.1;  // m

bool ReadMeasuredIrregularity(const std::string& path, const SourceLocation& referenced_at,
                              track::MeasuredIrregularitySpec* spec, Diagnostics* diagnostics) {
  spec->s.clear();
  spec->value.clear();
  schema::CsvTable table;
  const int errors_before = diagnostics->error_count();
  const bool parsed = schema::ReadCsvTable(path, {}, kKey, referenced_at, diagnostics, &table);
  if (table.header_line == 0) return false;  // unreadable or empty: reported
  const int header_line = table.header_line;
  if (table.columns.size() != 2) {
    std::string got;
    for (const auto& c : table.columns) got += (got.empty() ? "" : ",") + c;
    diagnostics->Error({path, header_line, 1}, kKey,
                       fmt::format("expected two columns, {}, got '{}'", kExpectedHeader, got));
    return false;
  }
  std::string message;
  const double distance_to_m =
      ParseUnitColumn(table.columns[0], "distance", kDistanceUnits, std::size(kDistanceUnits), &message);
  if (distance_to_m == 0.0) diagnostics->Error({path, header_line, 1}, kKey, message);
  const double value_to_m = ParseUnitColumn(table.columns[1], "value", kValueUnits, std::size(kValueUnits), &message);
  if (value_to_m == 0.0) diagnostics->Error({path, header_line, table.header_columns[1]}, kKey, message);
  if (!parsed || diagnostics->error_count() > errors_before) return false;

  if (table.rows.size() < 2) {
    diagnostics->Error(
        {path, table.row_lines.empty() ? header_line : table.row_lines.back(), 1}, kKey,
        fmt::format("too few samples; expected at least 2 data rows after the header, got {}", table.rows.size()));
    return false;
  }
  spec->s.reserve(table.rows.size());
  spec->value.reserve(table.rows.size());
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const double d = table.rows[i][0];
    if (i > 0 && !(d > table.rows[i - 1][0])) {
      diagnostics->Error({path, table.row_lines[i], 1}, kKey,
                         fmt::format("the distance must increase strictly from row to row; expected more than {} "
                                     "(line {}), got {}",
                                     table.rows[i - 1][0], table.row_lines[i - 1], d));
      continue;
    }
    const double value_m = table.rows[i][1] * value_to_m;
    if (!(std::abs(value_m) <= kMaxIrregularity)) {
      diagnostics->Error({path, table.row_lines[i], table.header_columns[1]}, kKey,
                         fmt::format("not a track irregularity; expected |value| <= {} mm, got {} mm; hint: check the "
                                     "unit in the header ({})",
                                     1e3 * kMaxIrregularity, 1e3 * value_m, table.columns[1]));
      continue;
    }
    spec->s.push_back(d * distance_to_m + spec->s_offset);
    spec->value.push_back(table.rows[i][1] * value_to_m * spec->scale);
  }
  if (diagnostics->error_count() > errors_before) {
    spec->s.clear();
    spec->value.clear();
    return false;
  }
  return true;
}

}  // namespace ferro::io
