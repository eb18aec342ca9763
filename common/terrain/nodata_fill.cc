#include "common/terrain/nodata_fill.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gdal_alg.h>
#include <gdal_priv.h>

#include "common/terrain/gdal_session.h"
#include "common/terrain/raster_georef.h"
#include "common/terrain/terrain_error.h"

namespace terrlab::terrain {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(ds); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

DatasetPtr make_mem(int cols, int rows, GDALDataType type) {
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  if (mem == nullptr) throw TerrainError("nodata fill: GDAL's MEM driver is not available");
  DatasetPtr ds(mem->Create("", cols, rows, 1, type, nullptr));
  if (!ds) throw TerrainError("nodata fill: cannot create a GDAL memory raster: " + gdal_last_error());
  return ds;
}

}  // namespace

std::size_t fill_nodata_constant(Grid& grid, float depth_m) {
  std::size_t n = 0;
  for (float& d : grid.depth_data()) {
    if (std::isnan(d)) {
      d = depth_m;
      ++n;
    }
  }
  return n;
}

std::size_t fill_nodata_from_background(Grid& grid, const Raster& background, std::optional<float> std_m) {
  const RasterGeoref georef(background);
  std::vector<float> node_std;
  if (std_m) {
    node_std.resize(grid.geometry().node_count());
    for (int r = 0; r < grid.rows(); ++r) {
      for (int c = 0; c < grid.cols(); ++c) node_std[grid.index(r, c)] = grid.node_std_m(r, c);
    }
  }
  std::size_t n = 0;
  for (int r = 0; r < grid.rows(); ++r) {
    for (int c = 0; c < grid.cols(); ++c) {
      if (!std::isnan(grid.depth_m(r, c))) continue;
      CellCoord cell;
      if (!georef.geodetic_to_cell(grid.frame().to_geodetic(grid.node_position(r, c)), cell)) continue;
      const double d = sample_raster_bilinear(background, cell);
      if (std::isnan(d)) continue;
      grid.set_depth_m(r, c, static_cast<float>(d));
      if (std_m) node_std[grid.index(r, c)] = *std_m;
      ++n;
    }
  }
  if (std_m && n > 0) grid.set_node_std_m(std::move(node_std));
  return n;
}

std::size_t fill_nodata_smooth(Grid& grid, int smoothing_iterations) {
  const std::size_t holes = grid.nodata_count();
  if (holes == 0) return 0;
  if (holes == grid.geometry().node_count()) throw TerrainError("nodata fill: the grid has no data to fill from");
  GdalSession session;
  const int cols = grid.cols();
  const int rows = grid.rows();
  DatasetPtr depth = make_mem(cols, rows, GDT_Float32);
  DatasetPtr mask = make_mem(cols, rows, GDT_Byte);
  std::vector<std::uint8_t> valid(grid.geometry().node_count());
  std::vector<float>& data = grid.depth_data();
  for (std::size_t i = 0; i < data.size(); ++i) valid[i] = std::isnan(data[i]) ? 0 : 1;
  // Grid rows go south to north; GDAL does not care about the orientation here (no georeference).
  GDALRasterBand* band = depth->GetRasterBand(1);
  GDALRasterBand* mask_band = mask->GetRasterBand(1);
  if (band->RasterIO(GF_Write, 0, 0, cols, rows, data.data(), cols, rows, GDT_Float32, 0, 0, nullptr) != CE_None ||
      mask_band->RasterIO(GF_Write, 0, 0, cols, rows, valid.data(), cols, rows, GDT_Byte, 0, 0, nullptr) != CE_None) {
    throw TerrainError("nodata fill: cannot write the GDAL memory raster: " + gdal_last_error());
  }
  const double max_search_cells = static_cast<double>(std::max(rows, cols)) * 1.5;
  if (GDALFillNodata(band, mask_band, max_search_cells, 0, std::max(0, smoothing_iterations), nullptr, nullptr,
                     nullptr) != CE_None) {
    throw TerrainError("nodata fill: GDALFillNodata failed: " + gdal_last_error());
  }
  std::vector<float> filled(data.size());
  if (band->RasterIO(GF_Read, 0, 0, cols, rows, filled.data(), cols, rows, GDT_Float32, 0, 0, nullptr) != CE_None) {
    throw TerrainError("nodata fill: cannot read the GDAL memory raster: " + gdal_last_error());
  }
  // Nodes FillNodata could not reach keep their NaN.
  std::size_t n = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (valid[i] != 0) continue;
    if (std::isnan(filled[i])) continue;
    data[i] = filled[i];
    ++n;
  }
  return n;
}

}  // namespace terrlab::terrain
