#include "tests/ins_bridge/trajectory.h"

#include <cmath>
#include <numbers>

#include "common/core/rotations.h"
#include "ins_bridge/strapdown.h"

namespace terrlab::ins::testing {

namespace {

Eigen::Vector3d velocity(const Motion& m) {
  return R_N_B_from_euler(m.roll_rad, m.pitch_rad, m.heading_rad) * Eigen::Vector3d(m.speed_mps, 0, 0);
}

Eigen::Vector3d rate(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  double rm, re;
  wgs84_radii(p.x(), rm, re);
  return Eigen::Vector3d(v.x() / (rm + p.z()), v.y() / ((re + p.z()) * std::cos(p.x())), -v.z());
}

}  // namespace

std::vector<TruthSample> make_trajectory(const std::function<Motion(double t)>& motion, double lat0, double lon0,
                                         double depth0, double duration_s, double rate_hz, int substeps,
                                         double altitude_m) {
  const auto n = static_cast<long>(std::llround(duration_s * rate_hz));
  const double dt = 1.0 / rate_hz / substeps;
  Eigen::Vector3d p(lat0, lon0, -depth0);  // lat, lon, height
  std::vector<TruthSample> out;
  out.reserve(static_cast<std::size_t>(n + 1));
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    const Motion m = motion(t);
    TruthSample s;
    s.stamp = from_seconds(t);
    s.lat_rad = p.x();
    s.lon_rad = p.y();
    s.depth_m = -p.z();
    s.attitude.roll = m.roll_rad;
    s.attitude.pitch = m.pitch_rad;
    s.attitude.heading = wrap_pi(m.heading_rad);
    s.v_N_mps = velocity(m);
    s.altitude_m = altitude_m;
    s.altitude_valid = true;
    out.push_back(s);
    if (k == n) break;
    for (int i = 0; i < substeps; ++i) {
      const double ti = t + i * dt;
      const Eigen::Vector3d v0 = velocity(motion(ti)), vh = velocity(motion(ti + dt / 2)), v1 = velocity(motion(ti + dt));
      const Eigen::Vector3d k1 = rate(p, v0);
      const Eigen::Vector3d k2 = rate(p + dt / 2 * k1, vh);
      const Eigen::Vector3d k3 = rate(p + dt / 2 * k2, vh);
      const Eigen::Vector3d k4 = rate(p + dt * k3, v1);
      p += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return out;
}

Motion s_turn(double t) {
  Motion m;
  m.speed_mps = 1.5;
  m.heading_rad = 0.5 + 0.7 * std::sin(2 * std::numbers::pi * t / 40.0);
  m.pitch_rad = deg_to_rad(3.0) * std::sin(2 * std::numbers::pi * t / 30.0);
  return m;
}

Motion turns_and_dives(double t) {
  using std::numbers::pi;
  Motion m;
  m.speed_mps = 2.0 + 0.5 * std::sin(2 * pi * t / 97.0);
  // Heading: a slow swing plus a full 360° turn every 200 s (over 60 s, smooth rate profile).
  const double cycle = std::fmod(t, 200.0);
  const double turn = cycle < 60.0 ? 0.5 * (1 - std::cos(pi * cycle / 60.0)) : 1.0;
  m.heading_rad = 0.3 + 0.4 * std::sin(2 * pi * t / 150.0) + 2 * pi * (std::floor(t / 200.0) + turn);
  const double turn_rate = cycle < 60.0 ? 2 * pi * 0.5 * pi / 60.0 * std::sin(pi * cycle / 60.0) : 0.0;
  m.roll_rad = 0.5 * turn_rate * 4.0 + deg_to_rad(2.0) * std::sin(2 * pi * t / 23.0);
  m.pitch_rad = deg_to_rad(15.0) * std::sin(2 * pi * t / 120.0);
  return m;
}

Motion lawnmower(double t, double leg_s) {
  using std::numbers::pi;
  const double turn_rate = deg_to_rad(3.0);
  const double turn_s = pi / turn_rate;
  const double period = 2 * (leg_s + turn_s);
  const double c = std::fmod(t, period);
  Motion m;
  m.speed_mps = 1.5;
  double h = pi / 2;  // east leg
  if (c < leg_s) {
    h = pi / 2;
  } else if (c < leg_s + turn_s) {
    h = pi / 2 - turn_rate * (c - leg_s);  // left turn through north to west
  } else if (c < 2 * leg_s + turn_s) {
    h = -pi / 2;
  } else {
    h = -pi / 2 + turn_rate * (c - 2 * leg_s - turn_s);  // right turn through north to east
  }
  m.heading_rad = h;
  return m;
}

}  // namespace terrlab::ins::testing
