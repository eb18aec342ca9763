#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/terrain/grid.h"
#include "common/terrain/raster.h"

namespace terrlab::terrain {

/// A rectangle in a LocalFrame.
struct NorthEastBounds {
  double north_min_m = 0.0;
  double north_max_m = 0.0;
  double east_min_m = 0.0;
  double east_max_m = 0.0;
};

/// How to lay a local N/E grid over a raster.
struct GridFromRasterOptions {
  /// Origin of the grid's LocalFrame; default: the geodetic centre of the raster.
  std::optional<GeoPoint> origin;
  /// Node spacing, same north and east; default: the raster's ground cell size at its centre,
  /// separately along north and east (rounded to the millimetre).
  std::optional<double> spacing_m;
  /// Node spacing along north and east, when spacing_m is not given (default: native, see above).
  std::optional<std::pair<double, double>> spacing_ne_m;
  /// Put the nodes at lattice_anchor + (i * dnorth, j * deast) for integers i, j instead of starting
  /// at the footprint's south-west corner, so grids of several rasters share one lattice.
  std::optional<NorthEast> lattice_anchor;
  /// Keep only the nodes of the full grid inside this rectangle (same node positions, and values
  /// equal to within the 1e-4-cell transform approximation; far less work for a local query).
  std::optional<NorthEastBounds> window;
  /// Node std when the raster has no per-cell uncertainty band.
  double node_std_m = 0.0;
  /// Most nodes laid (after the window): a sheared or tiny-spaced lattice over a small raster is refused
  /// before its nodes are allocated (about 30 bytes a node while resampling).
  double max_nodes = 4e8;
};

/// Resample a raster (any CRS) onto a regular grid in a local N/E frame.
///
/// The grid covers the largest north/east-aligned rectangle inside the raster's cell-centre
/// footprint (so "outside the grid" means outside the data), possibly cut by options.window.
/// Each node takes the raster's bilinear value at the node's position (WGS84 through GDAL/PROJ,
/// exact every 16 nodes and interpolated in between to within 1e-4 cells, checked per block);
/// a node touching a nodata cell stays nodata. A per-cell uncertainty band, if any, is
/// resampled the same way into a per-node std.
/// Throws TerrainError if the rectangle is empty, holds fewer than 2x2 nodes or more than
/// options.max_nodes, or (without a
/// window) if no node has data; a window wholly in a hole gives an all-nodata grid.
Grid raster_to_grid(const Raster& raster, const GridFromRasterOptions& options = {});

/// Narrows the node index range [row_first, row_last] x [col_first, col_last] of a lattice (first node at
/// north0/east0, spacing dnorth/deast) to the nodes inside `window`; unchanged without one.
void clip_to_window(const std::optional<NorthEastBounds>& window, double north0_m, double east0_m, double dnorth_m,
                    double deast_m, int& row_first, int& col_first, int& row_last, int& col_last);

/// The largest N/E-aligned rectangle inside the raster's cell-centre footprint, in `frame`.
NorthEastBounds raster_footprint(const Raster& raster, const LocalFrame& frame);

/// The raster's native cell size on the ground at its centre, split into its north and east parts
/// (rounded to the millimetre): raster_to_grid's default spacing (dnorth_m, deast_m).
std::pair<double, double> native_ground_spacing(const Raster& raster, const LocalFrame& frame);

/// The geodetic position of the raster's centre (the middle of its cell-centre extent).
GeoPoint raster_centre(const Raster& raster);

}  // namespace terrlab::terrain
