#pragma once

/// The ins_bridge node's step logic: maps VehicleTruth and PositionFix to the core (make_nav_model.h)
/// and its NavOutput to NavSolution, or republishes an external navigation log (external_nav.h).
///
/// Per lockstep step k (inputs stamped <= t_{k-1}):
/// - simulated models: the released truth samples go to the model in stamp order, then the released
///   fixes of the estimators in `ins.aiding` (others, and fixes with status DIVERGED or NO_COVERAGE,
///   ignored and not counted), fused at their own stamps (the model rewinds and re-propagates); then one NavSolution for each multiple of 1/rate_hz in
///   (t_{k-1}, t_k], stamped exactly there. The truth of that interval is being computed in the same
///   step by vehicle_sim, so those samples are the INS extrapolated from its latest epoch t_{k-1}
///   (NavModel::predict: the latest IMU increment held over at most one macro step, no measurement;
///   sub-millimetre at AUV dynamics) -- the one macro step of latency of a cross-process edge, with
///   every sample inside its step's interval as the lockstep contract requires (DESIGN.md §4). Step 0
///   has no truth yet and writes nothing.
/// - model external: the log's rows stamped in (t_{k-1}, t_k] (<= 0 at step 0), as they are.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/dds/step_context.h"
#include "ins_bridge/ins_config.h"
#include "ins_bridge/nav_model.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/position_fix.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::ins {

PositionFixSample to_fix_sample(const msg::PositionFix& s);
msg::NavSolution to_nav_solution(const NavOutput& o);

class InsNode {
 public:
  /// Reads the external log when model is external (throws ExternalNavError).
  InsNode(InsConfig config, std::uint64_t seed);
  InsNode(const InsNode&) = delete;
  InsNode& operator=(const InsNode&) = delete;

  /// The samples to write at this step, in stamp order.
  std::vector<msg::NavSolution> step(const dds::StepContext& ctx, const std::vector<msg::VehicleTruth>& truth,
                                     const std::vector<msg::PositionFix>& fixes);

  /// The fixes of `ins.aiding` the model was offered, by outcome (none for an external log).
  FixCounts fix_counts() const { return model_ ? model_->fix_counts() : FixCounts{}; }
  /// Fixes of `ins.aiding` not offered because their estimator said DIVERGED or NO_COVERAGE.
  std::uint32_t fixes_ignored_status() const { return ignored_status_; }

 private:
  InsConfig config_;
  std::unique_ptr<NavModel> model_;
  std::int64_t output_period_ns_;
  std::vector<NavOutput> external_;
  std::size_t external_next_ = 0;
  std::uint32_t ignored_status_ = 0;
};

/// config/<name>.metrics.json of the node: {"ins_bridge": {fixes_accepted, fixes_rejected_gate, ...}}.
nlohmann::ordered_json fix_metrics_json(const FixCounts& counts, std::uint32_t ignored_status);

}  // namespace terrlab::ins
