#include "io/acceleration_file.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "schema/csv_table.h"

namespace ferro::io {
namespace {

constexpr const char* kKey = "comfort.record";
constexpr const char* kExpectedHeader =
    "a header naming t_<unit>, ax_<unit>, ay_<unit>, az_<unit> with time unit s or ms and acceleration unit "
    "m_s2, cm_s2 or g (e.g. 't_s,ax_m_s2,ay_m_s2,az_m_s2')";
constexpr double kStandardGravity = 9.80665;  // m/s², the unit g

struct Unit {
  std::string_view name;
  double to_si;
};
constexpr Unit kTimeUnits[] = {{"s", 1.0}, {"ms", 1.0e-3}};
constexpr Unit kAccelerationUnits[] = {{"m_s2", 1.0}, {"cm_s2", 1.0e-2}, {"g", kStandardGravity}};
constexpr std::array<std::string_view, 4> kQuantities = {"t", "ax", "ay", "az"};

std::string UnitList(const Unit* units, size_t n) {
  std::string list;
  for (size_t i = 0; i < n; ++i) list += (i == 0 ? "" : ", ") + std::string(units[i].name);
  return list;
}

}  // namespace

bool ParseAccelerationRecord(std::string_view text, const std::string& file, Diagnostics* diagnostics,
                             AccelerationRecord* out) {
  *out = AccelerationRecord{};
  out->file = file;
  schema::CsvTable table;
  const int errors_before = diagnostics->error_count();
  const bool parsed = schema::ParseCsvTable(text, file, {}, kKey, diagnostics, &table);
  if (table.header_line == 0) {
    if (diagnostics->error_count() == errors_before)
      diagnostics->Error({file, 0, 0}, kKey,
                         fmt::format("the file has no header; expected {}, got none", kExpectedHeader));
    return false;
  }

  // 1. The header: each quantity once, with a known unit.
  std::array<int, 4> index{-1, -1, -1, -1};
  std::array<double, 4> to_si{0.0, 0.0, 0.0, 0.0};
  for (size_t c = 0; c < table.columns.size(); ++c) {
    const std::string& name = table.columns[c];
    const SourceLocation where{file, table.header_line, table.header_columns[c]};
    const size_t underscore = name.find('_');
    const std::string_view quantity = std::string_view(name).substr(0, underscore);
    int q = -1;
    for (int i = 0; i < 4; ++i)
      if (quantity == kQuantities[i]) q = i;
    if (q < 0) {
      diagnostics->Error(
          where, kKey,
          fmt::format("unknown column '{}'; expected {}; hint: remove other columns", name, kExpectedHeader));
      continue;
    }
    if (underscore == std::string::npos || underscore + 1 == name.size()) {
      diagnostics->Error(where, kKey,
                         fmt::format("column '{}' states no unit; expected {}, got '{}'", name, kExpectedHeader, name));
      continue;
    }
    if (index[q] >= 0) {
      diagnostics->Error(where, kKey,
                         fmt::format("column '{}' repeats the quantity '{}' of column {}; expected each of "
                                     "t, ax, ay, az once, got '{}' twice",
                                     name, std::string(quantity), index[q] + 1, std::string(quantity)));
      continue;
    }
    const std::string_view unit = std::string_view(name).substr(underscore + 1);
    const Unit* units = q == 0 ? kTimeUnits : kAccelerationUnits;
    const size_t n_units = q == 0 ? std::size(kTimeUnits) : std::size(kAccelerationUnits);
    double factor = 0.0;
    for (size_t u = 0; u < n_units; ++u)
      if (units[u].name == unit) factor = units[u].to_si;
    if (factor == 0.0) {
      diagnostics->Error(
          where, kKey,
          fmt::format("unknown {} unit '{}'; expected one of {}, got '{}'", q == 0 ? "time" : "acceleration",
                      std::string(unit), UnitList(units, n_units), name));
      continue;
    }
    index[q] = static_cast<int>(c);
    to_si[q] = factor;
  }
  std::string got;
  for (const auto& c : table.columns) got += (got.empty() ? "" : ",") + c;
  for (int q = 0; q < 4; ++q) {
    if (index[q] >= 0) continue;
    bool named = false;  // reported above as a column without (known) unit or repeated
    for (const auto& c : table.columns)
      if (c.substr(0, c.find('_')) == kQuantities[q]) named = true;
    if (!named)
      diagnostics->Error({file, table.header_line, 1}, kKey,
                         fmt::format("missing column '{}_<unit>'; expected {}, got '{}'", std::string(kQuantities[q]),
                                     kExpectedHeader, got));
  }
  if (!parsed || diagnostics->error_count() > errors_before) return false;

  // 2. The rows: at least 2, time strictly increasing with a uniform step.
  const Eigen::Index n = static_cast<Eigen::Index>(table.rows.size());
  if (n < 2) {
    diagnostics->Error({file, n == 0 ? table.header_line : table.row_lines.back(), 1}, kKey,
                       fmt::format("too few samples; expected at least 2 data rows after the header, got {}", n));
    return false;
  }
  VecX* columns[4] = {&out->t_s, &out->ax_m_s2, &out->ay_m_s2, &out->az_m_s2};
  for (int q = 0; q < 4; ++q) {
    columns[q]->resize(n);
    for (Eigen::Index k = 0; k < n; ++k) (*columns[q])[k] = table.rows[k][index[q]] * to_si[q];
  }
  const VecX& t = out->t_s;
  const int time_column = table.header_columns[index[0]];
  for (Eigen::Index k = 1; k < n; ++k) {
    if (t[k] > t[k - 1]) continue;
    diagnostics->Error({file, table.row_lines[k], time_column}, kKey,
                       fmt::format("the time must increase strictly from row to row; expected more than {} s (line "
                                   "{}), got {} s",
                                   t[k - 1], table.row_lines[k - 1], t[k]));
    return false;
  }
  // The reference step is the median (one odd step does not move it), so the first row whose
  // step is off is the one reported.
  VecX steps = t.tail(n - 1) - t.head(n - 1);
  VecX sorted = steps;
  std::nth_element(sorted.data(), sorted.data() + (n - 1) / 2, sorted.data() + (n - 1));
  const double median_step = sorted[(n - 1) / 2];
  for (Eigen::Index k = 1; k < n; ++k) {
    if (std::abs(steps[k - 1] - median_step) <= kAccelerationStepTolerance * median_step) continue;
    diagnostics->Error(
        {file, table.row_lines[k], time_column}, kKey,
        fmt::format("the sampling is not uniform; expected a time step of {} s ± {} % (the median "
                    "step), got {} s after line {}; hint: resample the record to a constant rate",
                    median_step, 100.0 * kAccelerationStepTolerance, steps[k - 1], table.row_lines[k - 1]));
    return false;
  }
  const double mean_step = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  out->fs_hz = 1.0 / mean_step;
  return true;
}

bool ReadAccelerationRecord(const std::string& path, Diagnostics* diagnostics, AccelerationRecord* out) {
  std::string text, why;
  bool missing = false;
  if (!schema::ReadWholeFile(path, &text, &why, &missing)) {
    diagnostics->Error(
        {path, 0, 0}, kKey,
        fmt::format("cannot read the acceleration record ({}); expected a readable CSV file, got '{}'", why, path));
    return false;
  }
  return ParseAccelerationRecord(text, path, diagnostics, out);
}

}  // namespace ferro::io
