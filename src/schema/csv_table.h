#pragma once
/// @file Numeric tables in CSV files, for the long tables of a model file (the rail geometry of
/// the paper's Table 1). The format is deliberately small:
///   - UTF-8 text, fields separated by ',', surrounding blanks ignored, "\n" or "\r\n" line ends;
///   - blank lines and lines whose first non-blank character is '#' are comments;
///   - the first other line is the header (column names), required;
///   - every following line holds exactly one finite decimal number per column.
/// No quoting (there are no text cells). Every problem is reported with the CSV file's line
/// and column (docs/style.md §5), and reading goes on so that all problems are listed at once
/// (at most kMaxCsvErrorsPerFile per file).

#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostics.h"

namespace ferro::schema {

/// Upper bound of the problems reported for one CSV file; one more line says the rest were
/// suppressed.
inline constexpr int kMaxCsvErrorsPerFile = 20;

/// A numeric table read from CSV.
struct CsvTable {
  std::string file{};                       ///< The file the table was read from.
  std::vector<std::string> columns{};       ///< Header names, in file order.
  std::vector<std::vector<double>> rows{};  ///< (n_rows x n_columns) values.
  std::vector<int> row_lines{};             ///< (n_rows) 1-based line of each row in `file`.
  int header_line{0};                       ///< 1-based line of the header (0: none).
  std::vector<int> header_columns{};        ///< 1-based column of each header cell.
};

/// Parses CSV `text`; `file` names it in messages and `key_path` is the model-file key that
/// referenced it (e.g. "geometry.rails.right").
/// @param expected_columns if not empty, the header must list exactly these names, in order.
/// @returns true if no problem was found; `out` then holds the table.
bool ParseCsvTable(std::string_view text, const std::string& file, const std::vector<std::string>& expected_columns,
                   const std::string& key_path, Diagnostics* diagnostics, CsvTable* out);

/// The whole file at `path` as text, for the readers of data files. On failure returns false with
/// the reason in `why` ("no such file", "not a regular file", or the system's reason for a read
/// error); `missing` is true for the first two.
bool ReadWholeFile(const std::string& path, std::string* text, std::string* why, bool* missing);

/// Reads and parses the CSV file at `path`. If the file cannot be read the error is located at
/// `referenced_from` (the model-file value that named it).
bool ReadCsvTable(const std::string& path, const std::vector<std::string>& expected_columns,
                  const std::string& key_path, const SourceLocation& referenced_from, Diagnostics* diagnostics,
                  CsvTable* out);

}  // namespace ferro::schema
