#include "common/terrain/gdal_raster.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "common/terrain/gdal_session.h"
#include "common/terrain/terrain_error.h"

namespace terrlab::terrain {

const char* to_string(ZConvention z) {
  switch (z) {
    case ZConvention::kAuto:
      return "auto";
    case ZConvention::kElevation:
      return "elevation";
    case ZConvention::kDepth:
      return "depth";
  }
  return "unknown";
}

std::size_t Raster::nodata_count() const {
  return static_cast<std::size_t>(std::count_if(depth_m.begin(), depth_m.end(), [](float d) { return std::isnan(d); }));
}

namespace {

struct DatasetCloser {
  void operator()(GDALDataset* dataset) const { GDALClose(GDALDataset::ToHandle(dataset)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool contains(const std::string& haystack, const char* needle) { return haystack.find(needle) != std::string::npos; }

/// Decide the sign convention from the driver and metadata (see RasterReadOptions::z_convention).
std::pair<ZConvention, std::string> detect_z_convention(GDALDataset& dataset, GDALRasterBand& band) {
  const std::string driver = dataset.GetDriverName() != nullptr ? dataset.GetDriverName() : "";
  if (driver == "BAG") {
    return {ZConvention::kElevation, "BAG stores elevation, positive up"};
  }
  // netCDF/GMT: "<var>#positive" in the dataset or band metadata, or "positive" in the band's.
  for (char** md : {band.GetMetadata(), dataset.GetMetadata()}) {
    for (int i = 0; md != nullptr && md[i] != nullptr; ++i) {
      const std::string item = lower(md[i]);
      const auto eq = item.find('=');
      if (eq == std::string::npos) {
        continue;
      }
      const std::string key = item.substr(0, eq);
      const std::string value = item.substr(eq + 1);
      if (key == "positive" || (key.size() > 9 && key.ends_with("#positive"))) {
        if (value == "down") {
          return {ZConvention::kDepth, "metadata " + key + "=down"};
        }
        if (value == "up") {
          return {ZConvention::kElevation, "metadata " + key + "=up"};
        }
      }
    }
  }
  std::vector<std::string> names{lower(band.GetDescription() != nullptr ? band.GetDescription() : "")};
  for (const char* key : {"standard_name", "long_name", "NETCDF_VARNAME"}) {
    const char* v = band.GetMetadataItem(key);
    if (v != nullptr) {
      names.push_back(lower(v));
    }
  }
  for (const auto& name : names) {
    if (contains(name, "depth")) {
      return {ZConvention::kDepth, "band name '" + name + "' says depth"};
    }
    if (contains(name, "elevation") || contains(name, "height") || contains(name, "altitude")) {
      return {ZConvention::kElevation, "band name '" + name + "' says elevation"};
    }
  }
  return {ZConvention::kElevation, "no sign metadata: GDAL/GMT convention, elevation positive up"};
}

void read_rows(const std::string& path, GDALRasterBand& band, int width, int row_first, int rows, float* out) {
  CPLErrorReset();
  const CPLErr err = band.RasterIO(GF_Read, 0, row_first, width, rows, out, width, rows, GDT_Float32, 0, 0, nullptr);
  if (err != CE_None) {
    throw TerrainError(path + ": cannot read band " + std::to_string(band.GetBand()) + " rows " +
                       std::to_string(row_first) + "-" + std::to_string(row_first + rows - 1) +
                       " (truncated or corrupt file?): " + gdal_last_error());
  }
}

/// Read a band as float, applying scale/offset and mapping nodata to NaN.
std::vector<float> read_band(const std::string& path, GDALRasterBand& band, int width, int height) {
  // In strips of about 4 MB, the buffer growing with what was read: a header that claims more rows than the
  // file holds (a truncated or corrupt grid) fails at its last real row, not after width x height floats were
  // allocated for it (found by tests/fuzz/dtm_fuzzer). Growth by at most doubling keeps the peak at 1.5x the band.
  const std::size_t total = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const int strip_rows = std::max(1, (1 << 20) / width);
  std::vector<float> values;
  for (int row = 0; row < height; row += strip_rows) {
    const int rows = std::min(strip_rows, height - row);
    const std::size_t needed = static_cast<std::size_t>(row + rows) * static_cast<std::size_t>(width);
    if (values.capacity() < needed) values.reserve(std::min(total, std::max(needed, 2 * values.capacity())));
    values.resize(needed);
    read_rows(path, band, width, row, rows, values.data() + static_cast<std::size_t>(row) * width);
  }
  int has_nodata = 0;
  const double nodata = band.GetNoDataValue(&has_nodata);
  const float nodata_f = static_cast<float>(nodata);
  int has_scale = 0;
  int has_offset = 0;
  const double scale = band.GetScale(&has_scale);
  const double offset = band.GetOffset(&has_offset);
  const bool apply_scale = (has_scale != 0 && scale != 1.0) || (has_offset != 0 && offset != 0.0);
  for (float& v : values) {
    if (std::isnan(v) || (has_nodata != 0 && (v == nodata_f || static_cast<double>(v) == nodata))) {
      v = std::numeric_limits<float>::quiet_NaN();
    } else if (std::isinf(v)) {
      v = std::numeric_limits<float>::quiet_NaN();
    } else if (apply_scale) {
      v = static_cast<float>(v * scale + offset);
    }
  }
  return values;
}

}  // namespace

Raster read_raster(const std::string& path, const RasterReadOptions& options) {
  GdalSession session;
  DatasetPtr dataset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (dataset == nullptr) {
    std::string why = gdal_last_error();
    throw TerrainError(path + ": cannot open as a raster: " + (why.empty() ? "unknown format" : why));
  }
  Raster r;
  r.source = path;
  r.driver = dataset->GetDriverName() != nullptr ? dataset->GetDriverName() : "";
  r.width = dataset->GetRasterXSize();
  r.height = dataset->GetRasterYSize();
  if (dataset->GetRasterCount() < options.band || options.band < 1) {
    throw TerrainError(path + ": has " + std::to_string(dataset->GetRasterCount()) + " band(s), band " +
                       std::to_string(options.band) + " requested");
  }
  if (r.width < 2 || r.height < 2) {
    throw TerrainError(path + ": raster is " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                       ", need at least 2x2 cells");
  }
  if (static_cast<double>(r.width) * static_cast<double>(r.height) > options.max_cells) {
    std::ostringstream msg;
    msg << path << ": raster claims " << r.width << " x " << r.height << " cells ("
        << 4.0 * r.width * r.height / 1e9 << " GB a band as float32), more than the " << options.max_cells
        << " cells read at most (corrupt header, or cut the DTM to the mission area first)";
    throw TerrainError(msg.str());
  }
  const OGRSpatialReference* srs = dataset->GetSpatialRef();
  if (srs == nullptr || srs->IsEmpty()) {
    throw TerrainError(path + ": has no coordinate reference system (CRS), so it cannot be placed on the Earth");
  }
  {
    char* wkt = nullptr;
    const char* wkt_options[] = {"FORMAT=WKT2_2018", nullptr};
    if (srs->exportToWkt(&wkt, wkt_options) != OGRERR_NONE || wkt == nullptr) {
      CPLFree(wkt);
      throw TerrainError(path + ": cannot export its CRS as WKT: " + gdal_last_error());
    }
    r.crs.wkt = wkt;
    CPLFree(wkt);
    r.crs.name = srs->GetName() != nullptr ? srs->GetName() : "";
    const char* auth_name = srs->GetAuthorityName(nullptr);
    const char* auth_code = srs->GetAuthorityCode(nullptr);
    if (auth_name != nullptr && auth_code != nullptr) {
      r.crs.authority = std::string(auth_name) + ":" + auth_code;
    }
  }
  if (dataset->GetGeoTransform(r.geotransform.data()) != CE_None) {
    throw TerrainError(path + ": has a CRS but no geotransform (cell positions unknown)");
  }
  const auto& gt = r.geotransform;
  const double det = gt[1] * gt[5] - gt[2] * gt[4];
  if (!std::isfinite(det) || det == 0.0) {
    throw TerrainError(path + ": degenerate geotransform (zero cell size)");
  }
  GDALRasterBand* band = dataset->GetRasterBand(options.band);
  auto [detected, reason] = detect_z_convention(*dataset, *band);
  if (options.z_convention != ZConvention::kAuto) {
    detected = options.z_convention;
    reason = "set by the caller";
  }
  r.z_convention = detected;
  r.z_convention_reason = reason;
  r.depth_m = read_band(path, *band, r.width, r.height);
  if (detected == ZConvention::kElevation) {
    for (float& v : r.depth_m) {
      v = -v;
    }
  }
  if (r.nodata_count() == r.depth_m.size()) {
    throw TerrainError(path + ": every cell is nodata (no valid depth in the file)");
  }
  if (options.read_uncertainty) {
    for (int b = 1; b <= dataset->GetRasterCount(); ++b) {
      GDALRasterBand* candidate = dataset->GetRasterBand(b);
      const std::string name = lower(candidate->GetDescription() != nullptr ? candidate->GetDescription() : "");
      if (b != options.band && (name == "uncertainty" || contains(name, "uncertainty"))) {
        r.std_m = read_band(path, *candidate, r.width, r.height);
        break;
      }
    }
  }
  return r;
}

Raster mosaic_rasters(const std::vector<Raster>& tiles, const MosaicOptions& options, MosaicReport* report) {
  if (tiles.empty()) {
    throw TerrainError("mosaic: no tiles given");
  }
  MosaicReport local_report;
  MosaicReport& rep = report != nullptr ? *report : local_report;
  rep = MosaicReport{};
  if (tiles.size() == 1) {
    return tiles.front();
  }
  GdalSession session;
  const Raster& first = tiles.front();
  const auto& g0 = first.geotransform;
  if (g0[2] != 0.0 || g0[4] != 0.0) {
    throw TerrainError("mosaic: " + first.source + " has a rotated geotransform; mosaicking needs axis-aligned tiles");
  }
  OGRSpatialReference srs0;
  srs0.importFromWkt(first.crs.wkt.c_str());
  // Lattice of the first tile: cell (col, row) edges at g0[0] + col*g0[1], g0[3] + row*g0[5].
  long long col_min = 0;
  long long row_min = 0;
  long long col_max = first.width;
  long long row_max = first.height;
  std::vector<std::pair<long long, long long>> offsets;
  for (const Raster& t : tiles) {
    const auto& g = t.geotransform;
    OGRSpatialReference srs;
    srs.importFromWkt(t.crs.wkt.c_str());
    if (!srs.IsSame(&srs0)) {
      throw TerrainError("mosaic: " + t.source + " has CRS '" + t.crs.name + "' but " + first.source + " has '" +
                         first.crs.name + "'");
    }
    if (g[2] != 0.0 || g[4] != 0.0 || (g[1] > 0.0) != (g0[1] > 0.0) || (g[5] > 0.0) != (g0[5] > 0.0)) {
      throw TerrainError("mosaic: " + t.source + " has a rotated geotransform or another row/column order than " +
                         first.source);
    }
    const double fc = (g[0] - g0[0]) / g0[1];
    const double fr = (g[3] - g0[3]) / g0[5];
    const long long oc = std::llround(fc);
    const long long orow = std::llround(fr);
    // How far this tile's cell centres sit from the lattice positions they are put at, in cells:
    // at its first and its last cell (cell sizes may differ slightly, e.g. Web Mercator tiles cut
    // along parallels).
    const double off_c = fc - static_cast<double>(oc);
    const double off_r = fr - static_cast<double>(orow);
    const double size_c = (g[1] - g0[1]) / g0[1];
    const double size_r = (g[5] - g0[5]) / g0[5];
    const double mis_c = std::max(std::abs(off_c + 0.5 * size_c), std::abs(off_c + (t.width - 0.5) * size_c));
    const double mis_r = std::max(std::abs(off_r + 0.5 * size_r), std::abs(off_r + (t.height - 0.5) * size_r));
    const double misplacement_cells = std::max(mis_c, mis_r);
    if (misplacement_cells > options.lattice_tolerance_cells) {
      std::ostringstream msg;
      msg.precision(12);
      msg << "mosaic: " << t.source << " (cell " << g[1] << " x " << g[5] << ") is not on the cell lattice of "
          << first.source << " (cell " << g0[1] << " x " << g0[5] << "): its cells are up to " << misplacement_cells
          << " cells off (tolerance " << options.lattice_tolerance_cells << ")";
      throw TerrainError(msg.str());
    }
    rep.max_misplacement_cells = std::max(rep.max_misplacement_cells, misplacement_cells);
    rep.max_misplacement_m = std::max(rep.max_misplacement_m,
                                      std::max(mis_c * std::abs(g0[1]), mis_r * std::abs(g0[5])));
    offsets.emplace_back(oc, orow);
    col_min = std::min(col_min, oc);
    row_min = std::min(row_min, orow);
    col_max = std::max(col_max, oc + t.width);
    row_max = std::max(row_max, orow + t.height);
  }
  Raster m;
  m.driver = first.driver;
  m.crs = first.crs;
  m.z_convention = first.z_convention;
  m.z_convention_reason = first.z_convention_reason;
  m.width = static_cast<int>(col_max - col_min);
  m.height = static_cast<int>(row_max - row_min);
  m.geotransform = g0;
  m.geotransform[0] = g0[0] + static_cast<double>(col_min) * g0[1];
  m.geotransform[3] = g0[3] + static_cast<double>(row_min) * g0[5];
  m.depth_m.assign(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height),
                   std::numeric_limits<float>::quiet_NaN());
  const bool all_have_std =
      std::all_of(tiles.begin(), tiles.end(), [](const Raster& t) { return !t.std_m.empty(); });
  if (all_have_std) {
    m.std_m.assign(m.depth_m.size(), std::numeric_limits<float>::quiet_NaN());
  }
  std::vector<int> owner(m.depth_m.size(), -1);
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const Raster& t = tiles[k];
    m.source += (k == 0 ? "" : ", ") + t.source;
    const long long oc = offsets[k].first - col_min;
    const long long orow = offsets[k].second - row_min;
    for (int row = 0; row < t.height; ++row) {
      for (int col = 0; col < t.width; ++col) {
        const std::size_t mi = m.index(static_cast<int>(col + oc), static_cast<int>(row + orow));
        const float v = t.depth_at(col, row);
        if (owner[mi] >= 0) {
          ++rep.overlap_cells;
          const float existing = m.depth_m[mi];
          if (!std::isnan(existing) && !std::isnan(v)) {
            ++rep.compared_cells;
            const double diff = std::abs(static_cast<double>(existing) - static_cast<double>(v));
            rep.max_abs_difference_m = std::max(rep.max_abs_difference_m, diff);
            if (diff > options.tolerance_m) {
              if (rep.disagreeing_cells == 0) {
                std::ostringstream where;
                where << tiles[static_cast<std::size_t>(owner[mi])].source << " and " << t.source
                      << " differ by " << diff << " m at cell (col " << col << ", row " << row << ") of "
                      << t.source;
                rep.first_disagreement = where.str();
              }
              ++rep.disagreeing_cells;
            }
            continue;
          }
          if (std::isnan(v)) {
            continue;
          }
        }
        if (owner[mi] < 0 || std::isnan(m.depth_m[mi])) {
          m.depth_m[mi] = v;
          if (all_have_std) {
            m.std_m[mi] = t.std_m[t.index(col, row)];
          }
          owner[mi] = static_cast<int>(k);
        }
      }
    }
  }
  if (rep.disagreeing_cells > 0 && options.fail_on_disagreement) {
    std::ostringstream msg;
    msg << "mosaic: overlapping tiles disagree in " << rep.disagreeing_cells << " of " << rep.compared_cells
        << " shared cells (max " << rep.max_abs_difference_m << " m, tolerance " << options.tolerance_m
        << " m): " << rep.first_disagreement;
    throw TerrainError(msg.str());
  }
  return m;
}

Raster read_rasters(const std::vector<std::string>& paths, const RasterReadOptions& read_options,
                    const MosaicOptions& mosaic_options, MosaicReport* report) {
  if (paths.empty()) {
    throw TerrainError("no raster file given");
  }
  std::vector<Raster> tiles;
  tiles.reserve(paths.size());
  for (const auto& p : paths) {
    tiles.push_back(read_raster(p, read_options));
  }
  return mosaic_rasters(tiles, mosaic_options, report);
}

}  // namespace terrlab::terrain
