#include "common/core/truth_sample.h"

namespace terrlab {

TruthPose pose_between(const TruthSample& a, const TruthSample& b, double u, SimTime t) {
  TruthPose p;
  p.stamp = t;
  set_position_between(p, a, b, u);
  p.q_N_B = slerp_attitude(a.attitude, b.attitude, u);
  return p;
}

}  // namespace terrlab
