#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "common/terrain/local_frame.h"
#include "common/terrain/raster_to_grid.h"

namespace terrlab::terrain {

/// Why a query has (no) answer.
enum class MapStatus : std::uint8_t {
  kOk = 0,
  kOutside = 1,  ///< outside the map's coverage
  kNoData = 2,   ///< inside the coverage, but the interpolation touches a node without data (a hole)
};
const char* to_string(MapStatus status);

/// Which results a query must compute; others are left out (batched) or NaN (single).
enum class MapFields : unsigned {
  kDepth = 1U,
  kStd = 2U,
  kGradient = 4U,
  kAll = 7U,
};
constexpr MapFields operator|(MapFields a, MapFields b) {
  return static_cast<MapFields>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
constexpr bool has(MapFields set, MapFields f) { return (static_cast<unsigned>(set) & static_cast<unsigned>(f)) != 0U; }

/// One answer of the Map. Depth positive down in metres; the gradient is d(depth)/d(north) and
/// d(depth)/d(east) (metres per metre). All values are NaN unless status == kOk.
struct MapSample {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  MapStatus status = MapStatus::kOutside;
  double depth_m = kNaN;
  double std_m = kNaN;
  double ddepth_dnorth = kNaN;
  double ddepth_deast = kNaN;
  bool ok() const { return status == MapStatus::kOk; }
};

/// Batched answers, one array per field (structure of arrays, for the filters' hot loops).
/// After a batched query every requested array has one entry per point; arrays of fields not
/// requested are empty. Entries with status != kOk are NaN.
struct MapSamples {
  std::vector<MapStatus> status;
  std::vector<double> depth_m;
  std::vector<double> std_m;
  std::vector<double> ddepth_dnorth;
  std::vector<double> ddepth_deast;

  std::size_t size() const { return status.size(); }
  /// Size the arrays for n points and the given fields (keeps capacity between calls).
  void resize(std::size_t n, MapFields fields);
  /// Point i as a MapSample (missing fields NaN).
  MapSample sample(std::size_t i) const;
};

/// A regular lattice of query offsets around a centre, as a point mass filter asks: point (a, b),
/// a < n_north, b < n_east, is at centre + (north0_m + a * dnorth_m, east0_m + b * deast_m) in the
/// map's frame; its result index is a * n_east + b.
struct OffsetGrid {
  double north0_m = 0.0;
  double east0_m = 0.0;
  double dnorth_m = 1.0;
  double deast_m = 1.0;
  int n_north = 0;
  int n_east = 0;
  std::size_t size() const { return static_cast<std::size_t>(n_north) * static_cast<std::size_t>(n_east); }
};

/// The DTM error model of the TerrLab paper, eq. (5)-(6): node errors Δh with the node std of the
/// grid and correlation between nodes `node_correlation`^|Δrow| * `node_correlation`^|Δcol|
/// (0 = independent nodes, 1 = one common error), entering the interpolated depth through the
/// interpolation weights; plus an optional interpolation (representation) error added in quadrature.
/// The map's std_m is the std of w_I only; the vehicle depth and sensor terms of eq. (5) are the
/// caller's.
struct MapErrorModel {
  double node_correlation = 0.0;     ///< in [0, 1]
  double interpolation_std_m = 0.0;  ///< >= 0
};

/// The Map plug-in: what the navigation filters know about the terrain (the DTM).
///
/// Positions are WGS84 latitude/longitude or N/E metres in the map's frame() (the batched calls take
/// the latter, so the geodetic conversion is done once by the caller, not per point). Every query
/// is const and thread-safe. Outside coverage() the answer is kOutside; where interpolation needs
/// a node without data it is kNoData; a depth is never invented.
class Map {
 public:
  Map() = default;
  virtual ~Map() = default;
  Map(const Map&) = delete;
  Map& operator=(const Map&) = delete;

  /// "nearest", "bilinear" or "bicubic".
  virtual std::string_view name() const = 0;
  /// The local frame of N/E positions.
  virtual const LocalFrame& frame() const = 0;
  /// Where queries can answer (node extent of the grid), in frame().
  virtual NorthEastBounds coverage() const = 0;

  /// One query at a position in frame().
  virtual MapSample query(const NorthEast& p_ne, MapFields fields = MapFields::kAll) const = 0;
  /// Many scattered positions in frame(); out[i] is query(points[i]).
  virtual void query_batch(std::span<const NorthEast> points, MapFields fields, MapSamples& out) const = 0;
  /// A lattice of offsets around `centre` (OffsetGrid); the same answers as query_batch on the
  /// lattice points, faster: row and column work is hoisted.
  virtual void query_offsets(const NorthEast& centre, const OffsetGrid& offsets, MapFields fields,
                             MapSamples& out) const = 0;

  /// One query at a geodetic position.
  MapSample query(const GeoPoint& p, MapFields fields = MapFields::kAll) const {
    return query(frame().to_local(p), fields);
  }
};

}  // namespace terrlab::terrain
