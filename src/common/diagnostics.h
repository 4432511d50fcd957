#pragma once
/// @file Diagnostics for user input: every problem carries the file, line and column it came
/// from and the key path, so that semantic errors found long after parsing still cite the line
/// (docs/style.md §5, after Drake's DiagnosticPolicy and MuJoCo's mjCError).
///
/// Message format:
///   <file>:<line>:<col>: error: <key.path>: <what is wrong>; expected <x>, got <y>[; hint: <h>]

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ferro {

/// Where a value came from. Lines and columns are 1-based; 0 means "not known"
/// (for example a value set on the command line with --set, where file is "<--set>").
struct SourceLocation {
  std::string file{};
  int line{0};
  int column{0};
};

/// One problem found in the user's input.
struct Diagnostic {
  enum class Severity { kError, kWarning };
  Severity severity{Severity::kError};
  SourceLocation where{};
  std::string key_path{};  ///< e.g. "rail_types.UIC60.E"
  std::string message{};   ///< what is wrong, expected, got, hint

  /// "<file>:<line>:<col>: error: <key>: <message>".
  std::string Format() const;
};

/// Collects every problem in an input, so a run fails once with all of them (never at the
/// first). Callers add an error and `return;` from the parsing function of that element.
class Diagnostics {
 public:
  void Error(const SourceLocation& where, std::string key_path, std::string message);
  void Warning(const SourceLocation& where, std::string key_path, std::string message);

  bool has_errors() const;
  int error_count() const;
  const std::vector<Diagnostic>& items() const { return items_; }

  /// The items recorded since the last call, marked reported: a command that reports after each
  /// stage (read, build, run) with one collection prints each item once.
  std::vector<Diagnostic> TakeUnreported();

  /// All diagnostics, one per line.
  std::string Format() const;

  /// Throws InputError with Format() if any error was recorded.
  void ThrowIfErrors() const;

 private:
  std::vector<Diagnostic> items_;
  std::size_t reported_{0};  ///< items_[0, reported_) were taken by TakeUnreported
};

/// Where each value of an input was written, by key path ("run.speed_kmh", "bodies[2].inertia"),
/// so that an engine compiling its spec reports a problem at the line of the key that caused it
/// (docs/style.md §5). The reader records every key it reads; list items are recorded by their index.
class SourceMap {
 public:
  void Record(const std::string& key_path, const SourceLocation& where);
  /// The location of `key_path`, else of its closest recorded parent ("a.b[2].c" → "a.b[2]" →
  /// "a.b" → "a"), else `fallback`.
  SourceLocation Where(const std::string& key_path, const SourceLocation& fallback = {}) const;

 private:
  std::vector<std::pair<std::string, SourceLocation>> entries_;
};

}  // namespace ferro
