#include "vehicle_sim/land_crossing.h"

#include <algorithm>
#include <cmath>

#include "common/core/rotations.h"

namespace terrlab::vehicle {

std::vector<Waypoint> guidance_path(const GuidanceConfig& gc, const Waypoint& centre) {
  std::vector<Waypoint> path;
  if (gc.lawnmower) {
    LawnmowerPattern l = *gc.lawnmower;
    l.first_corner = {centre.north_m + l.first_corner.north_m, centre.east_m + l.first_corner.east_m};
    path = lawnmower_waypoints(l);
  } else {
    for (const auto& w : gc.waypoints) path.push_back({centre.north_m + w.north_m, centre.east_m + w.east_m});
  }
  return path;
}

std::vector<Waypoint> planned_track(const VehicleConfig& config, const terrain::Grid& truth) {
  const terrain::GridGeometry& g = truth.geometry();
  const Waypoint centre{0.5 * (g.north0_m + g.north_max_m()), 0.5 * (g.east0_m + g.east_max_m())};
  const StartConfig& st = config.start;
  Waypoint start{centre.north_m + st.north_m.value_or(0.0), centre.east_m + st.east_m.value_or(0.0)};
  if (st.lat_deg && st.lon_deg) {
    const terrain::NorthEast ne = truth.frame().to_local({deg_to_rad(*st.lat_deg), deg_to_rad(*st.lon_deg)});
    start = {ne.north_m, ne.east_m};
  }
  std::vector<Waypoint> track{start};
  const std::vector<Waypoint> path = guidance_path(config.guidance, centre);
  track.insert(track.end(), path.begin(), path.end());
  return track;
}

std::vector<LandCrossing> find_land_crossings(const std::vector<Waypoint>& path, const terrain::Grid& truth) {
  std::vector<LandCrossing> out;
  const terrain::GridGeometry& g = truth.geometry();
  const double step_m = 0.5 * std::min(g.dnorth_m, g.deast_m);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Waypoint& a = path[i];
    const Waypoint& b = path[i + 1];
    const double length_m = std::hypot(b.north_m - a.north_m, b.east_m - a.east_m);
    const int samples = std::max(1, static_cast<int>(std::ceil(length_m / step_m)));
    for (int k = 0; k <= samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      const Waypoint p{a.north_m + s * (b.north_m - a.north_m), a.east_m + s * (b.east_m - a.east_m)};
      const long row = std::lround((p.north_m - g.north0_m) / g.dnorth_m);
      const long col = std::lround((p.east_m - g.east0_m) / g.deast_m);
      if (row < 0 || col < 0 || row >= g.rows || col >= g.cols) continue;
      const float d = truth.depth_m(static_cast<int>(row), static_cast<int>(col));
      if (d < 0.0F) {
        out.push_back({i, p, static_cast<double>(d)});
        break;
      }
    }
  }
  return out;
}

}  // namespace terrlab::vehicle
