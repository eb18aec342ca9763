#include "common/terrain/grid.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace terrlab::terrain {

Grid::Grid(const LocalFrame& frame, const GridGeometry& geometry) : frame_(frame), geometry_(geometry) {
  if (geometry.rows < 2 || geometry.cols < 2) {
    throw std::invalid_argument("Grid: need at least 2x2 nodes, got " + std::to_string(geometry.rows) + "x" +
                                std::to_string(geometry.cols));
  }
  if (!(geometry.dnorth_m > 0.0) || !(geometry.deast_m > 0.0) || !std::isfinite(geometry.dnorth_m) ||
      !std::isfinite(geometry.deast_m)) {
    throw std::invalid_argument("Grid: spacing must be positive and finite, got dnorth_m=" +
                                std::to_string(geometry.dnorth_m) + " deast_m=" + std::to_string(geometry.deast_m));
  }
  depth_m_.assign(geometry.node_count(), kNoData);
}

void Grid::set_uniform_node_std_m(float std_m) {
  if (!(std_m >= 0.0F) || !std::isfinite(std_m)) {
    throw std::invalid_argument("Grid: node std must be finite and >= 0, got " + std::to_string(std_m));
  }
  uniform_node_std_m_ = std_m;
  node_std_m_.clear();
}

void Grid::set_node_std_m(std::vector<float> std_m) {
  if (std_m.size() != depth_m_.size()) {
    throw std::invalid_argument("Grid: node std has " + std::to_string(std_m.size()) + " values for " +
                                std::to_string(depth_m_.size()) + " nodes");
  }
  for (std::size_t i = 0; i < std_m.size(); ++i) {
    // A node without data may carry NaN std; a valid node needs a valid std.
    if (!std::isnan(depth_m_[i]) && !(std_m[i] >= 0.0F && std::isfinite(std_m[i]))) {
      throw std::invalid_argument("Grid: node std at index " + std::to_string(i) +
                                  " must be finite and >= 0, got " + std::to_string(std_m[i]));
    }
  }
  node_std_m_ = std::move(std_m);
}

std::size_t Grid::nodata_count() const {
  std::size_t n = 0;
  for (float d : depth_m_) {
    n += std::isnan(d) ? 1U : 0U;
  }
  return n;
}

std::pair<double, double> Grid::depth_range_m() const {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (float d : depth_m_) {
    if (!std::isnan(d)) {
      lo = std::min(lo, static_cast<double>(d));
      hi = std::max(hi, static_cast<double>(d));
    }
  }
  if (lo > hi) {
    return {std::nan(""), std::nan("")};
  }
  return {lo, hi};
}

}  // namespace terrlab::terrain
