#include "terrain_nav/node/node_config.h"

#include "common/config/config.h"

namespace terrlab::nav {

NodeConfig read_node_config(const std::filesystem::path& file) {
  NodeConfig c;
  auto doc = config::Document::from_file(file);
  auto root = doc.root();
  auto scenario = root.section("scenario");
  scenario.get("name", c.scenario_name);
  scenario.get("seed", c.seed);
  scenario.get("duration_s", c.duration_s);
  scenario.get("step_s", c.step_s, config::Check::positive());
  scenario.finish();
  // The scenario's sensor names, against which decimation.sensors is checked (the runner did it too).
  std::vector<std::string> sensor_names;
  for (const auto& s : root.node("sensors")) {
    if (s.IsMap() && s["name"]) sensor_names.push_back(s["name"].as<std::string>());
  }
  c.estimator = read_estimator_config(root.section("estimator"), sensor_names);
  c.estimator.seed = c.seed;
  c.terrain = terrain::read_terrain_config(root.section("terrain"));
  root.node("ins");
  root.finish();
  return c;
}

NodeDtm build_node_dtm(const NodeConfig& config) {
  const auto truth = terrain::build_truth(config.terrain, config.seed);
  NodeDtm d;
  d.grid = terrain::build_dtm(config.terrain, *truth, config.seed);
  d.map = terrain::build_dtm_map(config.terrain, d.grid, &d.map_how);
  return d;
}

}  // namespace terrlab::nav
