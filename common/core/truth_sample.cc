#include "common/core/truth_sample.h"

namespace terrlab {

TruthPose pose_between(const TruthSample& a, const TruthSample& b, double u, SimTime t) {
  TruthPose p;
  p.stamp = t;
  p.lat_rad = lerp(a.lat_rad, b.lat_rad, u);
  p.lon_rad = lerp_longitude(a.lon_rad, b.lon_rad, u);
  p.depth_m = lerp(a.depth_m, b.depth_m, u);
  p.q_N_B = slerp_attitude(a.attitude, b.attitude, u);
  return p;
}

}  // namespace terrlab
