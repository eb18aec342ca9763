#include "common/terrain/raster_layers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <ogr_spatialref.h>

#include "common/terrain/gdal_session.h"
#include "common/terrain/raster_georef.h"
#include "common/terrain/terrain_error.h"

namespace terrlab::terrain {

namespace {

/// Whether b sits on a's CRS and cell lattice (what mosaic_rasters accepts).
bool same_lattice(const Raster& a, const Raster& b, double tolerance_cells) {
  OGRSpatialReference sa, sb;
  sa.importFromWkt(a.crs.wkt.c_str());
  sb.importFromWkt(b.crs.wkt.c_str());
  if (!sa.IsSame(&sb)) return false;
  const auto& g0 = a.geotransform;
  const auto& g = b.geotransform;
  if (g0[2] != 0.0 || g0[4] != 0.0 || g[2] != 0.0 || g[4] != 0.0) return false;
  if ((g[1] > 0.0) != (g0[1] > 0.0) || (g[5] > 0.0) != (g0[5] > 0.0)) return false;
  const double fc = (g[0] - g0[0]) / g0[1];
  const double fr = (g[3] - g0[3]) / g0[5];
  const double off_c = fc - std::round(fc);
  const double off_r = fr - std::round(fr);
  const double size_c = (g[1] - g0[1]) / g0[1];
  const double size_r = (g[5] - g0[5]) / g0[5];
  const double mis_c = std::max(std::abs(off_c + 0.5 * size_c), std::abs(off_c + (b.width - 0.5) * size_c));
  const double mis_r = std::max(std::abs(off_r + 0.5 * size_r), std::abs(off_r + (b.height - 0.5) * size_r));
  return std::max(mis_c, mis_r) <= tolerance_cells;
}

double cell_size_m(const Raster& r) {
  const RasterGeoref georef(r);
  const auto [sx, sy] = georef.ground_spacing_m({0.5 * (r.width - 1), 0.5 * (r.height - 1)});
  return std::max(sx, sy);
}

NorthEastBounds union_of(const std::vector<NorthEastBounds>& b) {
  NorthEastBounds u{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& x : b) {
    u.north_min_m = std::min(u.north_min_m, x.north_min_m);
    u.north_max_m = std::max(u.north_max_m, x.north_max_m);
    u.east_min_m = std::min(u.east_min_m, x.east_min_m);
    u.east_max_m = std::max(u.east_max_m, x.east_max_m);
  }
  return u;
}

}  // namespace

std::vector<Raster> group_layers(const std::vector<Raster>& tiles, const LayerOptions& options, LayerReport* report) {
  if (tiles.empty()) throw TerrainError("mosaic: no tiles given");
  GdalSession session;
  std::vector<std::vector<Raster>> groups;
  for (const Raster& t : tiles) {
    bool placed = false;
    for (auto& g : groups) {
      if (same_lattice(g.front(), t, options.mosaic.lattice_tolerance_cells)) {
        g.push_back(t);
        placed = true;
        break;
      }
    }
    if (!placed) groups.push_back({t});
  }
  struct Built {
    Raster raster;
    LayerReport::Layer info;
    std::size_t order = 0;
  };
  std::vector<Built> built;
  for (std::size_t k = 0; k < groups.size(); ++k) {
    Built b;
    b.raster = mosaic_rasters(groups[k], options.mosaic, &b.info.mosaic);
    b.info.source = b.raster.source;
    b.info.crs_name = b.raster.crs.name;
    b.info.tiles = groups[k].size();
    b.info.cell_m = cell_size_m(b.raster);
    b.order = k;
    built.push_back(std::move(b));
  }
  std::stable_sort(built.begin(), built.end(),
                   [](const Built& a, const Built& b) { return a.info.cell_m < b.info.cell_m; });
  std::vector<Raster> layers;
  if (report != nullptr) *report = LayerReport{};
  for (auto& b : built) {
    if (report != nullptr) report->layers.push_back(b.info);
    layers.push_back(std::move(b.raster));
  }
  return layers;
}

std::vector<Raster> read_raster_layers(const std::vector<std::string>& paths, const RasterReadOptions& read,
                                       const LayerOptions& options, LayerReport* report) {
  if (paths.empty()) throw TerrainError("no raster file given");
  std::vector<Raster> tiles;
  tiles.reserve(paths.size());
  for (const auto& p : paths) tiles.push_back(read_raster(p, read));
  return group_layers(tiles, options, report);
}

Grid layers_to_grid(const std::vector<Raster>& layers, const GridFromRasterOptions& options,
                    const LayerOptions& layer_options, LayerReport* report) {
  if (layers.empty()) throw TerrainError("mosaic: no layers given");
  if (layers.size() == 1) {
    Grid g = raster_to_grid(layers.front(), options);
    if (report != nullptr && !report->layers.empty()) {
      report->layers.front().nodes_used = g.geometry().node_count() - g.nodata_count();
    }
    return g;
  }
  // Frame: the given origin, or the centre of the union of the footprints.
  LocalFrame frame(options.origin.value_or(raster_centre(layers.front())));
  auto footprints = [&](const LocalFrame& f) {
    std::vector<NorthEastBounds> b;
    for (const Raster& r : layers) b.push_back(raster_footprint(r, f));
    return b;
  };
  if (!options.origin) {
    const NorthEastBounds u = union_of(footprints(frame));
    frame = LocalFrame(frame.to_geodetic({0.5 * (u.north_min_m + u.north_max_m), 0.5 * (u.east_min_m + u.east_max_m)}));
  }
  const NorthEastBounds u = union_of(footprints(frame));
  const auto [dnorth_m, deast_m] = options.spacing_m ? std::pair{*options.spacing_m, *options.spacing_m}
                                                     : native_ground_spacing(layers.front(), frame);
  if (!(dnorth_m > 0.0) || !(deast_m > 0.0) || !std::isfinite(dnorth_m) || !std::isfinite(deast_m)) {
    throw TerrainError("grid spacing must be positive, got " + std::to_string(dnorth_m) + " m");
  }
  const double shrink_m = 1e-6;
  const double north0_m = u.north_min_m + shrink_m;
  const double east0_m = u.east_min_m + shrink_m;
  int row_first = 0, col_first = 0;
  int row_last = static_cast<int>(std::floor((u.north_max_m - u.north_min_m - 2 * shrink_m) / dnorth_m));
  int col_last = static_cast<int>(std::floor((u.east_max_m - u.east_min_m - 2 * shrink_m) / deast_m));
  clip_to_window(options.window, north0_m, east0_m, dnorth_m, deast_m, row_first, col_first, row_last, col_last);
  GridGeometry geometry;
  geometry.north0_m = north0_m + row_first * dnorth_m;
  geometry.east0_m = east0_m + col_first * deast_m;
  geometry.dnorth_m = dnorth_m;
  geometry.deast_m = deast_m;
  geometry.rows = row_last - row_first + 1;
  geometry.cols = col_last - col_first + 1;
  if (geometry.rows < 2 || geometry.cols < 2 || geometry.rows > 100000 || geometry.cols > 100000) {
    std::ostringstream msg;
    msg << "mosaic of " << layers.size() << " layers: the requested area holds " << geometry.rows << " x "
        << geometry.cols << " grid nodes at " << dnorth_m << " x " << deast_m
        << " m (need at least 2 x 2, at most 100000 a side: set a coarser spacing_m)";
    throw TerrainError(msg.str());
  }
  Grid out(frame, geometry);
  std::string source;
  for (const Raster& r : layers) source += (source.empty() ? "" : " over ") + r.source;
  out.set_source(source);
  const bool any_std = std::any_of(layers.begin(), layers.end(), [](const Raster& r) { return !r.std_m.empty(); });
  std::vector<float> node_std(any_std ? geometry.node_count() : 0, Grid::kNoData);
  std::vector<std::size_t> used(layers.size(), 0);
  std::vector<float> first_value(geometry.node_count(), Grid::kNoData);
  std::vector<int> owner(geometry.node_count(), -1);
  double sum_diff = 0.0, max_abs = 0.0;
  std::size_t overlaps = 0;
  std::vector<std::size_t> overlap_with(layers.size(), 0);
  std::vector<double> diff_with(layers.size(), 0.0);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    GridFromRasterOptions o;
    o.origin = frame.origin();
    o.spacing_ne_m = std::pair{dnorth_m, deast_m};
    o.lattice_anchor = NorthEast{geometry.north0_m, geometry.east0_m};
    o.window = NorthEastBounds{geometry.north0_m - 1e-6, out.geometry().north_max_m() + 1e-6, geometry.east0_m - 1e-6,
                               out.geometry().east_max_m() + 1e-6};
    o.node_std_m = options.node_std_m;
    Grid lg;
    try {
      lg = raster_to_grid(layers[k], o);
    } catch (const TerrainError&) {
      continue;  // this layer does not reach the window with 2 x 2 nodes
    }
    const int r0 = static_cast<int>(std::lround((lg.geometry().north0_m - geometry.north0_m) / dnorth_m));
    const int c0 = static_cast<int>(std::lround((lg.geometry().east0_m - geometry.east0_m) / deast_m));
    for (int r = 0; r < lg.rows(); ++r) {
      for (int c = 0; c < lg.cols(); ++c) {
        const float v = lg.depth_m(r, c);
        if (std::isnan(v)) continue;
        const int orow = r0 + r, ocol = c0 + c;
        if (orow < 0 || ocol < 0 || orow >= geometry.rows || ocol >= geometry.cols) continue;
        const std::size_t i = out.index(orow, ocol);
        if (owner[i] >= 0) {
          const double d = static_cast<double>(v) - first_value[i];
          ++overlaps;
          sum_diff += d;
          max_abs = std::max(max_abs, std::abs(d));
          ++overlap_with[k];
          diff_with[k] += d;
          continue;
        }
        owner[i] = static_cast<int>(k);
        first_value[i] = v;
        out.depth_data()[i] = v;
        if (any_std) node_std[i] = lg.node_std_m(r, c);
        ++used[k];
      }
    }
  }
  for (std::size_t k = 1; k < layers.size(); ++k) {
    if (overlap_with[k] == 0) continue;
    const double mean = diff_with[k] / static_cast<double>(overlap_with[k]);
    if (std::abs(mean) > layer_options.layer_bias_tolerance_m) {
      std::ostringstream msg;
      msg.precision(4);
      msg << "mosaic: " << layers[k].source << " is on average " << mean << " m deeper than the finer "
          << layers.front().source << " over " << overlap_with[k] << " shared grid nodes (tolerance "
          << layer_options.layer_bias_tolerance_m
          << " m): a sign convention or vertical datum mismatch, not resolution";
      throw TerrainError(msg.str());
    }
  }
  if (!options.window && out.nodata_count() == out.depth_data().size()) {
    throw TerrainError(source + ": no valid depth in the requested area");
  }
  if (any_std) {
    out.set_node_std_m(std::move(node_std));
  } else {
    out.set_uniform_node_std_m(static_cast<float>(options.node_std_m));
  }
  if (report != nullptr) {
    if (report->layers.size() == layers.size()) {
      for (std::size_t k = 0; k < layers.size(); ++k) report->layers[k].nodes_used = used[k];
    }
    report->overlap_nodes = overlaps;
    report->max_abs_difference_m = max_abs;
    report->mean_difference_m = overlaps > 0 ? sum_diff / static_cast<double>(overlaps) : 0.0;
  }
  return out;
}

}  // namespace terrlab::terrain
