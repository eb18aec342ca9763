#include "terrain_nav/terrain_navigator.h"

#include <algorithm>
#include <cmath>

#include "common/core/wgs84.h"

namespace terrlab::nav {

std::optional<Eigen::Vector2d> navigation_jump_between(const Nav& prev, const Nav& n, const terrain::LocalFrame& frame) {
  if (n.fixes_accepted == prev.fixes_accepted) return std::nullopt;
  const double dt = static_cast<double>(n.stamp_ns - prev.stamp_ns) * 1e-9;
  const terrain::NorthEast a = frame.to_local({prev.lat_rad, prev.lon_rad});
  const terrain::NorthEast b = frame.to_local({n.lat_rad, n.lon_rad});
  return Eigen::Vector2d(b.north_m - a.north_m - 0.5 * (prev.v_N_mps.x() + n.v_N_mps.x()) * dt,
                         b.east_m - a.east_m - 0.5 * (prev.v_N_mps.y() + n.v_N_mps.y()) * dt);
}

TerrainNavigator::TerrainNavigator(const EstimatorConfig& config, std::shared_ptr<const terrain::Map> map)
    : config_(config),
      map_(std::move(map)),
      estimator_(make_estimator(config)),
      intake_(config) {}

Counters TerrainNavigator::counters() const {
  Counters c = estimator_->counters();
  c.skipped_bad_nav += own_.skipped_bad_nav;
  c.skipped_out_of_order += own_.skipped_out_of_order;
  c.skipped_no_valid_beams += own_.skipped_no_valid_beams;
  return c;
}

std::optional<Fix> TerrainNavigator::process(const Nav& nav, const Bat& bat, const SensorModel& sensor) {
  bool first = false;
  std::optional<Meas> meas;
  switch (intake_.add(nav, bat, sensor, first, meas)) {
    case PingIntake::Outcome::kBadNav: ++own_.skipped_bad_nav; return std::nullopt;
    case PingIntake::Outcome::kOutOfOrder: ++own_.skipped_out_of_order; return std::nullopt;
    case PingIntake::Outcome::kNoValidBeams: ++own_.skipped_no_valid_beams; break;
    case PingIntake::Outcome::kDecimated:
    case PingIntake::Outcome::kCollecting:
    case PingIntake::Outcome::kBatch: break;
  }
  if (first) {
    Prior prior;
    prior.cov_NE_m2 = config_.prior_from_nav ? nav.cov_NE_m2 : Eigen::Matrix2d::Identity() * config_.prior_std_m * config_.prior_std_m;
    prior.depth_std_m = config_.prior_depth_std_m;
    estimator_->reset(prior);
  }
  if (!meas) return std::nullopt;
  if (config_.wild_point.enabled || config_.decimation.min_spacing_m > 0) {
    wild_points_ += filter_wild_points_and_decimate(*meas, *map_, estimator_->estimate(), config_.wild_point,
                                                    config_.decimation.min_spacing_m > 0 ? &intake_.decimator() : nullptr);
  }
  if (meas->beams.empty()) return std::nullopt;  // every beam decimated away (or wild): nothing new
  estimator_->predict(intake_.take_drift());
  const UpdateReport rep = estimator_->update(*meas, *map_);
  return make_fix(*meas, rep.applied);
}

Fix TerrainNavigator::make_fix(const Meas& meas, bool updated) const {
  Fix f;
  f.stamp_ns = meas.stamp_ns;
  f.updated = updated;
  f.estimate = estimator_->estimate();
  const Estimate& e = f.estimate;
  const terrain::NorthEast p = map_->frame().to_local({meas.lat_rad, meas.lon_rad});
  const terrain::GeoPoint g = map_->frame().to_geodetic({p.north_m + e.delta_NE_m.x(), p.east_m + e.delta_NE_m.y()});
  f.lat_rad = g.lat_rad;
  f.lon_rad = g.lon_rad;
  f.cov_NED_m2.topLeftCorner<2, 2>() = e.cov_NE_m2;
  if (e.depth_is_state) {
    // The depth bias is the vehicle depth error: true depth = navigated depth - bias.
    f.depth_m = meas.depth_m - e.depth_bias_m;
    f.cov_NED_m2(2, 2) = e.depth_bias_std_m * e.depth_bias_std_m;
    f.cov_NED_m2.block<2, 1>(0, 2) = -e.cov_NE_bias;
    f.cov_NED_m2.block<1, 2>(2, 0) = -e.cov_NE_bias.transpose();
  } else {
    f.depth_m = meas.depth_m;
    f.cov_NED_m2(2, 2) = intake_.last_nav().depth_std_m * intake_.last_nav().depth_std_m;
  }
  return f;
}

}  // namespace terrlab::nav
