#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "common/terrain/local_frame.h"

namespace terrlab::terrain {

/// Geometry of a regular grid in a LocalFrame: node (row, col) sits at
/// north = north0_m + row * dnorth_m, east = east0_m + col * deast_m. Row 0 is the south edge.
struct GridGeometry {
  double north0_m = 0.0;
  double east0_m = 0.0;
  double dnorth_m = 1.0;
  double deast_m = 1.0;
  int rows = 0;  ///< nodes along north
  int cols = 0;  ///< nodes along east

  double north_max_m() const { return north0_m + (rows - 1) * dnorth_m; }
  double east_max_m() const { return east0_m + (cols - 1) * deast_m; }
  std::size_t node_count() const { return static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols); }
};

/// A regular terrain grid in a local N/E frame: depth positive down in metres, NaN where there is
/// no data, and the standard deviation of each node's error (the DTM accuracy).
///
/// Storage is row-major float (row = north index), which halves the cache footprint of the
/// filters' hot loops; all arithmetic on it is double. The node std is either one value for the
/// whole grid (uniform_node_std_m) or one value a node (node_std_m, same layout as depth).
/// This is storage only; interpolation lives in the Map plug-ins (map.h).
class Grid {
 public:
  static constexpr float kNoData = std::numeric_limits<float>::quiet_NaN();

  Grid() = default;
  /// A grid of the given geometry filled with no data. Throws std::invalid_argument on a
  /// geometry with fewer than 2x2 nodes or non-positive spacing.
  Grid(const LocalFrame& frame, const GridGeometry& geometry);

  const LocalFrame& frame() const { return frame_; }
  const GridGeometry& geometry() const { return geometry_; }
  int rows() const { return geometry_.rows; }
  int cols() const { return geometry_.cols; }

  float depth_m(int row, int col) const { return depth_m_[index(row, col)]; }
  void set_depth_m(int row, int col, float depth_m) { depth_m_[index(row, col)] = depth_m; }
  const std::vector<float>& depth_data() const { return depth_m_; }
  std::vector<float>& depth_data() { return depth_m_; }

  /// Node std: per node if has_node_std_per_node(), else the uniform value.
  float node_std_m(int row, int col) const {
    return node_std_m_.empty() ? uniform_node_std_m_ : node_std_m_[index(row, col)];
  }
  bool has_node_std_per_node() const { return !node_std_m_.empty(); }
  float uniform_node_std_m() const { return uniform_node_std_m_; }
  const std::vector<float>& node_std_data() const { return node_std_m_; }
  /// One std for every node (clears a per-node std). Throws on a negative or non-finite value.
  void set_uniform_node_std_m(float std_m);
  /// One std a node (same layout as depth). Throws on a size mismatch or a negative value.
  void set_node_std_m(std::vector<float> std_m);

  std::size_t index(int row, int col) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(geometry_.cols) +
           static_cast<std::size_t>(col);
  }
  NorthEast node_position(int row, int col) const {
    return {geometry_.north0_m + row * geometry_.dnorth_m, geometry_.east0_m + col * geometry_.deast_m};
  }

  /// Number of nodes that hold no data.
  std::size_t nodata_count() const;
  /// Minimum and maximum depth over the valid nodes (NaN, NaN if none).
  std::pair<double, double> depth_range_m() const;

  /// A short human-readable description of where the grid came from (file names, generator).
  const std::string& source() const { return source_; }
  void set_source(std::string source) { source_ = std::move(source); }

 private:
  LocalFrame frame_;
  GridGeometry geometry_;
  std::vector<float> depth_m_;
  std::vector<float> node_std_m_;
  float uniform_node_std_m_ = 0.0F;
  std::string source_;
};

}  // namespace terrlab::terrain
