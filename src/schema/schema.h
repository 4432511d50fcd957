#pragma once
/// @file One declaration per model-file schema, from which everything else about the file comes.
///
/// A schema is a function `void Declare(Archive* a, Spec* spec)` that names every key of the file
/// once, with its type, unit, range, default (the value `spec` holds when it is declared) and doc
/// text, in the style of Drake's name-value `Serialize()` archives and deal.II's `declare_entry`
/// with patterns. Four archives walk the same declaration:
///   - ReadSchema   fills the spec from a YAML tree: every error with file:line:col, key path and a
///                  did-you-mean hint, all errors collected; `--set` overrides applied first, and
///                  those aimed into a subsystem file (`--set contact.creep.mu=0.3` where `contact`
///                  names a file) handed on to that file's reader;
///   - EchoSchema   writes the resolved file (every key with its value, defaults included), which
///                  reads back as the same spec;
///   - DocumentSchema writes the key reference of docs/model-format.md;
///   - the key collector behind both, which lists the keys a map declares.
/// Adding a key to a model file is one line here plus the spec field it fills.
///
/// Units: values are SI inside; a key written in another unit (km/h, mm, mrad) declares it with a
/// `Unit`, and the conversion is done exactly as the hand-written readers did (x / 3.6, 1e-3 · x)
/// so that results stay bit-identical.

#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostics.h"

namespace ferro::schema {

struct Override;

namespace internal {
struct YamlNode;
}

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The unit a key is written in and its exact conversion to and from SI:
/// si = file · to_si_mul / to_si_div, file = si · from_si_mul.
struct Unit {
  const char* name{""};
  double to_si_mul{1.0};
  double to_si_div{1.0};
  double from_si_mul{1.0};
};
inline constexpr Unit kNoUnit{};
inline Unit SiUnit(const char* name) { return Unit{name, 1.0, 1.0, 1.0}; }
inline constexpr Unit kMillimetre{"mm", 1e-3, 1.0, 1e3};
inline constexpr Unit kMilliradian{"mrad", 1e-3, 1.0, 1e3};
inline constexpr Unit kKmPerHour{"km/h", 1.0, 3.6, 3.6};
inline constexpr Unit kDegree{"deg", std::numbers::pi / 180.0, 1.0, 180.0 / std::numbers::pi};  ///< x · π/180

/// A closed or open interval in the file's unit; infinite ends are unbounded.
struct Range {
  double lo{-kInf};
  double hi{kInf};
  bool lo_open{false};
  bool hi_open{false};
};
inline Range Within(double lo, double hi) { return {lo, hi, false, false}; }    ///< [lo, hi]
inline Range AboveUpTo(double lo, double hi) { return {lo, hi, true, false}; }  ///< (lo, hi]
inline Range AtLeast(double lo) { return {lo, kInf, false, false}; }            ///< [lo, ∞)
inline Range Above(double lo) { return {lo, kInf, true, false}; }               ///< (lo, ∞)
inline constexpr Range kAnyNumber{};

/// A number (double). `noun` names it in messages and docs ("a speed").
struct NumberField {
  const char* key;
  double* value;
  const char* noun{"a number"};
  Unit unit{};
  Range range{};
  bool required{false};
  const char* doc{""};
  /// Another spelling of the value, such as `auto` or a ratio "1:40": `parse_alternative`
  /// returns true and sets the SI value if it accepts the text; `format_alternative` gives the
  /// text the echo writes for a value ("" to write the number); `alternative_doc` describes it
  /// in messages and docs ("or `auto`").
  std::function<bool(const std::string&, double*)> parse_alternative{};
  std::function<std::string(double)> format_alternative{};
  const char* alternative_doc{""};
  /// Appended as "; hint: …" when the value is a number out of `range`.
  const char* hint{""};
  /// The values engineers meet (file unit): a value inside `range` but outside `usual` is read
  /// with a warning naming this range and `usual_why` (what lies outside it, or the slip of
  /// unit that would put a value there).
  Range usual{};
  const char* usual_why{""};
};

struct IntegerField {
  const char* key;
  int* value;
  long long min{0};
  long long max{1000000000LL};
  bool required{false};
  const char* doc{""};
};

struct BoolField {
  const char* key;
  bool* value;
  bool required{false};
  const char* doc{""};
};

/// A text. With `choices`, one of them (the enum helper `Choice` builds these). With
/// `file_base_dir`, a file path resolved against that folder that must name an existing file;
/// with `subsystem_overrides` too, `--set <key>.<rest>=v` is handed on as `<rest>=v`.
struct TextField {
  const char* key;
  std::string* value;
  bool required{false};
  const char* doc{""};
  std::vector<std::string> choices{};
  const std::string* file_base_dir{nullptr};
  std::vector<Override>* subsystem_overrides{nullptr};
  bool allow_empty{false};
  bool echo_when_empty{true};
};

class Archive;

/// A nested map, declared by `declare`. With `present`, the map is optional and `*present` says
/// whether the file has it; with `absent_word` too, that word (e.g. "none") may stand for it.
struct MapField {
  const char* key;
  std::function<void(Archive*)> declare;
  bool required{false};
  const char* doc{""};
  bool* present{nullptr};
  const char* absent_word{nullptr};
  bool flow_style{false};  ///< echo on one line, {key: value, …} (a map of scalars and flow lists)
  /// When *ignore, the reader checks the map's keys but reads none of its values (one of two
  /// exclusive forms, reported as such).
  const bool* ignore{nullptr};
};

/// A list. `resize(n)` makes room for n items as the file has them; `item(i, a)` declares the
/// i-th item on `a` (with the empty key "" for a scalar item, or as the keys of a map item).
/// A scalar given where a list is expected counts as one item if `scalar_is_one_item`.
struct ListField {
  const char* key;
  std::function<std::size_t()> size;
  std::function<void(std::size_t)> resize;
  std::function<void(std::size_t, Archive*)> item;
  std::size_t min_items{0};
  std::size_t max_items{1000000};
  const char* item_noun{"item"};
  bool required{false};
  const char* doc{""};
  bool scalar_is_one_item{false};
  bool flow_style{true};  ///< echo as [a, b] (scalar items)
};

/// A map from names the user chooses to maps of one schema (`rail_types: {UIC60: {...}}`).
/// `names()` lists the entries in order; `add(name)` appends one and returns its index;
/// `item(i, a)` declares entry i's keys on `a`. The doc archive documents the entry as `<name>`.
struct NamedMapsField {
  const char* key;
  std::function<std::vector<std::string>()> names;
  std::function<std::size_t(const std::string&)> add;
  std::function<void(std::size_t, Archive*)> item;
  const char* item_noun{"entry"};
  bool required{false};
  const char* doc{""};
  std::size_t min_entries{0};  ///< fewer is an error at the key ("expected at least one <noun>")
};

/// A table of numbers with fixed columns (the rail geometry of a track): either the name of a
/// CSV file (schema/csv_table.h; header = `columns`, resolved against `*base_dir`) or inline, a list
/// of rows of columns.size() numbers. The reader fills `rows`, the location of each row
/// (`row_where`: the CSV line, or the row in the YAML file) and `*file` (the resolved CSV path, ""
/// if inline); the echo writes the absolute path of `*file` if set, else the rows.
struct TableField {
  const char* key;
  const std::vector<std::string>* columns;
  std::vector<std::vector<double>>* rows;
  std::vector<SourceLocation>* row_where;
  std::string* file;
  const std::string* base_dir{nullptr};
  bool required{false};
  const char* doc{""};
};

/// A fixed number of numbers: `count` of them into `values[0..count)`, written as a list
/// (`position: [x, y, z]`), or with `columns` as rows of that many (`matrix: [[…], […], […]]`,
/// row-major). With `components`, the value may instead be a map of those names
/// (`inertia: {ixx: 1, iyy: 2, izz: 3}`) into `values[0..components.size())`, the first
/// `required_components` required and the others keeping their values; the echo writes that map
/// unless the list holds every component. Each number is checked against `range`, in `unit`.
struct NumbersField {
  const char* key;
  double* values;
  int count;
  Unit unit{};
  Range range{};
  bool required{false};
  const char* doc{""};
  int columns{0};
  std::vector<std::string> components{};
  int required_components{0};
};

/// A key that may be left out with no value standing for it (a free length that defaults to a
/// computed one; one of several forms): `declare` declares the key's field, `*present` says
/// whether the file has the key (the reader sets it either way, so a flag that holds the spec's
/// form for the echo may start true), and the echo leaves the key out while it is false. `absent` is
/// the Default column of the key reference. The key reference calls `declare` at once: what it
/// keeps for later (a map's or a list item's declaration) must not refer to the caller's locals.
struct OptionalField {
  const char* key;
  bool* present;
  std::function<void(Archive*)> declare;
  const char* absent{"—"};
};

/// The keys that depend on a discriminating key `key` (a text with these `choices`, declared
/// before, in the same map): `declare(i, a)` declares the keys of choice i. The reader reads the
/// keys of the choice the file names and reports a key of another choice as "'k' is not a key of
/// a <choice> <noun>; it applies to {…}" (nothing more when the discriminator is missing or not
/// a choice: that is reported already); the echo writes the keys of `*value`; the key reference
/// writes one table per group of choices that have the same keys.
struct VariantField {
  const char* key;
  const std::string* value;
  std::vector<std::string> choices;
  std::function<void(std::size_t, Archive*)> declare;
  const char* noun{"entry"};
};

/// The interface every archive implements.
class Archive {
 public:
  virtual ~Archive() = default;
  virtual void Number(const NumberField& f) = 0;
  virtual void Integer(const IntegerField& f) = 0;
  virtual void Bool(const BoolField& f) = 0;
  virtual void Text(const TextField& f) = 0;
  virtual void Map(const MapField& f) = 0;
  virtual void List(const ListField& f) = 0;
  virtual void NamedMaps(const NamedMapsField& f) = 0;
  /// A check across keys after they are read (e.g. "skip_time below duration"): `check` returns
  /// the message, or "" if fine; reported at `key` of the current map. Only the reader runs it.
  virtual void Check(const char* key, const std::function<std::string()>& check) = 0;
  virtual void Numbers(const NumbersField& f) = 0;
  virtual void Optional(const OptionalField& f) = 0;
  virtual void Variant(const VariantField& f) = 0;
  /// As Check, but the message is a warning (a value the file sets that goes unused).
  virtual void Warn(const char* /*key*/, const std::function<std::string()>& /*check*/) {}
  /// The reader stores where `key` of the current map was written (its value), or for "" where
  /// the map itself is (its key, or the list item), so that later problems cite that line.
  virtual void Locate(const char* /*key*/, SourceLocation* /*where*/) {}
  /// A table of numbers, from a CSV file or inline (TableField).
  virtual void Table(const TableField& f) = 0;
};

/// An enum written as one of its names: `table` pairs each name with its value.
template <typename E>
void Choice(Archive* a, const char* key, E* value, const std::vector<std::pair<const char*, E>>& table, const char* doc,
            bool required = false) {
  std::string text;
  std::vector<std::string> names;
  for (const auto& [name, v] : table) {
    names.emplace_back(name);
    if (v == *value && text.empty()) text = name;  // a value's first name is its echo
  }
  a->Text(TextField{.key = key, .value = &text, .required = required, .doc = doc, .choices = names});
  for (const auto& [name, v] : table)
    if (text == name) *value = v;
}

/// A list of values of one kind, each declared by `item(a, &element)`.
template <typename T, typename F>
ListField ListOf(const char* key, std::vector<T>* list, F item, const char* doc) {
  return ListField{.key = key,
                   .size = [list] { return list->size(); },
                   .resize = [list](std::size_t n) { list->resize(n); },
                   .item = [list, item](std::size_t i, Archive* a) { item(a, &(*list)[i]); },
                   .doc = doc};
}

/// The names of (name, value) entries, in order.
template <typename C>
std::vector<std::string> NamesOf(const C& entries) {
  std::vector<std::string> n;
  for (const auto& e : entries) n.push_back(e.first);
  return n;
}

/// Named maps kept as a vector of (name, value) in file order.
template <typename T, typename F>
NamedMapsField NamedMapsOf(const char* key, std::vector<std::pair<std::string, T>>* entries, F item, const char* doc) {
  return NamedMapsField{.key = key,
                        .names = [entries] { return NamesOf(*entries); },
                        .add =
                            [entries](const std::string& name) {
                              entries->emplace_back(name, T{});
                              return entries->size() - 1;
                            },
                        .item = [entries, item](std::size_t i, Archive* a) { item(a, &(*entries)[i].second); },
                        .doc = doc};
}

/// A std::optional value as an OptionalField: `declare(a, T*)` declares its field (one value, or
/// a list of scalars); an absent key leaves `*value` as it is. `fallback` stands for the value
/// while there is none (never echoed).
template <typename T, typename F>
void OptionalValue(Archive* a, const char* key, std::optional<T>* value, const T& fallback, F declare,
                   const char* absent = "—") {
  bool present = value->has_value();
  T v = present ? **value : fallback;
  a->Optional(
      {.key = key, .present = &present, .declare = [&v, &declare](Archive* x) { declare(x, &v); }, .absent = absent});
  if (present) *value = v;
}

/// Named maps kept in a std::map (sorted by name).
template <typename T, typename F>
NamedMapsField NamedMapsOf(const char* key, std::map<std::string, T>* entries, F item, const char* doc) {
  const auto at = [entries](std::size_t i) { return std::next(entries->begin(), static_cast<std::ptrdiff_t>(i)); };
  return NamedMapsField{.key = key,
                        .names = [entries] { return NamesOf(*entries); },
                        .add =
                            [entries](const std::string& name) {
                              const auto it = entries->emplace(name, T{}).first;
                              return static_cast<std::size_t>(std::distance(entries->begin(), it));
                            },
                        .item = [at, item](std::size_t i, Archive* a) { item(a, &at(i)->second); },
                        .doc = doc};
}

/// Runs `f` (reader only) once the keys declared before it are read: derives what the spec holds
/// in another form than the file (e.g. tables generated from design data).
inline void AfterRead(Archive* a, const std::function<void()>& f) {
  a->Check("", [f] {
    f();
    return std::string();
  });
}

/// The keys that depend on an enum declared with Choice under `key`: `declare(E, a)` declares
/// those of one value (VariantField).
template <typename E, typename F>
void VariantOf(Archive* a, const char* key, E value, const std::vector<std::pair<const char*, E>>& table, F declare,
               const char* noun) {
  std::vector<std::string> names;
  std::vector<E> values;
  std::string text;
  for (const auto& [name, v] : table) {
    names.emplace_back(name);
    values.push_back(v);
    if (v == value) text = name;
  }
  a->Variant({.key = key,
              .value = &text,
              .choices = names,
              .declare = [values, declare](std::size_t i, Archive* x) { declare(values[i], x); },
              .noun = noun});
}

/// A check that exactly one of the optional keys is given (their OptionalField flags), reported
/// at the map: "expected exactly one of {a, b}, got none" (or "got {a, b}").
void ExactlyOne(Archive* a, const std::vector<std::pair<const char*, const bool*>>& keys);

/// Where each value of a file was written, by key path (common/diagnostics.h); the reader fills it.
using SourceMap = ::ferro::SourceMap;

/// Fills what `declare` names from `root` (a map). Errors go to `diagnostics`; keys the
/// declaration does not name are errors with a did-you-mean hint. `sources` (optional) receives
/// the location of every key read.
void ReadSchema(const internal::YamlNode& root, const std::string& file, const std::function<void(Archive*)>& declare,
                Diagnostics* diagnostics, SourceMap* sources = nullptr);

/// Parses `yaml_text` (named `file` in messages), applies `overrides` (those aimed into subsystem
/// files go to their `subsystem_overrides`), then ReadSchema. Returns false if nothing could be read.
bool ParseAndReadSchema(const std::string& yaml_text, const std::string& file, const std::vector<Override>& overrides,
                        const std::function<void(Archive*)>& declare, Diagnostics* diagnostics,
                        SourceMap* sources = nullptr);

/// The resolved file: every declared key with its value (absent optional maps left out).
std::string EchoSchema(const std::function<void(Archive*)>& declare);

/// The key reference in Markdown: one table per map (key, type, unit, range, default, meaning).
/// `title` heads it; `declare` is walked on a default-constructed spec.
std::string DocumentSchema(const std::string& title, const std::function<void(Archive*)>& declare);

}  // namespace ferro::schema
