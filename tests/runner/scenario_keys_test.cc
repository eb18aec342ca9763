/// `terrlab scenario keys` against the readers (issue 19 part 5): walks every key the listing declares
/// through load_scenario, the path every scenario takes:
/// - a scenario setting the key (to its default, or to an example value) is accepted;
/// - without it, the reader fills in the default the listing prints (a required key is refused);
/// - a value outside the declared range or choices is refused, naming the key;
/// - a key the listing does not declare is refused in every map of the scenario;
/// - every key the shipped scenario files use is in the listing, and the listing prints every key.
/// A key the reader reads but the table does not declare fails here through std::logic_error.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/config/config.h"
#include "common/config/key_table.h"
#include "scenarios/runner/commands/keys_command.h"
#include "scenarios/runner/scenario.h"
#include "scenarios/runner/scenario_keys.h"

namespace terrlab::runner {
namespace {

namespace fs = std::filesystem;
using config::Key;
using config::KeyRow;
using config::KeyType;

const std::string kTile = std::string(TERRLAB_SHARED_DATA_DIR) + "/monterey/MontereyBay.R_-121.815_-121.805_36.790_36.800.epsg3857.tif";
const std::string kTrajectory = std::string(TERRLAB_SOURCE_DIR) + "/scenarios/data/real_trajectory/";
/// The name a `<name>` path element stands for (the base scenario's sensor, so decimation.sensors accepts it).
constexpr const char* kName = "dvl";

/// Closed loop over a synthetic terrain: every section the probes add to loads on top of it.
constexpr const char* kBase = R"(name: probe
duration_s: 1
terrain: {}
vehicle: {}
sensors: [{name: dvl, type: dvl}]
ins: {}
navigation: [{name: pmf}]
)";

/// For the `replay:` keys: the replayed topics' publishers (vehicle, ins, simulated sensors) left out.
constexpr const char* kReplayBase = R"(name: probe
duration_s: 1
)";

/// Values for keys without a default to set (required, optional without one, or a default in words), by the
/// end of their full path. The first match wins.
const std::vector<std::pair<std::string, std::string>>& examples() {
  static const std::vector<std::pair<std::string, std::string>> e = {
      {"participants[].name", "p1"},
      {"participants[].executable", "/bin/true"},
      {"participants[].config", "{any: 1}"},
      {"hosts[].name", "h1"},
      {"hosts[].participants", "[vehicle_sim]"},
      {"network.peers", "[127.0.0.1]"},
      {"network.server.address", "127.0.0.1"},
      {"output.dir", "runs/probe"},
      {"truth.origin.lat_deg", "36.8"},
      {"truth.origin.lon_deg", "-121.82"},
      {"truth.path", kTile},
      {"truth.background.path", kTile},
      {"truth.spacing_m", "10"},
      {"dtm.path", kTile},
      {"dtm.background.path", kTile},
      {"dtm.grid", "resampled"},
      {"start.north_m", "0"},
      {"start.east_m", "0"},
      {"end.north_m", "100"},
      {"end.east_m", "100"},
      {"region.north_min_m", "-100"},
      {"region.north_max_m", "100"},
      {"region.east_min_m", "-100"},
      {"region.east_max_m", "100"},
      {"vehicle.file", std::string(TERRLAB_SOURCE_DIR) + "/vehicle_sim/vehicles/remus100.yaml"},
      {"vehicle.start.lat_deg", "36.8"},
      {"vehicle.start.lon_deg", "-121.82"},
      {"guidance.depth_m", "20"},
      {"guidance.altitude_m", "20"},
      {"waypoints[].north_m", "100"},
      {"waypoints[].east_m", "100"},
      {"profile[].depth_m", "0"},
      {"profile[].north_mps", "0.1"},
      {"profile[].east_mps", "0"},
      {"trajectory.position_csv", kTrajectory + "position.csv"},
      {"trajectory.attitude_csv", kTrajectory + "attitude.csv"},
      {"trajectory.start_time_s", "43210"},
      {"sensors[].name", "dvl"},
      {"sensors[].type", "dvl"},
      {"external.participant", "driver"},
      {"svp.depth_m", "[0, 100]"},
      {"svp.speed_mps", "[1500, 1490]"},
      {"navigation[].name", "pmf"},
      {"name", "probe"},
  };
  return e;
}

/// Keys that are read only together with another one.
const std::map<std::string, std::pair<std::string, std::string>>& companions() {
  static const std::map<std::string, std::pair<std::string, std::string>> c = {
      {"vehicle.start.lat_deg", {"vehicle.start.lon_deg", "-121.82"}},
      {"vehicle.start.lon_deg", {"vehicle.start.lat_deg", "36.8"}},
  };
  return c;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0 &&
         (s.size() == tail.size() || s[s.size() - tail.size() - 1] == '.');
}

std::optional<std::string> example_for(const std::string& path) {
  for (const auto& [tail, value] : examples()) {
    if (ends_with(path, tail)) return value;
  }
  return std::nullopt;
}

/// One step of a concrete path in a document: a map key or a list index.
struct Step {
  std::string name;
  bool index = false;
};
using Path = std::vector<Step>;

/// "a.b[].<name>.c" -> a, b, 0, dvl, c.
Path concrete(const std::string& pattern) {
  Path out;
  std::stringstream in(pattern);
  std::string part;
  while (std::getline(in, part, '.')) {
    const bool list = part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0;
    if (list) part.resize(part.size() - 2);
    out.push_back({part == "<name>" ? kName : part, false});
    if (list) out.push_back({"0", true});
  }
  return out;
}

/// "a.b.0.dvl.c", as config::Error messages name keys.
std::string dotted(const Path& p) {
  std::string out;
  for (const Step& s : p) out += (out.empty() ? "" : ".") + s.name;
  return out;
}

YAML::Node get_at(const YAML::Node& root, const Path& p) {
  YAML::Node cur = YAML::Clone(root);
  for (const Step& s : p) {
    YAML::Node next;
    if (s.index) {
      if (!cur.IsSequence() || cur.size() <= std::stoul(s.name)) return YAML::Node(YAML::NodeType::Undefined);
      next = cur[std::stoul(s.name)];
    } else {
      if (!cur.IsMap() || !cur[s.name]) return YAML::Node(YAML::NodeType::Undefined);
      next = cur[s.name];
    }
    cur.reset(next);
  }
  return cur;
}

bool has_at(const YAML::Node& root, const Path& p) { return get_at(root, p).IsDefined(); }

void put_at(YAML::Node node, const Path& p, std::size_t i, const YAML::Node& value) {
  const Step& s = p[i];
  const bool last = i + 1 == p.size();
  const auto fresh = [&] { return YAML::Node(p[i + 1].index ? YAML::NodeType::Sequence : YAML::NodeType::Map); };
  if (s.index) {
    const std::size_t idx = std::stoul(s.name);
    while (node.size() <= idx) node.push_back(YAML::Node(YAML::NodeType::Map));
    if (last) {
      node[idx] = value;
    } else {
      if (node[idx].IsNull()) node[idx] = fresh();
      put_at(node[idx], p, i + 1, value);
    }
  } else if (last) {
    node[s.name] = value;
  } else {
    if (!node[s.name] || node[s.name].IsNull()) node[s.name] = fresh();
    put_at(node[s.name], p, i + 1, value);
  }
}

void put_at(YAML::Node& root, const Path& p, const YAML::Node& value) { put_at(root, p, 0, value); }

void erase_at(YAML::Node& root, const Path& p) {
  Path parent(p.begin(), p.end() - 1);
  YAML::Node cur = root;
  for (const Step& s : parent) {
    YAML::Node next = s.index ? cur[std::stoul(s.name)] : cur[s.name];
    cur.reset(next);
  }
  if (cur.IsMap()) cur.remove(p.back().name);
}

/// Compares a resolved value with a default as the listing prints it.
bool same_value(const YAML::Node& a, const YAML::Node& b, KeyType type) {
  if (a.IsSequence() || b.IsSequence()) {
    if (!a.IsSequence() || !b.IsSequence() || a.size() != b.size()) return false;
    const KeyType element = type == KeyType::kStrings ? KeyType::kString : KeyType::kNumber;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!same_value(a[i], b[i], element)) return false;
    }
    return true;
  }
  if (!a.IsScalar() || !b.IsScalar()) return a.IsNull() && b.IsNull();
  const bool number = type == KeyType::kNumber || type == KeyType::kNumbers || type == KeyType::kInt ||
                      type == KeyType::kInt64 || type == KeyType::kUint64 || type == KeyType::kInts;
  if (!number) return a.Scalar() == b.Scalar();
  const double x = std::stod(a.Scalar()), y = std::stod(b.Scalar());
  return std::abs(x - y) <= 1e-6 * std::max(1.0, std::max(std::abs(x), std::abs(y)));
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter out;
  out << n;
  return out.c_str();
}

class ScenarioKeys : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("terrlab_scenario_keys_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    recording_ = (dir_ / "record.mcap").string();
    std::ofstream(recording_) << "stands for a recording: only its existence is checked on loading\n";
    rows_ = config::flatten(scenario_keys());
    for (const KeyRow& r : rows_) by_path_[r.path] = &r;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// Loads `doc` as a scenario file; the config::Error message, or "" when it loads.
  std::string load(const YAML::Node& doc, Scenario* out = nullptr) const {
    const fs::path file = dir_ / "probe.yaml";
    std::ofstream(file) << emit(doc) << "\n";
    try {
      Scenario sc = load_scenario(file, {});
      if (out != nullptr) *out = std::move(sc);
      return "";
    } catch (const config::Error& e) {
      return e.what();
    } catch (const std::logic_error& e) {  // a reader reading an undeclared key
      return std::string("logic_error: ") + e.what();
    }
  }

  YAML::Node base_for(const std::string& path) const {
    YAML::Node doc = YAML::Load(config::section_of(path) == "replay" ? kReplayBase : kBase);
    if (config::section_of(path) == "replay") doc["replay"]["recording"] = recording_;
    return doc;
  }

  /// The pattern of the map that holds `path`: "sensors[]" for "sensors[].name", "" at the top.
  static std::string container_of(const std::string& path) {
    const auto dot = path.rfind('.');
    return dot == std::string::npos ? "" : path.substr(0, dot);
  }

  /// The row that declares that map (a list's or a names map's own row).
  static std::string parent_path(const std::string& path) {
    std::string p = container_of(path);
    if (p.size() > 2 && p.compare(p.size() - 2, 2, "[]") == 0) p.resize(p.size() - 2);
    if (ends_with(p, "<name>")) p.resize(p.size() - std::string(".<name>").size());
    return p;
  }

  /// Whether the conditions of `row` and of its ancestors hold in `doc` (an absent key has its default).
  bool conditions_hold(const YAML::Node& doc, const KeyRow& row) const {
    for (std::string p = row.path; !p.empty(); p = parent_path(p)) {
      const KeyRow* r = by_path_.at(p);
      for (const auto& c : r->conditions) {
        const YAML::Node v = get_at(doc, concrete(c.path));
        const KeyRow* cr = by_path_.at(c.path);
        const std::string text = v.IsDefined() ? v.Scalar() : cr->key->default_text();
        if (text != c.value) return false;
      }
    }
    return true;
  }

  /// A valid value of `row`: its default, its example, or (a default in words) what the reader fills in.
  YAML::Node value_for(const KeyRow& row) const {
    if (row.key->default_kind() == Key::Default::kValue) return YAML::Load(row.key->default_text());
    if (row.path == "replay.recording") return YAML::Node(recording_);
    if (const auto e = example_for(row.path)) return YAML::Load(*e);
    if (row.key->default_kind() == Key::Default::kNote) {
      Scenario sc;
      const std::string error = load(without(row), &sc);
      const YAML::Node filled = get_at(sc.resolved, concrete(row.path));
      if (error.empty() && filled.IsDefined()) return YAML::Clone(filled);
    }
    ADD_FAILURE() << "no example value for " << row.path << ": add one to examples()";
    return YAML::Node();
  }

  /// `doc` with the conditions of `row` and its ancestors applied and every required key (but `except`) of
  /// every container present filled in with its example, until nothing changes.
  void complete(YAML::Node& doc, const KeyRow& row, const std::string& except) const {
    for (std::string p = row.path; !p.empty(); p = parent_path(p)) {
      for (const auto& c : by_path_.at(p)->conditions) put_at(doc, concrete(c.path), YAML::Load(c.value));
    }
    if (const auto it = companions().find(row.path); it != companions().end()) {
      put_at(doc, concrete(it->second.first), YAML::Load(it->second.second));
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (const KeyRow& r : rows_) {
        if (r.key->default_kind() != Key::Default::kRequired || r.path == except) continue;
        const Path at = concrete(r.path);
        const std::string container = container_of(r.path);
        if (!container.empty() && !has_at(doc, concrete(container))) continue;
        if (has_at(doc, at) || !conditions_hold(doc, r)) continue;
        if (r.key->type() == KeyType::kMap) {
          put_at(doc, at, YAML::Node(YAML::NodeType::Map));
        } else {
          put_at(doc, at, value_for(r));
        }
        changed = true;
      }
    }
  }

  /// A document where `row`'s container exists (with what it requires) but `row` itself is absent.
  YAML::Node without(const KeyRow& row) const {
    YAML::Node doc = base_for(row.path);
    const std::string container = container_of(row.path);
    if (!container.empty() && !has_at(doc, concrete(container))) {
      put_at(doc, concrete(container), YAML::Node(YAML::NodeType::Map));
    }
    complete(doc, row, row.path);
    const Path at = concrete(row.path);
    if (has_at(doc, at)) erase_at(doc, at);
    return doc;
  }

  /// A document that sets `row` to `value`, with everything it needs.
  YAML::Node with(const KeyRow& row, const YAML::Node& value) const {
    YAML::Node doc = base_for(row.path);
    put_at(doc, concrete(row.path), value);
    complete(doc, row, "");
    put_at(doc, concrete(row.path), value);
    return doc;
  }

  fs::path dir_;
  std::string recording_;
  std::vector<KeyRow> rows_;
  std::map<std::string, const KeyRow*> by_path_;
};

TEST_F(ScenarioKeys, EveryListedKeyIsAcceptedByItsReader) {
  for (const KeyRow& row : rows_) {
    const YAML::Node value = row.key->type() == KeyType::kMap    ? YAML::Node(YAML::NodeType::Map)
                             : row.key->type() == KeyType::kList ? YAML::Node(YAML::NodeType::Sequence)
                             : row.key->type() == KeyType::kNames ? YAML::Node(YAML::NodeType::Map)
                                                                   : value_for(row);
    const YAML::Node doc = with(row, value);
    EXPECT_EQ(load(doc), "") << row.path << " = " << emit(value) << " in\n" << emit(doc);
  }
}

TEST_F(ScenarioKeys, WithoutAKeyTheReaderHasTheListedDefaultOrRefusesARequiredOne) {
  for (const KeyRow& row : rows_) {
    const Key::Default kind = row.key->default_kind();
    if (kind == Key::Default::kNote || kind == Key::Default::kNone) continue;  // nothing to compare
    const YAML::Node doc = without(row);
    Scenario sc;
    const std::string error = load(doc, &sc);
    const std::string key = dotted(concrete(row.path));
    if (kind == Key::Default::kRequired) {
      EXPECT_NE(error.find("key '" + key), std::string::npos) << row.path << " is listed as required; got '" << error
                                                               << "' from\n" << emit(doc);
      continue;
    }
    ASSERT_EQ(error, "") << row.path << " absent:\n" << emit(doc);
    const YAML::Node resolved = get_at(sc.resolved, concrete(row.path));
    EXPECT_TRUE(resolved.IsDefined()) << row.path << ": the reader does not fill in the default it is listed with";
    if (resolved.IsDefined()) {
      EXPECT_TRUE(same_value(resolved, YAML::Load(row.key->default_text()), row.key->type()))
          << row.path << ": listed default " << row.key->default_text() << ", the reader's " << emit(resolved);
    }
  }
}

TEST_F(ScenarioKeys, AValueOutsideTheListedRangeOrChoicesIsRefusedNamingTheKey) {
  int checked = 0;
  for (const KeyRow& row : rows_) {
    const config::Check& c = row.key->value_check();
    std::string bad;
    if (!c.one_of.empty()) {
      bad = "not_one_of_them";
    } else if (c.min) {
      bad = config::format_number(c.min_exclusive ? *c.min : *c.min - 1);
    } else if (c.max) {
      bad = config::format_number(c.max_exclusive ? *c.max : *c.max + 1);
    } else {
      continue;
    }
    const bool list = row.key->type() == KeyType::kNumbers || row.key->type() == KeyType::kStrings ||
                      row.key->type() == KeyType::kInts;
    const YAML::Node value = YAML::Load(list ? "[" + bad + ", " + bad + ", " + bad + "]" : bad);
    const YAML::Node doc = with(row, value);
    const std::string error = load(doc);
    EXPECT_NE(error.find("key '" + dotted(concrete(row.path))), std::string::npos) << row.path << " = " << bad << ": '" << error << "'";
    EXPECT_NE(error.find("must be"), std::string::npos) << row.path << " = " << bad << ": '" << error << "'";
    ++checked;
  }
  EXPECT_GE(checked, 150);
}

TEST_F(ScenarioKeys, AKeyNotListedIsRefusedInEveryMap) {
  std::vector<std::string> maps = {""};
  for (const KeyRow& row : rows_) {
    if (row.key->type() == KeyType::kMap) maps.push_back(row.path);
    if (row.key->type() == KeyType::kList) maps.push_back(row.path + "[]");
    if (row.key->type() == KeyType::kNames) maps.push_back(row.path + ".<name>");
  }
  for (const std::string& m : maps) {
    const std::string key = m.empty() ? "not_a_listed_key" : m + ".not_a_listed_key";
    YAML::Node doc;
    if (m.empty()) {
      doc = YAML::Load(kBase);
    } else {
      // Build the container through one of its listed keys, then add the stranger beside it.
      const KeyRow* inside = nullptr;
      for (const KeyRow& row : rows_) {
        if (row.path.rfind(m + ".", 0) == 0 && row.key->type() != KeyType::kMap && row.key->type() != KeyType::kList &&
            row.key->type() != KeyType::kNames) {
          inside = &row;
          break;
        }
      }
      ASSERT_NE(inside, nullptr) << m << " declares no keys";
      doc = with(*inside, value_for(*inside));
    }
    put_at(doc, concrete(key), YAML::Node(1));
    const std::string error = load(doc);
    EXPECT_NE(error.find("key '" + dotted(concrete(key)) + "': unknown key"), std::string::npos)
        << key << ": '" << error << "' from\n" << emit(doc);
  }
}

/// The listing's row for a key of a document at `pattern` (walked like the readers do).
void walk_keys(const YAML::Node& map, const std::string& pattern, const std::map<std::string, const KeyRow*>& rows,
               bool names, const std::string& file, std::set<std::string>& missing) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    const YAML::Node value = it->second;
    const std::string path = (pattern.empty() ? "" : pattern + ".") + (names ? "<name>" : key);
    if (names) {
      if (value.IsMap()) walk_keys(value, path, rows, false, file, missing);
      continue;
    }
    const auto row = rows.find(path);
    if (row == rows.end()) {
      missing.insert(file + ": " + path);
      continue;
    }
    const KeyType type = row->second->key->type();
    if (type == KeyType::kMap && value.IsMap()) walk_keys(value, path, rows, false, file, missing);
    if (type == KeyType::kNames && value.IsMap()) walk_keys(value, path, rows, true, file, missing);
    if (type == KeyType::kList && value.IsSequence()) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        const YAML::Node e = value[i];
        if (e.IsMap()) walk_keys(e, path + "[]", rows, false, file, missing);
      }
    }
  }
}

TEST_F(ScenarioKeys, EveryKeyOfTheShippedScenariosIsListed) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(TERRLAB_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  for (const auto& d : fs::directory_iterator(fs::path(TERRLAB_SOURCE_DIR) / "tests")) {
    if (!fs::is_directory(d.path() / "scenarios")) continue;
    for (const auto& e : fs::directory_iterator(d.path() / "scenarios")) {
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    }
  }
  ASSERT_GE(files.size(), 15u);
  std::set<std::string> missing;
  std::size_t keys = 0;
  for (const auto& f : files) {
    const YAML::Node doc = YAML::LoadFile(f.string());
    walk_keys(doc, "", by_path_, false, f.filename().string(), missing);
    keys += doc.size();
  }
  EXPECT_GT(keys, 0u);
  for (const auto& m : missing) ADD_FAILURE() << "not listed: " << m;
}

// A key read only on a branch no probe takes (and no shipped scenario uses) would escape the tests above if its
// declaration were missing: every key name the readers' sources ask for must be declared in their sections.
TEST_F(ScenarioKeys, EveryKeyNameTheReadersAskForIsDeclared) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> readers = {
      {"sensor_sim/sensor_config.cc", {"sensors"}},
      {"vehicle_sim/vehicle_config.cc", {"vehicle"}},
      {"ins_bridge/ins_config.cc", {"ins"}},
      {"terrain_nav/estimator_config.cc", {"navigation"}},
      {"common/terrain/terrain_config.cc", {"terrain"}},
      {"scenarios/runner/hosts.cc", {"network", "hosts"}},
      {"scenarios/runner/security_config.cc", {"security"}},
      {"scenarios/runner/scenario.cc", key_sections(scenario_keys())},
      {"scenarios/runner/components.cc", key_sections(scenario_keys())},
  };
  const std::regex call(
      R"re((?:\b(?:get|require|section|list|node|has|fail|where|read_deg|read_vector3|get_deg|get_enum)\((?:\w+, )?|std::pair\{)"([a-z_][a-z0-9_]*)")re");
  for (const auto& [file, sections] : readers) {
    std::set<std::string> declared;
    for (const KeyRow& row : rows_) {
      const std::string g = config::section_of(row.path);
      if (std::find(sections.begin(), sections.end(), g) == sections.end() &&
          !(std::find(sections.begin(), sections.end(), "top") != sections.end() && row.path == g)) {
        continue;
      }
      std::stringstream parts(row.path);
      for (std::string part; std::getline(parts, part, '.');) {
        if (part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0) part.resize(part.size() - 2);
        declared.insert(part);
      }
    }
    std::ifstream in(fs::path(TERRLAB_SOURCE_DIR) / file);
    ASSERT_TRUE(in) << file;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    int names = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), call); it != std::sregex_iterator(); ++it) {
      ++names;
      EXPECT_EQ(declared.count((*it)[1]), 1u) << file << " reads '" << (*it)[1] << "', declared in none of its sections";
    }
    EXPECT_GT(names, 0) << file;
  }
}

TEST_F(ScenarioKeys, TheListingPrintsEveryKeyGroupedBySection) {
  std::ostringstream out, err;
  ASSERT_EQ(print_keys(scenario_keys(), {}, out, err), 0) << err.str();
  std::set<std::string> printed;
  std::istringstream lines(out.str());
  for (std::string line; std::getline(lines, line);) printed.insert(line.substr(0, line.find(' ')));
  for (const KeyRow& row : rows_) EXPECT_EQ(printed.count(row.path), 1u) << row.path;

  const std::vector<std::string> sections = key_sections(scenario_keys());
  const std::vector<std::string> expected = {"top", "output", "run", "evaluation", "security", "participants", "replay",
                                             "terrain", "vehicle", "sensors", "ins", "navigation", "network", "hosts"};
  EXPECT_EQ(sections, expected);

  std::ostringstream one, md;
  ASSERT_EQ(print_keys(scenario_keys(), {"sensors", "text"}, one, err), 0);
  EXPECT_NE(one.str().find("sensors[].beam_width_deg"), std::string::npos);
  EXPECT_EQ(one.str().find("ins.rate_hz"), std::string::npos);
  ASSERT_EQ(print_keys(scenario_keys(), {"top", "md"}, md, err), 0);
  EXPECT_NE(md.str().find("| `duration_s` | number | 60 | s | > 0 |"), std::string::npos) << md.str();
}

TEST_F(ScenarioKeys, AnUnknownSectionNamesTheKnownOnes) {
  std::ostringstream out, err;
  EXPECT_EQ(print_keys(scenario_keys(), {"sensor", "text"}, out, err), 2);
  EXPECT_EQ(out.str(), "");
  EXPECT_NE(err.str().find("no section 'sensor'; the sections are: top, output, run"), std::string::npos) << err.str();
}

TEST_F(ScenarioKeys, AReaderAskingForAnUndeclaredKeyIsABug) {
  const config::KeyTable table("probe", {Key::of<double>("known", "m").def("1").doc("a declared key")});
  auto doc = config::Document::from_string("known: 2\nother: 3\n", "probe.yaml");
  config::Section s = doc.root().with_keys(table);
  double v = 0;
  s.get("known", v);
  EXPECT_EQ(v, 2.0);
  EXPECT_THROW(s.get("other", v), std::logic_error);
  int wrong_type = 0;
  EXPECT_THROW(s.get("known", wrong_type), std::logic_error);
  EXPECT_THROW(s.get("known", v, config::Check::positive()), std::logic_error);  // the table holds the check
}

}  // namespace
}  // namespace terrlab::runner
