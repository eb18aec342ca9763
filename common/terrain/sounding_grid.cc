#include "common/terrain/sounding_grid.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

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

  // Bucket the soundings by node cell so each node looks only at nearby buckets.
  const int reach = static_cast<int>(std::ceil(radius / spec.spacing_m));
  std::vector<std::vector<std::uint32_t>> buckets(g.node_count());
  for (std::size_t i = 0; i < ne.size(); ++i) {
    const int r = static_cast<int>(std::lround((ne[i].north_m - g.north0_m) / g.dnorth_m));
    const int c = static_cast<int>(std::lround((ne[i].east_m - g.east0_m) / g.deast_m));
    if (r >= -reach && r < g.rows + reach && c >= -reach && c < g.cols + reach) {
      buckets[grid.index(std::clamp(r, 0, g.rows - 1), std::clamp(c, 0, g.cols - 1))].push_back(
          static_cast<std::uint32_t>(i));
    }
  }
  const double r2max = radius * radius;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const NorthEast p = grid.node_position(r, c);
      double wsum = 0.0;
      double dsum = 0.0;
      int count = 0;
      bool exact = false;
      double exact_depth = 0.0;
      for (int br = std::max(0, r - reach - 1); br <= std::min(g.rows - 1, r + reach + 1) && !exact; ++br) {
        for (int bc = std::max(0, c - reach - 1); bc <= std::min(g.cols - 1, c + reach + 1) && !exact; ++bc) {
          for (const std::uint32_t i : buckets[grid.index(br, bc)]) {
            const double d2 = (ne[i].north_m - p.north_m) * (ne[i].north_m - p.north_m) +
                              (ne[i].east_m - p.east_m) * (ne[i].east_m - p.east_m);
            if (d2 > r2max) continue;
            if (d2 < 1e-12) {
              exact = true;
              exact_depth = soundings[i].depth_m;
              break;
            }
            const double w = std::pow(d2, -0.5 * spec.idw_power);
            wsum += w;
            dsum += w * soundings[i].depth_m;
            ++count;
          }
        }
      }
      if (exact) {
        grid.set_depth_m(r, c, static_cast<float>(exact_depth));
      } else if (count >= spec.min_soundings && wsum > 0.0) {
        grid.set_depth_m(r, c, static_cast<float>(dsum / wsum));
      }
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
