#pragma once
/// @file Helpers for reading model files: a YAML tree that remembers where every key and value
/// came from, `--set key=value` overrides applied on that tree, strict scalar conversion, the
/// "did you mean" hint, and YAML-safe formatting of numbers and strings.
///
/// Why an own tree rather than YAML::Node: overrides must be applied before conversion and
/// must report their values as coming from "<--set>", duplicate keys must be detected, and a
/// quoted scalar ("200e9") must stay a string. yaml-cpp stays a private dependency of io/.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostics.h"
#include "common/text.h"

namespace ferro::schema::internal {

/* The file name used for values given on the command line with --set. */
inline constexpr const char* kSetFile = "<--set>";

/* One node of a parsed YAML document. Maps keep their document order. */
struct YamlNode {
  enum class Kind { kNull, kScalar, kMap, kSequence };
  Kind kind{Kind::kNull};
  std::string scalar{}; /* kScalar: the text. */
  bool quoted{false};   /* kScalar: quoted or block scalar, i.e. always a string. */
  SourceLocation where{};
  /* kMap: parallel arrays, in document order. */
  std::vector<std::string> keys{};
  std::vector<SourceLocation> key_where{};
  std::vector<YamlNode> values{};
  /* kSequence. */
  std::vector<YamlNode> items{};

  bool is_null() const { return kind == Kind::kNull; }
  bool is_scalar() const { return kind == Kind::kScalar; }
  bool is_map() const { return kind == Kind::kMap; }
  bool is_sequence() const { return kind == Kind::kSequence; }

  /* The index of `key` in a map, or -1. */
  int FindKey(std::string_view key) const;

  /* A short description for "got ..." in messages: 'text' for a scalar, "a map", "a sequence
     of N items" or "nothing (null)". */
  std::string Describe() const;
};

/* Parses `text` as YAML; `file` names it in locations. A syntax error or a duplicate key is
   reported to `diagnostics` and makes the function return false. */
bool ParseYaml(const std::string& text, const std::string& file, Diagnostics* diagnostics, YamlNode* out);

/* Parses an override value; every node of the result is located at `where`. */
bool ParseYamlValue(const std::string& text, const SourceLocation& where, const std::string& key_path,
                    Diagnostics* diagnostics, YamlNode* out);

/* One step of a key path: a map key, or (index ≥ 0) a sequence index. */
struct KeyPathStep {
  std::string key{};
  int index{-1};
};

/* Splits "a.b[2].c" into steps; returns false and sets `error` if malformed. */
bool ParseKeyPath(std::string_view path, std::vector<KeyPathStep>* steps, std::string* error);

/* Sets the node at `key_path` to the YAML `value`, creating absent map keys (and a sequence
   item at index = size) on the way. Keys the schema does not know are not rejected here: the
   conversion reports them, located at "<--set>". Returns false after reporting a problem. */
bool ApplyOverride(const std::string& key_path, const std::string& value, YamlNode* root, Diagnostics* diagnostics);

/* The did-you-mean hint and braced lists (common/text.h). */
using ::ferro::ClosestMatch;
using ::ferro::EditDistance;
using ::ferro::JoinBraced;

/* "path.key" (just "key" at the top level). */
std::string JoinKeyPath(const std::string& path, const std::string& key);

/* The schema check of one map of a model file: `node` must be a map (null counts as empty), and
   each key outside `allowed` is an error at its line, with a did-you-mean hint when one is close.
   Returns false (after reporting it) if `node` is neither a map nor null. */
bool CheckMapKeys(const YamlNode& node, const std::string& path, const std::vector<std::string>& allowed,
                  Diagnostics* diagnostics);

/* A finite decimal number (optional sign, fraction, exponent); nullopt otherwise. */
std::optional<double> ParseFiniteDouble(std::string_view text);

/* A decimal integer; nullopt otherwise. */
std::optional<long long> ParseInteger(std::string_view text);

/* The shortest text that reads back as exactly `value`. */
std::string FormatDouble(double value);

/* `text` as a YAML scalar: plain if that reads back as the same string, else double-quoted. */
std::string FormatYamlString(std::string_view text);

}  // namespace ferro::schema::internal
