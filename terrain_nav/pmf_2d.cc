#include "terrain_nav/pmf_2d.h"

namespace terrlab::nav {

void grid_bias(const std::vector<double>& mass, const GridMeasurement& gm, double& bias_m, double& var_m2) {
  double b = 0, w = 0;
  for (std::size_t k = 0; k < mass.size(); ++k) {
    b += mass[k] * gm.level_m[k];
    w += mass[k];
  }
  b = w > 0 ? b / w : 0.0;
  double v = 0;
  for (std::size_t k = 0; k < mass.size(); ++k) {
    const double d = gm.level_m[k] - b;
    v += mass[k] * (d * d + gm.var_level_m2[k]);
  }
  bias_m = b;
  var_m2 = w > 0 ? v / w : 0.0;
}

void Pmf2d::do_reset(const Prior& prior) {
  grid_.layout(prior.mean_NE_m, config_.half_width_m, config_.cells);
  grid_.set_gaussian(prior.mean_NE_m, prior.cov_NE_m2);
  bias_m_ = 0.0;
  bias_var_m2_ = 0.0;
}

void Pmf2d::do_predict(const Eigen::Matrix3d& Q) { grid_.convolve(Q.topLeftCorner<2, 2>(), config_.convolution); }

UpdateReport Pmf2d::do_update(const Meas& meas, const terrain::Map& map) {
  UpdateReport rep;
  const terrain::NorthEast centre = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  const BeamSoA beams = make_beams(meas, config_.extra_std_m);
  grid_measurement(lik_, map, centre, grid_.cells, beams, config_, gm_);
  if (!gm_.any_valid) return rep;
  if (!grid_.multiply(gm_.loglik)) {
    grid_.set_uniform();
    grid_.multiply(gm_.loglik);
  }
  grid_bias(grid_.mass, gm_, bias_m_, bias_var_m2_);
  rep.applied = true;
  rep.beams_used = beams_used_ = beams.size();
  rep.chi2_per_beam = gm_.chi2_per_beam[grid_.argmax()];
  grid_.follow_mean(0.25);
  return rep;
}

Estimate Pmf2d::do_estimate() const {
  Estimate e;
  grid_estimate(grid_, config_.estimate, e.delta_NE_m, e.cov_NE_m2);
  e.depth_bias_m = bias_m_;
  e.depth_bias_std_m = std::sqrt(bias_var_m2_);
  e.beams_used = beams_used_;
  return e;
}

}  // namespace terrlab::nav
