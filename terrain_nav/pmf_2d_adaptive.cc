#include "terrain_nav/pmf_2d_adaptive.h"

#include <algorithm>
#include <cmath>

#include "terrain_nav/pmf_2d.h"

namespace terrlab::nav {

void Pmf2dAdaptive::do_reset(const Prior& prior) {
  const double hn = std::min(config_.half_width_m, config_.adaptive_sigma_span * std::sqrt(prior.cov_NE_m2(0, 0)));
  const double he = std::min(config_.half_width_m, config_.adaptive_sigma_span * std::sqrt(prior.cov_NE_m2(1, 1)));
  grid_.layout(prior.mean_NE_m, hn, he, config_.adaptive_cells);
  grid_.set_gaussian(prior.mean_NE_m, prior.cov_NE_m2);
  bias_m_ = bias_var_m2_ = 0.0;
}

void Pmf2dAdaptive::adapt() {
  const Eigen::Vector2d m = grid_.mean();
  const Eigen::Matrix2d P = grid_.covariance(m) - grid_.pending_Q;
  const int n = config_.adaptive_cells;
  const double min_half = 0.5 * (n - 1) * config_.adaptive_min_cell_m;
  const double cur_hn = 0.5 * (n - 1) * grid_.cells.dnorth_m, cur_he = 0.5 * (n - 1) * grid_.cells.deast_m;
  const bool leaking = grid_.edge_mass() > 1e-3;
  auto half = [&](double var, double cur) {
    double h = config_.adaptive_sigma_span * std::sqrt(std::max(var, 0.0));
    if (leaking) h = std::max(h, 1.5 * cur);
    return std::clamp(h, min_half, config_.half_width_m);
  };
  const double hn = half(P(0, 0) + grid_.pending_Q(0, 0), cur_hn), he = half(P(1, 1) + grid_.pending_Q(1, 1), cur_he);
  const Eigen::Vector2d c(grid_.cells.north0_m + cur_hn, grid_.cells.east0_m + cur_he);
  const bool resize = std::abs(hn / cur_hn - 1.0) > 0.25 || std::abs(he / cur_he - 1.0) > 0.25;
  const bool moved = std::abs(m.x() - c.x()) > 2 * grid_.cells.dnorth_m || std::abs(m.y() - c.y()) > 2 * grid_.cells.deast_m;
  if (!resize && !moved && !leaking) return;
  const terrain::OffsetGrid t{m.x() - hn, m.y() - he, 2 * hn / (n - 1), 2 * he / (n - 1), n, n};
  grid_.resample_to(t);
}

void Pmf2dAdaptive::do_predict(const Eigen::Matrix3d& Q) {
  grid_.convolve(Q.topLeftCorner<2, 2>(), config_.convolution);
  adapt();
}

UpdateReport Pmf2dAdaptive::do_update(const Meas& meas, const terrain::Map& map) {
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
  adapt();
  return rep;
}

Estimate Pmf2dAdaptive::do_estimate() const {
  Estimate e;
  grid_estimate(grid_, config_.estimate, e.delta_NE_m, e.cov_NE_m2);
  e.depth_bias_m = bias_m_;
  e.depth_bias_std_m = std::sqrt(bias_var_m2_);
  e.beams_used = beams_used_;
  return e;
}

}  // namespace terrlab::nav
