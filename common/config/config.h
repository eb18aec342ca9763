#pragma once

/// Scenario-style YAML configuration: loading, `--set` overrides, typed reads into plain structs,
/// and validation whose every error names the key and where it came from (file:line or --set).
///
/// Typical use (one place per struct, validated once, see STYLE.md §9):
///
///   auto doc = config::Document::from_file("scenario.yaml");
///   for (const auto& a : cli_sets) doc.set(a);           // all overrides before reading
///   config::Section root = doc.root();
///   root.require("duration_s", cfg.duration_s, config::Check::positive());
///   config::Section veh = root.section("vehicle");
///   veh.get("model", cfg.model, config::Check::choices({"remus100"}));
///   veh.finish();                                        // unknown keys are errors
///   root.finish();
///   write(doc.resolved());                               // the scenario with defaults filled in
///
/// A reader binds its section to the table of keys it accepts (key_table.h): then it reads a key only when
/// the table declares it, with the declared type and check:
///
///   config::Section s = section.with_keys(sensor_keys());
///   s.get("rate_hz", cfg.rate_hz);                       // Check from the table
///
/// Not thread-safe: a Document and its Sections belong to one thread.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace terrlab::config {

/// Bad user configuration: what() is one line "FILE:LINE: key 'a.b.c': problem" (or
/// "--set a.b=v: key 'a.b': problem" for command-line values).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Value checks, all optional. Bounds apply to numbers (and to each element of a number list);
/// `one_of` applies to strings (and to each element of a string list).
struct Check {
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> one_of;  ///< allowed strings; empty = any

  static Check positive();      ///< > 0
  static Check non_negative();  ///< >= 0
  static Check range(double lo, double hi);  ///< [lo, hi]
  static Check choices(std::vector<std::string> allowed);

  /// The problem with `value` ("must be > 0, got -1"), or nothing. `text` is how to show it.
  std::optional<std::string> problem(double value, std::string_view text) const;
  /// The problem with a string value ("must be one of {a, b}, got 'c'"), or nothing.
  std::optional<std::string> problem(std::string_view value) const;
  /// The check as `terrlab scenario keys` shows it: "[0, 1]", "> 0", "a|b|c"; "" when there is none.
  std::string text() const;
};

/// Shortest text that reads back as the same double ("0.1", "1e+21", ".inf"), as resolved() writes numbers.
std::string format_number(double value);

class KeyTable;
class Key;
enum class KeyType;

class Section;

namespace detail {
struct State;
/// One step of a dotted path: a map key, or a list index (kept as its decimal text).
struct PathElem {
  std::string name;
  bool index = false;
};
using Path = std::vector<PathElem>;

template <class T>
inline constexpr bool kSupported =
    std::is_same_v<T, bool> || std::is_same_v<T, int> || std::is_same_v<T, std::int64_t> ||
    std::is_same_v<T, std::uint64_t> || std::is_same_v<T, double> ||
    std::is_same_v<T, std::string> || std::is_same_v<T, std::vector<double>> ||
    std::is_same_v<T, std::vector<std::string>> || std::is_same_v<T, std::vector<int>>;
}  // namespace detail

/// A loaded YAML document (a mapping at the top) plus the record of what was read from it.
/// Copies share the same state.
class Document {
 public:
  /// Throws Error for a missing/unreadable file, a YAML syntax error (with its line), a duplicate
  /// key, or a top level that is not a mapping.
  static Document from_file(const std::filesystem::path& file);
  /// As from_file; `name` stands for the file name in messages.
  static Document from_string(const std::string& text, const std::string& name);

  /// "a.b.0.c=value": value parsed as YAML (so "[]" is an empty list, "2" a number, "{x: 1}" a map);
  /// list elements by index; creates missing map keys; index past the end of a list is an Error.
  /// Call every set() before root(). Later assignments win.
  void set(const std::string& assignment);

  /// The top-level mapping.
  Section root();

  /// Everything read through Sections so far, defaults filled in (for writing the resolved
  /// scenario.yaml). A deep copy.
  YAML::Node resolved() const;
  /// resolved() as YAML text, with string values that a YAML reader would take for something
  /// else ("007", "true", "1e3", "null", "") double-quoted, so any reader gets the same values.
  std::string resolved_text() const;
  /// The document as loaded and overridden.
  const YAML::Node& raw() const;

  /// finish() on every Section handed out so far: the first unknown key anywhere is an Error.
  void finish_all() const;

 private:
  explicit Document(std::shared_ptr<detail::State> state);
  std::shared_ptr<detail::State> state_;
};

/// A view of one YAML mapping at a dotted path. Cheap to copy; copies (and every Section at the
/// same path) share the document's state, including which keys were asked for.
class Section {
 public:
  /// This section read with the keys `table` declares (paths relative to this section). Its sub-sections
  /// and list elements inherit the table, or take the one a key links (Key::keys). Already bound to `table`
  /// here: returns it as is; bound to another table: std::logic_error (the parent must link `table`).
  Section with_keys(const KeyTable& table) const;

  /// Optional key: absent keeps `value` (the default); either way the value is recorded in
  /// resolved(). Throws Error on a wrong type or a failed check. In a bound section the check is the
  /// declared one (pass none) and an undeclared key, or one declared with another type, is std::logic_error.
  template <class T>
  void get(std::string_view key, T& value, const Check& check = {}) {
    static_assert(detail::kSupported<T>, "config::Section: unsupported value type");
    read(key, value, check, false);
  }
  /// As get(), but an absent key is an Error "missing required key".
  template <class T>
  void require(std::string_view key, T& value, const Check& check = {}) {
    static_assert(detail::kSupported<T>, "config::Section: unsupported value type");
    read(key, value, check, true);
  }
  /// A key without a default: absent leaves `value` as it is and out of resolved() (not even asked for);
  /// present reads as get().
  template <class T>
  void get(std::string_view key, std::optional<T>& value, const Check& check = {}) {
    if (!has(key)) return;
    T v{};
    get(key, v, check);
    value = v;
  }
  /// As require() into a T, then set.
  template <class T>
  void require(std::string_view key, std::optional<T>& value, const Check& check = {}) {
    T v{};
    require(key, v, check);
    value = v;
  }

  /// Sub-mapping; absent or null -> empty section (its defaults are still recorded);
  /// not a map -> Error.
  Section section(std::string_view key);
  /// Sequence of mappings; absent or null -> empty; not a list, or an element not a map -> Error.
  std::vector<Section> list(std::string_view key);
  /// Raw passthrough (a deep copy; recorded as is). Absent -> a null node.
  YAML::Node node(std::string_view key);
  /// Whether the key is present (does not count as asking for it).
  bool has(std::string_view key) const;
  /// The keys of this mapping in document order (none when absent or empty; asks for none of them).
  std::vector<std::string> keys() const;
  /// Throws Error naming the first key (in document order) that was never asked for
  /// ("unknown key", with a suggestion when a known key is close).
  void finish() const;

  /// Dotted path of this section, "sensors.0"; "" for the root.
  std::string path() const;
  /// Where `key` (or this section when empty) came from: "file.yaml:12" or
  /// "--set sensors.0.rate_hz=2". An absent key reports its nearest present ancestor.
  std::string where(std::string_view key = {}) const;
  /// Throws Error "<where(key)>: key '<path.key>': <problem>".
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

 private:
  friend class Document;
  Section(std::shared_ptr<detail::State> state, detail::Path path, YAML::Node node);

  void read(std::string_view key, bool& value, const Check& check, bool required);
  void read(std::string_view key, int& value, const Check& check, bool required);
  void read(std::string_view key, std::int64_t& value, const Check& check, bool required);
  void read(std::string_view key, std::uint64_t& value, const Check& check, bool required);
  void read(std::string_view key, double& value, const Check& check, bool required);
  void read(std::string_view key, std::string& value, const Check& check, bool required);
  void read(std::string_view key, std::vector<double>& value, const Check& check, bool required);
  void read(std::string_view key, std::vector<std::string>& value, const Check& check,
            bool required);
  void read(std::string_view key, std::vector<int>& value, const Check& check, bool required);
  /// What the numeric reads share: the declared type, no choices, the value checked and recorded.
  template <class T>
  void read_number_key(std::string_view key, KeyType type, T& value, const Check& given, bool required);
  /// The same for the list reads (numbers, integers, strings).
  template <class T>
  void read_list_key(std::string_view key, KeyType type, std::vector<T>& value, const Check& given, bool required);

  /// Marks `key` as asked for and returns its value node when present and not null.
  std::optional<YAML::Node> take(std::string_view key, bool required);
  /// The declaration of `key` in the bound table (nullptr when unbound); std::logic_error when bound and the
  /// table does not declare `key` as one of `types`.
  const Key* declared(std::string_view key, std::initializer_list<KeyType> types) const;
  /// The check to apply to a value key: `given` when unbound, else the declared one (`given` must be empty).
  const Check& check_for(std::string_view key, KeyType type, const Check& given) const;
  /// The table and pattern of a child section or list element opened through `decl` at `key`.
  void bind_child(Section& child, const Key* decl, std::string_view key, bool element) const;
  detail::Path child(std::string_view key) const;
  void record(std::string_view key, const YAML::Node& value) const;

  std::shared_ptr<detail::State> state_;
  detail::Path path_;
  YAML::Node node_;  ///< the mapping, or a null node when absent
  const KeyTable* keys_ = nullptr;  ///< the declared keys, when bound
  std::string pattern_;             ///< this section's path in keys_ ("" at its root, "guidance.waypoints[]")
  bool names_ = false;              ///< a kNames section: its keys are names, each a mapping
};

}  // namespace terrlab::config
