#include "common/terrain/sounding_grid.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <cpl_error.h>
#include <gdal_alg.h>

#include "common/terrain/terrain_error.h"

namespace terrlab::terrain {

Grid grid_soundings(std::span<const Sounding> soundings, const LocalFrame& frame, const SoundingGridSpec& spec) {
  if (soundings.empty()) {
    throw std::invalid_argument("grid_soundings: no soundings");
  }
  if (!(spec.spacing_m > 0.0) || !std::isfinite(spec.spacing_m)) {
    throw std::invalid_argument("grid_soundings: spacing_m must be positive, got " + std::to_string(spec.spacing_m));
  }
  if (spec.search_radius_m < 0.0 || spec.min_soundings < 1 || spec.idw_power < 0.0) {
    throw std::invalid_argument("grid_soundings: need search_radius_m >= 0, min_soundings >= 1, idw_power >= 0");
  }
  const double radius = spec.search_radius_m > 0.0 ? spec.search_radius_m : 1.5 * spec.spacing_m;
  std::vector<NorthEast> ne(soundings.size());
  NorthEastBounds b{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < soundings.size(); ++i) {
    if (!std::isfinite(soundings[i].depth_m)) {
      throw std::invalid_argument("grid_soundings: sounding " + std::to_string(i) + " has a non-finite depth");
    }
    ne[i] = frame.to_local(soundings[i].position);
    b.north_min_m = std::min(b.north_min_m, ne[i].north_m);
    b.north_max_m = std::max(b.north_max_m, ne[i].north_m);
    b.east_min_m = std::min(b.east_min_m, ne[i].east_m);
    b.east_max_m = std::max(b.east_max_m, ne[i].east_m);
  }
  if (spec.bounds) {
    b = *spec.bounds;
  }
  // Soundings scattered over an ocean (or one wild line) must not ask for an absurd grid: refuse it by name
  // (found by tests/fuzz/dtm_fuzzer: a lone sounding 119 degrees of latitude away asked for 10^11 nodes).
  const double rows_d = std::floor((b.north_max_m - b.north_min_m) / spec.spacing_m + 1e-9) + 1.0;
  const double cols_d = std::floor((b.east_max_m - b.east_min_m) / spec.spacing_m + 1e-9) + 1.0;
  if (!(rows_d * cols_d <= kMaxSoundingGridNodes)) {
    std::ostringstream what;
    what << "grid_soundings: the grid spans " << (b.north_max_m - b.north_min_m) << " m north x "
         << (b.east_max_m - b.east_min_m) << " m east, " << rows_d << " x " << cols_d << " nodes at " << spec.spacing_m
         << " m, more than " << kMaxSoundingGridNodes << " nodes; use a larger spacing_m, bounds, or check the soundings";
    throw std::invalid_argument(what.str());
  }
  GridGeometry g;
  g.north0_m = b.north_min_m;
  g.east0_m = b.east_min_m;
  g.dnorth_m = g.deast_m = spec.spacing_m;
  g.rows = std::max(2, static_cast<int>(rows_d));
  g.cols = std::max(2, static_cast<int>(cols_d));
  Grid grid(frame, g);

  // GDAL's inverse distance to a power with a search radius: x east, y north, one value per pixel centre,
  // so the extent reaches half a cell past the nodes; row 0 is ymin, the south edge, as in Grid.
  std::vector<double> east(ne.size()), north(ne.size()), depth(ne.size());
  for (std::size_t i = 0; i < ne.size(); ++i) {
    east[i] = ne[i].east_m;
    north[i] = ne[i].north_m;
    depth[i] = soundings[i].depth_m;
  }
  GDALGridInverseDistanceToAPowerNearestNeighborOptions idw{};
  idw.nSizeOfStructure = sizeof(idw);
  idw.dfPower = spec.idw_power;
  idw.dfRadius = radius;
  idw.dfSmoothing = 0.0;
  idw.nMaxPoints = static_cast<GUInt32>(ne.size());  // every sounding within the radius
  idw.nMinPoints = static_cast<GUInt32>(spec.min_soundings);
  idw.dfNoDataValue = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> nodes(g.node_count());
  const CPLErr err = GDALGridCreate(
      GGA_InverseDistanceToAPowerNearestNeighbor, &idw, static_cast<GUInt32>(ne.size()), east.data(), north.data(),
      depth.data(), g.east0_m - 0.5 * g.deast_m, g.east0_m + (g.cols - 0.5) * g.deast_m, g.north0_m - 0.5 * g.dnorth_m,
      g.north0_m + (g.rows - 0.5) * g.dnorth_m, static_cast<GUInt32>(g.cols), static_cast<GUInt32>(g.rows),
      GDT_Float64, nodes.data(), nullptr, nullptr);
  if (err != CE_None) {
    throw TerrainError(std::string("grid_soundings: GDALGridCreate failed: ") + CPLGetLastErrorMsg());
  }
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const double d = nodes[static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(c)];
      if (std::isfinite(d)) grid.set_depth_m(r, c, static_cast<float>(d));
    }
  }
  grid.set_uniform_node_std_m(static_cast<float>(spec.node_std_m));
  grid.set_source("gridded from " + std::to_string(soundings.size()) + " soundings");
  return grid;
}

std::vector<Sounding> read_xyz_soundings(const std::string& path, ZConvention z) {
  if (z == ZConvention::kAuto) {
    throw TerrainError(path + ": an XYZ text file does not say whether z is depth or elevation; choose one");
  }
  std::ifstream in(path);
  if (!in) {
    throw TerrainError(path + ": cannot open");
  }
  std::vector<Sounding> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double lon = 0.0;
    double lat = 0.0;
    double value = 0.0;
    if (!(fields >> lon)) {
      continue;  // blank or comment line
    }
    std::string rest;
    if (!(fields >> lat >> value) || (fields >> rest) || !(lat >= -90.0 && lat <= 90.0) ||
        !(lon >= -180.0 && lon <= 360.0) || !std::isfinite(value)) {
      throw TerrainError(path + ":" + std::to_string(line_no) + ": expected 'lon lat z' in degrees and metres");
    }
    out.push_back({{deg_to_rad(lat), deg_to_rad(lon)}, z == ZConvention::kElevation ? -value : value});
  }
  if (out.empty()) {
    throw TerrainError(path + ": no soundings");
  }
  return out;
}

}  // namespace terrlab::terrain
