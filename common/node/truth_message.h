#pragma once
/// The VehicleTruth message (idl/vehicle_truth.idl) and the core's TruthSample (common/core/truth_sample.h),
/// both ways: what vehicle_sim publishes and what sensor_sim, ins_bridge and the referee read.
#include "common/core/truth_sample.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::node {

/// altitude_m goes out as 0 where it is not valid.
msg::VehicleTruth to_vehicle_truth(const TruthSample& truth);
/// altitude_m comes in as NaN where it is not valid.
TruthSample to_truth_sample(const msg::VehicleTruth& truth);

}  // namespace terrlab::node
