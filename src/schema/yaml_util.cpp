#include "schema/yaml_util.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace ferro::schema::internal {
namespace {

/* yaml-cpp marks are 0-based; ours are 1-based with 0 meaning "unknown". */
SourceLocation MakeLocation(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

/* The most nodes a document may expand to. yaml-cpp shares an aliased node; the tree here copies
   it, so a few lines of nested aliases (`b: [*a, *a, …]`) would otherwise ask for gigabytes. */
constexpr long kMaxYamlNodes = 2'000'000;

/* The nodes still allowed, and the top-level key being read: an aliased node carries its
   anchor's location, so the key that expands too far is the place to report. */
struct ExpansionBudget {
  long nodes{kMaxYamlNodes};
  SourceLocation top_key{};
  std::string top_path{};
};

/* Converts a yaml-cpp node. If `fixed` is set, every node is located there (overrides).
   At the end of `budget` the conversion stops with one error. */
void Convert(const YAML::Node& node, const std::string& file, const SourceLocation* fixed, const std::string& path,
             Diagnostics* diagnostics, YamlNode* out, ExpansionBudget* budget) {
  out->where = fixed != nullptr ? *fixed : MakeLocation(file, node.Mark());
  if (budget->nodes <= 0) return;
  if (--budget->nodes == 0) {
    diagnostics->Error(budget->top_key.file.empty() ? out->where : budget->top_key,
                       budget->top_path.empty() ? path : budget->top_path,
                       fmt::format("the document is too large; expected at most {} values once its aliases (*name) "
                                   "are expanded, got more; hint: write the values out, or use fewer nested aliases",
                                   kMaxYamlNodes));
    return;
  }
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: out->kind = YamlNode::Kind::kNull; return;
    case YAML::NodeType::Scalar: {
      out->kind = YamlNode::Kind::kScalar;
      out->scalar = node.Scalar();
      const std::string& tag = node.Tag();
      out->quoted = tag == "!" || tag == "tag:yaml.org,2002:str";
      return;
    }
    case YAML::NodeType::Sequence: {
      out->kind = YamlNode::Kind::kSequence;
      int i = 0;
      for (const YAML::Node& item : node) {
        YamlNode converted;
        Convert(item, file, fixed, fmt::format("{}[{}]", path, i), diagnostics, &converted, budget);
        if (budget->nodes <= 0) return;
        out->items.push_back(std::move(converted));
        ++i;
      }
      return;
    }
    case YAML::NodeType::Map: {
      out->kind = YamlNode::Kind::kMap;
      for (auto it = node.begin(); it != node.end(); ++it) {
        const SourceLocation key_where = fixed != nullptr ? *fixed : MakeLocation(file, it->first.Mark());
        if (!it->first.IsScalar()) {
          diagnostics->Error(key_where, path, "expected a plain string as map key, got a complex key");
          continue;
        }
        const std::string key = it->first.Scalar();
        const std::string child_path = path.empty() ? key : path + "." + key;
        const int previous = out->FindKey(key);
        if (previous >= 0) {
          diagnostics->Error(key_where, child_path,
                             fmt::format("duplicate key '{}'; expected each key once, got a second definition "
                                         "(the first is at line {}); hint: remove one of them",
                                         key, out->key_where[previous].line));
          continue;
        }
        YamlNode value;
        if (path.empty()) {
          budget->top_key = key_where;
          budget->top_path = child_path;
        }
        Convert(it->second, file, fixed, child_path, diagnostics, &value, budget);
        if (budget->nodes <= 0) return;
        /* A null value ("key:" with nothing after it) is best located at its key. */
        if (value.is_null()) value.where = key_where;
        out->keys.push_back(key);
        out->key_where.push_back(key_where);
        out->values.push_back(std::move(value));
      }
      return;
    }
  }
}

bool ParseWithYamlCpp(const std::string& text, const std::string& file, const SourceLocation* fixed,
                      const std::string& key_path, const std::string& what, Diagnostics* diagnostics, YamlNode* out) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    const SourceLocation where = fixed != nullptr ? *fixed : MakeLocation(file, e.mark);
    diagnostics->Error(where, key_path, fmt::format("{}: {}", what, e.msg));
    return false;
  } catch (const YAML::Exception& e) {
    const SourceLocation where = fixed != nullptr ? *fixed : MakeLocation(file, e.mark);
    diagnostics->Error(where, key_path, fmt::format("{}: {}", what, e.msg));
    return false;
  }
  *out = YamlNode{};
  ExpansionBudget budget;
  Convert(root, file, fixed, key_path, diagnostics, out, &budget);
  if (budget.nodes <= 0) return false;
  if (out->is_null() && fixed == nullptr) out->where = {file, 1, 1};
  return true;
}

std::string PathOf(const std::vector<KeyPathStep>& steps, size_t count) {
  std::string path;
  for (size_t i = 0; i < count; ++i) {
    if (steps[i].index >= 0) {
      path += fmt::format("[{}]", steps[i].index);
    } else {
      if (!path.empty()) path += '.';
      path += steps[i].key;
    }
  }
  return path;
}

char Lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

}  // namespace

int YamlNode::FindKey(std::string_view key) const {
  for (size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == key) return static_cast<int>(i);
  }
  return -1;
}

std::string YamlNode::Describe() const {
  switch (kind) {
    case Kind::kNull: return "nothing (null)";
    case Kind::kScalar: return quoted ? fmt::format("the string \"{}\"", scalar) : fmt::format("'{}'", scalar);
    case Kind::kMap: return "a map";
    case Kind::kSequence: return fmt::format("a sequence of {} item{}", items.size(), items.size() == 1 ? "" : "s");
  }
  return "?";
}

bool ParseYaml(const std::string& text, const std::string& file, Diagnostics* diagnostics, YamlNode* out) {
  return ParseWithYamlCpp(text, file, nullptr, "", "YAML syntax error", diagnostics, out);
}

bool ParseYamlValue(const std::string& text, const SourceLocation& where, const std::string& key_path,
                    Diagnostics* diagnostics, YamlNode* out) {
  return ParseWithYamlCpp(text, where.file, &where, key_path, fmt::format("YAML syntax error in the value '{}'", text),
                          diagnostics, out);
}

bool ParseKeyPath(std::string_view path, std::vector<KeyPathStep>* steps, std::string* error) {
  steps->clear();
  size_t i = 0;
  const auto fail = [&](const std::string& why) {
    *error = why;
    steps->clear();
    return false;
  };
  if (path.empty()) return fail("the key path is empty");
  bool expect_key = true;
  while (i < path.size()) {
    if (path[i] == '[') {
      if (steps->empty()) return fail("an index must follow a key");
      const size_t close = path.find(']', i);
      if (close == std::string_view::npos) return fail("'[' without ']'");
      const std::optional<long long> index = ParseInteger(path.substr(i + 1, close - i - 1));
      if (!index || *index < 0 || *index > 1000000) {
        return fail(fmt::format("'{}' is not an index >= 0", path.substr(i + 1, close - i - 1)));
      }
      steps->push_back({"", static_cast<int>(*index)});
      i = close + 1;
      expect_key = false;
      continue;
    }
    if (path[i] == '.') {
      if (expect_key) return fail("empty key before '.'");
      ++i;
      expect_key = true;
      if (i == path.size()) return fail("empty key after '.'");
      continue;
    }
    if (!expect_key) return fail("expected '.' or '[' after ']'");
    const size_t end = path.find_first_of(".[]", i);
    const std::string_view key = path.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i);
    if (key.empty()) return fail("empty key");
    steps->push_back({std::string(key), -1});
    i += key.size();
    expect_key = false;
  }
  return true;
}

bool ApplyOverride(const std::string& key_path, const std::string& value, YamlNode* root, Diagnostics* diagnostics) {
  const SourceLocation set_where{kSetFile, 0, 0};
  std::vector<KeyPathStep> steps;
  std::string why;
  if (!ParseKeyPath(key_path, &steps, &why)) {
    diagnostics->Error(set_where, key_path,
                       fmt::format("invalid key path ({}); expected keys separated by '.' with "
                                   "optional [index], e.g. static_loads[0].s, got '{}'",
                                   why, key_path));
    return false;
  }
  YamlNode parsed;
  if (!ParseYamlValue(value, set_where, key_path, diagnostics, &parsed)) return false;

  YamlNode* node = root;
  for (size_t i = 0; i < steps.size(); ++i) {
    const KeyPathStep& step = steps[i];
    const std::string prefix = PathOf(steps, i);
    if (step.index < 0) {
      if (node->is_null()) node->kind = YamlNode::Kind::kMap;
      if (!node->is_map()) {
        diagnostics->Error(set_where, prefix.empty() ? key_path : prefix,
                           fmt::format("cannot set key '{}' here; expected a map, got {}", step.key, node->Describe()));
        return false;
      }
      int k = node->FindKey(step.key);
      if (k < 0) {
        node->keys.push_back(step.key);
        node->key_where.push_back(set_where);
        YamlNode created;
        created.where = set_where;
        node->values.push_back(std::move(created));
        k = static_cast<int>(node->keys.size()) - 1;
      }
      node = &node->values[k];
    } else {
      if (node->is_null()) node->kind = YamlNode::Kind::kSequence;
      if (!node->is_sequence()) {
        diagnostics->Error(
            set_where, prefix,
            fmt::format("cannot index with [{}]; expected a sequence, got {}", step.index, node->Describe()));
        return false;
      }
      const int size = static_cast<int>(node->items.size());
      if (step.index > size) {
        diagnostics->Error(set_where, prefix,
                           fmt::format("index out of range; expected an index in [0, {}] ({} appends an item), "
                                       "got {}",
                                       size, size, step.index));
        return false;
      }
      if (step.index == size) {
        YamlNode created;
        created.where = set_where;
        node->items.push_back(std::move(created));
      }
      node = &node->items[step.index];
    }
  }
  *node = std::move(parsed);
  return true;
}

std::string JoinKeyPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

bool CheckMapKeys(const YamlNode& node, const std::string& path, const std::vector<std::string>& allowed,
                  Diagnostics* diagnostics) {
  if (!node.is_map() && !node.is_null()) {
    diagnostics->Error(node.where, path,
                       fmt::format("expected a map with keys {}, got {}", JoinBraced(allowed), node.Describe()));
    return false;
  }
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const std::string& key = node.keys[i];
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    if (const auto match = ClosestMatch(key, allowed)) {
      diagnostics->Error(node.key_where[i], path, fmt::format("unknown key '{}' (did you mean '{}'?)", key, *match));
    } else {
      diagnostics->Error(node.key_where[i], path,
                         fmt::format("unknown key '{}'; expected one of {}", key, JoinBraced(allowed)));
    }
  }
  return true;
}

std::optional<double> ParseFiniteDouble(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  /* from_chars also accepts "inf" and "nan": those are rejected as non-finite below. */
  const char c = text.front();
  if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.')) return std::nullopt;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> ParseInteger(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value, 10);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::string FormatDouble(double value) { return fmt::format("{}", value); }

std::string FormatYamlString(std::string_view text) {
  bool plain = !text.empty() && (std::isalpha(static_cast<unsigned char>(text.front())) || text.front() == '_');
  for (const char c : text) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/';
    plain = plain && ok;
  }
  if (plain) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(), Lower);
    static const char* const kReserved[] = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "nan", "inf"};
    for (const char* reserved : kReserved) plain = plain && lower != reserved;
  }
  if (plain) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace ferro::schema::internal
