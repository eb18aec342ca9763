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

/// The Estimator face of a Grid2dFilter (snapshot, estimate, shift, a fresh grid from a prior); Pmf2d and
/// Pmf2dAdaptive add how the grid is laid out and how it moves.
class Grid2dEstimator : public Estimator {
 public:
  Snapshot snapshot() const override { return f_.grid.snapshot(); }
  const PointMassGrid& grid() const { return f_.grid; }

 protected:
  explicit Grid2dEstimator(EstimatorConfig config) : Estimator(std::move(config)) {}
  /// A grid of `cells` x `cells` over the prior's mean +- half widths, holding its Gaussian; no bias yet.
  void start(const Prior& prior, double half_north_m, double half_east_m, int cells);
  Estimate do_estimate() const override { return f_.estimate(config_.estimate); }
  void do_shift(const Eigen::Vector2d& d) override { f_.grid.translate(d); }

  Grid2dFilter f_;
};

/// The fixed grid: config.cells over +- half_width_m, following the mean by whole cells.
class Pmf2d final : public Grid2dEstimator {
 public:
  explicit Pmf2d(EstimatorConfig config) : Grid2dEstimator(std::move(config)) {}

 protected:
  void do_reset(const Prior& prior) override;
  void do_predict(const Eigen::Matrix3d& Q) override;
  UpdateReport do_update(const Meas& meas, const terrain::Map& map) override;
};

/// The bias estimate of a grid: the PDF-weighted level and its variance (spread + measurement).
void grid_bias(const std::vector<double>& mass, const GridMeasurement& gm, double& bias_m, double& var_m2);

}  // namespace terrlab::nav
