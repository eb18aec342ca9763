#include "terrain_nav/ping_intake.h"

#include <algorithm>
#include <cmath>

#include "common/core/wgs84.h"

namespace terrlab::nav {

Eigen::Matrix3d drift_covariance(const EstimatorConfig& config, const Nav& from, const Nav& to) {
  // Drift of the navigation error: random walk in time plus a share of the distance run, per
  // horizontal axis; the depth bias drifts slowly.
  const double dt = std::max(0.0, static_cast<double>(to.stamp_ns - from.stamp_ns) * 1e-9);
  const geo::NorthEast d = geo::displacement({from.lat_rad, from.lon_rad}, {to.lat_rad, to.lon_rad});
  const double dist = std::hypot(d.north, d.east);
  const double q = config.drift_std_m_per_sqrt_s * config.drift_std_m_per_sqrt_s * dt +
                   std::pow(config.drift_pct_of_distance / 100.0 * dist, 2);
  return Eigen::Vector3d(q, q, 0.01 * q).asDiagonal();
}

PingIntake::Outcome PingIntake::add(const Nav& nav, const Bat& bat, const SensorModel& sensor, bool& first,
                                    std::optional<Meas>& meas) {
  first = false;
  meas.reset();
  if (!nav.finite()) return Outcome::kBadNav;
  // Older than the last ping, or the same sensor's ping again: out of order. Two sensors may ping
  // at the same stamp.
  if (has_last_ping_ && (bat.stamp_ns < last_ping_ns_ || (bat.stamp_ns == last_ping_ns_ && bat.sensor == last_sensor_))) {
    return Outcome::kOutOfOrder;
  }
  has_last_ping_ = true;
  last_ping_ns_ = bat.stamp_ns;
  last_sensor_ = bat.sensor;
  if (!started_) {
    first = true;
    started_ = true;
    last_nav_ = nav;
  }
  pending_Q_ += drift_covariance(config_, last_nav_, nav);
  last_nav_ = nav;
  if (!decimator_.accept_ping(bat.stamp_ns)) return Outcome::kDecimated;
  const Meas ping = fuse_meas(nav, bat, sensor);
  if (ping.beams.empty()) return Outcome::kNoValidBeams;
  meas = batch_.add(ping);
  return meas ? Outcome::kBatch : Outcome::kCollecting;
}

Eigen::Matrix3d PingIntake::take_drift() {
  const Eigen::Matrix3d Q = pending_Q_;
  pending_Q_.setZero();
  return Q;
}

void PingIntake::navigation_jump(const Eigen::Vector2d& jump_NE_m) {
  if (!started_ || !jump_NE_m.allFinite()) return;
  batch_.navigation_jump(jump_NE_m.x(), jump_NE_m.y());
  const geo::LatLon p = geo::offset({last_nav_.lat_rad, last_nav_.lon_rad}, jump_NE_m.x(), jump_NE_m.y(), -last_nav_.depth_m);
  last_nav_.lat_rad = p.lat;
  last_nav_.lon_rad = p.lon;
}

}  // namespace terrlab::nav
