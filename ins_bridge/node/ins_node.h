#pragma once

/// The ins_bridge node's step logic: maps VehicleTruth and PositionFix to the core (make_nav_model.h)
/// and its NavOutput to NavSolution, or republishes an external navigation log (external_nav.h).
///
/// Per lockstep step k (inputs stamped <= t_{k-1}):
/// - simulated models: the released truth samples go to the model in stamp order, then the released
///   fixes of the estimators in `ins.aiding` (others ignored), fused at their own stamps; then one
///   NavSolution is written for each navigation epoch of this step that falls on the output clock
///   (the first epoch at or after each multiple of 1/rate_hz), stamped with that epoch's truth stamp,
///   so outputs lag the truth by the one macro step of the cross-process edge and reflect every fix
///   fused so far. Step 0 has no truth and writes nothing.
/// - model external: the log's rows stamped in (t_{k-1}, t_k] (<= 0 at step 0), as they are.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/dds/lockstep_participant.h"
#include "ins_bridge/aiding_sensors.h"
#include "ins_bridge/ins_config.h"
#include "ins_bridge/nav_model.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/position_fix.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::ins {

TruthSample to_truth_sample(const msg::VehicleTruth& s);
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

 private:
  InsConfig config_;
  std::unique_ptr<NavModel> model_;
  RateClock output_clock_;
  std::vector<NavOutput> external_;
  std::size_t external_next_ = 0;
};

}  // namespace terrlab::ins
