#include "terrain_nav/estimator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace terrlab::nav {

const char* to_string(FixStatus s) {
  switch (s) {
    case FixStatus::kInitialising: return "initialising";
    case FixStatus::kConverged: return "converged";
    case FixStatus::kDiverged: return "diverged";
    case FixStatus::kNoCoverage: return "no_coverage";
  }
  return "?";
}

Estimator::Estimator(EstimatorConfig config) : config_(std::move(config)) { config_.validate(); }

void Estimator::reset(const Prior& prior) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(prior.cov_NE_m2);
  if (!prior.cov_NE_m2.allFinite() || es.eigenvalues().minCoeff() <= 0.0) {
    throw std::invalid_argument("estimator '" + config_.name + "': prior covariance is not positive definite");
  }
  const bool windowed = config_.algorithm != Algorithm::kPf2d && config_.algorithm != Algorithm::kPf3d;
  const double three_sigma = 3.0 * std::sqrt(es.eigenvalues().maxCoeff());
  if (windowed && three_sigma > config_.half_width_m + 1e-9) {
    throw std::invalid_argument("estimator '" + config_.name + "': prior 3 sigma (" + std::to_string(three_sigma) +
                                " m) exceeds the window half width (" + std::to_string(config_.half_width_m) + " m)");
  }
  if ((config_.algorithm == Algorithm::kPmf3d) && 3.0 * prior.depth_std_m > config_.depth_half_width_m + 1e-9) {
    throw std::invalid_argument("estimator '" + config_.name + "': prior depth 3 sigma (" +
                                std::to_string(3.0 * prior.depth_std_m) + " m) exceeds the depth window (" +
                                std::to_string(config_.depth_half_width_m) + " m)");
  }
  do_reset(prior);
  reset_done_ = true;
  has_stamp_ = false;
  last_off_map_ = false;
  high_chi2_run_ = 0;
}

void Estimator::predict(const Eigen::Matrix3d& Q) {
  if (!Q.allFinite()) return;
  do_predict(Q);
}

UpdateReport Estimator::update(const Meas& meas, const terrain::Map& map) {
  UpdateReport rep;
  if (!reset_done_) throw std::logic_error("Estimator::update before reset");
  if (!std::isfinite(meas.lat_rad) || !std::isfinite(meas.lon_rad) || !std::isfinite(meas.depth_m)) {
    ++counters_.skipped_bad_nav;
    rep.skipped = "navigation not finite";
    return rep;
  }
  if (has_stamp_ && meas.stamp_ns < last_stamp_ns_) {
    ++counters_.skipped_out_of_order;
    rep.skipped = "stamp before the last update";
    return rep;
  }
  bool any = false;
  for (const MeasBeam& b : meas.beams) any = any || (b.d_N_m.allFinite() && std::isfinite(b.var_depth_m2));
  if (!any) {
    ++counters_.skipped_no_valid_beams;
    rep.skipped = "no valid beam";
    return rep;
  }
  const Meas* use = &meas;
  Meas clean;
  if (std::any_of(meas.beams.begin(), meas.beams.end(),
                  [](const MeasBeam& b) { return !b.d_N_m.allFinite() || !std::isfinite(b.var_depth_m2); })) {
    clean = meas;
    std::erase_if(clean.beams, [](const MeasBeam& b) { return !b.d_N_m.allFinite() || !std::isfinite(b.var_depth_m2); });
    use = &clean;
  }
  // Holes of the DTM (land, survey gaps) and its outer edge at the current estimate: counted; every
  // filter skips such a beam for each hypothesis where the Map has no answer (a per-hypothesis count
  // would scale with the lattice, not with the data lost: the estimate's is the one to report).
  const Eigen::Vector2d delta = do_estimate().delta_NE_m;
  const terrain::NorthEast p_nav = map.frame().to_local(terrain::GeoPoint{use->lat_rad, use->lon_rad});
  hole_points_.resize(use->beams.size());
  for (std::size_t i = 0; i < use->beams.size(); ++i) {
    hole_points_[i] = {p_nav.north_m + delta.x() + use->beams[i].d_N_m.x(), p_nav.east_m + delta.y() + use->beams[i].d_N_m.y()};
  }
  map.query_batch(hole_points_, terrain::MapFields::kDepth, hole_samples_);
  const auto in_holes = static_cast<std::size_t>(std::count(hole_samples_.status.begin(), hole_samples_.status.end(),
                                                            terrain::MapStatus::kNoData));
  const auto off_dtm = static_cast<std::size_t>(std::count(hole_samples_.status.begin(), hole_samples_.status.end(),
                                                            terrain::MapStatus::kOutside));
  counters_.beams_in_dtm_holes += in_holes;
  counters_.beams_off_dtm += off_dtm;
  rep = do_update(*use, map);
  rep.beams_in_dtm_holes = in_holes;
  rep.beams_off_dtm = off_dtm;
  if (!rep.applied) {
    ++counters_.skipped_off_map;
    last_off_map_ = true;
    if (rep.skipped.empty()) rep.skipped = "off map";
    return rep;
  }
  last_off_map_ = false;
  has_stamp_ = true;
  last_stamp_ns_ = meas.stamp_ns;
  ++counters_.updates;
  high_chi2_run_ = rep.chi2_per_beam > config_.diverged_chi2 ? high_chi2_run_ + 1 : 0;
  return rep;
}

Estimate Estimator::estimate() const {
  Estimate e = do_estimate();
  const double sigma_max = std::sqrt(std::max(e.cov_NE_m2.eigenvalues().real().maxCoeff(), 0.0));
  if (last_off_map_) {
    e.status = FixStatus::kNoCoverage;
  } else if (high_chi2_run_ >= 3) {
    e.status = FixStatus::kDiverged;
  } else if (counters_.updates > 0 && sigma_max < config_.converged_std_m) {
    e.status = FixStatus::kConverged;
  } else {
    e.status = FixStatus::kInitialising;
  }
  return e;
}

}  // namespace terrlab::nav
