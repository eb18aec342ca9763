#include "common/node/truth_message.h"

#include <limits>

#include "common/node/vector_message.h"

namespace terrlab::node {

msg::VehicleTruth to_vehicle_truth(const TruthSample& t) {
  msg::VehicleTruth m;
  m.header().stamp_ns(t.stamp.count());
  m.lat_rad(t.lat_rad);
  m.lon_rad(t.lon_rad);
  m.depth_m(t.depth_m);
  m.roll_rad(t.attitude.roll);
  m.pitch_rad(t.attitude.pitch);
  m.heading_rad(t.attitude.heading);
  m.v_B_mps(to_vector3(t.v_B_mps));
  m.v_N_mps(to_vector3(t.v_N_mps));
  m.w_B_rps(to_vector3(t.w_B_rps));
  m.f_B_mps2(to_vector3(t.f_B_mps2));
  m.altitude_m(t.altitude_valid ? t.altitude_m : 0.0);
  m.altitude_valid(t.altitude_valid);
  m.seabed_contact(t.seabed_contact);
  return m;
}

TruthSample to_truth_sample(const msg::VehicleTruth& m) {
  TruthSample t;
  t.stamp = SimTime(m.header().stamp_ns());
  t.lat_rad = m.lat_rad();
  t.lon_rad = m.lon_rad();
  t.depth_m = m.depth_m();
  t.attitude = Euler{m.roll_rad(), m.pitch_rad(), m.heading_rad()};
  t.v_B_mps = from_vector3(m.v_B_mps());
  t.v_N_mps = from_vector3(m.v_N_mps());
  t.w_B_rps = from_vector3(m.w_B_rps());
  t.f_B_mps2 = from_vector3(m.f_B_mps2());
  t.altitude_valid = m.altitude_valid();
  t.altitude_m = t.altitude_valid ? m.altitude_m() : std::numeric_limits<double>::quiet_NaN();
  t.seabed_contact = m.seabed_contact();
  return t;
}

}  // namespace terrlab::node
