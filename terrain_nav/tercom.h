#pragma once
/// TERCOM (paper §V.B): the MAD (mean absolute difference) or MSD (mean squared difference)
/// correlation surface of the (batched) profile against the DTM over a grid about the position;
/// the surface minimum is the fix. Memoryless: each update searches a window centred on the
/// navigation solution (delta = 0), never on its own last fix (one false fix would drag every later
/// search after it), with a half width gated by the navigation's covariance:
/// min(grid.half_width_m, max(tercom.min_half_width_m, tercom.gate_k sigma_max)) (estimator_config.h;
/// the whole grid.half_width_m until a navigation covariance was given). The per-beam likelihood of
/// the surface-as-PDF is the PMF's (residual_loglik with measurement.pdf, the same beam variance:
/// eq. (5) + the Map's std + extra_std_m^2 + the cell extent). Covariance, two variants (paper §V.B):
/// - kPdf: the matching-strength surface as the position PDF in the PMF framework ([9]): uniform
///   prior over the search area, uncorrelated Gaussian errors, no drift, ML; covariance of that
///   PDF about the fix.
/// - kMlTheory: the theoretical accuracy of an ML estimator for large batches ([16]): the inverse
///   Fisher information sum_b (g_b g_b^T - C_b) / var_b with the DTM gradients g_b at the fix's
///   footprints (about their weighted mean in a relative profile mode) and C_b the covariance of
///   the DTM error's gradient there (dtm_gradient_noise.h), which is noise, not terrain, and is
///   already in var_b. Optimistic for small batches, a posterior wider than the DTM's cells
///   (nonlinearity), beams sharing DTM nodes (correlated). Where the surface is 3x
///   wider (in sigma) than that in some direction, the assumption has failed (flat or self-similar
///   terrain, several minima) and the surface's covariance is reported instead.
#include <limits>

#include "terrain_nav/estimator.h"
#include "terrain_nav/pmf_likelihood.h"
#include "terrain_nav/point_mass_grid.h"

namespace terrlab::nav {

class Tercom final : public Estimator {
 public:
  explicit Tercom(EstimatorConfig config) : Estimator(std::move(config)) {}
  Snapshot snapshot() const override { return surface_.snapshot(); }
  /// The last correlation surface (MAD or MSD per cell, NaN without beams) over surface_cells().
  const std::vector<double>& correlation() const { return correlation_; }
  const terrain::OffsetGrid& surface_cells() const { return surface_.cells; }
  void set_navigation_covariance(const Eigen::Matrix2d& cov_NE_m2) override { nav_cov_ = cov_NE_m2; }
  /// The half width the next search window gets from the navigation covariance given last.
  double window_half_width_m() const;

 protected:
  void do_reset(const Prior& prior) override;
  void do_predict(const Eigen::Matrix3d& Q) override;
  UpdateReport do_update(const Meas& meas, const terrain::Map& map) override;
  Estimate do_estimate() const override;
  void do_shift(const Eigen::Vector2d& d) override {
    fix_ += d;
    surface_.translate(d);
  }

 private:
  PointMassGrid surface_;  ///< the matching-strength PDF of the last update
  GridLikelihood lik_;
  std::vector<double> correlation_;
  Eigen::Vector2d fix_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_ = Eigen::Matrix2d::Zero();
  /// The navigation's covariance at the newest ping (NaN: none given; the window is grid.half_width_m).
  Eigen::Matrix2d nav_cov_ = Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double bias_m_ = 0.0, bias_std_m_ = 0.0;
  std::size_t beams_used_ = 0;
};

}  // namespace terrlab::nav
