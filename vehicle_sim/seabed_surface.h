#pragma once

/// The true seabed as the hull and the sensors see it: the piecewise-linear surface of the truth
/// grid split along the (row, col)-(row+1, col+1) diagonal, the same triangles as the Bullet
/// heightfield (flip_quad_edges) and the Embree mesh (common/terrain/triangle_mesh.h), so the
/// altitude in VehicleTruth is the range to the surface the vehicle can touch.

#include <memory>
#include <optional>

#include "common/terrain/grid.h"

namespace terrlab::vehicle {

class SeabedSurface {
 public:
  explicit SeabedSurface(std::shared_ptr<const terrain::Grid> grid);

  const terrain::Grid& grid() const { return *grid_; }
  /// Depth of the seabed [m, down] straight below (north_m, east_m) in the grid's frame; nothing
  /// outside the node extent or where a corner of the triangle has no data.
  std::optional<double> depth_m(double north_m, double east_m) const;
  /// Whether (north_m, east_m) lies inside the node extent.
  bool contains(double north_m, double east_m) const;

 private:
  std::shared_ptr<const terrain::Grid> grid_;
};

}  // namespace terrlab::vehicle
