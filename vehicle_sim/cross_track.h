#pragma once

/// Cross-track statistics of a track against a planned polyline (the survey pattern): for each
/// sample the horizontal distance to the nearest point of the polyline.

#include <cstddef>
#include <vector>

#include "vehicle_sim/lawnmower.h"

namespace terrlab::vehicle {

struct CrossTrackSummary {
  std::size_t samples = 0;
  double rms_m = 0;
  double mean_m = 0;
  double p95_m = 0;
  double max_m = 0;
};

/// Distance from (north_m, east_m) to the polyline through `path` (at least one point).
double distance_to_path_m(const std::vector<Waypoint>& path, double north_m, double east_m);

class CrossTrackStats {
 public:
  explicit CrossTrackStats(std::vector<Waypoint> path);
  void add(double north_m, double east_m);
  CrossTrackSummary summary() const;
  const std::vector<Waypoint>& path() const { return path_; }

 private:
  std::vector<Waypoint> path_;
  std::vector<double> distances_m_;
};

}  // namespace terrlab::vehicle
