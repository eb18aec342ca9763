#pragma once
/// Point mass filter on an adaptive 2D grid (paper §V.A, [13]; Bergman 1999, ch. 6): a fixed
/// number of cells whose spacing and centre follow the PDF: after each update and prediction the
/// grid is laid out over the mean +- sigma_span sigma per axis (refined around the mass when it
/// contracts, widened when it spreads or touches the border), never finer than min_cell_m nor
/// wider than the prior window, and the density is resampled onto it (bilinear).
#include "terrain_nav/pmf_2d.h"

namespace terrlab::nav {

class Pmf2dAdaptive final : public Grid2dEstimator {
 public:
  explicit Pmf2dAdaptive(EstimatorConfig config) : Grid2dEstimator(std::move(config)) {}

 protected:
  void do_reset(const Prior& prior) override;
  void do_predict(const Eigen::Matrix3d& Q) override;
  UpdateReport do_update(const Meas& meas, const terrain::Map& map) override;

 private:
  void adapt();
};

}  // namespace terrlab::nav
