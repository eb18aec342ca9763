#include "scenarios/runner/components.h"

#include <algorithm>
#include <memory>
#include <set>
#include <sstream>

#include <spdlog/spdlog.h>

#include "common/config/key_table.h"
#include "common/terrain/terrain_config.h"
#include "ins_bridge/ins_config.h"
#include "sensor_sim/sensor_config.h"
#include "terrain_nav/estimator_config.h"
#include "vehicle_sim/land_crossing.h"
#include "vehicle_sim/trajectory_file.h"
#include "scenarios/runner/scenario_keys.h"
#include "vehicle_sim/vehicle_config.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {

/// Relative paths in the sections the participants get are made absolute here, so their --config files
/// (in the run folder) mean the same as the scenario.
/// Makes a relative path (or list of paths) at node[keys...] absolute against dir; a key "x[]" walks every
/// element of the list x, "<name>" every value of a mapping (common/config/key_table.h's paths).
/// (yaml-cpp: `a = b` overwrites what a refers to; reset() rebinds, which is what a walk needs.)
void absolutize(YAML::Node node, const std::vector<std::string>& keys, std::size_t from, const fs::path& dir) {
  for (std::size_t i = from; i + 1 < keys.size(); ++i) {
    const std::string& key = keys[i];
    if (key == "<name>" || (key.size() > 2 && key.compare(key.size() - 2, 2, "[]") == 0)) {
      YAML::Node container = node;
      if (key != "<name>") {
        if (!node.IsMap() || !node[key.substr(0, key.size() - 2)]) return;
        container.reset(node[key.substr(0, key.size() - 2)]);
      }
      if (!container.IsSequence() && !container.IsMap()) return;
      for (auto element : container) {
        absolutize(container.IsMap() ? YAML::Node(element.second) : YAML::Node(element), keys, i + 1, dir);
      }
      return;
    }
    if (!node.IsMap() || !node[key]) return;
    node.reset(node[key]);
  }
  if (!node.IsMap() || !node[keys.back()]) return;
  YAML::Node leaf = node[keys.back()];
  auto fix = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (dir / p).lexically_normal().string(); };
  if (leaf.IsScalar()) {
    const auto v = leaf.as<std::string>();
    if (!v.empty()) node[keys.back()] = fix(v);
  } else if (leaf.IsSequence()) {
    for (std::size_t i = 0; i < leaf.size(); ++i) leaf[i] = fix(leaf[i].as<std::string>());
  }
}

/// The keys the components declare as files (Key::file), each as its path from the scenario's root split at
/// the dots: {"terrain", "truth", "path"}, {"vehicle", "trajectory", "position_csv"}, ...
const std::vector<std::vector<std::string>>& file_keys() {
  static const std::vector<std::vector<std::string>> keys = [] {
    std::vector<std::vector<std::string>> out;
    for (const config::KeyRow& row : config::flatten(scenario_keys())) {
      if (!row.key->names_file()) continue;
      std::vector<std::string> parts;
      std::stringstream path(row.path);
      for (std::string part; std::getline(path, part, '.');) parts.push_back(part);
      out.push_back(parts);
    }
    return out;
  }();
  return keys;
}

/// resolved[key] for a participant's --config file, with the section's file keys made absolute.
YAML::Node section_copy(const YAML::Node& resolved, const char* key, const fs::path& dir) {
  YAML::Node copy = resolved[key] ? YAML::Clone(resolved[key]) : YAML::Node(YAML::NodeType::Map);
  YAML::Node holder;
  holder[key] = copy;
  for (const auto& keys : file_keys()) {
    if (config::section_of(keys.front()) == key) absolutize(holder, keys, 0, dir);
  }
  return holder[key];
}

}  // namespace

void read_component_sections(config::Section root, const fs::path& scenario_dir, double duration_s) {
  // The truth of a file is built here, so holes without a nodata policy are exit 2 before any start.
  std::shared_ptr<const terrain::Grid> truth;
  if (root.has("terrain")) truth = terrain::validate_terrain(terrain::read_terrain_config(root.section("terrain"), scenario_dir));
  if (root.has("vehicle")) {
    const auto v = vehicle::read_vehicle_config(root.section("vehicle"));
    // Land (terrain.truth.nodata: land) on the planned track: said here, on the terminal, before the run.
    if (truth && !v.trajectory) {
      const auto track = vehicle::planned_track(v, *truth);
      const terrain::GridGeometry& g = truth->geometry();
      const double centre_n = 0.5 * (g.north0_m + g.north_max_m()), centre_e = 0.5 * (g.east0_m + g.east_max_m());
      for (const auto& c : vehicle::find_land_crossings(track, *truth)) {
        spdlog::warn("{}: key 'vehicle.guidance': the planned track crosses land on the leg to path point {} of {}, "
                     "first at north {:.1f} m, east {:.1f} m from the terrain centre ({:.1f} m above the datum)",
                     root.where("vehicle"), c.leg, track.size() - 1, c.at.north_m - centre_n, c.at.east_m - centre_e,
                     -c.depth_m);
      }
    }
    if (v.trajectory) vehicle::check_trajectory_files(*v.trajectory, duration_s);
  }
  std::vector<std::string> aiding;
  if (root.has("ins")) aiding = ins::read_ins_config(root.section("ins")).aiding;
  std::vector<std::string> sensor_names;
  if (root.has("sensors")) {
    for (const auto& s : sensor::read_sensors_config(root)) sensor_names.push_back(s.name);
  }
  std::set<std::string> names;
  std::vector<std::string> feedback;  // estimators in ins.aiding whose posterior the INS takes (CLOSED_LOOP.md)
  for (auto entry : root.list("navigation")) {
    const auto est = nav::read_estimator_config(entry, sensor_names);
    if (!names.insert(est.name).second) entry.fail("name", "estimator '" + est.name + "' is defined twice");
    const bool aids = std::find(aiding.begin(), aiding.end(), est.name) != aiding.end();
    if (aids && est.algorithm != nav::Algorithm::kTercom && est.aiding_fix == nav::AidingFix::kFeedback) {
      feedback.push_back(est.name);
      if (!est.drift_from_nav) {
        spdlog::warn("{}: estimator '{}' aids the INS with aiding.fix: feedback but predicts with its own drift "
                     "model (drift.from_nav: false): the prior its pings update is then not the INS's",
                     entry.where("drift"), est.name);
      }
    }
  }
  if (feedback.size() > 1) {
    root.section("ins").fail("aiding", "estimators '" + feedback[0] + "' and '" + feedback[1] +
                                           "' both use aiding.fix: feedback: each would replace the INS's position "
                                           "by its own posterior; keep one, or give the others aiding.fix: information");
  }
  if (root.has("navigation") && !root.has("terrain")) root.fail("navigation", "needs a terrain: section (the DTM)");
  if (root.has("vehicle") && !root.has("terrain")) root.fail("vehicle", "needs a terrain: section (the seabed)");
}

std::vector<ParticipantSpec> component_participants(const YAML::Node& resolved, const fs::path& scenario_dir) {
  std::vector<ParticipantSpec> out;
  auto spec = [&](const std::string& name, const std::string& role, std::initializer_list<const char*> sections) {
    ParticipantSpec p;
    p.name = name;
    p.role = role;
    p.executable = role;
    p.config = YAML::Node(YAML::NodeType::Map);
    for (const char* s : sections) {
      if (resolved[s]) p.config[s] = section_copy(resolved, s, scenario_dir);
    }
    return p;
  };
  if (resolved["vehicle"]) out.push_back(spec("vehicle_sim", "vehicle_sim", {"terrain", "vehicle"}));
  bool simulated = false;
  if (resolved["sensors"]) {
    for (const auto& s : resolved["sensors"]) {
      if (!s["source"] || s["source"].as<std::string>() == "simulated") simulated = true;
    }
  }
  if (simulated) out.push_back(spec("sensor_sim", "sensor_sim", {"terrain", "sensors"}));
  if (resolved["ins"] && !ins_is_external_participant(resolved)) out.push_back(spec("ins_bridge", "ins_bridge", {"ins"}));
  if (resolved["navigation"]) {
    for (const auto& entry : resolved["navigation"]) {
      const auto name = entry["name"].as<std::string>();
      auto p = spec("nav_" + name, "terrain_nav", {"terrain", "sensors", "ins"});
      p.config["estimator"] = YAML::Clone(entry);
      for (const auto& keys : file_keys()) {  // an entry of navigation: its keys after "navigation[]"
        if (config::section_of(keys.front()) == "navigation") absolutize(p.config["estimator"], keys, 1, scenario_dir);
      }
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace terrlab::runner
