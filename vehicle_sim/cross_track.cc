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

namespace {
constexpr double kLowestM = 1e-4;      // bin 0 holds [0, kLowestM)
constexpr double kHighestM = 1e5;      // the last bin holds [kHighestM, inf)
constexpr double kBinRatio = 1.001;    // each bin is 0.1 % wide
const double kLogRatio = std::log(kBinRatio);
const std::size_t kBins = 2 + static_cast<std::size_t>(std::ceil(std::log(kHighestM / kLowestM) / kLogRatio));

std::size_t bin_of(double d) {
  if (!(d >= kLowestM)) return 0;
  if (d >= kHighestM) return kBins - 1;
  return std::min(kBins - 2, 1 + static_cast<std::size_t>(std::log(d / kLowestM) / kLogRatio));
}

/// Upper edge of a bin.
double upper_edge(std::size_t bin) {
  return bin == 0 ? kLowestM : kLowestM * std::pow(kBinRatio, static_cast<double>(bin));
}
}  // namespace

CrossTrackStats::CrossTrackStats(std::vector<Waypoint> path) : path_(std::move(path)), bins_(kBins, 0) {
  if (path_.empty()) throw std::invalid_argument("CrossTrackStats: empty path");
}

void CrossTrackStats::add(double north_m, double east_m) {
  const double d = distance_to_path_m(path_, north_m, east_m);
  ++samples_;
  sum_m_ += d;
  sum2_m2_ += d * d;
  max_m_ = std::max(max_m_, d);
  ++bins_[bin_of(d)];
}

CrossTrackSummary CrossTrackStats::summary() const {
  CrossTrackSummary s;
  s.samples = samples_;
  if (s.samples == 0) return s;
  s.max_m = max_m_;
  s.mean_m = sum_m_ / static_cast<double>(s.samples);
  s.rms_m = std::sqrt(sum2_m2_ / static_cast<double>(s.samples));
  // The sample of rank ceil(0.95 n) (1-based), as the sorted definition had it.
  const std::size_t rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(s.samples))));
  std::size_t seen = 0;
  for (std::size_t b = 0; b < bins_.size(); ++b) {
    seen += bins_[b];
    if (seen >= rank) {
      s.p95_m = std::min(max_m_, upper_edge(b));
      break;
    }
  }
  return s;
}

}  // namespace terrlab::vehicle
