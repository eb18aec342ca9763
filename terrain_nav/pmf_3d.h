#pragma once
/// Point mass filter on a 3D regular grid: horizontal navigation error and the vehicle depth error
/// (bias of measured against DTM depth) as the third state (paper §V.A, [14]; Anonsen &
/// Hallingstad). Gaussian beams use the per-cell stats once for every depth layer
/// (chi2(b) = s2 - 2 b s1 + b^2 s0); other PDFs evaluate residuals per layer. In a relative profile
/// mode the depth state is unobservable and keeps its prior (only drifts).
#include <vector>

#include "terrain_nav/estimator.h"
#include "terrain_nav/pmf_likelihood.h"
#include "terrain_nav/point_mass_grid.h"

namespace terrlab::nav {

class Pmf3d final : public Estimator {
 public:
  explicit Pmf3d(EstimatorConfig config) : Estimator(std::move(config)) {}
  Snapshot snapshot() const override;

 protected:
  void do_reset(const Prior& prior) override;
  void do_predict(const Eigen::Matrix3d& Q) override;
  UpdateReport do_update(const Meas& meas, const terrain::Map& map) override;
  Estimate do_estimate() const override;
  void do_shift(const Eigen::Vector2d& d) override {
    cells_.north0_m += d.x();
    cells_.east0_m += d.y();
  }

 private:
  double bias_at(int k) const { return -config_.depth_half_width_m + k * dz_; }
  /// Horizontal marginal as a PointMassGrid.
  PointMassGrid marginal() const;
  terrain::OffsetGrid cells_;
  int nz_ = 0;
  double dz_ = 1.0;
  std::vector<double> mass_;  ///< [layer * cells + cell]
  GridLikelihood lik_;
  std::size_t beams_used_ = 0;
};

}  // namespace terrlab::nav
