#pragma once
/// Point mass filter on a 2D regular grid of horizontal navigation errors (paper §V.A, Figure 3;
/// Bergman 1999): Gaussian a priori PDF, Gaussian or Student-t beams, drift by convolution, MMSE or
/// ML with covariance, and the depth-bias estimate. The grid follows the mass by whole cells.
#include "terrain_nav/estimator.h"
#include "terrain_nav/pmf_likelihood.h"
#include "terrain_nav/point_mass_grid.h"

namespace terrlab::nav {

class Pmf2d final : public Estimator {
 public:
  explicit Pmf2d(EstimatorConfig config) : Estimator(std::move(config)) {}
  Snapshot snapshot() const override { return grid_.snapshot(); }
  const PointMassGrid& grid() const { return grid_; }

 protected:
  void do_reset(const Prior& prior) override;
  void do_predict(const Eigen::Matrix3d& Q) override;
  UpdateReport do_update(const Meas& meas, const terrain::Map& map) override;
  Estimate do_estimate() const override;
  void do_shift(const Eigen::Vector2d& d) override { grid_.translate(d); }

 private:
  PointMassGrid grid_;
  GridLikelihood lik_;
  GridMeasurement gm_;
  double bias_m_ = 0.0, bias_var_m2_ = 0.0;
  std::size_t beams_used_ = 0;
};

/// The bias estimate of a grid: the PDF-weighted level and its variance (spread + measurement).
void grid_bias(const std::vector<double>& mass, const GridMeasurement& gm, double& bias_m, double& var_m2);

}  // namespace terrlab::nav
