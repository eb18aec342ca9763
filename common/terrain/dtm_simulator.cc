#include "common/terrain/dtm_simulator.h"

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/terrain/bilinear_map.h"
#include "common/terrain/random_draws.h"

namespace terrlab::terrain {

void add_node_noise(Grid& grid, double node_std_m, double node_correlation, std::uint64_t seed) {
  if (!(node_std_m >= 0.0) || !std::isfinite(node_std_m)) {
    throw std::invalid_argument("DTM simulator: node_std_m must be finite and >= 0, got " + std::to_string(node_std_m));
  }
  if (!(node_correlation >= 0.0 && node_correlation < 1.0)) {
    throw std::invalid_argument("DTM simulator: node_correlation must be in [0, 1), got " +
                                std::to_string(node_correlation));
  }
  const int rows = grid.rows();
  const int cols = grid.cols();
  std::mt19937_64 rng(seed);
  // Separable AR(1): along each row, then down the columns; unit variance, correlation rho^|d|.
  const double rho = node_correlation;
  const double k = std::sqrt(1.0 - rho * rho);
  std::vector<double> z(grid.geometry().node_count());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double w = standard_normal(rng);
      const std::size_t i = grid.index(r, c);
      z[i] = c == 0 ? w : rho * z[i - 1] + k * w;
    }
  }
  for (int r = 1; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = grid.index(r, c);
      z[i] = rho * z[i - static_cast<std::size_t>(cols)] + k * z[i];
    }
  }
  std::vector<float>& depth = grid.depth_data();
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (!std::isnan(depth[i])) {
      depth[i] = static_cast<float>(depth[i] + node_std_m * z[i]);
    }
  }
  grid.set_uniform_node_std_m(static_cast<float>(node_std_m));
}

Grid simulate_dtm(const Grid& truth, const DtmSimSpec& spec, std::uint64_t seed) {
  if (!(spec.spacing_m > 0.0) || !std::isfinite(spec.spacing_m)) {
    throw std::invalid_argument("DTM simulator: spacing_m must be positive, got " + std::to_string(spec.spacing_m));
  }
  const GridGeometry& tg = truth.geometry();
  GridGeometry g;
  g.north0_m = tg.north0_m;
  g.east0_m = tg.east0_m;
  g.dnorth_m = g.deast_m = spec.spacing_m;
  g.rows = static_cast<int>(std::floor((tg.north_max_m() - tg.north0_m) / spec.spacing_m + 1e-9)) + 1;
  g.cols = static_cast<int>(std::floor((tg.east_max_m() - tg.east0_m) / spec.spacing_m + 1e-9)) + 1;
  if (g.rows < 2 || g.cols < 2) {
    throw std::invalid_argument("DTM simulator: spacing_m " + std::to_string(spec.spacing_m) +
                                " m leaves fewer than 2x2 nodes on the truth's extent");
  }
  Grid dtm(truth.frame(), g);
  // Share the truth without copying it (the aliasing shared_ptr owns nothing).
  const BilinearMap truth_map(std::shared_ptr<const Grid>(std::shared_ptr<const Grid>(), &truth));
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const MapSample s = truth_map.query(dtm.node_position(r, c), MapFields::kDepth);
      dtm.set_depth_m(r, c, s.ok() ? static_cast<float>(s.depth_m) : Grid::kNoData);
    }
  }
  add_node_noise(dtm, spec.node_std_m, spec.node_correlation, seed);
  dtm.set_source("DTM simulated from " + truth.source() + " (spacing " + std::to_string(spec.spacing_m) +
                 " m, node std " + std::to_string(spec.node_std_m) + " m, seed " + std::to_string(seed) + ")");
  return dtm;
}

}  // namespace terrlab::terrain
