#include "tests/terrain_nav/sim_messages.h"

namespace terrlab::nav::test {

msg::SensorInfo sensor_info_message(const SensorSim& sensor, msg::SensorType type, double rate_hz) {
  msg::SensorInfo info;
  info.sensor("sim");
  info.type(type);
  info.beam_count(static_cast<uint32_t>(sensor.az_ze_rad.size()));
  msg::Vector3 lever;
  lever.x(sensor.model.p_B_S_m.x());
  lever.y(sensor.model.p_B_S_m.y());
  lever.z(sensor.model.p_B_S_m.z());
  info.p_B_S_m(lever);
  info.beam_width_rad(sensor.model.beam_width_rad);
  info.range_std_pct(sensor.model.range_std_pct);
  info.angle_std_pct(sensor.model.angle_std_pct);
  info.rate_hz(rate_hz);
  info.error_model("generic");
  return info;
}

msg::NavSolution nav_message(const Nav& n) {
  msg::NavSolution m;
  m.header().stamp_ns(n.stamp_ns);
  m.lat_rad(n.lat_rad);
  m.lon_rad(n.lon_rad);
  m.depth_m(n.depth_m);
  m.roll_rad(n.attitude.roll);
  m.pitch_rad(n.attitude.pitch);
  m.heading_rad(n.attitude.heading);
  m.roll_std_rad(n.roll_std_rad);
  m.pitch_std_rad(n.pitch_std_rad);
  m.heading_std_rad(n.heading_std_rad);
  m.depth_std_m(n.depth_std_m);
  m.north_std_m(100.0);
  m.east_std_m(100.0);
  m.cov_NE_m2({1e4, 0.0, 0.0, 1e4});
  return m;
}

msg::BathyPing ping_message(const Bat& b) {
  msg::BathyPing p;
  p.header().stamp_ns(b.stamp_ns);
  p.sensor(b.sensor);
  p.geometry(msg::BeamGeometry::RANGE_B);
  for (const BatBeam& beam : b.beams) {
    msg::Beam m;
    m.triple({beam.triple.x(), beam.triple.y(), beam.triple.z()});
    m.valid(beam.valid);
    m.has_cov(false);
    p.beams().push_back(m);
  }
  return p;
}

}  // namespace terrlab::nav::test
