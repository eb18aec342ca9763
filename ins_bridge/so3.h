#pragma once

/// Rotation-vector exponential and logarithm on unit quaternions (Groves 2013, §2.2 and App. E),
/// used by the strapdown attitude update and the error-state injection.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace terrlab::ins {

/// The rotation by rotation vector `phi` [rad] (axis · angle) as a unit quaternion.
Eigen::Quaterniond quat_exp(const Eigen::Vector3d& phi);
/// The rotation vector of unit quaternion `q` (angle in [0, π]).
Eigen::Vector3d quat_log(const Eigen::Quaterniond& q);

}  // namespace terrlab::ins
