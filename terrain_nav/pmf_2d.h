#pragma once
/// Point mass filter on a 2D regular grid of horizontal navigation errors (paper §V.A, Figure 3;
/// Bergman 1999): Gaussian a priori PDF, Gaussian or Student-t beams, drift by convolution, MMSE or
/// ML with covariance, and the depth-bias estimate. The grid follows the mass by whole cells.
#include "terrain_nav/estimator.h"
#include "terrain_nav/pmf_likelihood.h"
#include "terrain_nav/point_mass_grid.h"

namespace terrlab::nav {

/// What the 2D grid filters (Pmf2d, Pmf2dAdaptive) share: the PDF grid, the likelihood's buffers
/// and the depth-bias estimate. They differ only in how the grid moves after an update.
struct Grid2dFilter {
  PointMassGrid grid;
  GridLikelihood lik;
  GridMeasurement gm;
  double bias_m = 0.0, bias_var_m2 = 0.0;
  std::size_t beams_used = 0;

  /// The measurement step: the Meas's likelihood over the grid, Bayes' rule (from a uniform PDF
  /// when every cell's mass underflowed), the bias estimate and the report. Not applied when no
  /// cell saw a beam on the map.
  UpdateReport update(const Meas& meas, const terrain::Map& map, const EstimatorConfig& config);
  Estimate estimate(PointEstimate how) const;
};

class Pmf2d final : public Estimator {
 public:
  explicit Pmf2d(EstimatorConfig config) : Estimator(std::move(config)) {}
  Snapshot snapshot() const override { return f_.grid.snapshot(); }
  const PointMassGrid& grid() const { return f_.grid; }

 protected:
  void do_reset(const Prior& prior) override;
  void do_predict(const Eigen::Matrix3d& Q) override;
  UpdateReport do_update(const Meas& meas, const terrain::Map& map) override;
  Estimate do_estimate() const override { return f_.estimate(config_.estimate); }
  void do_shift(const Eigen::Vector2d& d) override { f_.grid.translate(d); }

 private:
  Grid2dFilter f_;
};

/// The bias estimate of a grid: the PDF-weighted level and its variance (spread + measurement).
void grid_bias(const std::vector<double>& mass, const GridMeasurement& gm, double& bias_m, double& var_m2);

}  // namespace terrlab::nav
