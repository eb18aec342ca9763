#pragma once
/// The contract's Vector3 (idl/common.idl) and Eigen's, both ways: every message with a 3-vector field
/// (velocities, rates, lever arms, mounting angles) maps it through these.
#include <Eigen/Core>

#include "terrlab_msgs/common.h"

namespace terrlab::node {

inline msg::Vector3 to_vector3(const Eigen::Vector3d& v) {
  msg::Vector3 m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}

inline Eigen::Vector3d from_vector3(const msg::Vector3& m) { return {m.x(), m.y(), m.z()}; }

}  // namespace terrlab::node
