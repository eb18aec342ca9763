/// The file paths a participant gets in its --config file are absolute: the runner makes absolute the keys the
/// components' key tables declare as files (Key::file), the eight it once listed itself.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "common/config/key_table.h"
#include "scenarios/runner/components.h"
#include "scenarios/runner/scenario_keys.h"

namespace terrlab::runner {
namespace {

using config::Key;

std::vector<std::string> file_keys() {
  std::vector<std::string> out;
  for (const auto& row : config::flatten(scenario_keys())) {
    if (row.key->names_file()) out.push_back(row.path);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ComponentPaths, TheTablesDeclareTheFileKeysTheRunnerListedBefore) {
  EXPECT_EQ(file_keys(), (std::vector<std::string>{
                             "ins.external.csv",
                             "terrain.dtm.background.path",
                             "terrain.dtm.path",
                             "terrain.truth.background.path",
                             "terrain.truth.path",
                             "vehicle.file",
                             "vehicle.trajectory.attitude_csv",
                             "vehicle.trajectory.position_csv",
                         }));
}

const ParticipantSpec& participant(const std::vector<ParticipantSpec>& all, const std::string& name) {
  const auto it = std::find_if(all.begin(), all.end(), [&](const ParticipantSpec& p) { return p.name == name; });
  EXPECT_NE(it, all.end()) << name;
  return *it;
}

TEST(ComponentPaths, EveryFileKeyIsAbsoluteInTheParticipantsConfig) {
  const YAML::Node resolved = YAML::Load(R"(
terrain:
  truth: {source: file, path: maps/truth.tif, nodata: fill, background: {path: [coarse.tif, /data/gebco.tif]}}
  dtm: {from: file, path: ../survey/dtm.tif, background: {path: coarse.tif}}
vehicle:
  file: vehicles/auv.yaml
  trajectory: {position_csv: traj/position.csv, attitude_csv: /abs/attitude.csv}
sensors: [{name: dvl, type: dvl}]
ins: {model: external, external: {csv: nav/log.csv}}
navigation: [{name: pmf, algorithm: pmf2d}]
)");
  const auto all = component_participants(resolved, "/base/scenarios");
  for (const char* name : {"vehicle_sim", "sensor_sim", "nav_pmf"}) {
    const YAML::Node terrain = participant(all, name).config["terrain"];
    EXPECT_EQ(terrain["truth"]["path"].as<std::string>(), "/base/scenarios/maps/truth.tif") << name;
    EXPECT_EQ(terrain["truth"]["background"]["path"][0].as<std::string>(), "/base/scenarios/coarse.tif") << name;
    EXPECT_EQ(terrain["truth"]["background"]["path"][1].as<std::string>(), "/data/gebco.tif") << name;
    EXPECT_EQ(terrain["dtm"]["path"].as<std::string>(), "/base/survey/dtm.tif") << name;
    EXPECT_EQ(terrain["dtm"]["background"]["path"].as<std::string>(), "/base/scenarios/coarse.tif") << name;
  }
  const YAML::Node vehicle = participant(all, "vehicle_sim").config["vehicle"];
  EXPECT_EQ(vehicle["file"].as<std::string>(), "/base/scenarios/vehicles/auv.yaml");
  EXPECT_EQ(vehicle["trajectory"]["position_csv"].as<std::string>(), "/base/scenarios/traj/position.csv");
  EXPECT_EQ(vehicle["trajectory"]["attitude_csv"].as<std::string>(), "/abs/attitude.csv");
  EXPECT_EQ(participant(all, "ins_bridge").config["ins"]["external"]["csv"].as<std::string>(),
            "/base/scenarios/nav/log.csv");
  EXPECT_EQ(participant(all, "nav_pmf").config["ins"]["external"]["csv"].as<std::string>(), "/base/scenarios/nav/log.csv");
  // The scenario itself is left as it was.
  EXPECT_EQ(resolved["terrain"]["truth"]["path"].as<std::string>(), "maps/truth.tif");
}

TEST(ComponentPaths, OnlyAKeyThatCanHoldAPathIsAFile) {
  EXPECT_THROW(config::KeyTable("probe", {Key::of<double>("rate_hz", "Hz").file().doc("not a path")}), std::logic_error);
  EXPECT_NO_THROW(config::KeyTable("probe", {Key::of<std::string>("a").file().doc("a path"),
                                             Key::of<std::vector<std::string>>("b").file().doc("paths"),
                                             Key::yaml("c", "path|[path]").file().doc("one or a list")}));
}

}  // namespace
}  // namespace terrlab::runner
