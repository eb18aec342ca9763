#include "common/config/config.h"

#include "common/config/key_table.h"
#include "common/core/text_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace terrlab::config {

std::string format_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

namespace detail {

/// One --set: the path it assigned (or a map key it created on the way) and the assignment text.
struct Override {
  std::vector<std::string> path;
  std::string assignment;
};

/// State shared by a Document and all its Sections.
struct State {
  std::string name;  ///< file name for messages
  YAML::Node root;   ///< the document (a mapping), overrides applied
  YAML::Node resolved{YAML::NodeType::Map};
  std::vector<Override> overrides;                       ///< in order; later ones win
  std::map<std::string, std::set<std::string>> asked;    ///< section path -> keys asked for
  std::vector<std::pair<Path, YAML::Node>> opened;       ///< sections handed out (finish_all)
  std::set<std::string> opened_paths;
};

}  // namespace detail

namespace {

using detail::Path;
using detail::PathElem;
using detail::State;

std::string join(const Path& path) {
  std::string out;
  for (const PathElem& e : path) {
    if (!out.empty()) out += '.';
    out += e.name;
  }
  return out;
}

std::string join(const std::vector<std::string>& parts, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) out += '.';
    out += parts[i];
  }
  return out;
}

/// How a node looks in a message: 'text' for scalars, otherwise its kind.
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

/// The key and value nodes of `key` in a mapping (first match), by scanning: const access only,
/// so the document is never modified by a lookup.
std::optional<std::pair<YAML::Node, YAML::Node>> find_key(const YAML::Node& map,
                                                          std::string_view key) {
  if (!map.IsMap()) return std::nullopt;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return std::make_pair(it->first, it->second);
    }
  }
  return std::nullopt;
}

std::optional<YAML::Node> element(const YAML::Node& seq, std::size_t i) {
  if (!seq.IsSequence() || i >= seq.size()) return std::nullopt;
  const YAML::Node& c = seq;
  return c[i];
}

std::optional<std::size_t> parse_index(const std::string& s) {
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::size_t v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc{}) return std::nullopt;
  return v;
}

std::string line_of(const State& st, int zero_based_line) {
  return st.name + ":" + std::to_string(zero_based_line >= 0 ? zero_based_line + 1 : 1);
}

/// The latest --set that produced the value at `path` (it assigned a prefix of it).
const detail::Override* overridden(const State& st, const Path& path) {
  for (auto it = st.overrides.rbegin(); it != st.overrides.rend(); ++it) {
    if (it->path.size() > path.size()) continue;
    bool prefix = true;
    for (std::size_t i = 0; i < it->path.size() && prefix; ++i) prefix = it->path[i] == path[i].name;
    if (prefix) return &*it;
  }
  return nullptr;
}

/// "file:line" of the node at `path` (its key's line for map entries), or of its nearest present
/// ancestor; "--set ..." when the value came from the command line.
std::string location(const State& st, const Path& path) {
  if (const detail::Override* o = overridden(st, path)) return "--set " + o->assignment;
  YAML::Node cur = st.root;
  int line = cur.Mark().is_null() ? -1 : cur.Mark().line;
  for (const PathElem& e : path) {
    std::optional<YAML::Node> next;
    int next_line = -1;
    if (cur.IsMap()) {
      if (auto kv = find_key(cur, e.name)) {
        next = kv->second;
        next_line = kv->first.Mark().is_null() ? -1 : kv->first.Mark().line;
      }
    } else if (cur.IsSequence()) {
      if (auto idx = parse_index(e.name)) {
        next = element(cur, *idx);
        if (next) next_line = next->Mark().is_null() ? -1 : next->Mark().line;
      }
    }
    if (!next) break;
    if (next_line >= 0) line = next_line;
    cur.reset(*next);
  }
  return line_of(st, line);
}

[[noreturn]] void fail_at(const State& st, const Path& path, const std::string& problem) {
  const std::string key = join(path);
  throw Error(location(st, path) + ": " + (key.empty() ? "" : "key '" + key + "': ") + problem);
}

/// The node at `path` in `root` (a handle into the tree), creating maps and lists on the way as
/// the path's elements require. The node itself is left as found (possibly a fresh null).
YAML::Node walk_create(YAML::Node cur, const Path& path, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    const PathElem& e = path[i];
    if (e.index) {
      if (!cur.IsSequence()) cur = YAML::Node(YAML::NodeType::Sequence);
      const std::size_t idx = parse_index(e.name).value();
      while (cur.size() <= idx) cur.push_back(YAML::Node());
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else {
      if (!cur.IsMap()) cur = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[e.name];
      cur.reset(next);
    }
  }
  return cur;
}

void put(const YAML::Node& root, const Path& path, const YAML::Node& value) {
  if (path.empty()) return;
  YAML::Node parent = walk_create(root, path, path.size() - 1);
  const PathElem& last = path.back();
  if (last.index) {
    if (!parent.IsSequence()) parent = YAML::Node(YAML::NodeType::Sequence);
    const std::size_t idx = parse_index(last.name).value();
    while (parent.size() <= idx) parent.push_back(YAML::Node());
    parent[idx] = value;
  } else {
    if (!parent.IsMap()) parent = YAML::Node(YAML::NodeType::Map);
    parent[last.name] = value;
  }
}

/// Makes the resolved node at `path` a container of `type` (keeping what is recorded there).
YAML::Node ensure(const YAML::Node& root, const Path& path, YAML::NodeType::value type) {
  YAML::Node n = walk_create(root, path, path.size());
  if (n.Type() != type) n = YAML::Node(type);
  return n;
}

/// Rejects duplicate keys anywhere below `n` (yaml-cpp keeps both and silently uses the first).
void check_duplicates(const State& st, const YAML::Node& n, const std::string& prefix) {
  if (n.IsMap()) {
    std::map<std::string, int> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.Scalar();
      const std::string full = prefix.empty() ? key : prefix + "." + key;
      const int line = it->first.Mark().is_null() ? -1 : it->first.Mark().line;
      if (auto [pos, inserted] = seen.emplace(key, line); !inserted) {
        throw Error(line_of(st, line) + ": key '" + full + "': duplicate key (first at line " +
                    std::to_string(pos->second + 1) + ")");
      }
      check_duplicates(st, it->second, full);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      check_duplicates(st, *element(n, i),
                       prefix.empty() ? std::to_string(i) : prefix + "." + std::to_string(i));
    }
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// ---- scalar conversions: each returns the problem, or nothing on success ----

using Problem = std::optional<std::string>;

Problem to_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return "expected a number, got " + describe(n);
  std::string t = n.Scalar();
  static const std::map<std::string, double> kSpecial = {
      {".inf", HUGE_VAL},   {".Inf", HUGE_VAL},   {".INF", HUGE_VAL},  {"+.inf", HUGE_VAL},
      {"+.Inf", HUGE_VAL},  {"+.INF", HUGE_VAL},  {"-.inf", -HUGE_VAL}, {"-.Inf", -HUGE_VAL},
      {"-.INF", -HUGE_VAL}};
  if (auto it = kSpecial.find(t); it != kSpecial.end()) {
    out = it->second;
    return std::nullopt;
  }
  if (t == ".nan" || t == ".NaN" || t == ".NAN") return "expected a number, got '" + t + "' (NaN)";
  const bool ok_chars = !t.empty() && std::all_of(t.begin(), t.end(), [](char c) {
    return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E';
  });
  if (!ok_chars) return "expected a number, got '" + t + "'";
  std::string_view s = t;
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec == std::errc::result_out_of_range) {
    return "expected a number, got '" + t + "' (out of range)";
  }
  if (res.ec != std::errc{} || res.ptr != s.data() + s.size()) {
    return "expected a number, got '" + t + "'";
  }
  out = v;
  return std::nullopt;
}

template <class I>
Problem to_integer(const YAML::Node& n, I& out) {
  const char* what = std::is_signed_v<I> ? "expected an integer" : "expected a non-negative integer";
  if (!n.IsScalar()) return std::string(what) + ", got " + describe(n);
  const std::string& t = n.Scalar();
  std::string_view s = t;
  if (s.size() > 1 && s[0] == '+' && s[1] >= '0' && s[1] <= '9') s.remove_prefix(1);
  if (!std::is_signed_v<I> && !s.empty() && s[0] == '-') {
    return std::string(what) + ", got '" + t + "'";
  }
  I v{};
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec == std::errc::result_out_of_range && res.ptr == s.data() + s.size()) {
    return std::string(what) + " in [" + std::to_string(std::numeric_limits<I>::min()) + ", " +
           std::to_string(std::numeric_limits<I>::max()) + "], got '" + t + "'";
  }
  if (res.ec != std::errc{} || res.ptr != s.data() + s.size()) {
    return std::string(what) + ", got '" + t + "'";
  }
  out = v;
  return std::nullopt;
}

Problem to_bool(const YAML::Node& n, bool& out) {
  if (!n.IsScalar()) return "expected true or false, got " + describe(n);
  const std::string& t = n.Scalar();
  if (t == "true" || t == "True" || t == "TRUE") {
    out = true;
  } else if (t == "false" || t == "False" || t == "FALSE") {
    out = false;
  } else {
    return "expected true or false, got '" + t + "'";
  }
  return std::nullopt;
}

Problem to_string(const YAML::Node& n, std::string& out) {
  if (!n.IsScalar()) return "expected a string, got " + describe(n);
  out = n.Scalar();
  return std::nullopt;
}

YAML::Node encode(bool v) { return YAML::Node(v ? "true" : "false"); }
YAML::Node encode(double v) { return YAML::Node(format_number(v)); }
YAML::Node encode(const std::string& v) {
  YAML::Node n(v);
  n.SetTag("!");  // a string: resolved_text() quotes it when it would read as something else
  return n;
}

/// Whether a plain scalar `s` would be read by YAML 1.1 or 1.2 readers as other than a string.
bool reads_as_non_string(const std::string& s) {
  static const std::set<std::string> kWords = {
      "~",   "null", "Null", "NULL", "true", "True", "TRUE", "false", "False", "FALSE", "yes",
      "Yes", "YES",  "no",   "No",   "NO",   "on",   "On",   "ON",    "off",   "Off",   "OFF",
      "y",   "Y",    "n",    "N",    ".inf", ".Inf", ".INF", "-.inf", "-.Inf", "-.INF", "+.inf",
      ".nan", ".NaN", ".NAN"};
  if (s.empty() || kWords.count(s) != 0) return true;
  // Numbers in any schema (1e3, 0x1f, 0o7, 1_000, 12:30, 2024-01-01) start with a digit, or with
  // a sign or point and a digit; quoting a few strings like "3d_survey" too is harmless.
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  return digit(s[0]) || (s.size() > 1 && (s[0] == '+' || s[0] == '-' || s[0] == '.') &&
                         (digit(s[1]) || (s[1] == '.' && s.size() > 2 && digit(s[2]))));
}

void emit(YAML::Emitter& out, const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      if (n.Style() == YAML::EmitterStyle::Flow) out << YAML::Flow;
      out << YAML::BeginMap;
      for (auto it = n.begin(); it != n.end(); ++it) {
        out << YAML::Key;
        emit(out, it->first);
        out << YAML::Value;
        emit(out, it->second);
      }
      out << YAML::EndMap;
      break;
    case YAML::NodeType::Sequence:
      if (n.Style() == YAML::EmitterStyle::Flow) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (auto it = n.begin(); it != n.end(); ++it) emit(out, *it);
      out << YAML::EndSeq;
      break;
    case YAML::NodeType::Scalar:
      if (n.Tag() == "!" && reads_as_non_string(n.Scalar())) out << YAML::DoubleQuoted;
      out << n.Scalar();
      break;
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      out << YAML::Null;
      break;
  }
}
template <class I>
YAML::Node encode_integer(I v) {
  return YAML::Node(std::to_string(v));
}
template <class T>
YAML::Node encode_list(const std::vector<T>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const T& x : v) {
    if constexpr (std::is_integral_v<T>) {
      n.push_back(encode_integer(x));
    } else {
      n.push_back(encode(x));
    }
  }
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

void no_bounds(const Check& check, std::string_view key) {
  if (check.min || check.max) {
    throw std::logic_error("config: numeric bounds given for non-numeric key '" + std::string(key) +
                           "'");
  }
}
void no_choices(const Check& check, std::string_view key) {
  if (!check.one_of.empty()) {
    throw std::logic_error("config: string choices given for non-string key '" + std::string(key) +
                           "'");
  }
}

}  // namespace

// ---------------------------------------------------------------- Check

Check Check::positive() {
  Check c;
  c.min = 0.0;
  c.min_exclusive = true;
  return c;
}

Check Check::non_negative() {
  Check c;
  c.min = 0.0;
  return c;
}

Check Check::range(double lo, double hi) {
  Check c;
  c.min = lo;
  c.max = hi;
  return c;
}

Check Check::choices(std::vector<std::string> allowed) {
  Check c;
  c.one_of = std::move(allowed);
  return c;
}

namespace {
/// "[0, 1]", "> 0", "<= 5"; "" without bounds.
std::string bounds_text(const Check& c) {
  if (c.min && c.max) {
    return std::string(c.min_exclusive ? "(" : "[") + format_number(*c.min) + ", " + format_number(*c.max) +
           (c.max_exclusive ? ")" : "]");
  }
  if (c.min) return (c.min_exclusive ? "> " : ">= ") + format_number(*c.min);
  if (c.max) return (c.max_exclusive ? "< " : "<= ") + format_number(*c.max);
  return "";
}
}  // namespace

std::optional<std::string> Check::problem(double value, std::string_view text) const {
  const bool below = min && (min_exclusive ? !(value > *min) : !(value >= *min));
  const bool above = max && (max_exclusive ? !(value < *max) : !(value <= *max));
  if (!below && !above) return std::nullopt;
  return "must be " + std::string(min && max ? "in " : "") + bounds_text(*this) + ", got " + std::string(text);
}

std::string Check::text() const {
  std::string out = bounds_text(*this);
  for (const std::string& s : one_of) out += (out.empty() ? "" : "|") + s;
  return out;
}

std::optional<std::string> Check::problem(std::string_view value) const {
  if (one_of.empty() || std::find(one_of.begin(), one_of.end(), value) != one_of.end()) {
    return std::nullopt;
  }
  std::string list;
  for (const std::string& s : one_of) list += (list.empty() ? "" : ", ") + s;
  return "must be one of [" + list + "], got '" + std::string(value) + "'";
}

// ---------------------------------------------------------------- Document

Document::Document(std::shared_ptr<detail::State> state) : state_(std::move(state)) {}

Document Document::from_string(const std::string& text, const std::string& name) {
  auto st = std::make_shared<State>();
  st->name = name;
  try {
    st->root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(line_of(*st, e.mark.is_null() ? -1 : e.mark.line) + ": YAML syntax error: " +
                e.msg);
  }
  if (st->root.IsNull() || !st->root.IsDefined()) {
    st->root = YAML::Node(YAML::NodeType::Map);
  }
  if (!st->root.IsMap()) {
    throw Error(line_of(*st, st->root.Mark().is_null() ? -1 : st->root.Mark().line) +
                ": expected a map at the top level, got " + describe(st->root));
  }
  check_duplicates(*st, st->root, "");
  return Document(std::move(st));
}

Document Document::from_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw Error(file.string() + ": cannot read file: is a directory");
  }
  const std::optional<std::string> text = read_text_file(file);
  if (!text) {
    throw Error(file.string() + ": cannot read file: " +
                (std::filesystem::exists(file, ec) ? "permission denied or I/O error"
                                                   : "no such file"));
  }
  return from_string(*text, file.string());
}

void Document::set(const std::string& assignment) {
  State& st = *state_;
  auto fail = [&](const std::string& key, const std::string& problem) {
    throw Error("--set " + assignment + ": " + (key.empty() ? "" : "key '" + key + "': ") + problem);
  };
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) fail("", "expected key.path=value");
  const std::string path_text = assignment.substr(0, eq);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path_text.find('.', start);
    parts.push_back(path_text.substr(start, dot == std::string::npos ? dot : dot - start));
    if (parts.back().empty()) fail(path_text, "empty key in the path");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail(path_text, "value is not valid YAML: " + e.msg);
  }
  if (!value.IsDefined()) value = YAML::Node();
  check_duplicates(st, value, path_text);

  std::vector<detail::Override> created;
  YAML::Node cur = st.root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& comp = parts[i];
    const bool last = i + 1 == parts.size();
    if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);
    if (cur.IsSequence()) {
      const auto idx = parse_index(comp);
      if (!idx) {
        fail(join(parts, i + 1), "expected a list index (the value at '" + join(parts, i) +
                                     "' is a list), got '" + comp + "'");
      }
      if (*idx >= cur.size()) {
        fail(join(parts, i + 1), "index " + comp + " past the end of the list (" +
                                     std::to_string(cur.size()) + " elements)");
      }
      if (last) {
        cur[*idx] = value;
      } else {
        YAML::Node next = cur[*idx];
        cur.reset(next);
      }
    } else if (cur.IsMap()) {
      const bool present = find_key(cur, comp).has_value();
      if (!present) {
        created.push_back({std::vector<std::string>(parts.begin(), parts.begin() + i + 1),
                           assignment});
      }
      if (last) {
        cur[comp] = value;
      } else {
        if (!present) cur[comp] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = find_key(cur, comp)->second;
        cur.reset(next);
      }
    } else {
      fail(join(parts, i), "expected a map or a list to set '" + comp + "' in, got " +
                               describe(cur));
    }
  }
  for (auto& c : created) st.overrides.push_back(std::move(c));
  st.overrides.push_back({parts, assignment});
}

Section Document::root() {
  State& st = *state_;
  if (st.opened_paths.insert("").second) st.opened.emplace_back(Path{}, st.root);
  return Section(state_, {}, state_->root);
}

YAML::Node Document::resolved() const { return YAML::Clone(state_->resolved); }

std::string Document::resolved_text() const {
  YAML::Emitter out;
  emit(out, state_->resolved);
  return std::string(out.c_str()) + "\n";
}

const YAML::Node& Document::raw() const { return state_->root; }

void Document::finish_all() const {
  for (const auto& [path, node] : state_->opened) Section(state_, path, node).finish();
}

// ---------------------------------------------------------------- Section

Section::Section(std::shared_ptr<detail::State> state, detail::Path path, YAML::Node node)
    : state_(std::move(state)), path_(std::move(path)), node_(std::move(node)) {}

std::string Section::path() const { return join(path_); }

detail::Path Section::child(std::string_view key) const {
  Path p = path_;
  if (!key.empty()) p.push_back({std::string(key), false});
  return p;
}

std::string Section::where(std::string_view key) const { return location(*state_, child(key)); }

void Section::fail(std::string_view key, const std::string& problem) const {
  fail_at(*state_, child(key), problem);
}

bool Section::has(std::string_view key) const { return find_key(node_, key).has_value(); }

std::vector<std::string> Section::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

std::optional<YAML::Node> Section::take(std::string_view key, bool required) {
  state_->asked[path()].insert(std::string(key));
  auto kv = find_key(node_, key);
  if (!kv) {
    if (required) fail(key, "missing required key");
    return std::nullopt;
  }
  return kv->second;
}

void Section::record(std::string_view key, const YAML::Node& value) const {
  put(state_->resolved, child(key), value);
}

void Section::read(std::string_view key, bool& value, const Check& given, bool required) {
  const Check& check = check_for(key, KeyType::kBool, given);
  no_bounds(check, key);
  no_choices(check, key);
  if (auto n = take(key, required)) {
    if (auto p = to_bool(*n, value)) fail(key, *p);
  }
  record(key, encode(value));
}

namespace {
/// Reads one number of type T from `n` at `path`, applying `check`.
template <class T>
void read_number(const State& st, const Path& path, const YAML::Node& n, T& value,
                 const Check& check) {
  T v{};
  Problem p;
  if constexpr (std::is_same_v<T, double>) {
    p = to_double(n, v);
  } else {
    p = to_integer(n, v);
  }
  if (p) fail_at(st, path, *p);
  if (auto q = check.problem(static_cast<double>(v), n.Scalar())) fail_at(st, path, *q);
  value = v;
}

template <class T>
void read_list(const State& st, const Path& path, const YAML::Node& n, std::vector<T>& value,
               const Check& check) {
  const char* what = std::is_same_v<T, std::string> ? "expected a list of strings, got "
                     : std::is_same_v<T, int>       ? "expected a list of integers, got "
                                                    : "expected a list of numbers, got ";
  if (!n.IsSequence()) fail_at(st, path, what + describe(n));
  std::vector<T> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    Path ep = path;
    ep.push_back({std::to_string(i), true});
    const YAML::Node e = *element(n, i);
    T v{};
    if constexpr (std::is_same_v<T, std::string>) {
      if (auto p = to_string(e, v)) fail_at(st, ep, *p);
      if (auto p = check.problem(v)) fail_at(st, ep, *p);
    } else {
      read_number(st, ep, e, v, check);
    }
    out.push_back(std::move(v));
  }
  value = std::move(out);
}
}  // namespace

template <class T>
void Section::read_number_key(std::string_view key, KeyType type, T& value, const Check& given, bool required) {
  const Check& check = check_for(key, type, given);
  no_choices(check, key);
  if (auto n = take(key, required)) read_number(*state_, child(key), *n, value, check);
  if constexpr (std::is_integral_v<T>) {
    record(key, encode_integer(value));
  } else {
    record(key, encode(value));
  }
}

void Section::read(std::string_view key, int& value, const Check& given, bool required) {
  read_number_key(key, KeyType::kInt, value, given, required);
}

void Section::read(std::string_view key, std::int64_t& value, const Check& given, bool required) {
  read_number_key(key, KeyType::kInt64, value, given, required);
}

void Section::read(std::string_view key, std::uint64_t& value, const Check& given, bool required) {
  read_number_key(key, KeyType::kUint64, value, given, required);
}

void Section::read(std::string_view key, double& value, const Check& given, bool required) {
  read_number_key(key, KeyType::kNumber, value, given, required);
}

void Section::read(std::string_view key, std::string& value, const Check& given, bool required) {
  const Check& check = check_for(key, KeyType::kString, given);
  no_bounds(check, key);
  if (auto n = take(key, required)) {
    std::string v;
    if (auto p = to_string(*n, v)) fail(key, *p);
    if (auto p = check.problem(v)) fail(key, *p);
    value = std::move(v);
  }
  record(key, encode(value));
}

template <class T>
void Section::read_list_key(std::string_view key, KeyType type, std::vector<T>& value, const Check& given,
                            bool required) {
  const Check& check = check_for(key, type, given);
  if constexpr (std::is_same_v<T, std::string>) {
    no_bounds(check, key);
  } else {
    no_choices(check, key);
  }
  if (auto n = take(key, required)) read_list(*state_, child(key), *n, value, check);
  record(key, encode_list(value));
}

void Section::read(std::string_view key, std::vector<double>& value, const Check& given, bool required) {
  read_list_key(key, KeyType::kNumbers, value, given, required);
}

void Section::read(std::string_view key, std::vector<std::string>& value, const Check& given, bool required) {
  read_list_key(key, KeyType::kStrings, value, given, required);
}

void Section::read(std::string_view key, std::vector<int>& value, const Check& given, bool required) {
  read_list_key(key, KeyType::kInts, value, given, required);
}

Section Section::with_keys(const KeyTable& table) const {
  if (keys_ == &table && pattern_.empty()) return *this;
  if (keys_ != nullptr) {
    throw std::logic_error("config: section '" + path() + "' is read with the keys of '" + table.name() +
                           "' but '" + keys_->name() + "' declares it as '" + pattern_ +
                           "' without linking that table");
  }
  Section s = *this;
  s.keys_ = &table;
  s.pattern_.clear();
  s.names_ = false;
  return s;
}

const Key* Section::declared(std::string_view key, std::initializer_list<KeyType> types) const {
  if (keys_ == nullptr) return nullptr;
  const std::string full = pattern_.empty() ? std::string(key) : pattern_ + "." + std::string(key);
  const Key* decl = keys_->find(full);
  auto where = [&] { return "config: key '" + full + "' (at '" + path() + "') of '" + keys_->name() + "'"; };
  if (decl == nullptr) throw std::logic_error(where() + " is read but not declared");
  if (std::find(types.begin(), types.end(), decl->type()) == types.end()) {
    throw std::logic_error(where() + " is declared as " + decl->type_text() + " but read as " +
                           to_string(*types.begin()));
  }
  return decl;
}

const Check& Section::check_for(std::string_view key, KeyType type, const Check& given) const {
  if (names_) throw std::logic_error("config: '" + path() + "' holds names, each a map: no value '" + std::string(key) + "'");
  const Key* decl = declared(key, {type});
  if (decl == nullptr) return given;
  if (given.min || given.max || !given.one_of.empty()) {
    throw std::logic_error("config: key '" + std::string(key) + "' of '" + keys_->name() +
                           "': its check belongs in the key table");
  }
  return decl->value_check();
}

void Section::bind_child(Section& child, const Key* decl, std::string_view key, bool element) const {
  if (keys_ == nullptr) return;
  if (decl != nullptr && decl->linked() != nullptr) {
    child.keys_ = decl->linked();
    child.pattern_.clear();
    return;
  }
  child.keys_ = keys_;
  const std::string name = names_ ? std::string("<name>") : std::string(key);
  child.pattern_ = (pattern_.empty() ? name : pattern_ + "." + name) + (element ? "[]" : "");
  child.names_ = decl != nullptr && decl->type() == KeyType::kNames;
}

Section Section::section(std::string_view key) {
  // The entries of a names map are maps by declaration; other sub-sections are declared maps or names.
  const Key* decl = names_ ? nullptr : declared(key, {KeyType::kMap, KeyType::kNames});
  auto n = take(key, false);
  if (n && !n->IsMap() && !n->IsNull()) fail(key, "expected a map, got " + describe(*n));
  const Path p = child(key);
  ensure(state_->resolved, p, YAML::NodeType::Map);
  YAML::Node node = n && n->IsMap() ? *n : YAML::Node();
  if (state_->opened_paths.insert(join(p)).second) state_->opened.emplace_back(p, node);
  Section child(state_, p, node);
  bind_child(child, decl, key, false);
  return child;
}

std::vector<Section> Section::list(std::string_view key) {
  if (names_) throw std::logic_error("config: '" + path() + "' holds names, each a map: no list '" + std::string(key) + "'");
  const Key* decl = declared(key, {KeyType::kList});
  auto n = take(key, false);
  const Path p = child(key);
  if (n && !n->IsSequence() && !n->IsNull()) {
    fail(key, "expected a list of maps, got " + describe(*n));
  }
  ensure(state_->resolved, p, YAML::NodeType::Sequence);
  std::vector<Section> out;
  if (!n || n->IsNull()) return out;
  out.reserve(n->size());
  for (std::size_t i = 0; i < n->size(); ++i) {
    Path ep = p;
    ep.push_back({std::to_string(i), true});
    const YAML::Node e = *element(*n, i);
    if (!e.IsMap()) fail_at(*state_, ep, "expected a map, got " + describe(e));
    ensure(state_->resolved, ep, YAML::NodeType::Map);
    if (state_->opened_paths.insert(join(ep)).second) state_->opened.emplace_back(ep, e);
    Section element(state_, ep, e);
    bind_child(element, decl, key, true);
    out.push_back(std::move(element));
  }
  return out;
}

YAML::Node Section::node(std::string_view key) {
  if (names_) throw std::logic_error("config: '" + path() + "' holds names, each a map: no value '" + std::string(key) + "'");
  declared(key, {KeyType::kYaml});
  auto n = take(key, false);
  if (!n) return YAML::Node();
  YAML::Node copy = YAML::Clone(*n);
  record(key, copy);
  return YAML::Clone(*n);
}

void Section::finish() const {
  if (!node_.IsMap()) return;
  const std::set<std::string>& asked = state_->asked[path()];
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (asked.count(key) != 0) continue;
    std::string hint;
    std::size_t best = 3;
    for (const std::string& known : asked) {
      const std::size_t d = edit_distance(key, known);
      if (d < best && d < std::max(key.size(), known.size())) {
        best = d;
        hint = " (did you mean '" + known + "'?)";
      }
    }
    fail(key, "unknown key" + hint);
  }
}

}  // namespace terrlab::config
