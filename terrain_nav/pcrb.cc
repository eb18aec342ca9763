#include "terrain_nav/pcrb.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "terrain_nav/terrain_navigator.h"

namespace terrlab::nav {

namespace {

bool positive_definite(const Eigen::Matrix3d& P) {
  if (!P.allFinite()) return false;
  const Eigen::LLT<Eigen::Matrix3d> llt(0.5 * (P + P.transpose()));
  return llt.info() == Eigen::Success;
}

bool depth_is_state(Algorithm a) { return a == Algorithm::kPmf3d || a == Algorithm::kPf3d; }

}  // namespace

bool PcrbRecursion::reset(const Eigen::Matrix3d& P0) {
  if (!positive_definite(P0)) return false;
  J_ = P0.inverse();
  return true;
}

void PcrbRecursion::predict(const Eigen::Matrix3d& Q) {
  if (Q.isZero(0.0)) return;
  const Eigen::Matrix3d P = J_.inverse() + Q;
  J_ = P.inverse();
  J_ = 0.5 * (J_ + J_.transpose());
}

Eigen::Matrix3d PcrbRecursion::bound() const {
  const Eigen::Matrix3d P = J_.inverse();
  return 0.5 * (P + P.transpose());
}

int slope_bin(double slope) { return slope < 0.1 ? 0 : slope < 0.3 ? 1 : 2; }

BeamInformation beam_information(const Meas& meas, const terrain::NorthEast& p_true, const terrain::Map& map,
                                 const EstimatorConfig& config, const terrain::Map* gradient_map) {
  BeamInformation info;
  const std::size_t nb = meas.beams.size();
  std::vector<terrain::NorthEast> pts(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    pts[b] = {p_true.north_m + meas.beams[b].d_N_m.x(), p_true.east_m + meas.beams[b].d_N_m.y()};
  }
  terrain::MapSamples s;
  map.query_batch(pts, terrain::MapFields::kDepth | terrain::MapFields::kStd | terrain::MapFields::kGradient, s);
  if (gradient_map != nullptr) {
    terrain::MapSamples g;
    gradient_map->query_batch(pts, terrain::MapFields::kGradient, g);
    for (std::size_t b = 0; b < nb; ++b) {
      s.ddepth_dnorth[b] = g.status[b] == terrain::MapStatus::kOk ? g.ddepth_dnorth[b] : std::nan("");
      s.ddepth_deast[b] = g.status[b] == terrain::MapStatus::kOk ? g.ddepth_deast[b] : std::nan("");
    }
  }
  // Fisher information of a location in Gaussian noise is 1/sigma^2; of a Student-t of scale sigma,
  // (nu + 1) / ((nu + 3) sigma^2).
  const double c = config.pdf == MeasurementPdf::kStudentT ? (config.student_nu + 1.0) / (config.student_nu + 3.0) : 1.0;
  const double with_bias = depth_is_state(config.algorithm) ? 1.0 : 0.0;
  const double extra2 = config.extra_std_m * config.extra_std_m;
  // A level common to the beams (Meas::common_var_m2) is integrated out where the filters do (2D,
  // Gaussian, absolute); elsewhere each beam carries it.
  const bool integrate_common = with_bias == 0.0 && config.pdf == MeasurementPdf::kGaussian &&
                                config.profile == ProfileMode::kAbsolute && meas.common_var_m2 > 0;
  const double fold = integrate_common ? 0.0 : meas.common_var_m2;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();  // sum of w h (relative profiles, common level)
  double w_sum = 0.0;
  double e_over_var = 0.0, inv_var_sum = 0.0;  // the calibration's Woodbury sums
  for (std::size_t b = 0; b < nb; ++b) {
    if (s.status[b] != terrain::MapStatus::kOk) {
      ++info.off_map;
      continue;
    }
    const Eigen::Vector3d h(s.ddepth_dnorth[b], s.ddepth_deast[b], with_bias);
    if (!h.allFinite() || !std::isfinite(s.std_m[b])) {
      ++info.no_gradient;
      continue;
    }
    // The variance the filters use (pmf_likelihood.cc make_beams, particle_filter.cc).
    const double var = std::max(1e-6, meas.beams[b].var_depth_m2 + extra2 + fold) + s.std_m[b] * s.std_m[b];
    const double w = c / var;
    info.J += w * h * h.transpose();
    u += w * h;
    w_sum += w;
    ++info.beams;
    const double e = meas.bottom_depth_m(b) - s.depth_m[b];
    const double level = integrate_common ? meas.common_var_m2 : 0.0;
    e_over_var += e / var;
    inv_var_sum += 1.0 / var;
    info.nis += e * e / var;
    info.residual_sum_m += e;
    const int bin = slope_bin(std::hypot(h.x(), h.y()));
    info.z2_sum[bin] += e * e / (var + level);
    ++info.z2_beams[bin];
  }
  // e^T R^-1 e with R = D + c 1 1^T (Woodbury), as the likelihood integrates the common level; a relative
  // profile fits its level to each update (one degree of freedom less).
  info.nis_dof = static_cast<double>(info.beams);
  if (config.profile != ProfileMode::kAbsolute && info.beams > 0) {
    info.nis -= e_over_var * e_over_var / inv_var_sum;
    info.nis_dof -= 1.0;
  } else if (integrate_common && info.beams > 0) {
    info.nis -= meas.common_var_m2 * e_over_var * e_over_var / (1.0 + meas.common_var_m2 * inv_var_sum);
  }
  if (config.profile != ProfileMode::kAbsolute && w_sum > 0.0) {
    // The level of a relative profile is a nuisance parameter of each update: its Schur complement.
    info.J -= u * u.transpose() / w_sum;
  } else if (integrate_common && w_sum > 0.0) {
    // R = D + c 1 1^T (Woodbury): the common level is a nuisance with prior variance c.
    info.J -= u * u.transpose() / (w_sum + 1.0 / meas.common_var_m2);
  }
  return info;
}

PcrbTracker::PcrbTracker(const EstimatorConfig& config, std::shared_ptr<const terrain::Map> map,
                         std::shared_ptr<const terrain::Map> gradient_map)
    : config_(config), map_(std::move(map)), gradient_map_(std::move(gradient_map)), intake_(config) {}

void PcrbTracker::navigation_jump(const Eigen::Vector2d& jump_NE_m) { intake_.navigation_jump(jump_NE_m); }

std::optional<PcrbEpoch> PcrbTracker::process(const Nav& nav, const Bat& bat, const SensorModel& sensor,
                                              const terrain::NorthEast& p_true_NE) {
  if (!computable()) return std::nullopt;
  bool first = false;
  std::optional<Meas> meas;
  intake_.add(nav, bat, sensor, first, meas);
  if (first) {
    Eigen::Matrix3d P0 = Eigen::Matrix3d::Zero();
    P0.topLeftCorner<2, 2>() = config_.prior_from_nav
                                   ? nav.cov_NE_m2
                                   : Eigen::Matrix2d::Identity() * config_.prior_std_m * config_.prior_std_m;
    P0(2, 2) = depth_is_state(config_.algorithm) ? config_.prior_depth_std_m * config_.prior_depth_std_m : 1.0;
    if (!recursion_.reset(P0)) {
      problem_ = "the prior covariance is not positive definite";
      return std::nullopt;
    }
  }
  if (!meas) return std::nullopt;
  // The estimator's beam model, at the true position (the bound knows where the vehicle is).
  Estimate at_truth;
  const terrain::NorthEast p_nav = map_->frame().to_local({meas->lat_rad, meas->lon_rad});
  at_truth.delta_NE_m = Eigen::Vector2d(p_true_NE.north_m - p_nav.north_m, p_true_NE.east_m - p_nav.east_m);
  if (config_.measurement_model == MeasurementModel::kSensor) beam_model_.apply(*meas, *map_, at_truth);
  if (config_.spatial_decimation()) {
    // The estimator's greedy thinning (decimation.cc): footprints placed by the navigation solution, as
    // the estimator places them, so the same beams survive; prioritised by slope^2 / variance at the
    // true footprints (the estimator uses its estimate's: only the order of the greedy choice differs).
    const std::size_t nb = meas->beams.size();
    std::vector<terrain::NorthEast> pts(nb);
    for (std::size_t b = 0; b < nb; ++b) {
      pts[b] = {p_true_NE.north_m + meas->beams[b].d_N_m.x(), p_true_NE.east_m + meas->beams[b].d_N_m.y()};
    }
    terrain::MapSamples s;
    map_->query_batch(pts, terrain::MapFields::kStd | terrain::MapFields::kGradient, s);
    std::vector<double> priority(nb, 0.0);
    for (std::size_t b = 0; b < nb; ++b) {
      if (s.status[b] != terrain::MapStatus::kOk) continue;
      const double var = meas->beams[b].var_depth_m2 + s.std_m[b] * s.std_m[b];
      const double g2 = s.ddepth_dnorth[b] * s.ddepth_dnorth[b] + s.ddepth_deast[b] * s.ddepth_deast[b];
      priority[b] = std::isfinite(g2 / var) ? g2 / var : 0.0;
    }
    // Each sensor's beams by its own Decimator, TERCOM's memory no longer than its batch, as TerrainNavigator does.
    intake_.decimators().thin(*meas, p_nav, priority, decimation_memory_start_ns(config_, *meas));
  }
  if (meas->beams.empty()) return std::nullopt;
  // The calibration judges each beam's own variance, before the inflation for DTM nodes shared with other
  // beams: that one weights correlated beams and claims nothing about one beam's error.
  const BeamInformation own = beam_information(*meas, p_true_NE, *map_, config_, gradient_map_.get());
  // As TerrainNavigator: the DTM nodes beams share.
  if (counts_shared_nodes(config_)) beam_model_.account_for_shared_nodes(*meas, *map_, at_truth, config_.shared_nodes_memory_s);
  recursion_.predict(intake_.take_drift());
  const BeamInformation info = beam_information(*meas, p_true_NE, *map_, config_, gradient_map_.get());
  off_map_ += info.off_map;
  if (info.no_gradient > 0) {
    problem_ = "the DTM (" + std::string(map_->name()) + " Map) gave no gradient at a footprint";
    return std::nullopt;
  }
  recursion_.update(info.J);
  ++updates_;
  PcrbEpoch e;
  e.stamp_ns = meas->stamp_ns;
  e.bound_NE_m2 = recursion_.bound().topLeftCorner<2, 2>();
  e.beams = info.beams;
  e.nis_at_truth = own.nis;
  e.nis_dof = own.nis_dof;
  e.z2_sum = own.z2_sum;
  e.z2_beams = own.z2_beams;
  e.residual_sum_m = own.residual_sum_m;
  return e;
}

}  // namespace terrlab::nav
