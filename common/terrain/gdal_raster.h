#pragma once

#include <string>
#include <vector>

#include "common/terrain/raster.h"

namespace terrlab::terrain {

/// Options for reading a raster file through GDAL.
struct RasterReadOptions {
  int band = 1;  ///< 1-based band index holding elevation or depth
  /// kAuto decides in this order: a BAG file holds elevation (BAG spec); a netCDF/GMT `positive`
  /// attribute ("up" / "down"); band description, standard_name or long_name mentioning "depth"
  /// (depth) or "elevation"/"height"/"altitude" (elevation); otherwise elevation, the GDAL/GMT
  /// convention for DEMs. The decision and its reason are kept in Raster::z_convention(_reason).
  ZConvention z_convention = ZConvention::kAuto;
  /// Read a per-cell uncertainty band as node std when the file has one (BAG "uncertainty").
  bool read_uncertainty = true;
  /// Largest band read, in cells (each band is held as float32: 4 bytes a cell, so 1.6 GB at the
  /// default 4e8, a 20000 x 20000 DTM). A header that claims more is refused before anything is
  /// allocated: a corrupt or hostile file must not take the machine's memory.
  double max_cells = 4e8;
};

/// Read one raster file that GDAL understands (GeoTIFF, ESRI ASCII grid, netCDF/GMT grid, BAG, ...),
/// applying the band's scale/offset and nodata value.
///
/// Throws TerrainError naming the file when it cannot be opened, is not a raster, cannot be read
/// (truncated), has no CRS, has a degenerate geotransform, holds no valid cell, or claims more than
/// options.max_cells cells. A file that claims more rows than it holds fails at its last real row, with
/// only the rows read so far allocated.
/// GDAL's own messages are captured into the exception, never printed.
Raster read_raster(const std::string& path, const RasterReadOptions& options = {});

/// Options for mosaicking tiles.
struct MosaicOptions {
  double tolerance_m = 1e-3;  ///< overlapping valid cells may differ by at most this
  bool fail_on_disagreement = true;  ///< throw when they differ more; otherwise keep the first tile's value
  /// Tiles whose cell size or origin differ slightly from the first tile's are put on its lattice
  /// if no cell moves by more than this fraction of a cell (reported in MosaicReport).
  double lattice_tolerance_cells = 0.05;
};

/// What a mosaic found in the overlaps.
struct MosaicReport {
  std::size_t overlap_cells = 0;      ///< cells covered by more than one tile
  std::size_t compared_cells = 0;     ///< of those, cells valid in both
  std::size_t disagreeing_cells = 0;  ///< of those, cells differing by more than the tolerance
  double max_abs_difference_m = 0.0;
  std::string first_disagreement;     ///< which tiles and where, empty if none
  double max_misplacement_cells = 0.0;  ///< largest shift of a cell put onto the common lattice
  double max_misplacement_m = 0.0;      ///< the same in CRS units (metres for projected CRSs)
};

/// Mosaic tiles that share a CRS and sit on one cell lattice, within lattice_tolerance_cells (any
/// overlap; any row order, the same for all); the mosaic takes the first tile's cell size. Holes in one tile are filled by another where it has data.
/// Throws TerrainError naming the tiles when the CRS, cell size or lattice differ, or (by default)
/// when overlapping cells disagree. One tile is returned unchanged.
Raster mosaic_rasters(const std::vector<Raster>& tiles, const MosaicOptions& options = {},
                      MosaicReport* report = nullptr);

/// read_raster on every path, then mosaic_rasters.
Raster read_rasters(const std::vector<std::string>& paths, const RasterReadOptions& read_options = {},
                    const MosaicOptions& mosaic_options = {}, MosaicReport* report = nullptr);

}  // namespace terrlab::terrain
