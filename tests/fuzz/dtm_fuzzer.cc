/// libFuzzer target: the DTM loaders of common/terrain. The first byte picks the format ('a' ESRI ASCII
/// grid, 't' GeoTIFF, 'n' netCDF, 'x' scattered "lon lat z" text; other values modulo 4), the rest is the
/// file. Rasters go through GDAL's /vsimem/ into read_raster() and raster_to_grid(); XYZ text through
/// read_xyz_soundings() and grid_soundings(). TerrainError (and std::invalid_argument from
/// grid_soundings, as documented) are the allowed errors. Only the drivers of the formats we document stay
/// registered: the target fuzzes our code, not every GDAL driver.
/// netCDF only with TERRLAB_FUZZ_NETCDF set (not in `./terrlab test`): libnetcdf 4.9 callocs whatever a corrupt
/// header declares (17 GB and 113 GB seen) and dereferences the NULL it gets under ASan, a crash inside
/// libnetcdf that no check of ours can prevent; without ASan the kernel's overcommit hands it lazy pages.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <cpl_vsi.h>
#include <gdal.h>

#include "common/terrain/gdal_raster.h"
#include "common/terrain/gdal_session.h"
#include "common/terrain/local_frame.h"
#include "common/terrain/raster_to_grid.h"
#include "common/terrain/sounding_grid.h"
#include "common/terrain/terrain_error.h"

namespace {
bool netcdf_enabled() {
  static const bool enabled = std::getenv("TERRLAB_FUZZ_NETCDF") != nullptr;
  return enabled;
}

void keep_documented_drivers() {
  terrlab::terrain::GdalSession session;  // registers every driver once
  for (int i = GDALGetDriverCount() - 1; i >= 0; --i) {
    GDALDriverH driver = GDALGetDriver(i);
    const std::string name = GDALGetDriverShortName(driver);
    const bool keep = name == "AAIGrid" || name == "GTiff" || (name == "netCDF" && netcdf_enabled());
    if (!keep) {
      GDALDeregisterDriver(driver);
      GDALDestroyDriver(driver);
    }
  }
}

/// The ESRI ASCII grid takes its CRS from a .prj beside it: a fixed one (UTM 31N, as ../shared/data/medes),
/// so the fuzzed grid gets past the CRS check.
constexpr char kUtm31nPrj[] =
    "PROJCS[\"WGS_1984_UTM_Zone_31N\",GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\",SPHEROID[\"WGS_1984\","
    "6378137.0,298.257223563]],PRIMEM[\"Greenwich\",0.0],UNIT[\"Degree\",0.0174532925199433]],"
    "PROJECTION[\"Transverse_Mercator\"],PARAMETER[\"False_Easting\",500000.0],PARAMETER[\"False_Northing\",0.0],"
    "PARAMETER[\"Central_Meridian\",3.0],PARAMETER[\"Scale_Factor\",0.9996],PARAMETER[\"Latitude_Of_Origin\",0.0],"
    "UNIT[\"Meter\",1.0]]";

void write_prj() {
  VSILFILE* f = VSIFileFromMemBuffer("/vsimem/fuzz.prj", reinterpret_cast<GByte*>(const_cast<char*>(kUtm31nPrj)),
                                     sizeof(kUtm31nPrj) - 1, FALSE);
  if (f != nullptr) VSIFCloseL(f);
}

void fuzz_raster(const std::string& path, const uint8_t* data, std::size_t size) {
  VSILFILE* f = VSIFileFromMemBuffer(path.c_str(), const_cast<GByte*>(data), size, FALSE);
  if (f == nullptr) return;
  VSIFCloseL(f);
  try {
    // 10^7 cells at most (40 MB a band): the limits are part of what is fuzzed, and a legitimately big
    // raster is not work for one input under ASan's 2 GB RSS limit.
    terrlab::terrain::RasterReadOptions read_options;
    read_options.max_cells = 1e7;
    const auto raster = terrlab::terrain::read_raster(path, read_options);
    terrlab::terrain::GridFromRasterOptions grid_options;
    grid_options.max_nodes = 1e7;
    (void)terrlab::terrain::raster_to_grid(raster, grid_options);
  } catch (const terrlab::terrain::TerrainError&) {
  }
  VSIUnlink(path.c_str());
}

void fuzz_xyz(const uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("terrlab_fuzz_" + std::to_string(getpid()) + ".xyz")).string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const auto soundings = terrlab::terrain::read_xyz_soundings(path, terrlab::terrain::ZConvention::kDepth);
    const terrlab::terrain::LocalFrame frame(soundings.front().position);
    // 50 m nodes, coarser when the soundings spread so far that the grid would pass 10^4 nodes: a big grid is
    // legitimate work (up to kMaxSoundingGridNodes), just not for one fuzz input under ASan.
    double n_min = 0, n_max = 0, e_min = 0, e_max = 0;
    for (const auto& s : soundings) {
      const auto ne = frame.to_local(s.position);
      n_min = std::min(n_min, ne.north_m);
      n_max = std::max(n_max, ne.north_m);
      e_min = std::min(e_min, ne.east_m);
      e_max = std::max(e_max, ne.east_m);
    }
    terrlab::terrain::SoundingGridSpec spec;
    spec.spacing_m = std::max(50.0, std::sqrt((n_max - n_min + 1.0) * (e_max - e_min + 1.0) / 1e4));
    (void)terrlab::terrain::grid_soundings(soundings, frame, spec);
  } catch (const terrlab::terrain::TerrainError&) {
  } catch (const std::invalid_argument&) {
  }
}
}  // namespace


extern "C" int LLVMFuzzerInitialize(int*, char***) {
  keep_documented_drivers();
  write_prj();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const uint8_t kind = data[0];
  ++data;
  --size;
  switch (kind == 'a' ? 0 : kind == 't' ? 1 : kind == 'n' ? 2 : kind == 'x' ? 3 : kind % 4) {
    case 0: fuzz_raster("/vsimem/fuzz.asc", data, size); break;
    case 1: fuzz_raster("/vsimem/fuzz.tif", data, size); break;
    case 2: fuzz_raster(netcdf_enabled() ? "/vsimem/fuzz.nc" : "/vsimem/fuzz.asc", data, size); break;
    default: fuzz_xyz(data, size); break;
  }
  return 0;
}
