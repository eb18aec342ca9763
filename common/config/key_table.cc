#include "common/config/key_table.h"

#include <stdexcept>
#include <utility>

namespace terrlab::config {
namespace {

std::string join(const std::string& prefix, const std::string& path) {
  return prefix.empty() ? path : path.empty() ? prefix : prefix + "." + path;
}

bool numeric(KeyType t) {
  return t == KeyType::kInt || t == KeyType::kInt64 || t == KeyType::kUint64 || t == KeyType::kNumber ||
         t == KeyType::kNumbers || t == KeyType::kInts;
}

bool textual(KeyType t) { return t == KeyType::kString || t == KeyType::kStrings; }

/// The path of the container `path` is in ("" at the table's root) and the type that container must have.
std::pair<std::string, KeyType> parent_of(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return {"", KeyType::kMap};
  std::string parent = path.substr(0, dot);
  if (parent.size() > 2 && parent.compare(parent.size() - 2, 2, "[]") == 0) {
    return {parent.substr(0, parent.size() - 2), KeyType::kList};
  }
  static const std::string kName = ".<name>";
  if (parent.size() > kName.size() && parent.compare(parent.size() - kName.size(), kName.size(), kName) == 0) {
    return {parent.substr(0, parent.size() - kName.size()), KeyType::kNames};
  }
  return {parent, KeyType::kMap};
}

}  // namespace

const char* to_string(KeyType type) {
  switch (type) {
    case KeyType::kBool: return "bool";
    case KeyType::kInt: return "int";
    case KeyType::kInt64: return "int";
    case KeyType::kUint64: return "uint";
    case KeyType::kNumber: return "number";
    case KeyType::kString: return "string";
    case KeyType::kNumbers: return "[number]";
    case KeyType::kStrings: return "[string]";
    case KeyType::kInts: return "[int]";
    case KeyType::kMap: return "map";
    case KeyType::kList: return "[map]";
    case KeyType::kNames: return "{name: map}";
    case KeyType::kYaml: return "yaml";
  }
  return "?";
}

// ---------------------------------------------------------------- Key

Key::Key(std::string path, KeyType type, std::string unit)
    : path_(std::move(path)), type_(type), unit_(std::move(unit)) {}

Key Key::map(std::string path) { return Key(std::move(path), KeyType::kMap, {}); }
Key Key::list(std::string path) { return Key(std::move(path), KeyType::kList, {}); }
Key Key::names(std::string path) { return Key(std::move(path), KeyType::kNames, {}); }

Key Key::yaml(std::string path, std::string shape) {
  Key k(std::move(path), KeyType::kYaml, {});
  k.shape_ = std::move(shape);
  return k;
}

Key& Key::def(std::string yaml_text) {
  default_kind_ = Default::kValue;
  default_text_ = std::move(yaml_text);
  return *this;
}

Key& Key::def_note(std::string words) {
  default_kind_ = Default::kNote;
  default_text_ = std::move(words);
  return *this;
}

Key& Key::required() {
  default_kind_ = Default::kRequired;
  default_text_.clear();
  return *this;
}

Key& Key::check(Check c) {
  check_ = std::move(c);
  return *this;
}

Key& Key::when(std::string path, std::string value) {
  when_.push_back({std::move(path), std::move(value)});
  return *this;
}

Key& Key::keys(const KeyTable& table) {
  linked_ = &table;
  return *this;
}

Key& Key::file() {
  names_file_ = true;
  return *this;
}

Key& Key::doc(std::string line) {
  doc_ = std::move(line);
  return *this;
}

std::string Key::type_text() const { return type_ == KeyType::kYaml ? shape_ : to_string(type_); }

// ---------------------------------------------------------------- KeyTable

KeyTable::KeyTable(std::string name, std::vector<Key> keys) : name_(std::move(name)), keys_(std::move(keys)) {
  auto fail = [&](const Key& k, const std::string& what) {
    throw std::logic_error("config: key table '" + name_ + "': key '" + k.path() + "': " + what);
  };
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    const Key& k = keys_[i];
    if (k.path().empty()) fail(k, "empty path");
    if (!index_.emplace(k.path(), i).second) fail(k, "declared twice");
    const auto [parent, kind] = parent_of(k.path());
    if (!parent.empty()) {
      const Key* p = find(parent);
      if (p == nullptr || p->type() != kind) {
        fail(k, "its parent '" + parent + "' is not declared (before it) as " + to_string(kind));
      }
      if (p->linked() != nullptr) fail(k, "its parent '" + parent + "' has its keys in table '" + p->linked()->name() + "'");
    }
    if (k.doc_line().empty()) fail(k, "no doc line");
    const Check& c = k.value_check();
    if ((c.min || c.max) && !numeric(k.type())) fail(k, "bounds on a non-numeric key");
    if (!c.one_of.empty() && !textual(k.type())) fail(k, "choices on a non-string key");
    if (k.linked() != nullptr && k.type() != KeyType::kMap && k.type() != KeyType::kList) {
      fail(k, "only a map or a list can have its keys in another table");
    }
    if (k.names_file() && k.type() != KeyType::kString && k.type() != KeyType::kStrings && k.type() != KeyType::kYaml) {
      fail(k, "a file key holds a string, a list of strings or YAML");
    }
  }
  for (const Key& k : keys_) {
    for (const KeyCondition& c : k.conditions()) {
      if (find(c.path) == nullptr) fail(k, "its condition names '" + c.path + "', not declared");
    }
  }
}

const Key* KeyTable::find(std::string_view path) const {
  const auto it = index_.find(path);
  return it == index_.end() ? nullptr : &keys_[it->second];
}

namespace {

void add_rows(const KeyTable& table, const std::string& prefix, std::vector<KeyRow>& out) {
  for (const Key& k : table.keys()) {
    KeyRow row;
    row.path = join(prefix, k.path());
    row.key = &k;
    for (const KeyCondition& c : k.conditions()) row.conditions.push_back({join(prefix, c.path), c.value});
    out.push_back(row);
    if (k.linked() != nullptr) add_rows(*k.linked(), k.type() == KeyType::kList ? row.path + "[]" : row.path, out);
  }
}

}  // namespace

std::vector<KeyRow> flatten(const KeyTable& root) {
  std::vector<KeyRow> out;
  add_rows(root, "", out);
  return out;
}

std::string section_of(std::string_view full_path) {
  return std::string(full_path.substr(0, full_path.find_first_of(".[")));
}

}  // namespace terrlab::config
