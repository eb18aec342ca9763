#include "vehicle_sim/cross_track.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace terrlab::vehicle {

double distance_to_path_m(const std::vector<Waypoint>& path, double north_m, double east_m) {
  if (path.empty()) throw std::invalid_argument("distance_to_path_m: empty path");
  double best = std::hypot(north_m - path[0].north_m, east_m - path[0].east_m);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double an = path[i - 1].north_m, ae = path[i - 1].east_m;
    const double dn = path[i].north_m - an, de = path[i].east_m - ae;
    const double len2 = dn * dn + de * de;
    const double s = len2 > 0 ? std::clamp(((north_m - an) * dn + (east_m - ae) * de) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(north_m - (an + s * dn), east_m - (ae + s * de)));
  }
  return best;
}

CrossTrackStats::CrossTrackStats(std::vector<Waypoint> path) : path_(std::move(path)) {
  if (path_.empty()) throw std::invalid_argument("CrossTrackStats: empty path");
}

void CrossTrackStats::add(double north_m, double east_m) {
  distances_m_.push_back(distance_to_path_m(path_, north_m, east_m));
}

CrossTrackSummary CrossTrackStats::summary() const {
  CrossTrackSummary s;
  s.samples = distances_m_.size();
  if (s.samples == 0) return s;
  double sum = 0, sum2 = 0;
  for (const double d : distances_m_) {
    sum += d;
    sum2 += d * d;
    s.max_m = std::max(s.max_m, d);
  }
  s.mean_m = sum / static_cast<double>(s.samples);
  s.rms_m = std::sqrt(sum2 / static_cast<double>(s.samples));
  std::vector<double> sorted = distances_m_;
  const std::size_t k = std::min(s.samples - 1, static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(s.samples))) - 1);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  s.p95_m = sorted[k];
  return s;
}

}  // namespace terrlab::vehicle
