#pragma once

#include <memory>

#include "common/terrain/grid_map.h"

namespace terrlab::terrain {

/// Bicubic Map plug-in: separable Catmull-Rom (cubic convolution, a = -0.5) over the 4x4 nodes
/// around the position; C1-continuous, exact at nodes and on planes. Needs data at the four corners
/// of the cell (else kNoData); an outer node that is outside the grid or a hole is replaced by
/// linear extrapolation of the two inner ones (2 h1 - h2), which keeps planes exact. The std comes
/// from the node covariance through the 16 effective weights (eq. (6) generalised).
class BicubicMap final : public GridMapBase<BicubicMap> {
 public:
  explicit BicubicMap(std::shared_ptr<const Grid> grid, const MapErrorModel& model = {})
      : GridMapBase(std::move(grid), model) {}

  std::string_view name() const override { return "bicubic"; }
  MapSample sample(double fi, double fj, MapFields fields) const;
};

}  // namespace terrlab::terrain
