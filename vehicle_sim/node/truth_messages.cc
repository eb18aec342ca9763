#include "vehicle_sim/node/truth_messages.h"

#include "common/node/vector_message.h"

namespace terrlab::vehicle {
NavSample from_message(const msg::NavSolution& s) {
  NavSample n;
  n.stamp = SimTime(s.header().stamp_ns());
  n.lat_rad = s.lat_rad();
  n.lon_rad = s.lon_rad();
  n.depth_m = s.depth_m();
  n.attitude = Euler{s.roll_rad(), s.pitch_rad(), s.heading_rad()};
  n.v_N_mps = node::from_vector3(s.v_N_mps());
  return n;
}

}  // namespace terrlab::vehicle
