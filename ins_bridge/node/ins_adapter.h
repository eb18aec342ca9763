#pragma once
/// ins_bridge's node adapter (common/node/node_main.h): what the vehicle believes (NavSolution), from the
/// simulated INS (bias model or aided strapdown) or an external navigation log, with the terrain-navigation
/// fixes of `ins.aiding` taken back in. The step logic is InsNode's (ins_node.h).
///
/// --config FILE.yaml: `ins:` (ins_config.h) and `scenario:`; a relative ins.external.csv is resolved like
/// every node path (node_file.h). Metrics: {"ins_bridge": {fixes_accepted, fixes_rejected_gate, ...}}.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "common/dds/step_context.h"
#include "common/node/node_file.h"
#include "common/node/ports.h"
#include "ins_bridge/ins_config.h"
#include "ins_bridge/node/ins_node.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/position_fix.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::ins {

class InsAdapter {
 public:
  static constexpr const char* kRole = "ins_bridge";
  static constexpr const char* kAbout = "TerrLab ins_bridge: INS simulation and navigation bridge";

  struct Config {
    InsConfig ins;
    std::uint64_t seed = 1;
  };
  using Inputs = node::Inputs<msg::VehicleTruth, msg::PositionFix>;
  using Outputs = node::Outputs<msg::NavSolution>;

  /// Reads `ins:` (throws config::Error naming key and file:line).
  static Config read_config(node::NodeFile& file);
  /// Builds the model, or reads the external log (throws ExternalNavError).
  InsAdapter(Config config, const std::string& name);

  void step(const dds::StepContext& step, const Inputs& in, Outputs& out);
  /// Logs the fixes' outcomes and returns them.
  nlohmann::ordered_json finish();

  const InsNode& ins() const { return ins_; }

 private:
  std::string name_;
  InsNode ins_;
};

}  // namespace terrlab::ins
