#pragma once

#include <memory>

#include "common/terrain/grid_map.h"

namespace terrlab::terrain {

/// The default Map plug-in: bilinear interpolation of the four nodes around the position
/// (TerrLab paper eq. (3) in 2D); std from the node covariance through the four bilinear weights
/// (eq. (6)); gradient is the exact derivative of the bilinear patch (discontinuous across cell
/// edges). A query needs data at all four corners of its cell, else kNoData.
class BilinearMap final : public GridMapBase<BilinearMap> {
 public:
  explicit BilinearMap(std::shared_ptr<const Grid> grid, const MapErrorModel& model = {})
      : GridMapBase(std::move(grid), model) {}

  std::string_view name() const override { return "bilinear"; }
  /// Row and column work hoisted out of the inner loop; same results as query_batch.
  void query_offsets(const NorthEast& centre, const OffsetGrid& offsets, MapFields fields,
                     MapSamples& out) const override;

  /// Kernel at fractional row fi, column fj.
  MapSample sample(double fi, double fj, MapFields fields) const;
};

}  // namespace terrlab::terrain
