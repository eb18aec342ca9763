#include "terrain_nav/ping_intake.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "common/core/wgs84.h"
#include "terrain_nav/information_increment.h"

namespace terrlab::nav {

namespace {

/// Random walk in time (std_m_per_sqrt_s^2 dt) plus a share of the distance run, per horizontal axis; the
/// depth bias drifts with 1 % of that.
Eigen::Matrix3d walk_and_distance_drift(double std_m_per_sqrt_s, double pct_of_distance, const Nav& from, const Nav& to) {
  const double dt = std::max(0.0, static_cast<double>(to.stamp_ns - from.stamp_ns) * 1e-9);
  const geo::NorthEast d = geo::displacement({from.lat_rad, from.lon_rad}, {to.lat_rad, to.lon_rad});
  const double dist = std::hypot(d.north_m, d.east_m);
  const double q = std_m_per_sqrt_s * std_m_per_sqrt_s * dt + std::pow(pct_of_distance / 100.0 * dist, 2);
  return Eigen::Vector3d(q, q, 0.01 * q).asDiagonal();
}

}  // namespace

Eigen::Matrix3d drift_covariance(const EstimatorConfig& config, const Nav& from, const Nav& to) {
  return walk_and_distance_drift(config.drift_std_m_per_sqrt_s, config.drift_pct_of_distance, from, to);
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
    drift_from_ns_ = nav.stamp_ns;  // the prior is the navigation's covariance now
  }
  if (config_.drift_from_nav) {
    pending_Q_ += walk_and_distance_drift(0.0, config_.drift_pct_of_distance, last_nav_, nav);
    const Eigen::Matrix2d growth = growth_at(nav.stamp_ns) - growth_at(drift_from_ns_);
    pending_Q_.topLeftCorner<2, 2>() += growth;
    pending_Q_(2, 2) += 0.01 * growth.trace() / 2;
    drift_from_ns_ = nav.stamp_ns;
    while (growth_m2_.size() > 2 && growth_m2_[1].first <= drift_from_ns_) growth_m2_.pop_front();
  } else {
    pending_Q_ += drift_covariance(config_, last_nav_, nav);
  }
  last_nav_ = nav;
  const int slot = decimators_.slot(bat.sensor);
  if (!decimators_.at(slot).accept_ping(bat.stamp_ns)) return Outcome::kDecimated;
  Meas ping = fuse_meas(nav, bat, sensor);
  if (ping.beams.empty()) return Outcome::kNoValidBeams;
  for (MeasBeam& b : ping.beams) b.sensor_slot = slot;
  meas = batch_.add(ping);
  return meas ? Outcome::kBatch : Outcome::kCollecting;
}

Eigen::Matrix3d PingIntake::take_drift() {
  const Eigen::Matrix3d Q = pending_Q_;
  pending_Q_.setZero();
  return Q;
}

Eigen::Matrix2d PingIntake::growth_at(std::int64_t t) const {
  if (growth_m2_.empty()) return Eigen::Matrix2d::Zero();
  if (t <= growth_m2_.front().first) return growth_m2_.front().second;
  if (t >= growth_m2_.back().first) {
    return growth_m2_.back().second + nav_growth_rate_m2_s_ * (static_cast<double>(t - growth_m2_.back().first) * 1e-9);
  }
  auto it = std::lower_bound(growth_m2_.begin(), growth_m2_.end(), t,
                             [](const std::pair<std::int64_t, Eigen::Matrix2d>& p, std::int64_t s) { return p.first < s; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double f = static_cast<double>(t - a.first) / static_cast<double>(b.first - a.first);
  return a.second + f * (b.second - a.second);
}

void PingIntake::navigation_sample(const Nav& prev, const Nav& next) {
  if (!config_.drift_from_nav) return;
  const double dt = static_cast<double>(next.stamp_ns - prev.stamp_ns) * 1e-9;
  if (!(dt > 0) || !prev.cov_NE_m2.allFinite() || !next.cov_NE_m2.allFinite()) return;
  if (growth_m2_.empty()) growth_m2_.emplace_back(prev.stamp_ns, Eigen::Matrix2d::Zero());
  if (next.stamp_ns <= growth_m2_.back().first) return;  // seen already
  Eigen::Matrix2d grown = Eigen::Matrix2d::Zero();
  if (next.fixes_accepted == prev.fixes_accepted) {
    const Eigen::Matrix2d dP = symmetric(next.cov_NE_m2 - prev.cov_NE_m2);
    // Only growth is drift (a GNSS or depth-driven decrease is information the estimator does not get).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(dP);
    const Eigen::Vector2d l = es.eigenvalues().cwiseMax(0.0);
    const Eigen::Matrix2d growth = es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
    grown = growth;
    nav_growth_rate_m2_s_ = growth / dt;
  } else {
    grown = nav_growth_rate_m2_s_ * dt;
  }
  growth_m2_.emplace_back(next.stamp_ns, growth_m2_.back().second + grown);
}

void PingIntake::navigation_jump(const Eigen::Vector2d& jump_NE_m) {
  if (!started_ || !jump_NE_m.allFinite()) return;
  batch_.navigation_jump(jump_NE_m.x(), jump_NE_m.y());
  const geo::GeoPoint p = geo::offset({last_nav_.lat_rad, last_nav_.lon_rad}, jump_NE_m.x(), jump_NE_m.y(), -last_nav_.depth_m);
  last_nav_.lat_rad = p.lat_rad;
  last_nav_.lon_rad = p.lon_rad;
}

}  // namespace terrlab::nav
