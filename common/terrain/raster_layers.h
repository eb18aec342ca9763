#pragma once
/// Mosaics of tiles in different CRSs and resolutions (a high-resolution survey over a regional
/// grid): tiles that share a CRS and a cell lattice are mosaicked as before (mosaic_rasters, their
/// overlaps checked to tolerance_m); the resulting layers are stacked finest first, and a grid node
/// takes its value from the finest layer that has data there. Where a coarser layer overlaps a
/// finer one the differences are measured (reported by `terrlab map info`); a mean difference over
/// layer_bias_tolerance_m is a sign or vertical-datum mismatch and an error naming both layers.

#include <string>
#include <vector>

#include "common/terrain/gdal_raster.h"
#include "common/terrain/grid.h"
#include "common/terrain/raster.h"
#include "common/terrain/raster_to_grid.h"

namespace terrlab::terrain {

/// Options for stacking layers.
struct LayerOptions {
  MosaicOptions mosaic;  ///< within a layer (same CRS and lattice)
  /// Largest |mean(coarser - finer)| over the nodes where both have data.
  double layer_bias_tolerance_m = 5.0;
};

/// What stacking layers found.
struct LayerReport {
  struct Layer {
    std::string source;   ///< its tiles
    std::string crs_name;
    double cell_m = 0.0;  ///< ground cell size at its centre (the larger of x and y)
    std::size_t tiles = 0;
    MosaicReport mosaic;  ///< its own tiles' overlaps
    std::size_t nodes_used = 0;  ///< grid nodes that took their value from this layer (layers_to_grid)
  };
  std::vector<Layer> layers;  ///< finest first
  std::size_t overlap_nodes = 0;     ///< nodes where a coarser layer has data under a finer one's
  double max_abs_difference_m = 0.0;  ///< there, coarser minus finer
  double mean_difference_m = 0.0;
};

/// Groups tiles by CRS and lattice (tiles on one lattice within mosaic.lattice_tolerance_cells
/// join), mosaics each group (mosaic_rasters: its checks and errors), and orders the layers finest
/// first (ties: the order of the tiles). Fills report->layers (without nodes_used).
std::vector<Raster> group_layers(const std::vector<Raster>& tiles, const LayerOptions& options = {},
                                 LayerReport* report = nullptr);

/// read_raster on every path, then group_layers.
std::vector<Raster> read_raster_layers(const std::vector<std::string>& paths, const RasterReadOptions& read = {},
                                       const LayerOptions& options = {}, LayerReport* report = nullptr);

/// One local N/E grid over all layers: origin options.origin (default: the centre of the union of
/// the layers' footprints), spacing options.spacing_m (default: the finest layer's native ground
/// spacing), extent the bounding rectangle of the layers' footprints (nodes no layer covers have no
/// data), options.window as in raster_to_grid. Each node takes the finest layer's bilinear value
/// where that layer has data (raster_to_grid's sampling), else the next layer's. One layer: exactly
/// raster_to_grid. Throws TerrainError naming both layers when their mean difference exceeds
/// layer_bias_tolerance_m, or as raster_to_grid does.
Grid layers_to_grid(const std::vector<Raster>& layers, const GridFromRasterOptions& options = {},
                    const LayerOptions& layer_options = {}, LayerReport* report = nullptr);

}  // namespace terrlab::terrain
