#pragma once

/// Declared scenario keys: for each key a reader accepts, its path, type, default (as printed), unit, range or
/// choices and a one-line doc, written once in a table per reader (sensor_sim/sensor_keys.cc, ...).
///
/// The same declarations serve validation and documentation:
/// - a Section bound to a table (Section::with_keys) reads a key only when the table declares it, with the
///   declared type (std::logic_error otherwise: a reader bug) and the declared Check, so a key the reader
///   accepts is always in the table;
/// - `terrlab scenario keys` prints the tables (flatten(), from the scenario's root table).
/// Defaults stay in the config structs' members (STYLE.md §9); the table says them in words for the listing,
/// and tests/runner/scenario_keys_test checks both agree, and that each declared key is accepted.
///
/// Paths are relative to the table's root and dotted: "error.range_std_pct"; "[]" marks the elements of a
/// list ("guidance.waypoints[].north_m"), "<name>" those of a map keyed by names
/// ("decimation.sensors.<name>.memory_s"). Every key's parent (map, list or names) is declared before it.
///
/// A key whose value names files (Key::file) says so in its table; the runner makes those values absolute
/// against the scenario's folder when it writes a participant's --config file (scenarios/runner/components.cc),
/// so the file in the run folder means what the scenario meant.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/config/config.h"

namespace terrlab::config {

enum class KeyType {
  kBool,
  kInt,
  kInt64,
  kUint64,
  kNumber,
  kString,
  kNumbers,   ///< list of numbers
  kStrings,   ///< list of strings
  kInts,      ///< list of integers
  kMap,       ///< a sub-mapping (Section::section)
  kList,      ///< a list of mappings (Section::list)
  kNames,     ///< a mapping from names to mappings (Section::section of each name)
  kYaml,      ///< passed through as is (Section::node)
};

/// How the listing shows a type: "number", "[string]", "map", ...
const char* to_string(KeyType type);

/// The KeyType of a value type Section::get reads.
template <class T>
constexpr KeyType key_type_of() {
  if constexpr (std::is_same_v<T, bool>) return KeyType::kBool;
  else if constexpr (std::is_same_v<T, int>) return KeyType::kInt;
  else if constexpr (std::is_same_v<T, std::int64_t>) return KeyType::kInt64;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return KeyType::kUint64;
  else if constexpr (std::is_same_v<T, double>) return KeyType::kNumber;
  else if constexpr (std::is_same_v<T, std::string>) return KeyType::kString;
  else if constexpr (std::is_same_v<T, std::vector<double>>) return KeyType::kNumbers;
  else if constexpr (std::is_same_v<T, std::vector<std::string>>) return KeyType::kStrings;
  else {
    static_assert(std::is_same_v<T, std::vector<int>>, "config::Key: unsupported value type");
    return KeyType::kInts;
  }
}

class KeyTable;

/// A condition under which a key is read: another key of the same table has a value ("type", "multibeam").
struct KeyCondition {
  std::string path;
  std::string value;
};

/// One declared key, built with chained setters:
///   Key::of<double>("rate_hz", "Hz").def("1").check(Check::positive()).doc("pings per second")
class Key {
 public:
  /// What the listing says about the default.
  enum class Default {
    kNone,      ///< optional, absent means "not set" (the doc says what that does)
    kValue,     ///< a value, as YAML text; the reader's when the key is absent
    kNote,      ///< depends on other keys, said in words
    kRequired,  ///< the reader refuses its absence
  };

  /// A value key (bool, int, int64, uint64, double, string or a list of those); `unit` as printed ("m", "Hz").
  template <class T>
  static Key of(std::string path, std::string unit = {}) {
    return Key(std::move(path), key_type_of<T>(), std::move(unit));
  }
  static Key map(std::string path);
  static Key list(std::string path);
  static Key names(std::string path);
  /// A key passed through as YAML; `shape` is how the listing shows its type ("path|[path]", "map").
  static Key yaml(std::string path, std::string shape);

  Key& def(std::string yaml_text);
  Key& def_note(std::string words);
  Key& required();
  Key& check(Check c);
  Key& when(std::string path, std::string value);
  /// The content of this map or list is declared by `table` (its paths relative to this key).
  Key& keys(const KeyTable& table);
  /// The value is a file path, relative to the scenario file's folder when not absolute (a string key, a list
  /// of strings, or a YAML key holding either: "path|[path]").
  Key& file();
  Key& doc(std::string line);

  const std::string& path() const { return path_; }
  KeyType type() const { return type_; }
  std::string type_text() const;  ///< to_string(type()), or the shape of a yaml key
  const std::string& unit() const { return unit_; }
  Default default_kind() const { return default_kind_; }
  const std::string& default_text() const { return default_text_; }  ///< the value or the note
  const Check& value_check() const { return check_; }
  const std::vector<KeyCondition>& conditions() const { return when_; }
  const KeyTable* linked() const { return linked_; }
  bool names_file() const { return names_file_; }  ///< declared with file()
  const std::string& doc_line() const { return doc_; }

 private:
  Key(std::string path, KeyType type, std::string unit);

  std::string path_;
  KeyType type_;
  std::string unit_;
  std::string shape_;
  Default default_kind_ = Default::kNone;
  std::string default_text_;
  Check check_;
  std::vector<KeyCondition> when_;
  const KeyTable* linked_ = nullptr;
  bool names_file_ = false;
  std::string doc_;
};

/// The keys one reader accepts. Built once (a function-local static in the reader's *_keys.cc).
class KeyTable {
 public:
  /// `name` says whose keys these are in messages ("sensors[]"). Throws std::logic_error for a key declared
  /// twice, a key whose parent is not a declared map/list/names, a condition on an undeclared key, a check that
  /// does not fit the type, a link on a value key, a file() key that cannot hold a path, or a key without a doc
  /// line.
  KeyTable(std::string name, std::vector<Key> keys);
  KeyTable(const KeyTable&) = delete;
  KeyTable& operator=(const KeyTable&) = delete;

  const std::string& name() const { return name_; }
  const std::vector<Key>& keys() const { return keys_; }
  /// The key at `path` ("error.model"), or nullptr.
  const Key* find(std::string_view path) const;

 private:
  std::string name_;
  std::vector<Key> keys_;
  std::map<std::string, std::size_t, std::less<>> index_;
};

/// One key as the listing shows it: its full path from the scenario root ("sensors[].error.model") and its
/// conditions with full paths.
struct KeyRow {
  std::string path;
  const Key* key = nullptr;
  std::vector<KeyCondition> conditions;
};

/// Every key of `root` with the tables it links expanded in place (a link's own key first), in declaration
/// order.
std::vector<KeyRow> flatten(const KeyTable& root);

/// The top-level key a full path belongs to: "sensors" for "sensors[].error.model", "name" for "name".
std::string section_of(std::string_view full_path);

}  // namespace terrlab::config
