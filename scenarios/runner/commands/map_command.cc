#include "scenarios/runner/commands/map_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/terrain/gdal_raster.h"
#include "common/terrain/make_map.h"
#include "common/terrain/native_grid.h"
#include "common/terrain/raster_layers.h"
#include "common/terrain/raster_georef.h"
#include "common/terrain/raster_info.h"
#include "common/terrain/raster_to_grid.h"
#include "common/terrain/terrain_error.h"

namespace terrlab::runner {

namespace {

namespace terrain = terrlab::terrain;

using nlohmann::ordered_json;

/// v to `digits` significant digits (all the output claims), null when not finite.
ordered_json rounded(double v, int digits = 10) {
  if (!std::isfinite(v)) return nullptr;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return std::strtod(buf, nullptr);
}

/// v as a user wrote it (up to 10 significant digits), for messages.
std::string shortest(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

/// The JSON text printed: two-space indent, one key a line; bytes that are not UTF-8 (a file name, a
/// CRS name) become U+FFFD instead of failing the command.
void print(const ordered_json& j) {
  std::cout << j.dump(2, ' ', false, ordered_json::error_handler_t::replace) << "\n";
}

/// Options of the map subcommands (kept alive by the CLI::App through shared_ptr captures).
struct MapArgs {
  std::vector<std::string> files;
  double lat_deg = std::nan("");
  double lon_deg = std::nan("");
  std::string interp = "bilinear";
  double node_std_m = 0.0;
  double node_correlation = 0.0;
};

void check_files_exist(const std::vector<std::string>& files) {
  for (const auto& f : files) {
    std::FILE* fp = std::fopen(f.c_str(), "rb");
    if (fp == nullptr) {
      throw terrain::TerrainError(f + ": cannot open: no such file or not readable");
    }
    std::fclose(fp);
  }
}

/// The "grid" object of `map info`: how a scenario would use the raster (native or resampled) and the
/// representation error of the resampled local grid at the file's nodes.
ordered_json grid_json(const terrain::Raster& raster) {
  ordered_json o;
  const std::string why = terrain::native_grid_refusal(raster);
  o["native"] = why.empty();
  if (why.empty()) {
    const terrain::LocalFrame frame(terrain::raster_centre(raster));
    terrain::NativeMapReport native;
    (void)terrain::make_native_map(raster, frame, terrain::Interpolation::kBilinear, {}, 0.0, &native);
    o["transform_degree"] = native.transform_degree;
    o["transform_max_error_m"] = rounded(native.transform_max_error_m, 3);
  } else {
    o["resampled_because"] = why;
  }
  const terrain::ResamplingError e = terrain::resampling_error(raster);
  o["resampling_error_m"] = {{"max", rounded(e.max_abs_m, 4)}, {"rms", rounded(e.rms_m, 4)}, {"nodes_checked", e.points}};
  return o;
}

/// `map info` of tiles in several CRSs or resolutions: one entry a layer, finest first, and their overlap.
ordered_json layers_json(const MapArgs& args, const std::vector<terrain::Raster>& layers,
                         terrain::LayerReport& layers_report) {
  (void)terrain::layers_to_grid(layers, {}, {}, &layers_report);
  ordered_json o;
  o["files"] = args.files;
  o["layers"] = ordered_json::array();
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const auto& l = layers_report.layers[k];
    const terrain::RasterInfo info = terrain::describe_raster(layers[k]);
    o["layers"].push_back({{"source", l.source},
                           {"crs", l.crs_name},
                           {"tiles", l.tiles},
                           {"cell_m", rounded(l.cell_m, 6)},
                           {"size", {{"cols", info.width}, {"rows", info.height}}},
                           {"nodata_count", info.nodata_count},
                           {"grid_nodes_used", l.nodes_used},
                           {"mosaic_overlap_cells", l.mosaic.overlap_cells}});
  }
  o["layer_overlap"] = {{"nodes", layers_report.overlap_nodes},
                        {"max_abs_difference_m", rounded(layers_report.max_abs_difference_m, 6)},
                        {"mean_difference_m", rounded(layers_report.mean_difference_m, 6)}};
  o["grid"] = {{"native", false}, {"resampled_because", "several layers"}};
  return o;
}

void run_info(const MapArgs& args) {
  check_files_exist(args.files);
  terrain::LayerReport layers_report;
  const std::vector<terrain::Raster> layers = terrain::read_raster_layers(args.files, {}, {}, &layers_report);
  if (layers.size() > 1) {
    print(layers_json(args, layers, layers_report));
    return;
  }
  const terrain::Raster& raster = layers.front();
  const terrain::MosaicReport& report = layers_report.layers.front().mosaic;
  const terrain::RasterInfo info = terrain::describe_raster(raster);
  ordered_json o;
  o["files"] = args.files;
  o["driver"] = raster.driver;
  o["size"] = {{"cols", info.width}, {"rows", info.height}};
  o["spacing_m"] = {{"x", rounded(info.spacing_x_m, 6)}, {"y", rounded(info.spacing_y_m, 6)}};
  o["crs"] = {{"name", raster.crs.name}, {"id", raster.crs.authority}};
  o["bounds_deg"] = {{"lat_min", rounded(info.lat_min_deg)},
                     {"lat_max", rounded(info.lat_max_deg)},
                     {"lon_min", rounded(info.lon_min_deg)},
                     {"lon_max", rounded(info.lon_max_deg)}};
  o["depth_m"] = {{"min", rounded(info.depth_min_m, 7)}, {"max", rounded(info.depth_max_m, 7)}};
  o["nodata_count"] = info.nodata_count;
  o["valid_count"] = info.valid_count;
  o["row0"] = info.north_up ? "north" : "south";
  o["z_convention"] = terrain::to_string(raster.z_convention);
  o["z_convention_reason"] = raster.z_convention_reason;
  o["has_uncertainty"] = !raster.std_m.empty();
  o["mosaic"] = {{"tiles", args.files.size()},
                 {"overlap_cells", report.overlap_cells},
                 {"compared_cells", report.compared_cells},
                 {"max_abs_difference_m", rounded(report.max_abs_difference_m, 6)}};
  o["grid"] = grid_json(raster);
  print(o);
}

void run_query(const MapArgs& args) {
  if (!(args.lat_deg >= -90.0 && args.lat_deg <= 90.0)) {
    throw std::invalid_argument("--lat must be in [-90, 90] degrees, got " + shortest(args.lat_deg));
  }
  if (!(args.lon_deg >= -180.0 && args.lon_deg <= 360.0)) {
    throw std::invalid_argument("--lon must be in [-180, 360] degrees, got " + shortest(args.lon_deg));
  }
  const terrain::Interpolation interpolation = terrain::parse_interpolation(args.interp);
  check_files_exist(args.files);
  const std::vector<terrain::Raster> layers = terrain::read_raster_layers(args.files);
  const terrain::Raster& raster = layers.front();
  const terrain::GeoPoint p{terrain::deg_to_rad(args.lat_deg), terrain::deg_to_rad(args.lon_deg)};
  std::ostringstream where;
  where.precision(10);
  where << "(lat " << args.lat_deg << ", lon " << args.lon_deg << ")";
  terrain::MapErrorModel model;
  model.node_correlation = args.node_correlation;

  // The map a scenario would build from these files: a projected survey in its own grid; otherwise
  // the local N/E grid at the native ground spacing, origin at the raster centre, but only its nodes
  // near the query point.
  const terrain::GeoPoint origin = terrain::raster_centre(raster);
  const terrain::LocalFrame frame(origin);
  const terrain::NorthEast p_ne = frame.to_local(p);
  std::unique_ptr<terrain::Map> map;
  bool native = false;
  if (layers.size() == 1 && terrain::native_grid_refusal(raster).empty()) {
    map = terrain::make_native_map(raster, frame, interpolation, model, args.node_std_m);
    native = true;
  } else {
    const terrain::RasterInfo info = terrain::describe_raster(raster);
    const double reach_m = 4.0 * std::max(info.spacing_x_m, info.spacing_y_m);
    terrain::GridFromRasterOptions grid_options;
    grid_options.origin = origin;
    grid_options.node_std_m = args.node_std_m;
    grid_options.window = terrain::NorthEastBounds{p_ne.north_m - reach_m, p_ne.north_m + reach_m,
                                                   p_ne.east_m - reach_m, p_ne.east_m + reach_m};
    if (layers.size() == 1) {
      const terrain::NorthEastBounds footprint = terrain::raster_footprint(raster, frame);
      if (!(p_ne.north_m >= footprint.north_min_m && p_ne.north_m <= footprint.north_max_m &&
            p_ne.east_m >= footprint.east_min_m && p_ne.east_m <= footprint.east_max_m)) {
        throw terrain::TerrainError(where.str() + " is outside the DTM coverage of " + raster.source);
      }
      map = terrain::make_map(std::make_shared<const terrain::Grid>(terrain::raster_to_grid(raster, grid_options)),
                              interpolation, model);
    } else {
      try {
        map = terrain::make_map(
            std::make_shared<const terrain::Grid>(terrain::layers_to_grid(layers, grid_options)), interpolation, model);
      } catch (const terrain::TerrainError& e) {
        if (std::string(e.what()).find("grid nodes") == std::string::npos) throw;
        throw terrain::TerrainError(where.str() + " is outside the DTM coverage of the layers");
      }
    }
  }
  const terrain::MapSample s = map->query(p_ne);
  if (s.status == terrain::MapStatus::kOutside) {
    throw terrain::TerrainError(where.str() + " is outside the DTM coverage of " + raster.source);
  }
  if (s.status == terrain::MapStatus::kNoData) {
    throw terrain::TerrainError(where.str() + " is in a nodata hole of " + raster.source);
  }
  ordered_json o;
  o["lat_deg"] = rounded(args.lat_deg, 12);
  o["lon_deg"] = rounded(args.lon_deg, 12);
  o["interp"] = terrain::to_string(interpolation);
  o["depth_m"] = rounded(s.depth_m);
  o["std_m"] = rounded(s.std_m);
  o["ddepth_dnorth"] = rounded(s.ddepth_dnorth);
  o["ddepth_deast"] = rounded(s.ddepth_deast);
  o["grid"] = native ? "native" : "resampled";
  print(o);
}

/// Runs a subcommand body; any failure becomes one line on stderr and exit code 1.
template <class Body>
void guarded(const char* what, int& exit_code, Body body) {
  try {
    body();
    exit_code = 0;
  } catch (const std::exception& e) {
    std::string msg = e.what();
    for (char& ch : msg) {
      if (ch == '\n' || ch == '\r') ch = ' ';
    }
    std::cerr << "terrlab map " << what << ": error: " << msg << "\n";
    exit_code = 1;
  }
}

}  // namespace

void add_map_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* map = app.add_subcommand("map", "Inspect and query DTM rasters (any GDAL raster, any CRS)");
  map->require_subcommand(1);

  CLI::App* info = map->add_subcommand("info", "Print size, spacing, CRS, bounds, depth range and nodata count as JSON");
  info->add_option("files", args->files, "Raster file(s); several are mosaicked")->required();
  info->callback([args, &exit_code] { guarded("info", exit_code, [&] { run_info(*args); }); });

  CLI::App* query = map->add_subcommand("query", "Print depth, std and gradient at a position as JSON");
  query->add_option("files", args->files, "Raster file(s); several are mosaicked")->required();
  query->add_option("--lat", args->lat_deg, "Latitude, degrees (WGS84)")->required();
  query->add_option("--lon", args->lon_deg, "Longitude, degrees (WGS84)")->required();
  query->add_option("--interp", args->interp, "Interpolation")
      ->check(CLI::IsMember({"nearest", "bilinear", "bicubic"}))
      ->capture_default_str();
  query->add_option("--node-std-m", args->node_std_m, "Node std when the file has no uncertainty band, metres")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  query->add_option("--node-correlation", args->node_correlation, "Correlation of neighbouring node errors, [0, 1]")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  query->callback([args, &exit_code] { guarded("query", exit_code, [&] { run_query(*args); }); });
}

}  // namespace terrlab::runner
