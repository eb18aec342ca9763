#include "sensor_sim/beam_pattern.h"

#include <cmath>
#include <numbers>

namespace terrlab::sensor {

Eigen::Vector3d unit_vector(const BeamAngles& a) {
  const double s = std::sin(a.zenith_rad);
  return {std::cos(a.azimuth_rad) * s, std::sin(a.azimuth_rad) * s, std::cos(a.zenith_rad)};
}

BeamAngles beam_angles(const Eigen::Vector3d& v) {
  const double horizontal = std::hypot(v.x(), v.y());
  BeamAngles a;
  a.zenith_rad = std::atan2(horizontal, v.z());
  a.azimuth_rad = horizontal > 0.0 ? std::atan2(v.y(), v.x()) : 0.0;
  return a;
}

std::vector<double> multibeam_across_angles_rad(int beam_count, double swath_rad, BeamSpacing spacing) {
  std::vector<double> out(static_cast<std::size_t>(beam_count), 0.0);
  if (beam_count == 1) return out;
  const double half = swath_rad / 2.0;
  for (int i = 0; i < beam_count; ++i) {
    const double u = -1.0 + 2.0 * i / (beam_count - 1.0);  // -1 .. 1
    out[static_cast<std::size_t>(i)] = spacing == BeamSpacing::kEquiangular ? u * half : std::atan(u * std::tan(half));
  }
  return out;
}

std::vector<BeamAngles> nominal_beams_S(const SensorConfig& c) {
  std::vector<BeamAngles> out;
  switch (c.type) {
    case SensorType::kAltimeter:
    case SensorType::kSingleBeam:
      out.push_back({0.0, 0.0});
      break;
    case SensorType::kDvl:
      for (int k = 0; k < 4; ++k) out.push_back({c.dvl_rotation_rad + k * std::numbers::pi / 2.0, c.dvl_beam_angle_rad});
      break;
    case SensorType::kMultibeam:
      for (double theta : multibeam_across_angles_rad(c.beam_count, c.swath_rad, c.spacing)) {
        out.push_back({theta >= 0.0 ? std::numbers::pi / 2.0 : -std::numbers::pi / 2.0, std::abs(theta)});
      }
      break;
  }
  return out;
}

}  // namespace terrlab::sensor
