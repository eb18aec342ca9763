#include "terrain_nav/pmf_2d_adaptive.h"

#include <algorithm>
#include <cmath>


namespace terrlab::nav {

void Pmf2dAdaptive::do_reset(const Prior& prior) {
  const double hn = std::min(config_.half_width_m, config_.adaptive_sigma_span * std::sqrt(prior.cov_NE_m2(0, 0)));
  const double he = std::min(config_.half_width_m, config_.adaptive_sigma_span * std::sqrt(prior.cov_NE_m2(1, 1)));
  start(prior, hn, he, config_.adaptive_cells);
}

void Pmf2dAdaptive::adapt() {
  const Eigen::Vector2d m = f_.grid.mean();
  const Eigen::Matrix2d P = f_.grid.covariance(m);
  const int n = config_.adaptive_cells;
  const double min_half = 0.5 * (n - 1) * config_.adaptive_min_cell_m;
  const double cur_hn = 0.5 * (n - 1) * f_.grid.cells.dnorth_m, cur_he = 0.5 * (n - 1) * f_.grid.cells.deast_m;
  const bool leaking = f_.grid.edge_mass() > 1e-3;
  auto half = [&](double var, double cur) {
    double h = config_.adaptive_sigma_span * std::sqrt(std::max(var, 0.0));
    if (leaking) h = std::max(h, 1.5 * cur);
    return std::clamp(h, min_half, config_.half_width_m);
  };
  const double hn = half(P(0, 0), cur_hn), he = half(P(1, 1), cur_he);
  const Eigen::Vector2d c(f_.grid.cells.north0_m + cur_hn, f_.grid.cells.east0_m + cur_he);
  const bool resize = std::abs(hn / cur_hn - 1.0) > 0.25 || std::abs(he / cur_he - 1.0) > 0.25;
  const bool moved = std::abs(m.x() - c.x()) > 2 * f_.grid.cells.dnorth_m || std::abs(m.y() - c.y()) > 2 * f_.grid.cells.deast_m;
  if (!resize && !moved && !leaking) return;
  const terrain::OffsetGrid t{m.x() - hn, m.y() - he, 2 * hn / (n - 1), 2 * he / (n - 1), n, n};
  f_.grid.resample_to(t);
}

void Pmf2dAdaptive::do_predict(const Eigen::Matrix3d& Q) {
  f_.grid.convolve(Q.topLeftCorner<2, 2>(), config_.convolution);
  adapt();
}

UpdateReport Pmf2dAdaptive::do_update(const Meas& meas, const terrain::Map& map) {
  const UpdateReport rep = f_.update(meas, map, config_);
  if (rep.applied) adapt();
  return rep;
}

}  // namespace terrlab::nav
