#include "sensor_sim/truth_track.h"

namespace terrlab::sensor {

void TruthTrack::add(const TruthSample& sample) {
  if (!samples_.empty() && sample.stamp <= samples_.back().stamp) return;
  samples_.push_back(sample);
}

std::optional<SimTime> TruthTrack::latest() const {
  if (samples_.empty()) return std::nullopt;
  return samples_.back().stamp;
}

std::optional<TruthPose> TruthTrack::at(SimTime t) const { return truth_pose_at(samples_, t); }

void TruthTrack::forget_before(SimTime t) {
  while (samples_.size() >= 2 && samples_[1].stamp <= t) samples_.pop_front();
}

}  // namespace terrlab::sensor
