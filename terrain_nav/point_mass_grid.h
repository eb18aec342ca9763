#pragma once
/// A point-mass PDF on a regular 2D grid of navigation errors (north/east): the storage and the
/// operations the point mass filters share (Bergman 1999; paper §V.A): Gaussian prior, Bayes
/// update by a log-likelihood per cell, drift convolution, MMSE/ML with covariance, shifts.
#include <vector>

#include <Eigen/Core>

#include "common/terrain/map.h"
#include "terrain_nav/estimator.h"
#include "terrain_nav/estimator_config.h"

namespace terrlab::nav {

class PointMassGrid {
 public:
  /// Cell (i, j) at delta = (north0 + i d_north, east0 + j d_east); i along north (row 0 south).
  terrain::OffsetGrid cells;
  std::vector<double> mass;  ///< probability of each cell, sums to 1

  /// A grid of n x n cells spanning +-half_width about `centre` (delta space).
  void layout(const Eigen::Vector2d& centre, double half_width_m, int n);
  void layout(const Eigen::Vector2d& centre, double half_width_north_m, double half_width_east_m, int n);
  /// Mass of N(mean, cov) integrated per cell (sampled at centres, normalised).
  void set_gaussian(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov);
  void set_uniform();
  /// mass *= exp(loglik); normalise. Returns false (mass untouched) if every product underflows.
  bool multiply(const std::vector<double>& loglik);
  void normalise();
  /// Applies drift Q (m^2, north/east) by convolution, now, whatever its size (convolve_drift).
  void convolve(const Eigen::Matrix2d& Q_m2, DriftConvolution how);

  Eigen::Vector2d position(std::size_t k) const;
  Eigen::Vector2d mean() const;
  /// Second moment about `about`.
  Eigen::Matrix2d covariance(const Eigen::Vector2d& about) const;
  std::size_t argmax() const;
  /// Adds d to every cell position (the mass moves with its cells).
  void translate(const Eigen::Vector2d& d) {
    cells.north0_m += d.x();
    cells.east0_m += d.y();
  }
  /// Moves the grid by whole cells (mass that leaves is dropped; new cells start empty).
  void shift_cells(int di, int dj);
  /// Re-centres by whole cells when the mean is more than `fraction` of the half width off centre.
  void follow_mean(double fraction);
  /// Bilinear resampling of the density onto a new layout (Bergman's grid adaptation).
  void resample_to(const terrain::OffsetGrid& target);
  /// Density snapshot (per m^2).
  Snapshot snapshot() const;
  /// Probability in the outermost ring of cells (how much may have leaked out).
  double edge_mass() const;
};

/// Estimate from a PMF grid: MMSE or ML, covariance about it.
void grid_estimate(const PointMassGrid& g, PointEstimate how, Eigen::Vector2d& x, Eigen::Matrix2d& P);

}  // namespace terrlab::nav
