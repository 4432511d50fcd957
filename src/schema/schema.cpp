#include "schema/schema.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "schema/csv_table.h"
#include "schema/override.h"
#include "schema/yaml_util.h"

namespace ferro::schema {

bool ParseOverrideArgument(const std::string& argument, Override* out, Diagnostics* diagnostics) {
  const size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    diagnostics->Error({internal::kSetFile, 0, 0}, "",
                       fmt::format("invalid override; expected key.path=value, e.g. "
                                   "rail_types.UIC60.E=210e9, got '{}'",
                                   argument));
    return false;
  }
  out->key_path = argument.substr(0, eq);
  out->value = argument.substr(eq + 1);
  return true;
}

std::vector<Override> ParseOverrideArguments(const std::vector<std::string>& arguments, Diagnostics* diagnostics) {
  std::vector<Override> overrides;
  for (const auto& argument : arguments) {
    Override o;
    if (ParseOverrideArgument(argument, &o, diagnostics)) overrides.push_back(o);
  }
  return overrides;
}

namespace {

using internal::FormatDouble;
using internal::JoinKeyPath;
using internal::YamlNode;

std::string ItemPath(const std::string& path, std::size_t i) { return fmt::format("{}[{}]", path, i); }

/* "(0, 600]", "≥ 0", "> 0", "≤ 5" or "" (any number). */
std::string RangeText(const Range& r) {
  const bool lo = std::isfinite(r.lo), hi = std::isfinite(r.hi);
  if (lo && hi)
    return fmt::format("{}{}, {}{}", r.lo_open ? "(" : "[", FormatDouble(r.lo), FormatDouble(r.hi),
                       r.hi_open ? ")" : "]");
  if (lo) return fmt::format("{} {}", r.lo_open ? ">" : "≥", FormatDouble(r.lo));
  if (hi) return fmt::format("{} {}", r.hi_open ? "<" : "≤", FormatDouble(r.hi));
  return "";
}

std::string NumberExpectation(const NumberField& f) {
  std::string s = f.noun;
  if (f.unit.name[0] != '\0') s += fmt::format(" in {}", f.unit.name);
  const std::string range = RangeText(f.range);
  if (!range.empty()) s += (range[0] == '(' || range[0] == '[') ? " within " + range : " " + range;
  if (f.alternative_doc[0] != '\0') s += fmt::format(" {}", f.alternative_doc);
  return s;
}

/* "within [0.05, 0.6]", "≤ 400 km/h": the usual values of a number, in its unit. */
std::string UsualText(const NumberField& f) {
  const std::string range = RangeText(f.usual);
  std::string s = (range[0] == '(' || range[0] == '[') ? "within " + range : range;
  if (f.unit.name[0] != '\0') s += fmt::format(" {}", f.unit.name);
  return s;
}

std::string IntegerExpectation(const IntegerField& f) {
  if (f.max >= 1000000000LL) return fmt::format("an integer ≥ {}", f.min);
  return fmt::format("an integer within [{}, {}]", f.min, f.max);
}

/* "a list of 3 numbers", "a list of loads", "a list of at least 1 track type", "a list of 1 to 8 …". */
std::string ListExpectation(const ListField& f) {
  if (f.min_items == f.max_items) return fmt::format("a list of {} {}s", f.min_items, f.item_noun);
  if (f.max_items < 1000000) return fmt::format("a list of {} to {} {}s", f.min_items, f.max_items, f.item_noun);
  if (f.min_items == 0) return fmt::format("a list of {}s", f.item_noun);
  if (f.min_items == 1) return fmt::format("a list of at least one {}", f.item_noun);
  return fmt::format("a list of at least {} {}s", f.min_items, f.item_noun);
}

bool InRange(double x, const Range& r) {
  if (r.lo_open ? !(x > r.lo) : !(x >= r.lo)) return false;
  if (r.hi_open ? !(x < r.hi) : !(x <= r.hi)) return false;
  return true;
}

std::string ResolvePath(const std::string& base_dir, const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path p(file);
  // Absolute, so that the resolved echo reads back from any folder.
  if (p.is_absolute() || base_dir.empty()) return fs::absolute(p).lexically_normal().string();
  return fs::absolute(fs::path(base_dir) / p).lexically_normal().string();
}

/* Lists the keys a declaration names, and the paths of the subsystem-file keys under it. */
class KeyCollector final : public Archive {
 public:
  explicit KeyCollector(std::string path = "") : path_(std::move(path)) {}
  std::vector<std::string> keys;
  std::vector<std::pair<std::string, std::vector<Override>*>> subsystems;

  void Number(const NumberField& f) override { keys.emplace_back(f.key); }
  void Integer(const IntegerField& f) override { keys.emplace_back(f.key); }
  void Bool(const BoolField& f) override { keys.emplace_back(f.key); }
  void Text(const TextField& f) override {
    keys.emplace_back(f.key);
    if (f.subsystem_overrides != nullptr) subsystems.emplace_back(JoinKeyPath(path_, f.key), f.subsystem_overrides);
  }
  void Map(const MapField& f) override {
    keys.emplace_back(f.key);
    KeyCollector inner(JoinKeyPath(path_, f.key));
    f.declare(&inner);
    subsystems.insert(subsystems.end(), inner.subsystems.begin(), inner.subsystems.end());
  }
  void List(const ListField& f) override { keys.emplace_back(f.key); }
  void NamedMaps(const NamedMapsField& f) override { keys.emplace_back(f.key); }
  void Check(const char*, const std::function<std::string()>&) override {}
  void Numbers(const NumbersField& f) override { keys.emplace_back(f.key); }
  void Optional(const OptionalField& f) override { f.declare(this); }
  void Variant(const VariantField& f) override {
    for (std::size_t i = 0; i < f.choices.size(); ++i) f.declare(i, this);
  }
  void Table(const TableField& f) override { keys.emplace_back(f.key); }

 private:
  std::string path_;
};

/* The shortest text of `si` in the file's unit that reads back as exactly `si` (1e3 · x printed
   in full may not: 91.05 mm read as 0.09105 m echoes as 91.05000000000001). */
std::string FileValueText(double si, const Unit& u) {
  const double file = si * u.from_si_mul;
  for (int digits = 1; digits <= 17; ++digits) {
    const std::string text = fmt::format("{:.{}g}", file, digits);
    const auto back = internal::ParseFiniteDouble(text);
    if (back && *back * u.to_si_mul / u.to_si_div == si) return FormatDouble(*back);
  }
  return FormatDouble(file);
}

/* "a list of 3 numbers in m", "3 rows of 3 numbers", "… or a map with keys {…}". */
std::string NumbersExpectation(const NumbersField& f) {
  const std::string shape = f.columns > 0 ? fmt::format("{} rows of {} numbers", f.count / f.columns, f.columns)
                                          : fmt::format("a list of {} numbers", f.count);
  std::string s = NumberExpectation(
      NumberField{.key = "", .value = nullptr, .noun = shape.c_str(), .unit = f.unit, .range = f.range});
  if (!f.components.empty()) s += fmt::format(" or a map with keys {}", internal::JoinBraced(f.components));
  return s;
}

/* "[1, 2, 3]", "[[1, 0], [0, 1]]", or the map of the components "{ixx: 1, …}". */
std::string NumbersText(const NumbersField& f) {
  if (!f.components.empty() && static_cast<std::size_t>(f.count) < f.components.size()) {
    std::string out = "{";
    for (std::size_t k = 0; k < f.components.size(); ++k)
      out += fmt::format("{}{}: {}", k ? ", " : "", f.components[k], FileValueText(f.values[k], f.unit));
    return out + "}";
  }
  std::string out = "[";
  for (int k = 0; k < f.count; ++k) {
    if (k > 0) out += ", ";
    if (f.columns > 0 && k % f.columns == 0) out += "[";
    out += FileValueText(f.values[k], f.unit);
    if (f.columns > 0 && k % f.columns == f.columns - 1) out += "]";
  }
  return out + "]";
}

/* Reads one map (or, for a scalar list item, one node under the key ""). */
class Reader final : public Archive {
 public:
  Reader(const YamlNode* node, std::string path, SourceLocation owner, Diagnostics* d, SourceMap* sources,
         bool scalar_item = false)
      : node_(node),
        path_(std::move(path)),
        owner_(std::move(owner)),
        d_(d),
        sources_(sources),
        scalar_item_(scalar_item) {}

  void Number(const NumberField& f) override {
    const YamlNode* v = Find(f.key, f.required);
    if (v == nullptr) return;
    if (f.parse_alternative && v->is_scalar() && f.parse_alternative(v->scalar, f.value)) return;
    const auto x = v->is_scalar() && !v->quoted ? internal::ParseFiniteDouble(v->scalar) : std::nullopt;
    if (!x || !InRange(*x, f.range)) {
      std::string hint;
      if (!x && v->is_scalar() && v->quoted && internal::ParseFiniteDouble(v->scalar))
        hint = "; hint: remove the quotes";
      if (x && f.hint[0] != '\0') hint = fmt::format("; hint: {}", f.hint);
      Error(v, f.key, fmt::format("expected {}, got {}{}", NumberExpectation(f), v->Describe(), hint));
      return;
    }
    if (!InRange(*x, f.usual))
      d_->Warning(v->where, KeyPath(f.key),
                  fmt::format("{}{} is accepted but unusual: expected {} usually ({}); check the value and its unit",
                              v->scalar, f.unit.name[0] != '\0' ? fmt::format(" {}", f.unit.name) : std::string(),
                              UsualText(f), f.usual_why));
    *f.value = *x * f.unit.to_si_mul / f.unit.to_si_div;
  }
  void Integer(const IntegerField& f) override {
    const YamlNode* v = Find(f.key, f.required);
    if (v == nullptr) return;
    const auto x = v->is_scalar() && !v->quoted ? internal::ParseInteger(v->scalar) : std::nullopt;
    if (!x || *x < f.min || *x > f.max) {
      Error(v, f.key, fmt::format("expected {}, got {}", IntegerExpectation(f), v->Describe()));
      return;
    }
    *f.value = static_cast<int>(*x);
  }
  void Bool(const BoolField& f) override {
    const YamlNode* v = Find(f.key, f.required);
    if (v == nullptr) return;
    for (const char* word : {"true", "True", "TRUE", "false", "False", "FALSE"}) {
      if (v->is_scalar() && !v->quoted && v->scalar == word) {
        *f.value = word[0] == 't' || word[0] == 'T';
        return;
      }
    }
    Error(v, f.key, fmt::format("expected true or false, got {}", v->Describe()));
  }
  void Text(const TextField& f) override {
    const YamlNode* v = Find(f.key, f.required);
    if (v == nullptr) return;
    if (!v->is_scalar() || (v->scalar.empty() && !f.allow_empty)) {
      Error(v, f.key, fmt::format("expected a non-empty text, got {}", v->Describe()));
      return;
    }
    if (!f.choices.empty() && std::find(f.choices.begin(), f.choices.end(), v->scalar) == f.choices.end()) {
      const auto close = internal::ClosestMatch(v->scalar, f.choices);
      Error(v, f.key,
            fmt::format("expected one of {}, got '{}'{}", internal::JoinBraced(f.choices), v->scalar,
                        close ? fmt::format("; hint: did you mean '{}'?", *close) : std::string()));
      return;
    }
    if (f.file_base_dir != nullptr) {
      const std::string resolved = ResolvePath(*f.file_base_dir, v->scalar);
      std::error_code ec;  // a name the file system refuses (too long, say) is a missing file, not a crash
      if (!std::filesystem::is_regular_file(resolved, ec)) {
        Error(v, f.key, fmt::format("expected an existing file, got '{}' (resolved to '{}')", v->scalar, resolved));
        return;
      }
      *f.value = resolved;
      return;
    }
    *f.value = v->scalar;
  }
  void Map(const MapField& f) override {
    const YamlNode* v = Find(f.key, f.required, true);
    if (v == nullptr) return;  // an optional map keeps its default presence
    if (f.present != nullptr) *f.present = true;
    const std::string path = JoinKeyPath(path_, f.key);
    if (f.absent_word != nullptr && v->is_scalar() && v->scalar == f.absent_word) {
      if (f.present != nullptr) *f.present = false;
      return;
    }
    if (f.ignore != nullptr && *f.ignore) {
      KeyCollector keys;
      f.declare(&keys);
      internal::CheckMapKeys(*v, path, keys.keys, d_);
      return;
    }
    ReadMap(*v, path, KeyWhere(f.key), f.declare, f.absent_word, d_, sources_);
  }
  void List(const ListField& f) override {
    const YamlNode* v = Find(f.key, f.required, true);
    if (v == nullptr) return;
    const std::string path = JoinKeyPath(path_, f.key);
    std::vector<const YamlNode*> items;
    if (v->is_sequence()) {
      for (const YamlNode& i : v->items) items.push_back(&i);
    } else if (v->is_scalar() && f.scalar_is_one_item) {
      items.push_back(v);
    } else if (!v->is_null()) {  // null: an empty list
      Error(v, f.key, fmt::format("expected {}, got {}", ListExpectation(f), v->Describe()));
      return;
    }
    if (items.size() < f.min_items || items.size() > f.max_items) {
      Error(v, f.key, fmt::format("expected {}, got {}", ListExpectation(f), v->Describe()));
      return;
    }
    f.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (sources_ != nullptr) sources_->Record(ItemPath(path, i), items[i]->where);
      const auto declare = [&f, i](Archive* a) { f.item(i, a); };
      ReadMap(*items[i], ItemPath(path, i), items[i]->where, declare, nullptr, d_, sources_);
    }
  }
  void NamedMaps(const NamedMapsField& f) override {
    const YamlNode* v = Find(f.key, f.required, true);
    if (v == nullptr) return;
    const std::string path = JoinKeyPath(path_, f.key);
    if (!v->is_map() && !v->is_null()) {
      Error(v, f.key, fmt::format("expected a map of {} names to their maps, got {}", f.item_noun, v->Describe()));
      return;
    }
    if (v->keys.size() < f.min_entries) {
      d_->Error(
          KeyWhere(f.key), path,
          fmt::format("expected at least {} {}{}, got {}", f.min_entries == 1 ? "one" : std::to_string(f.min_entries),
                      f.item_noun, f.min_entries == 1 ? "" : "s",
                      v->keys.empty() ? std::string("none") : std::to_string(v->keys.size())));
      return;
    }
    for (std::size_t k = 0; k < v->keys.size(); ++k) {
      const std::string& name = v->keys[k];
      const std::vector<std::string> existing = f.names();
      const std::string item_path = JoinKeyPath(path, name);
      if (sources_ != nullptr) sources_->Record(item_path, v->key_where[k]);
      // A name given again (the file and an override) updates the entry.
      const auto at = std::find(existing.begin(), existing.end(), name);
      const std::size_t i = at != existing.end() ? static_cast<std::size_t>(at - existing.begin()) : f.add(name);
      const auto declare = [&f, i](Archive* a) { f.item(i, a); };
      ReadMap(v->values[k], item_path, v->key_where[k], declare, nullptr, d_, sources_);
    }
  }
  void Check(const char* key, const std::function<std::string()>& check) override {
    const bool whole_map = key[0] == '\0';
    if (!whole_map && Get(key) == nullptr) return;
    const std::string message = check();
    if (message.empty()) return;
    d_->Error(whole_map ? owner_ : Get(key)->where, whole_map ? path_ : JoinKeyPath(path_, key), message);
  }
  void Numbers(const NumbersField& f) override {
    const YamlNode* v = Find(f.key, f.required);
    if (v == nullptr) return;
    const std::string path = KeyPath(f.key);
    if (v->is_map() && !f.components.empty()) {
      const auto declare = [&f](Archive* a) {
        for (std::size_t k = 0; k < f.components.size(); ++k)
          a->Number({.key = f.components[k].c_str(),
                     .value = &f.values[k],
                     .unit = f.unit,
                     .range = f.range,
                     .required = static_cast<int>(k) < f.required_components});
      };
      ReadMap(*v, path, KeyWhere(f.key), declare, nullptr, d_, sources_);
      return;
    }
    const std::size_t columns = f.columns > 0 ? static_cast<std::size_t>(f.columns) : 1;
    const std::size_t rows = static_cast<std::size_t>(f.count) / columns;
    if (!v->is_sequence() || v->items.size() != rows) {
      Error(v, f.key, fmt::format("expected {}, got {}", NumbersExpectation(f), v->Describe()));
      return;
    }
    const NumberField number{.key = "", .value = nullptr, .unit = f.unit, .range = f.range};
    for (std::size_t r = 0; r < rows; ++r) {
      const YamlNode& row = v->items[r];
      const std::string row_path = ItemPath(path, r);
      if (f.columns <= 0) {
        ReadNumber(row, row_path, number, &f.values[r]);
      } else if (!row.is_sequence() || row.items.size() != columns) {
        d_->Error(row.where, row_path, fmt::format("expected a list of {} numbers, got {}", columns, row.Describe()));
      } else {
        for (std::size_t c = 0; c < columns; ++c)
          ReadNumber(row.items[c], ItemPath(row_path, c), number, &f.values[r * columns + c]);
      }
    }
  }
  void Optional(const OptionalField& f) override {
    *f.present = Get(f.key) != nullptr;  // the file decides, whatever the flag said before
    if (*f.present) f.declare(this);
  }
  void Variant(const VariantField& f) override {
    const YamlNode* tag = Get(f.key);
    if (tag == nullptr || !tag->is_scalar()) return;
    const auto at = std::find(f.choices.begin(), f.choices.end(), tag->scalar);
    if (at == f.choices.end()) return;  // reported by the discriminator's own field
    const std::size_t chosen = static_cast<std::size_t>(at - f.choices.begin());
    std::vector<KeyCollector> keys(f.choices.size());
    for (std::size_t i = 0; i < f.choices.size(); ++i) f.declare(i, &keys[i]);
    const auto has = [&keys](std::size_t i, const std::string& key) {
      return std::find(keys[i].keys.begin(), keys[i].keys.end(), key) != keys[i].keys.end();
    };
    for (std::size_t k = 0; node_ != nullptr && node_->is_map() && k < node_->keys.size(); ++k) {
      const std::string& key = node_->keys[k];
      if (has(chosen, key)) continue;
      std::vector<std::string> owners;
      for (std::size_t i = 0; i < f.choices.size(); ++i)
        if (has(i, key)) owners.push_back(f.choices[i]);
      if (!owners.empty())
        d_->Error(node_->key_where[k], KeyPath(key.c_str()),
                  fmt::format("'{}' is not a key of a {} {}; it applies to {}", key, f.choices[chosen], f.noun,
                              internal::JoinBraced(owners)));
    }
    f.declare(chosen, this);
  }
  void Warn(const char* key, const std::function<std::string()>& check) override {
    if (Get(key) == nullptr) return;
    const std::string message = check();
    if (!message.empty()) d_->Warning(Get(key)->where, JoinKeyPath(path_, key), message);
  }
  void Locate(const char* key, SourceLocation* where) override {
    if (key[0] == '\0')
      *where = owner_;
    else if (const YamlNode* v = Get(key))
      *where = v->where;
  }
  void Table(const TableField& f) override {
    const YamlNode* v = Get(f.key);
    if (v == nullptr && f.required) d_->Error(owner_, path_, fmt::format("missing required key '{}'", f.key));
    if (v == nullptr) return;
    const std::string path = KeyPath(f.key);
    if (sources_ != nullptr) sources_->Record(path, v->is_scalar() ? v->where : KeyWhere(f.key));
    f.rows->clear();
    f.row_where->clear();
    f.file->clear();
    const std::string columns = fmt::format("{}", fmt::join(*f.columns, ", "));
    if (v->is_scalar()) {
      CsvTable table;
      *f.file = ResolvePath(f.base_dir != nullptr ? *f.base_dir : std::string(), v->scalar);
      if (!ReadCsvTable(*f.file, *f.columns, path, v->where, d_, &table)) return;
      *f.rows = std::move(table.rows);
      for (int line : table.row_lines) f.row_where->push_back({*f.file, line, 0});
      return;
    }
    if (!v->is_sequence()) {
      Error(v, f.key, fmt::format("expected a CSV file name or a list of rows [{}], got {}", columns, v->Describe()));
      return;
    }
    for (std::size_t i = 0; i < v->items.size(); ++i) {
      const YamlNode& row = v->items[i];
      if (!row.is_sequence() || row.items.size() != f.columns->size()) {
        d_->Error(row.where, ItemPath(path, i),
                  fmt::format("expected a row of {} numbers [{}], got {}", f.columns->size(), columns, row.Describe()));
        continue;
      }
      std::vector<double> values;
      for (std::size_t c = 0; c < row.items.size(); ++c) {
        const YamlNode& cell = row.items[c];
        const auto x = cell.is_scalar() && !cell.quoted ? internal::ParseFiniteDouble(cell.scalar) : std::nullopt;
        if (!x)
          d_->Error(cell.where, ItemPath(ItemPath(path, i), c),
                    fmt::format("expected a number, got {}", cell.Describe()));
        values.push_back(x.value_or(0.0));
      }
      f.rows->push_back(std::move(values));
      f.row_where->push_back(row.where);
    }
  }

  /* Reads `node` as the map `declare` names (or as one scalar if it names only the key ""). */
  static void ReadMap(const YamlNode& node, const std::string& path, const SourceLocation& owner,
                      const std::function<void(Archive*)>& declare, const char* absent_word, Diagnostics* d,
                      SourceMap* sources) {
    KeyCollector collector;
    declare(&collector);
    if (collector.keys.size() == 1 && collector.keys.front().empty()) {
      Reader r(&node, path, owner, d, sources, true);
      declare(&r);
      return;
    }
    if (!node.is_map() && !node.is_null()) {
      std::string expected = fmt::format("a map with keys {}", internal::JoinBraced(collector.keys));
      if (absent_word != nullptr) expected += fmt::format(" or '{}'", absent_word);
      d->Error(node.where, path, fmt::format("expected {}, got {}", expected, node.Describe()));
      return;
    }
    internal::CheckMapKeys(node, path, collector.keys, d);
    Reader r(&node, path, owner, d, sources);
    declare(&r);
  }

 private:
  const YamlNode* Get(const char* key) const {
    if (scalar_item_) return key[0] == '\0' ? node_ : nullptr;
    if (node_ == nullptr || !node_->is_map()) return nullptr;
    const int k = node_->FindKey(key);
    return k < 0 ? nullptr : &node_->values[static_cast<std::size_t>(k)];
  }
  SourceLocation KeyWhere(const char* key) const {
    if (scalar_item_ || node_ == nullptr || !node_->is_map()) return owner_;
    const int k = node_->FindKey(key);
    return k < 0 ? owner_ : node_->key_where[static_cast<std::size_t>(k)];
  }
  /* The value of `key`, recorded in the source map at the value (a scalar) or at the key (a map
     or list, whose value starts on the next line). */
  const YamlNode* Find(const char* key, bool required, bool at_key = false) {
    const YamlNode* v = Get(key);
    if (v == nullptr && required) d_->Error(owner_, path_, fmt::format("missing required key '{}'", key));
    if (v != nullptr && sources_ != nullptr) sources_->Record(KeyPath(key), at_key ? KeyWhere(key) : v->where);
    return v;
  }
  std::string KeyPath(const char* key) const { return key[0] == '\0' ? path_ : JoinKeyPath(path_, key); }
  /* One number of a list at `path`, checked against `f`'s range. */
  void ReadNumber(const YamlNode& v, const std::string& path, const NumberField& f, double* out) {
    const auto x = v.is_scalar() && !v.quoted ? internal::ParseFiniteDouble(v.scalar) : std::nullopt;
    if (!x || !InRange(*x, f.range)) {
      d_->Error(v.where, path, fmt::format("expected {}, got {}", NumberExpectation(f), v.Describe()));
      return;
    }
    *out = *x * f.unit.to_si_mul / f.unit.to_si_div;
  }
  void Error(const YamlNode* v, const char* key, std::string message) {
    d_->Error(v->where, KeyPath(key), std::move(message));
  }

  const YamlNode* node_;
  std::string path_;
  SourceLocation owner_;
  Diagnostics* d_;
  SourceMap* sources_;
  bool scalar_item_;
};

/* Writes the resolved YAML. A list item's first line gets the "- " of the item. */
class Echo final : public Archive {
 public:
  Echo(std::string* out, int indent) : out_(out), indent_(indent) {}
  /* For a scalar list item: the text, written by the caller into the flow list. */
  std::string scalar;
  bool dash_pending{false};

  void Number(const NumberField& f) override {
    const std::string alternative = f.format_alternative ? f.format_alternative(*f.value) : std::string();
    Line(f.key, alternative.empty() ? FileValueText(*f.value, f.unit) : alternative);
  }
  void Integer(const IntegerField& f) override { Line(f.key, fmt::format("{}", *f.value)); }
  void Bool(const BoolField& f) override { Line(f.key, *f.value ? "true" : "false"); }
  void Text(const TextField& f) override {
    if (f.value->empty() && !f.echo_when_empty) return;
    Line(f.key, internal::FormatYamlString(*f.value));
  }
  void Map(const MapField& f) override {
    if (f.present != nullptr && !*f.present) {
      if (f.absent_word != nullptr) Line(f.key, f.absent_word);
      return;
    }
    if (f.flow_style) {
      std::vector<std::string> entries;
      Echo inner(nullptr, 0);
      inner.flow_ = &entries;
      f.declare(&inner);
      Line(f.key, fmt::format("{{{}}}", fmt::join(entries, ", ")));
      return;
    }
    Line(f.key, "");
    Echo inner(out_, indent_ + 2);
    f.declare(&inner);
  }
  void List(const ListField& f) override {
    const std::size_t n = f.size();
    std::vector<std::string> scalars;
    bool all_scalar = true;
    for (std::size_t i = 0; i < n && all_scalar; ++i) {
      KeyCollector c;
      f.item(i, &c);
      all_scalar = c.keys.size() == 1 && c.keys.front().empty();
    }
    if (all_scalar && f.flow_style) {
      std::string text = "[";
      for (std::size_t i = 0; i < n; ++i) {
        Echo item(nullptr, 0);
        f.item(i, &item);
        text += fmt::format("{}{}", i ? ", " : "", item.scalar);
      }
      Line(f.key, text + "]");
      return;
    }
    Line(f.key, n == 0 ? "[]" : "");
    for (std::size_t i = 0; i < n; ++i) {
      Echo item(out_, indent_ + 4);
      item.dash_pending = true;
      f.item(i, &item);
      if (!item.scalar.empty()) *out_ += fmt::format("{:{}}- {}\n", "", indent_ + 2, item.scalar);
    }
  }
  void NamedMaps(const NamedMapsField& f) override {
    const std::vector<std::string> names = f.names();
    Line(f.key, names.empty() ? "{}" : "");
    for (std::size_t i = 0; i < names.size(); ++i) {
      *out_ += fmt::format("{:{}}{}:\n", "", indent_ + 2, internal::FormatYamlString(names[i]));
      Echo item(out_, indent_ + 4);
      f.item(i, &item);
    }
  }
  void Check(const char*, const std::function<std::string()>&) override {}
  void Numbers(const NumbersField& f) override { Line(f.key, NumbersText(f)); }
  void Optional(const OptionalField& f) override {
    if (*f.present) f.declare(this);
  }
  void Variant(const VariantField& f) override {
    const auto at = std::find(f.choices.begin(), f.choices.end(), *f.value);
    if (at != f.choices.end()) f.declare(static_cast<std::size_t>(at - f.choices.begin()), this);
  }
  void Table(const TableField& f) override {
    if (!f.file->empty()) {
      std::error_code ec;
      const std::filesystem::path abs = std::filesystem::absolute(*f.file, ec);
      Line(f.key, internal::FormatYamlString((ec ? std::filesystem::path(*f.file) : abs).lexically_normal().string()));
      return;
    }
    Line(f.key, f.rows->empty() ? "[]" : "");
    for (const std::vector<double>& row : *f.rows) {
      std::vector<std::string> cells;
      for (double x : row) cells.push_back(FormatDouble(x));
      *out_ += fmt::format("{:{}}- [{}]\n", "", indent_ + 2, fmt::join(cells, ", "));
    }
  }

 private:
  void Line(const char* key, const std::string& value) {
    if (key[0] == '\0') {
      scalar = value;
      return;
    }
    if (flow_ != nullptr) {
      flow_->push_back(fmt::format("{}: {}", key, value));
      return;
    }
    const std::string sep = value.empty() ? ":" : ": ";
    if (dash_pending) {
      *out_ += fmt::format("{:{}}- {}{}{}\n", "", indent_ - 2, key, sep, value);
      dash_pending = false;
    } else {
      *out_ += fmt::format("{:{}}{}{}{}\n", "", indent_, key, sep, value);
    }
  }

  std::string* out_;
  int indent_;
  std::vector<std::string>* flow_{nullptr};  // inside a flow-style map: its "key: value" entries
};

/* Markdown tables: one per map, rows in declaration order, nested maps after their parent. */
class Doc final : public Archive {
 public:
  Doc(std::string prefix, std::string path, std::vector<std::pair<std::string, std::string>>* tables)
      : prefix_(std::move(prefix)), path_(std::move(path)), tables_(tables) {}

  void Number(const NumberField& f) override {
    std::string type = "number";
    if (f.unit.name[0] != '\0') type += fmt::format(", {}", f.unit.name);
    const std::string range = RangeText(f.range);
    if (!range.empty()) type += ", " + range;
    if (f.alternative_doc[0] != '\0') type += fmt::format(", {}", f.alternative_doc);
    if (!RangeText(f.usual).empty()) type += fmt::format(" (usually {}: warned outside)", RangeText(f.usual));
    const std::string alternative = f.format_alternative ? f.format_alternative(*f.value) : std::string();
    if (!alternative.empty() && !f.required) {
      Row(f.key, type, fmt::format("`{}`", alternative), f.doc);
      return;
    }
    Row(f.key, type, f.required ? "required" : FileValueText(*f.value, f.unit), f.doc);
  }
  void Integer(const IntegerField& f) override {
    Row(f.key, IntegerExpectation(f).substr(3), f.required ? "required" : fmt::format("{}", *f.value), f.doc);
  }
  void Bool(const BoolField& f) override {
    Row(f.key, "true/false", f.required ? "required" : (*f.value ? "true" : "false"), f.doc);
  }
  void Text(const TextField& f) override {
    std::string type = "text";
    if (!f.choices.empty()) {
      type = "one of";
      for (std::size_t i = 0; i < f.choices.size(); ++i) type += fmt::format("{} `{}`", i ? "," : "", f.choices[i]);
    }
    if (f.file_base_dir != nullptr) type = "file (relative to this file)";
    std::string def = f.required ? "required" : (f.value->empty() ? "—" : fmt::format("`{}`", *f.value));
    Row(f.key, type, def, f.doc);
  }
  void Map(const MapField& f) override {
    const std::string path = JoinKeyPath(path_, f.key);
    std::string type = fmt::format("map, [below](#{})", Anchor(prefix_ + "-" + path));
    if (f.absent_word != nullptr) type += fmt::format(" or `{}`", f.absent_word);
    Row(f.key, type, f.required ? "required" : (f.present != nullptr && !*f.present ? "absent" : "see below"), f.doc);
    nested_.push_back(
        [prefix = prefix_, path, declare = f.declare](std::vector<std::pair<std::string, std::string>>* tables) {
          Doc inner(prefix, path, tables);
          declare(&inner);
          inner.Flush();
        });
  }
  void List(const ListField& f) override {
    const std::string path = JoinKeyPath(path_, f.key) + "[]";
    // An empty list gets one item to learn the items' type; its default stays the empty list.
    const std::size_t default_size = f.size();
    if (default_size == 0) f.resize(1);
    KeyCollector c;
    f.item(0, &c);
    const bool scalar = c.keys.size() == 1 && c.keys.front().empty();
    std::string type;
    if (scalar) {
      std::vector<std::pair<std::string, std::string>> scratch;
      Doc item(prefix_, "", &scratch);
      f.item(0, &item);
      type = fmt::format("list of {} ({})", f.item_noun, item.last_type_);
    } else {
      type = fmt::format("list of maps, [below](#{})", Anchor(prefix_ + "-" + path));
      nested_.push_back([prefix = prefix_, path, f](std::vector<std::pair<std::string, std::string>>* tables) {
        Doc inner(prefix, path, tables);
        f.item(0, &inner);
        inner.Flush();
      });
    }
    std::vector<std::string> defaults;
    for (std::size_t i = 0; i < default_size && scalar && !f.required; ++i) {
      Echo e(nullptr, 0);
      f.item(i, &e);
      defaults.push_back(e.scalar);
    }
    const std::string def = f.required ? std::string("required")
                            : scalar   ? fmt::format("`[{}]`", fmt::join(defaults, ", "))
                                       : std::string("—");
    Row(f.key, type, def, f.doc);
  }
  void NamedMaps(const NamedMapsField& f) override {
    const std::string path = JoinKeyPath(path_, f.key) + ".<name>";
    Row(f.key, fmt::format("map of {} names, each [below](#{})", f.item_noun, Anchor(prefix_ + "-" + path)),
        f.required ? "required" : "—", f.doc);
    nested_.push_back([prefix = prefix_, path, f](std::vector<std::pair<std::string, std::string>>* tables) {
      if (f.names().empty()) f.add("<name>");
      Doc inner(prefix, path, tables);
      f.item(0, &inner);
      inner.Flush();
    });
  }
  void Check(const char*, const std::function<std::string()>&) override {}
  void Numbers(const NumbersField& f) override {
    std::string type = f.columns > 0 ? fmt::format("{} rows of {} numbers", f.count / f.columns, f.columns)
                                     : fmt::format("list of {} numbers", f.count);
    if (!f.components.empty()) type += fmt::format(" or map {}", internal::JoinBraced(f.components));
    if (f.unit.name[0] != '\0') type += fmt::format(", {}", f.unit.name);
    const std::string range = RangeText(f.range);
    if (!range.empty()) type += ", " + range;
    Row(f.key, type, f.required ? "required" : fmt::format("`{}`", NumbersText(f)), f.doc);
  }
  void Optional(const OptionalField& f) override {
    const char* outer = absent_;
    absent_ = f.absent;
    f.declare(this);
    absent_ = outer;
  }
  /* One table per group of choices with the same keys, headed "path (key: a, b)". */
  void Variant(const VariantField& f) override {
    nested_.push_back([prefix = prefix_, path = path_, f](std::vector<std::pair<std::string, std::string>>* tables) {
      std::vector<std::vector<std::pair<std::string, std::string>>> per(f.choices.size());
      for (std::size_t i = 0; i < f.choices.size(); ++i) {
        Doc inner(prefix, path, &per[i]);
        f.declare(i, &inner);
        inner.Flush();
      }
      std::vector<bool> done(f.choices.size(), false);
      for (std::size_t i = 0; i < f.choices.size(); ++i) {
        if (done[i] || per[i].empty()) continue;
        std::vector<std::string> group;
        for (std::size_t j = i; j < f.choices.size(); ++j)
          if (!done[j] && per[j] == per[i]) {
            group.push_back(f.choices[j]);
            done[j] = true;
          }
        Doc inner(prefix, fmt::format("{} ({}: {})", path, f.key, fmt::join(group, ", ")), tables);
        f.declare(i, &inner);
        inner.Flush();
      }
    });
  }
  void Table(const TableField& f) override {
    Row(f.key,
        fmt::format("CSV file (relative to this file; header `{}`) or list of rows [{}]", fmt::join(*f.columns, ","),
                    fmt::join(*f.columns, ", ")),
        f.required ? "required" : "—", f.doc);
  }

  void Flush() {
    if (!rows_.empty()) tables_->emplace_back(path_, rows_);
    for (const auto& n : nested_) n(tables_);
  }
  static std::string Anchor(const std::string& path) {
    std::string a;
    for (char c : path)
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')
        a += c == '_' ? '_' : static_cast<char>(std::tolower(c));
    return a;
  }

 private:
  void Row(const char* key, const std::string& type, const std::string& def, const char* doc) {
    last_type_ = type;
    if (key[0] == '\0') return;
    rows_ += fmt::format("| `{}` | {} | {} | {} |\n", key, type, absent_ != nullptr ? std::string(absent_) : def, doc);
  }

  std::string prefix_;
  std::string path_;
  std::vector<std::pair<std::string, std::string>>* tables_;
  std::string rows_;
  std::string last_type_;
  std::vector<std::function<void(std::vector<std::pair<std::string, std::string>>*)>> nested_;
  const char* absent_{nullptr};  // the Default column inside an OptionalField
};

}  // namespace

void ReadSchema(const YamlNode& root, const std::string& file, const std::function<void(Archive*)>& declare,
                Diagnostics* diagnostics, SourceMap* sources) {
  Reader::ReadMap(root, "", SourceLocation{file, 1, 1}, declare, nullptr, diagnostics, sources);
}

bool ParseAndReadSchema(const std::string& yaml_text, const std::string& file, const std::vector<Override>& overrides,
                        const std::function<void(Archive*)>& declare, Diagnostics* diagnostics, SourceMap* sources) {
  YamlNode root;
  if (!internal::ParseYaml(yaml_text, file, diagnostics, &root)) return false;
  KeyCollector collector;
  declare(&collector);
  for (const Override& o : overrides) {
    bool handed_on = false;
    for (const auto& [path, into] : collector.subsystems) {
      const std::string& k = o.key_path;
      if (k.size() > path.size() + 1 && k.compare(0, path.size(), path) == 0 &&
          (k[path.size()] == '.' || k[path.size()] == '[')) {
        into->push_back(Override{k.substr(path.size() + (k[path.size()] == '.' ? 1 : 0)), o.value});
        handed_on = true;
      }
    }
    if (!handed_on && !internal::ApplyOverride(o.key_path, o.value, &root, diagnostics)) return false;
  }
  if (root.is_null() && root.where.file == file) {
    diagnostics->Error({file, 0, 0}, "",
                       "the model file is empty; expected a map with the keys of docs/model-format.md, got nothing");
    return false;
  }
  ReadSchema(root, file, declare, diagnostics, sources);
  return true;
}

std::string EchoSchema(const std::function<void(Archive*)>& declare) {
  std::string out;
  Echo echo(&out, 0);
  declare(&echo);
  return out;
}

std::string DocumentSchema(const std::string& title, const std::function<void(Archive*)>& declare) {
  std::vector<std::pair<std::string, std::string>> tables;
  Doc doc(Doc::Anchor(title), "", &tables);
  declare(&doc);
  doc.Flush();
  std::string out = fmt::format("### {}\n\n", title);
  /* A table of plain keys (no nested maps) equal to one before it refers to that one. */
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const auto& [path, rows] = tables[i];
    const auto heading = [](const std::string& p) {
      return p.empty() ? std::string("top level") : fmt::format("`{}`", p);
    };
    out += fmt::format("<a id=\"{}\"></a>\n**{}**\n\n", Doc::Anchor(title + "-" + path), heading(path));
    std::size_t same = rows.find("](#") == std::string::npos ? 0 : i;
    while (same < i && tables[same].second != rows) ++same;
    if (same < i)
      out += fmt::format("The keys of [{}](#{}).\n\n", heading(tables[same].first),
                         Doc::Anchor(title + "-" + tables[same].first));
    else
      out += fmt::format("| Key | Type | Default | Meaning |\n|---|---|---|---|\n{}\n", rows);
  }
  return out;
}

void ExactlyOne(Archive* a, const std::vector<std::pair<const char*, const bool*>>& keys) {
  a->Check("", [keys] {
    std::vector<std::string> all, given;
    for (const auto& [key, present] : keys) {
      all.emplace_back(key);
      if (*present) given.emplace_back(key);
    }
    if (given.size() == 1) return std::string();
    return fmt::format("expected exactly one of {}, got {}", internal::JoinBraced(all),
                       given.empty() ? std::string("none") : internal::JoinBraced(given));
  });
}

}  // namespace ferro::schema
