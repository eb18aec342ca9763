#include "terrain_nav/node/node_config.h"

#include "common/config/config.h"

namespace terrlab::nav {

NodeConfig read_node_config(node::NodeFile& file) {
  NodeConfig c;
  c.scenario_name = file.scenario().name;
  c.seed = file.scenario().seed;
  c.duration_s = file.scenario().duration_s;
  c.step_s = file.scenario().step_s;
  auto root = file.root();
  // The scenario's sensor names, against which decimation.sensors is checked (the runner did it too).
  std::vector<std::string> sensor_names;
  for (const auto& s : root.node("sensors")) {
    if (s.IsMap() && s["name"]) sensor_names.push_back(s["name"].as<std::string>());
  }
  c.estimator = read_estimator_config(root.section("estimator"), sensor_names);
  c.estimator.seed = c.seed;
  c.terrain = terrain::read_terrain_config(root.section("terrain"), file.base_dir());
  root.node("ins");
  file.finish();
  return c;
}

NodeConfig read_node_config(const std::filesystem::path& file) {
  node::NodeFile f(file);
  return read_node_config(f);
}

NodeDtm build_node_dtm(const NodeConfig& config) {
  const auto truth = terrain::build_truth(config.terrain, config.seed);
  NodeDtm d;
  d.grid = terrain::build_dtm(config.terrain, *truth, config.seed);
  d.map = terrain::build_dtm_map(config.terrain, d.grid, &d.map_how);
  return d;
}

}  // namespace terrlab::nav
