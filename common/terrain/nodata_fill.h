#pragma once

/// What to do with the nodes of a real survey that hold no data (land, gaps between swaths):
/// make them solid land, fill them from a coarser background raster, or fill them smoothly from
/// the surrounding data (GDAL's FillNodata). Pure functions on a Grid; each returns how many nodes
/// it changed and never touches a node that has data.

#include <cstddef>
#include <optional>

#include "common/terrain/grid.h"
#include "common/terrain/raster.h"

namespace terrlab::terrain {

/// Sets every node without data to `depth_m` (land: a negative depth, above the datum).
std::size_t fill_nodata_constant(Grid& grid, float depth_m);

/// Fills nodes without data with the background raster's bilinear value at the node's position
/// (any CRS: WGS84 through GDAL/PROJ). Nodes the background does not cover, or where it has no data
/// itself, stay holes. With `std_m`, the grid gets a per-node std: `std_m` at the filled nodes and
/// the grid's own std elsewhere (a coarser map is less accurate: MBARI's low-resolution fallback).
/// Throws TerrainError if the background's CRS cannot be transformed to WGS84.
std::size_t fill_nodata_from_background(Grid& grid, const Raster& background, std::optional<float> std_m = std::nullopt);

/// Fills nodes without data by GDAL's FillNodata (inverse-distance interpolation from the valid
/// edges, searching the whole grid, then `smoothing_iterations` 3x3 smoothing passes over the filled
/// nodes). Deterministic. Throws TerrainError when GDAL fails or the grid has no data at all.
std::size_t fill_nodata_smooth(Grid& grid, int smoothing_iterations = 0);

}  // namespace terrlab::terrain
