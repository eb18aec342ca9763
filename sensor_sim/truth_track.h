#pragma once

#include <deque>
#include <optional>

#include <Eigen/Geometry>

#include "common/core/sim_time.h"
#include "common/core/truth_sample.h"

namespace terrlab::sensor {

/// The true state at a time between two samples: position linear in (lat, lon, depth), attitude by
/// quaternion slerp of R_N_B (so headings across +-pi and any attitude interpolate correctly).
struct TruthState {
  SimTime stamp{0};
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double depth_m = 0.0;
  Eigen::Quaterniond q_N_B = Eigen::Quaterniond::Identity();
};

/// The truth trajectory a sensor node has received so far. Samples arrive in stamp order (the lockstep
/// inputs are sorted); a sample not later than the newest is ignored. Holds a bounded history.
class TruthTrack {
 public:
  void add(const TruthSample& sample);
  /// The state at t, if t lies within the samples held (a sample exactly at t is returned as is).
  std::optional<TruthState> at(SimTime t) const;
  /// Stamp of the newest sample, or nothing before the first.
  std::optional<SimTime> latest() const;
  /// Forgets the samples no longer needed to interpolate at times >= t.
  void forget_before(SimTime t);
  std::size_t size() const { return samples_.size(); }

 private:
  std::deque<TruthSample> samples_;
};

}  // namespace terrlab::sensor
