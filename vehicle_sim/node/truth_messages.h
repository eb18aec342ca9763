#pragma once
/// Mapping between the vehicle core's types and the DDS contract (idl/vehicle_truth.idl,
/// idl/nav_solution.idl).
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/vehicle_truth.h"
#include "vehicle_sim/vehicle_simulator.h"

namespace terrlab::vehicle {

/// VehicleTruth of a truth sample (stamp exact; altitude 0 when not valid, the wire needs a finite value).
msg::VehicleTruth to_message(const TruthSample& t);
/// What the vehicle believes, from a NavSolution.
NavSample from_message(const msg::NavSolution& s);

}  // namespace terrlab::vehicle
