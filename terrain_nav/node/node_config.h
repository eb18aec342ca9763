#pragma once
/// The terrain_nav node's --config file (see node/nav_adapter.h): one `estimator:` (a navigation entry), the
/// `terrain:` its DTM is built from, and the run-wide `scenario:` keys; `sensors:` and `ins:` are passed
/// through unread. Read here once, so the node and the runner's evaluation (the PCRB replays the
/// estimator's configuration from the run folder's config/nav_<name>.yaml) build the same DTM and filter.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "common/node/node_file.h"
#include "common/terrain/grid.h"
#include "common/terrain/map.h"
#include "common/terrain/terrain_config.h"
#include "terrain_nav/estimator_config.h"

namespace terrlab::nav {

struct NodeConfig {
  EstimatorConfig estimator;  ///< with seed = scenario.seed
  terrain::TerrainConfig terrain;
  std::string scenario_name;
  std::uint64_t seed = 1;
  double duration_s = 0.0;
  double step_s = 0.1;
};

/// Throws config::Error "FILE:LINE: key '...': ..." for unknown keys, wrong types and bad values. Relative
/// terrain paths are resolved like every node's (common/node/node_file.h).
NodeConfig read_node_config(node::NodeFile& file);
/// The same from a file name (the runner's evaluation reads config/nav_<name>.yaml of a run folder).
NodeConfig read_node_config(const std::filesystem::path& file);

/// The DTM the filter carries and its Map plug-in, made from the truth by the DTM simulator (or read
/// from a survey); the truth itself is dropped. Throws config::Error like terrain::build_truth.
struct NodeDtm {
  std::shared_ptr<const terrain::Grid> grid;
  std::shared_ptr<const terrain::Map> map;
  std::string map_how;  ///< "native grid of ..." when the map runs on a survey's own lattice, else ""
};
NodeDtm build_node_dtm(const NodeConfig& config);

}  // namespace terrlab::nav
