#include "vehicle_sim/node/truth_messages.h"

namespace terrlab::vehicle {
namespace {

msg::Vector3 vec(const Eigen::Vector3d& v) {
  msg::Vector3 m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}

}  // namespace

msg::VehicleTruth to_message(const TruthSample& t) {
  msg::VehicleTruth m;
  m.header().stamp_ns(t.stamp.count());
  m.lat_rad(t.lat_rad);
  m.lon_rad(t.lon_rad);
  m.depth_m(t.p_N_m.z());
  m.roll_rad(t.attitude.roll);
  m.pitch_rad(t.attitude.pitch);
  m.heading_rad(t.attitude.heading);
  m.v_B_mps(vec(t.v_B_mps));
  m.v_N_mps(vec(t.v_N_mps));
  m.w_B_rps(vec(t.w_B_rps));
  m.f_B_mps2(vec(t.f_B_mps2));
  m.altitude_m(t.altitude_valid ? t.altitude_m : 0.0);
  m.altitude_valid(t.altitude_valid);
  m.seabed_contact(t.seabed_contact);
  return m;
}

NavSample from_message(const msg::NavSolution& s) {
  NavSample n;
  n.stamp = SimTime(s.header().stamp_ns());
  n.lat_rad = s.lat_rad();
  n.lon_rad = s.lon_rad();
  n.depth_m = s.depth_m();
  n.attitude = Euler{s.roll_rad(), s.pitch_rad(), s.heading_rad()};
  n.v_N_mps = Eigen::Vector3d(s.v_N_mps().x(), s.v_N_mps().y(), s.v_N_mps().z());
  return n;
}

}  // namespace terrlab::vehicle
