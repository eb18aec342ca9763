#pragma once

/// Cross-track statistics of a track against a planned polyline (the survey pattern): for each
/// sample the horizontal distance to the nearest point of the polyline.

#include <cstddef>
#include <cstdint>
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

/// Running statistics in constant memory: mean, rms and max exact; p95 from a histogram with log-spaced bins
/// (0.1 % wide from 0.1 mm to 100 km), reported as the upper edge of its bin (at most 0.1 % high, never above
/// max). Keeping every distance for an exact percentile grew the vehicle_sim process by 8 bytes a
/// dynamics step, 5.8 MB an hour (found by the soak test, tests/integration/soak_test.cc).
class CrossTrackStats {
 public:
  explicit CrossTrackStats(std::vector<Waypoint> path);
  void add(double north_m, double east_m);
  CrossTrackSummary summary() const;
  const std::vector<Waypoint>& path() const { return path_; }

 private:
  std::vector<Waypoint> path_;
  std::vector<std::uint64_t> bins_;  ///< fixed size, allocated once
  std::size_t samples_ = 0;
  double sum_m_ = 0, sum2_m2_ = 0, max_m_ = 0;
};

}  // namespace terrlab::vehicle
