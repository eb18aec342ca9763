#pragma once
/// terrain_nav's node adapter (common/node/node_main.h): ONE configured estimator (the runner starts one
/// process per `navigation:` entry). NavSolution, BathyPing and SensorInfo in; a PositionFix per update
/// (stamped at its ping, with status) and a FilterSnapshot every `snapshot_interval_s` out. The step logic is
/// PingFusion's (ping_fusion.h); this class maps the messages and counts. Estimators that are not in
/// `ins.aiding` are observers: the node does not know or care, the INS decides whom it fuses.
///
/// --config FILE.yaml (node_config.h): `estimator:` (one navigation entry), `terrain:` (the DTM is built
/// from it; the filter never sees the truth), `scenario:`, and `sensors:` / `ins:` (passed through).
/// Metrics: {"terrain_nav": {estimator, pings, fixes, ..., beams_used: {sensor: beams}}}.
#include <cstddef>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "common/dds/step_context.h"
#include "common/node/node_file.h"
#include "common/node/ports.h"
#include "terrain_nav/node/node_config.h"
#include "terrain_nav/node/ping_fusion.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/filter_snapshot.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/position_fix.h"
#include "terrlab_msgs/sensor_info.h"

namespace terrlab::nav {

class NavAdapter {
 public:
  static constexpr const char* kRole = "terrain_nav";
  static constexpr const char* kAbout = "TerrLab terrain_nav: one terrain navigation estimator";
  /// Particles of a FilterSnapshot at most.
  static constexpr std::size_t kSnapshotParticles = 2000;

  struct Config {
    EstimatorConfig estimator;
    std::shared_ptr<const terrain::Map> map;  ///< the DTM the filter carries
    std::string dtm_summary;                  ///< for the log: source, size, spacing
  };
  using Inputs = node::Inputs<msg::NavSolution, msg::BathyPing, msg::SensorInfo>;
  using Outputs = node::Outputs<msg::PositionFix, msg::FilterSnapshot>;

  /// Reads the node's file and builds its DTM (throws config::Error naming key and file:line).
  static Config read_config(node::NodeFile& file);
  /// Builds the estimator; `name` is the participant (the fixes' source).
  NavAdapter(Config config, const std::string& name);

  void step(const dds::StepContext& step, const Inputs& in, Outputs& out);
  /// Logs the counters and returns them.
  nlohmann::ordered_json finish();

  const PingFusion& fusion() const { return fusion_; }

 private:
  Config config_;
  std::string name_;
  PingFusion fusion_;
};

}  // namespace terrlab::nav
