#pragma once

#include <deque>
#include <optional>

#include "common/core/sim_time.h"
#include "common/core/truth_sample.h"

namespace terrlab::sensor {

/// The truth trajectory a sensor node has received so far. Samples arrive in stamp order (the lockstep
/// inputs are sorted); a sample not later than the newest is ignored. Holds a bounded history.
class TruthTrack {
 public:
  void add(const TruthSample& sample);
  /// The pose at t (truth_pose_at: position linear, attitude by slerp), if t lies within the samples held
  /// (a sample exactly at t is returned as it is).
  std::optional<TruthPose> at(SimTime t) const;
  /// Stamp of the newest sample, or nothing before the first.
  std::optional<SimTime> latest() const;
  /// Forgets the samples no longer needed to interpolate at times >= t.
  void forget_before(SimTime t);
  std::size_t size() const { return samples_.size(); }

 private:
  std::deque<TruthSample> samples_;
};

}  // namespace terrlab::sensor
