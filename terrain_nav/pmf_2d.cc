#include "terrain_nav/pmf_2d.h"

#include <cmath>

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

UpdateReport Grid2dFilter::update(const Meas& meas, const terrain::Map& map, const EstimatorConfig& config) {
  UpdateReport rep;
  const terrain::NorthEast centre = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  const BeamSoA beams = make_beams(meas, config.extra_std_m);
  grid_measurement(lik, map, centre, grid.cells, beams, config, gm);
  if (!gm.any_valid) return rep;
  if (!grid.multiply(gm.loglik)) {
    grid.set_uniform();
    grid.multiply(gm.loglik);
  }
  grid_bias(grid.mass, gm, bias_m, bias_var_m2);
  rep.applied = true;
  rep.beams_used = beams_used = beams.size();
  rep.chi2_per_beam = gm.chi2_per_beam[grid.argmax()];
  return rep;
}

Estimate Grid2dFilter::estimate(PointEstimate how) const {
  Estimate e;
  grid_estimate(grid, how, e.delta_NE_m, e.cov_NE_m2);
  e.depth_bias_m = bias_m;
  e.depth_bias_std_m = std::sqrt(bias_var_m2);
  e.beams_used = beams_used;
  return e;
}

void Grid2dEstimator::start(const Prior& prior, double half_north_m, double half_east_m, int cells) {
  f_.grid.layout(prior.mean_NE_m, half_north_m, half_east_m, cells);
  f_.grid.set_gaussian(prior.mean_NE_m, prior.cov_NE_m2);
  f_.bias_m = f_.bias_var_m2 = 0.0;
}

void Pmf2d::do_reset(const Prior& prior) { start(prior, config_.half_width_m, config_.half_width_m, config_.cells); }

void Pmf2d::do_predict(const Eigen::Matrix3d& Q) { f_.grid.convolve(Q.topLeftCorner<2, 2>(), config_.convolution); }

UpdateReport Pmf2d::do_update(const Meas& meas, const terrain::Map& map) {
  const UpdateReport rep = f_.update(meas, map, config_);
  if (rep.applied) f_.grid.follow_mean(0.25);
  return rep;
}

}  // namespace terrlab::nav
