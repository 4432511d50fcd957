#include "schema/csv_table.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/text.h"
#include "schema/yaml_util.h"

namespace ferro::schema {
namespace {

struct Cell {
  std::string_view text{};
  int column{1};  // 1-based character column of the cell's first non-blank character.
};

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view Trim(std::string_view s, int* leading = nullptr) {
  size_t b = 0;
  while (b < s.size() && IsBlank(s[b])) ++b;
  size_t e = s.size();
  while (e > b && IsBlank(s[e - 1])) --e;
  if (leading != nullptr) *leading = static_cast<int>(b);
  return s.substr(b, e - b);
}

std::vector<Cell> SplitCells(std::string_view line) {
  std::vector<Cell> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const std::string_view raw =
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    int leading = 0;
    const std::string_view text = Trim(raw, &leading);
    cells.push_back({text, static_cast<int>(start) + leading + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string JoinColumns(const std::vector<std::string>& columns) {
  std::string out;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) out += ',';
    out += columns[i];
  }
  return out;
}

}  // namespace

bool ParseCsvTable(std::string_view text, const std::string& file, const std::vector<std::string>& expected_columns,
                   const std::string& key_path, Diagnostics* diagnostics, CsvTable* out) {
  *out = CsvTable{};
  out->file = file;
  int errors = 0;
  /* Reports a problem unless too many were reported already. */
  const auto report = [&](const SourceLocation& where, const std::string& message) {
    ++errors;
    if (errors <= kMaxCsvErrorsPerFile) diagnostics->Error(where, key_path, message);
    if (errors == kMaxCsvErrorsPerFile + 1) {
      diagnostics->Error(where, key_path,
                         fmt::format("further problems in this file are not reported (more than "
                                     "{}); fix the ones above first",
                                     kMaxCsvErrorsPerFile));
    }
  };
  text = WithoutByteOrderMark(text);

  bool have_header = false;
  int line_number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view trimmed = Trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;

    const std::vector<Cell> cells = SplitCells(line);
    if (!have_header) {
      have_header = true;
      out->header_line = line_number;
      for (const Cell& cell : cells) {
        out->columns.emplace_back(cell.text);
        out->header_columns.push_back(cell.column);
      }
      if (!expected_columns.empty() && out->columns != expected_columns) {
        report({file, line_number, 1}, fmt::format("unexpected CSV header; expected '{}', got '{}'",
                                                   JoinColumns(expected_columns), std::string(trimmed)));
        return false;
      }
      continue;
    }
    if (cells.size() != out->columns.size()) {
      report({file, line_number, 1}, fmt::format("wrong number of columns; expected {} (as in the header '{}'), got {}",
                                                 out->columns.size(), JoinColumns(out->columns), cells.size()));
      continue;
    }
    std::vector<double> row(cells.size(), 0.0);
    bool row_ok = true;
    for (size_t c = 0; c < cells.size(); ++c) {
      const std::optional<double> value = internal::ParseFiniteDouble(cells[c].text);
      if (!value) {
        report({file, line_number, cells[c].column}, fmt::format("column '{}': expected a finite number, got '{}'",
                                                                 out->columns[c], std::string(cells[c].text)));
        row_ok = false;
        continue;
      }
      row[c] = *value;
    }
    if (!row_ok) continue;
    out->rows.push_back(std::move(row));
    out->row_lines.push_back(line_number);
  }
  if (!have_header) {
    report({file, 0, 0},
           fmt::format("the file has no header line; expected a header '{}' and data rows, got "
                       "an empty file",
                       expected_columns.empty() ? std::string("<column names>") : JoinColumns(expected_columns)));
  }
  return errors == 0;
}

bool ReadWholeFile(const std::string& path, std::string* text, std::string* why, bool* missing) {
  std::error_code ec;
  *missing = !std::filesystem::is_regular_file(path, ec);
  if (*missing) {
    *why = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  if (in) buffer << in.rdbuf();
  if (!in || in.bad()) {
    *why = std::strerror(errno);
    return false;
  }
  *text = buffer.str();
  return true;
}

bool ReadCsvTable(const std::string& path, const std::vector<std::string>& expected_columns,
                  const std::string& key_path, const SourceLocation& referenced_from, Diagnostics* diagnostics,
                  CsvTable* out) {
  *out = CsvTable{};
  std::string text, why;
  bool missing = false;
  if (!ReadWholeFile(path, &text, &why, &missing)) {
    diagnostics->Error(
        referenced_from, key_path,
        fmt::format("cannot read the CSV file ({}); expected a readable CSV file, got '{}'{}", why, path,
                    missing ? "; hint: relative paths are resolved against the model file's folder" : ""));
    return false;
  }
  return ParseCsvTable(text, path, expected_columns, key_path, diagnostics, out);
}

}  // namespace ferro::schema
