// Loading cost of real DTMs: read + mosaic, and resampling onto the local N/E grid.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/terrain/gdal_raster.h"
#include "common/terrain/raster_to_grid.h"

namespace terrlab::terrain {
namespace {

std::string data(const std::string& relative) {
  const auto p = std::filesystem::path(TERRLAB_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

/// Reading the files (a mosaic when several) and resampling them onto the local N/E grid, each iteration;
/// skipped naming `what` when a file is missing.
void read_to_grid(benchmark::State& state, const std::vector<std::string>& paths, const char* what) {
  for (const std::string& p : paths) {
    if (p.empty()) {
      state.SkipWithError(what);
      return;
    }
  }
  std::size_t nodes = 0;
  for (auto _ : state) {
    const Grid g = raster_to_grid(paths.size() == 1 ? read_raster(paths.front()) : read_rasters(paths));
    nodes = g.geometry().node_count();
  }
  state.counters["grid_nodes"] = static_cast<double>(nodes);
}

void BM_MontereyReadMosaicToGrid(benchmark::State& state) {
  std::vector<std::string> paths;
  for (const char* t : {"MontereyBay.R_-121.825_-121.815_36.790_36.800.epsg3857.tif",
                        "MontereyBay.R_-121.815_-121.805_36.790_36.800.epsg3857.tif",
                        "MontereyBay.R_-121.825_-121.815_36.800_36.810.epsg3857.tif",
                        "MontereyBay.R_-121.815_-121.805_36.800_36.810.epsg3857.tif"}) {
    paths.push_back(data(std::string("monterey/") + t));
  }
  read_to_grid(state, paths, "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR);
}
BENCHMARK(BM_MontereyReadMosaicToGrid)->Unit(benchmark::kMillisecond);

void BM_NavoBagReadToGrid(benchmark::State& state) {
  read_to_grid(state, {data("navo_bag/JD211_public_Release_1-4_UTM.bag")},
               "navo_bag not found under " TERRLAB_SHARED_DATA_DIR);
}
BENCHMARK(BM_NavoBagReadToGrid)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace terrlab::terrain
