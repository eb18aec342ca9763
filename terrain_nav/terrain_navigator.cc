#include "terrain_nav/terrain_navigator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include <boost/math/distributions/chi_squared.hpp>

#include "common/core/wgs84.h"
#include "terrain_nav/multimodality.h"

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
    first_prior_cov_NE_m2_ = prior.cov_NE_m2;
  }
  if (!meas) return std::nullopt;
  // The belief before this update, once (a PMF's or PF's moments are a pass over its cells or particles).
  const Estimate before = estimator_->estimate();
  // The beam model before the wild-point filter: residuals are then judged without the cone's bias.
  if (config_.measurement_model == MeasurementModel::kSensor) beam_model_.apply(*meas, *map_, before);
  if (config_.wild_point.enabled || config_.spatial_decimation()) {
    wild_points_ += filter_wild_points_and_decimate(*meas, *map_, before, config_.wild_point, intake_.decimators(),
                                                    decimation_memory_start_ns(config_, *meas));
  }
  if (meas->beams.empty()) return std::nullopt;  // every beam decimated away (or wild): nothing new
  if (counts_shared_nodes(config_)) beam_model_.account_for_shared_nodes(*meas, *map_, before, config_.shared_nodes_memory_s);
  estimator_->predict(intake_.take_drift());
  Estimate pred = estimator_->estimate();
  pred.cov_NE_m2 += estimator_->update_process_noise_NE_m2();
  estimator_->set_navigation_covariance(intake_.last_nav().cov_NE_m2);
  const UpdateReport rep = estimator_->update(*meas, *map_);
  if (rep.applied) {
    beams_used_slot_.resize(static_cast<std::size_t>(intake_.decimators().size()), 0);
    for (const MeasBeam& b : meas->beams) ++beams_used_slot_[static_cast<std::size_t>(b.sensor_slot)];
  }
  const bool reinitialised = rep.applied && check_health(rep);
  if (rep.applied && !reinitialised && config_.aiding_fix == AidingFix::kInformation) {
    const Estimate post = estimator_->estimate();
    information_.add(pred.delta_NE_m, pred.cov_NE_m2, post.delta_NE_m, post.cov_NE_m2);
  }
  Fix fix = make_fix(*meas, rep.applied);
  if (rep.applied) {
    fix.mass_outside_main_mode = mass_outside_main_mode(estimator_->snapshot());
    fix.multimodal = fix.mass_outside_main_mode > config_.max_mass_outside_mode;
    if (fix.multimodal) ++multimodal_fixes_;
  }
  if (config_.algorithm == Algorithm::kTercom) {
    fix.kind = FixKind::kIndependent;  // a flat prior over its window each batch
  } else if (config_.aiding_fix == AidingFix::kPosterior) {
    fix.kind = FixKind::kPosterior;
  } else if (config_.aiding_fix == AidingFix::kFeedback) {
    fix.kind = FixKind::kFeedback;  // the posterior itself; the INS's jump brings the belief back to it
  } else if (rep.applied && !fix.multimodal) {
    // While multimodal the information stays in the accumulator: the increments telescope, and the
    // whole gain is handed over once the belief is one blob again.
    fix.increment = information_.take(fix.estimate.cov_NE_m2, config_.aiding_min_gain);
    if (fix.increment) {
      const terrain::NorthEast p = map_->frame().to_local({meas->lat_rad, meas->lon_rad});
      const terrain::GeoPoint g =
          map_->frame().to_geodetic({p.north_m + fix.increment->delta_NE_m.x(), p.east_m + fix.increment->delta_NE_m.y()});
      fix.inc_lat_rad = g.lat_rad;
      fix.inc_lon_rad = g.lon_rad;
    }
  }
  return fix;
}

std::vector<std::pair<std::string, std::size_t>> TerrainNavigator::beams_used_by_sensor() const {
  std::vector<std::pair<std::string, std::size_t>> out;
  const SensorDecimators& d = intake_.decimators();
  for (int i = 0; i < d.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.emplace_back(d.name(i), k < beams_used_slot_.size() ? beams_used_slot_[k] : 0);
  }
  return out;
}

bool TerrainNavigator::check_health(const UpdateReport& rep) {
  // TERCOM is memoryless: a poor fit is one bad batch, nothing to restart.
  if (!config_.health_reinitialise || config_.algorithm == Algorithm::kTercom || rep.beams_used == 0) return false;
  fit_window_.emplace_back(rep.chi2_per_beam * static_cast<double>(rep.beams_used), rep.beams_used);
  if (static_cast<int>(fit_window_.size()) > config_.health_window_updates) fit_window_.pop_front();
  if (static_cast<int>(fit_window_.size()) < config_.health_window_updates) return false;
  double chi2 = 0;
  std::size_t beams = 0;
  for (const auto& [c, n] : fit_window_) {
    chi2 += c;
    beams += n;
  }
  const double limit = boost::math::quantile(boost::math::chi_squared(static_cast<double>(beams)), config_.health_probability);
  if (!(chi2 > limit)) return false;
  reinitialise();
  return true;
}

void TerrainNavigator::reinitialise() {
  // Lost: restart about the navigation with a prior as wide as its own covariance (what the INS claims
  // to know), narrowed to fit the window when the navigation claims more than it can hold.
  Prior prior;
  prior.cov_NE_m2 = symmetric(intake_.last_nav().cov_NE_m2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(prior.cov_NE_m2);
  if (!prior.cov_NE_m2.allFinite() || !(es.eigenvalues().minCoeff() > 0)) {
    prior.cov_NE_m2 = Eigen::Matrix2d::Identity() * config_.prior_std_m * config_.prior_std_m;
  }
  // With feedback the navigation's covariance is this filter's own last claim when it aids the INS, the
  // claim the health check just found wrong: restart from the wider of it and the filter's first prior.
  if (config_.aiding_fix == AidingFix::kFeedback && first_prior_cov_NE_m2_.trace() > prior.cov_NE_m2.trace()) {
    prior.cov_NE_m2 = first_prior_cov_NE_m2_;
  }
  const bool windowed = config_.algorithm != Algorithm::kPf2d && config_.algorithm != Algorithm::kPf3d;
  const double three_sigma = 3.0 * std::sqrt(prior.cov_NE_m2.eigenvalues().real().maxCoeff());
  if (windowed && three_sigma > config_.half_width_m) {
    prior.cov_NE_m2 *= std::pow(config_.half_width_m / three_sigma, 2) * (1 - 1e-9);
  }
  prior.depth_std_m = config_.prior_depth_std_m;
  estimator_->reset(prior);
  information_.clear();
  fit_window_.clear();
  ++reinitialisations_;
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
  f.cov_NED_m2.topLeftCorner<2, 2>() = symmetric(e.cov_NE_m2);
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
  f.reinitialisations = reinitialisations_;
  return f;
}

}  // namespace terrlab::nav
