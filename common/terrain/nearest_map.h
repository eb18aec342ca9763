#pragma once

#include <memory>

#include "common/terrain/grid_map.h"

namespace terrlab::terrain {

/// Nearest-node Map plug-in: the depth and std of the nearest node (eq. (6): with nearest-neighbour
/// interpolation only the nearest node's variance enters). The depth surface is piecewise constant,
/// so its derivative is zero almost everywhere; the gradient reported instead is the terrain slope
/// at the nearest node by central differences of its neighbours (one-sided at an edge or next to a
/// hole; NaN only for an isolated node), which is what a filter wants from a slope.
class NearestMap final : public GridMapBase<NearestMap> {
 public:
  explicit NearestMap(std::shared_ptr<const Grid> grid, const MapErrorModel& model = {})
      : GridMapBase(std::move(grid), model) {}

  std::string_view name() const override { return "nearest"; }
  MapSample sample(double fi, double fj, MapFields fields) const;
};

}  // namespace terrlab::terrain
