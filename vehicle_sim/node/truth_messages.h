#pragma once
/// Mapping between the vehicle core's types and the DDS contract: what the vehicle believes from
/// idl/nav_solution.idl (its truth goes out through common/node/truth_message.h).
#include "terrlab_msgs/nav_solution.h"
#include "vehicle_sim/vehicle_simulator.h"

namespace terrlab::vehicle {

/// What the vehicle believes, from a NavSolution.
NavSample from_message(const msg::NavSolution& s);

}  // namespace terrlab::vehicle
