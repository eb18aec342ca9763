#include "sensor_sim/node/ping_messages.h"

#include "common/node/vector_message.h"

namespace terrlab::sensor {

msg::BathyPing to_message(const SimPing& ping, const std::string& sensor) {
  msg::BathyPing m;
  m.header().stamp_ns(ping.stamp.count());
  m.sensor(sensor);
  m.geometry(ping.geometry == OutputGeometry::kRangeB ? msg::BeamGeometry::RANGE_B : msg::BeamGeometry::VECTOR_BM);
  m.beams().resize(ping.beams.size());
  for (std::size_t i = 0; i < ping.beams.size(); ++i) {
    const SimBeam& b = ping.beams[i];
    msg::Beam& out = m.beams()[i];
    out.triple(b.triple);
    out.valid(b.valid);
    out.has_cov(b.valid);
    std::array<double, 9> cov{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) cov[static_cast<std::size_t>(3 * r + c)] = b.cov_m2(r, c);
    }
    out.cov_m2(cov);
  }
  return m;
}

msg::SensorInfo to_message(const SensorConfig& c) {
  msg::SensorInfo m;
  m.header().stamp_ns(0);
  m.sensor(c.name);
  switch (c.type) {
    case SensorType::kAltimeter: m.type(msg::SensorType::ALTIMETER); break;
    case SensorType::kSingleBeam: m.type(msg::SensorType::SINGLE_BEAM_ECHO_SOUNDER); break;
    case SensorType::kDvl: m.type(msg::SensorType::DVL); break;
    case SensorType::kMultibeam: m.type(msg::SensorType::MULTIBEAM); break;
  }
  m.beam_count(static_cast<std::uint32_t>(c.beam_count));
  m.p_B_S_m(node::to_vector3(c.p_B_S_m));
  m.rpy_B_S_rad(node::to_vector3(c.rpy_B_S_rad));
  m.beam_width_rad(c.beam_width_rad);
  m.rays_per_beam(static_cast<std::uint32_t>(c.rays_per_beam));
  m.detection(c.detection == Detection::kClosest ? msg::BeamDetection::CLOSEST : msg::BeamDetection::CENTRE_OF_GRAVITY);
  m.rate_hz(c.rate_hz);
  m.max_range_m(c.max_range_m);
  m.range_std_pct(c.error.range_std_pct);
  m.angle_std_pct(c.error.angle_std_pct);
  m.error_model(to_string(c.error.model));
  return m;
}

}  // namespace terrlab::sensor
