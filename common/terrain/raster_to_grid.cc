#include "common/terrain/raster_to_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include "common/terrain/raster_georef.h"
#include "common/terrain/terrain_error.h"

namespace terrlab::terrain {

namespace {
/// Largest grid side raster_to_grid lays (a node count that fits int, and 10^10 nodes at most in all).
constexpr double kMaxGridSideNodes = 1e5;
}  // namespace

namespace {

/// Cell-centre coordinates along the four edges of the raster, `samples` points each.
std::vector<std::vector<CellCoord>> edge_cells(const Raster& raster, int samples) {
  std::vector<std::vector<CellCoord>> edges(4);
  const double w = raster.width - 1;
  const double h = raster.height - 1;
  for (int k = 0; k <= samples; ++k) {
    const double f = static_cast<double>(k) / samples;
    edges[0].push_back({f * w, 0.0});
    edges[1].push_back({f * w, h});
    edges[2].push_back({0.0, f * h});
    edges[3].push_back({w, f * h});
  }
  return edges;
}

double round_to_mm(double v) { return std::round(v * 1000.0) / 1000.0; }

/// Exact raster cell coordinates of a list of grid nodes (local N/E -> WGS84 -> raster CRS).
std::vector<CellCoord> exact_cells(const Grid& grid, const RasterGeoref& georef,
                                   const std::vector<std::pair<int, int>>& nodes) {
  std::vector<GeoPoint> geo(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    geo[k] = grid.frame().to_geodetic(grid.node_position(nodes[k].first, nodes[k].second));
  }
  std::vector<CellCoord> cells(nodes.size());
  georef.geodetic_to_cell(geo, cells);
  return cells;
}

/// Raster cell coordinates of every grid node. Like GDAL's approximate transformer: exact on a
/// coarse lattice (every kBlock nodes), bilinear in between, checked against the exact transform
/// at each block's centre and done exactly for a block whose error exceeds kMaxErrorCells.
std::vector<CellCoord> node_cells(const Grid& grid, const RasterGeoref& georef) {
  constexpr int kBlock = 16;
  constexpr double kMaxErrorCells = 1e-4;
  const int rows = grid.rows();
  const int cols = grid.cols();
  std::vector<int> knot_rows;
  std::vector<int> knot_cols;
  for (int r = 0; r < rows - 1; r += kBlock) knot_rows.push_back(r);
  knot_rows.push_back(rows - 1);
  for (int c = 0; c < cols - 1; c += kBlock) knot_cols.push_back(c);
  knot_cols.push_back(cols - 1);
  std::vector<std::pair<int, int>> knots;
  for (int r : knot_rows) {
    for (int c : knot_cols) knots.emplace_back(r, c);
  }
  const std::vector<CellCoord> knot_cells = exact_cells(grid, georef, knots);
  const std::size_t nkc = knot_cols.size();
  auto knot = [&](std::size_t a, std::size_t b) { return knot_cells[a * nkc + b]; };
  // Block centres, exact, to check the interpolation.
  std::vector<std::pair<int, int>> centres;
  for (std::size_t a = 0; a + 1 < knot_rows.size(); ++a) {
    for (std::size_t b = 0; b + 1 < nkc; ++b) {
      centres.emplace_back((knot_rows[a] + knot_rows[a + 1]) / 2, (knot_cols[b] + knot_cols[b + 1]) / 2);
    }
  }
  const std::vector<CellCoord> centre_cells = exact_cells(grid, georef, centres);
  std::vector<CellCoord> cells(grid.geometry().node_count());
  std::vector<std::pair<int, int>> fallback;
  for (std::size_t a = 0; a + 1 < knot_rows.size(); ++a) {
    for (std::size_t b = 0; b + 1 < nkc; ++b) {
      const int r0 = knot_rows[a];
      const int r1 = knot_rows[a + 1];
      const int c0 = knot_cols[b];
      const int c1 = knot_cols[b + 1];
      const CellCoord k00 = knot(a, b);
      const CellCoord k01 = knot(a, b + 1);
      const CellCoord k10 = knot(a + 1, b);
      const CellCoord k11 = knot(a + 1, b + 1);
      auto interp = [&](int r, int c) {
        const double s = static_cast<double>(r - r0) / (r1 - r0);
        const double t = static_cast<double>(c - c0) / (c1 - c0);
        return CellCoord{(1 - s) * ((1 - t) * k00.col + t * k01.col) + s * ((1 - t) * k10.col + t * k11.col),
                         (1 - s) * ((1 - t) * k00.row + t * k01.row) + s * ((1 - t) * k10.row + t * k11.row)};
      };
      const std::size_t block = a * (nkc - 1) + b;
      const CellCoord guess = interp(centres[block].first, centres[block].second);
      const CellCoord truth = centre_cells[block];
      const bool ok = std::isfinite(k00.col) && std::isfinite(k01.col) && std::isfinite(k10.col) &&
                      std::isfinite(k11.col) && std::isfinite(truth.col) &&
                      std::abs(guess.col - truth.col) <= kMaxErrorCells &&
                      std::abs(guess.row - truth.row) <= kMaxErrorCells;
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          if (ok) {
            cells[grid.index(r, c)] = interp(r, c);
          } else {
            fallback.emplace_back(r, c);
          }
        }
      }
    }
  }
  if (!fallback.empty()) {
    const std::vector<CellCoord> exact = exact_cells(grid, georef, fallback);
    for (std::size_t k = 0; k < fallback.size(); ++k) {
      cells[grid.index(fallback[k].first, fallback[k].second)] = exact[k];
    }
  }
  return cells;
}

}  // namespace

std::pair<double, double> native_ground_spacing(const Raster& raster, const LocalFrame& frame) {
  const RasterGeoref georef(raster);
  const CellCoord mid{0.5 * (raster.width - 1), 0.5 * (raster.height - 1)};
  const NorthEast p0 = frame.to_local(georef.cell_to_geodetic(mid));
  const NorthEast pc = frame.to_local(georef.cell_to_geodetic({mid.col + 1.0, mid.row}));
  const NorthEast pr = frame.to_local(georef.cell_to_geodetic({mid.col, mid.row + 1.0}));
  const double col_n = std::abs(pc.north_m - p0.north_m);
  const double col_e = std::abs(pc.east_m - p0.east_m);
  const double row_n = std::abs(pr.north_m - p0.north_m);
  const double row_e = std::abs(pr.east_m - p0.east_m);
  return {round_to_mm(col_n > row_n ? std::hypot(col_n, col_e) : std::hypot(row_n, row_e)),
          round_to_mm(col_e >= row_e ? std::hypot(col_n, col_e) : std::hypot(row_n, row_e))};
}

GeoPoint raster_centre(const Raster& raster) {
  const RasterGeoref georef(raster);
  return georef.cell_to_geodetic({0.5 * (raster.width - 1), 0.5 * (raster.height - 1)});
}

NorthEastBounds raster_footprint(const Raster& raster, const LocalFrame& frame) {
  const RasterGeoref georef(raster);
  struct EdgeNe {
    std::vector<NorthEast> points;
    double mean_north = 0.0;
    double mean_east = 0.0;
  };
  std::vector<EdgeNe> edges;
  for (const auto& cells : edge_cells(raster, 64)) {
    EdgeNe e;
    for (const auto& c : cells) {
      e.points.push_back(frame.to_local(georef.cell_to_geodetic(c)));
      e.mean_north += e.points.back().north_m / static_cast<double>(cells.size());
      e.mean_east += e.points.back().east_m / static_cast<double>(cells.size());
    }
    edges.push_back(std::move(e));
  }
  auto pick = [&](auto key) {
    return std::min_element(edges.begin(), edges.end(), [&](const EdgeNe& a, const EdgeNe& b) { return key(a) < key(b); });
  };
  const auto south = pick([](const EdgeNe& e) { return e.mean_north; });
  const auto north = pick([](const EdgeNe& e) { return -e.mean_north; });
  const auto west = pick([](const EdgeNe& e) { return e.mean_east; });
  const auto east = pick([](const EdgeNe& e) { return -e.mean_east; });
  NorthEastBounds b{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (const auto& p : south->points) b.north_min_m = std::max(b.north_min_m, p.north_m);
  for (const auto& p : north->points) b.north_max_m = std::min(b.north_max_m, p.north_m);
  for (const auto& p : west->points) b.east_min_m = std::max(b.east_min_m, p.east_m);
  for (const auto& p : east->points) b.east_max_m = std::min(b.east_max_m, p.east_m);
  return b;
}

void clip_to_window(const std::optional<NorthEastBounds>& window, double north0_m, double east0_m, double dnorth_m,
                    double deast_m, int& row_first, int& col_first, int& row_last, int& col_last) {
  if (!window) return;
  const NorthEastBounds& w = *window;
  row_first = std::max(row_first, static_cast<int>(std::ceil((w.north_min_m - north0_m) / dnorth_m)));
  col_first = std::max(col_first, static_cast<int>(std::ceil((w.east_min_m - east0_m) / deast_m)));
  row_last = std::min(row_last, static_cast<int>(std::floor((w.north_max_m - north0_m) / dnorth_m)));
  col_last = std::min(col_last, static_cast<int>(std::floor((w.east_max_m - east0_m) / deast_m)));
}

Grid raster_to_grid(const Raster& raster, const GridFromRasterOptions& options) {
  const RasterGeoref georef(raster);
  const GeoPoint origin = options.origin.value_or(
      georef.cell_to_geodetic({0.5 * (raster.width - 1), 0.5 * (raster.height - 1)}));
  const LocalFrame frame(origin);

  double dnorth_m = 0.0;
  double deast_m = 0.0;
  if (options.spacing_m) {
    if (!(*options.spacing_m > 0.0) || !std::isfinite(*options.spacing_m)) {
      throw TerrainError("grid spacing must be positive, got " + std::to_string(*options.spacing_m) + " m");
    }
    dnorth_m = deast_m = *options.spacing_m;
  } else if (options.spacing_ne_m) {
    std::tie(dnorth_m, deast_m) = *options.spacing_ne_m;
  } else {
    std::tie(dnorth_m, deast_m) = native_ground_spacing(raster, frame);
  }

  const NorthEastBounds b = raster_footprint(raster, frame);
  // The node lattice is anchored at the footprint, so a window selects nodes of the full grid. Shrink by a hair so the outermost nodes
  // stay inside the footprint after round-off.
  const double shrink_m = 1e-6;
  double north0_m = b.north_min_m + shrink_m;
  double east0_m = b.east_min_m + shrink_m;
  if (options.lattice_anchor && dnorth_m > 0.0 && deast_m > 0.0) {
    // The first anchor-lattice node inside the footprint; the spans below then count from it.
    north0_m = options.lattice_anchor->north_m + std::ceil((north0_m - options.lattice_anchor->north_m) / dnorth_m) * dnorth_m;
    east0_m = options.lattice_anchor->east_m + std::ceil((east0_m - options.lattice_anchor->east_m) / deast_m) * deast_m;
  }
  // A geotransform that is finite but maps off the ellipsoid (or a zero cell size) gives a NaN or infinite
  // footprint; converting that to a node count was undefined behaviour (found by tests/fuzz/dtm_fuzzer).
  const double rows_span = options.lattice_anchor ? std::floor((b.north_max_m - shrink_m - north0_m) / dnorth_m)
                                                  : std::floor((b.north_max_m - b.north_min_m - 2 * shrink_m) / dnorth_m);
  const double cols_span = options.lattice_anchor ? std::floor((b.east_max_m - shrink_m - east0_m) / deast_m)
                                                  : std::floor((b.east_max_m - b.east_min_m - 2 * shrink_m) / deast_m);
  if (!std::isfinite(rows_span) || !std::isfinite(cols_span) || !(dnorth_m > 0.0) || !(deast_m > 0.0) ||
      std::abs(rows_span) > kMaxGridSideNodes || std::abs(cols_span) > kMaxGridSideNodes) {
    std::ostringstream msg;
    msg << raster.source << ": cannot lay a local grid over the raster: footprint north [" << b.north_min_m << ", "
        << b.north_max_m << "] m, east [" << b.east_min_m << ", " << b.east_max_m << "] m at " << dnorth_m << " x "
        << deast_m << " m (georeferencing off the Earth, or more than " << kMaxGridSideNodes << " nodes a side)";
    throw TerrainError(msg.str());
  }
  int row_first = 0;
  int col_first = 0;
  int row_last = static_cast<int>(rows_span);
  int col_last = static_cast<int>(cols_span);
  clip_to_window(options.window, north0_m, east0_m, dnorth_m, deast_m, row_first, col_first, row_last, col_last);
  const int rows = row_last - row_first + 1;
  const int cols = col_last - col_first + 1;
  if (!(b.north_max_m > b.north_min_m) || !(b.east_max_m > b.east_min_m) || rows < 2 || cols < 2) {
    std::ostringstream msg;
    msg << raster.source << ": the requested area holds fewer than 2x2 grid nodes at " << dnorth_m << " x "
        << deast_m << " m";
    throw TerrainError(msg.str());
  }
  if (static_cast<double>(rows) * static_cast<double>(cols) > options.max_nodes) {
    std::ostringstream msg;
    msg << raster.source << ": a grid of " << rows << " x " << cols << " nodes at " << dnorth_m << " x " << deast_m
        << " m over the raster is more than the " << options.max_nodes
        << " nodes laid at most (a coarser spacing, or a window over the mission area)";
    throw TerrainError(msg.str());
  }
  GridGeometry geometry;
  geometry.north0_m = north0_m + row_first * dnorth_m;
  geometry.east0_m = east0_m + col_first * deast_m;
  geometry.dnorth_m = dnorth_m;
  geometry.deast_m = deast_m;
  geometry.rows = rows;
  geometry.cols = cols;
  Grid grid(frame, geometry);
  grid.set_source(raster.source);

  const std::vector<CellCoord> cells = node_cells(grid, georef);
  const bool has_std = !raster.std_m.empty();
  std::vector<float> node_std;
  if (has_std) {
    node_std.resize(cells.size());
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double d = sample_raster_bilinear(raster, cells[i]);
    grid.depth_data()[i] = static_cast<float>(d);
    if (has_std) {
      const double s = sample_raster_bilinear(raster, cells[i], true);
      node_std[i] = std::isnan(d) ? Grid::kNoData : static_cast<float>(std::isnan(s) ? options.node_std_m : s);
    }
  }
  if (!options.window && grid.nodata_count() == grid.depth_data().size()) {
    throw TerrainError(raster.source + ": no valid depth in the requested area");
  }
  if (has_std) {
    grid.set_node_std_m(std::move(node_std));
  } else {
    grid.set_uniform_node_std_m(static_cast<float>(options.node_std_m));
  }
  return grid;
}

}  // namespace terrlab::terrain
