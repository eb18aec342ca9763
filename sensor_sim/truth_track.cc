#include "sensor_sim/truth_track.h"

#include <algorithm>

#include "common/core/rotations.h"

namespace terrlab::sensor {
namespace {

Eigen::Quaterniond attitude(const TruthSample& s) {
  return Eigen::Quaterniond(R_N_B_from_euler(s.attitude));
}

TruthState state_of(const TruthSample& s) { return {s.stamp, s.lat_rad, s.lon_rad, s.depth_m, attitude(s)}; }

}  // namespace

void TruthTrack::add(const TruthSample& sample) {
  if (!samples_.empty() && sample.stamp <= samples_.back().stamp) return;
  samples_.push_back(sample);
}

std::optional<SimTime> TruthTrack::latest() const {
  if (samples_.empty()) return std::nullopt;
  return samples_.back().stamp;
}

std::optional<TruthState> TruthTrack::at(SimTime t) const {
  if (samples_.empty() || t < samples_.front().stamp || t > samples_.back().stamp) return std::nullopt;
  const auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                                   [](const TruthSample& s, SimTime v) { return s.stamp < v; });
  if (it->stamp == t) return state_of(*it);
  const TruthSample& b = *it;
  const TruthSample& a = *(it - 1);
  const double u = static_cast<double>((t - a.stamp).count()) / static_cast<double>((b.stamp - a.stamp).count());
  TruthState s;
  s.stamp = t;
  s.lat_rad = a.lat_rad + u * (b.lat_rad - a.lat_rad);
  s.lon_rad = a.lon_rad + u * (wrap_pi(b.lon_rad - a.lon_rad));
  s.depth_m = a.depth_m + u * (b.depth_m - a.depth_m);
  s.q_N_B = attitude(a).slerp(u, attitude(b));
  return s;
}

void TruthTrack::forget_before(SimTime t) {
  while (samples_.size() >= 2 && samples_[1].stamp <= t) samples_.pop_front();
}

}  // namespace terrlab::sensor
