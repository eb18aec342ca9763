#include "scenarios/runner/components.h"

#include <algorithm>
#include <memory>
#include <set>

#include <spdlog/spdlog.h>

#include "common/terrain/terrain_config.h"
#include "ins_bridge/ins_config.h"
#include "sensor_sim/sensor_config.h"
#include "terrain_nav/estimator_config.h"
#include "vehicle_sim/land_crossing.h"
#include "vehicle_sim/trajectory_file.h"
#include "vehicle_sim/vehicle_config.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {

/// Relative paths in the sections the participants get are made absolute here, so their --config files
/// (in the run folder) mean the same as the scenario.
/// Makes a relative path (or list of paths) at node[keys...] absolute against dir.
/// (yaml-cpp: `a = b` overwrites what a refers to; reset() rebinds, which is what a walk needs.)
void absolutize(YAML::Node node, const std::vector<std::string>& keys, const fs::path& dir) {
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    if (!node.IsMap() || !node[keys[i]]) return;
    node.reset(node[keys[i]]);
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

YAML::Node section_copy(const YAML::Node& resolved, const char* key, const fs::path& dir) {
  YAML::Node copy = resolved[key] ? YAML::Clone(resolved[key]) : YAML::Node(YAML::NodeType::Map);
  YAML::Node holder;
  holder[key] = copy;
  absolutize(holder, {key, "truth", "path"}, dir);
  absolutize(holder, {key, "dtm", "path"}, dir);
  absolutize(holder, {key, "truth", "background", "path"}, dir);
  absolutize(holder, {key, "dtm", "background", "path"}, dir);
  absolutize(holder, {key, "file"}, dir);
  absolutize(holder, {key, "external", "csv"}, dir);
  absolutize(holder, {key, "trajectory", "position_csv"}, dir);
  absolutize(holder, {key, "trajectory", "attitude_csv"}, dir);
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
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace terrlab::runner
