#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/terrain/grid.h"
#include "common/terrain/raster.h"
#include "common/terrain/raster_to_grid.h"

namespace terrlab::terrain {

/// One scattered depth sounding (WGS84, depth positive down).
struct Sounding {
  GeoPoint position;
  double depth_m = 0.0;
};

/// How to grid scattered soundings.
struct SoundingGridSpec {
  double spacing_m = 10.0;
  /// Soundings within this distance of a node enter it; default (0): 1.5 x spacing_m.
  double search_radius_m = 0.0;
  int min_soundings = 1;  ///< nodes with fewer stay no data
  double idw_power = 2.0;  ///< inverse-distance weight exponent
  double node_std_m = 0.0;  ///< stored as the grid's (uniform) node std
  /// Grid extent in the frame; default: the soundings' bounding box.
  std::optional<NorthEastBounds> bounds;
};

/// Largest grid grid_soundings makes (10^8 nodes: 10 km x 10 km at 1 m, 400 MB of depths).
inline constexpr double kMaxSoundingGridNodes = 1e8;

/// Grid scattered soundings onto a regular N/E grid in `frame` by GDAL's inverse distance to a power
/// over the soundings within the search radius (GDALGridCreate, GGA_InverseDistanceToAPowerNearestNeighbor;
/// a sounding on a node gives that node its depth).
/// Throws std::invalid_argument naming the bad field, when there are no soundings, or when the grid would
/// have more than kMaxSoundingGridNodes nodes; TerrainError with GDAL's message when gridding fails.
Grid grid_soundings(std::span<const Sounding> soundings, const LocalFrame& frame, const SoundingGridSpec& spec);

/// Read "lon lat z" lines (WGS84 degrees; separated by spaces, tabs or commas; '#' starts a comment)
/// with z converted by `z` (kAuto is not allowed here: a text file does not say).
/// Throws TerrainError naming the file and line of a malformed line.
std::vector<Sounding> read_xyz_soundings(const std::string& path, ZConvention z);

}  // namespace terrlab::terrain
