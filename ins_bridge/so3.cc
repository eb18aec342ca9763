#include "ins_bridge/so3.h"

#include <cmath>

namespace terrlab::ins {

Eigen::Quaterniond quat_exp(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-8) {
    Eigen::Quaterniond q(1.0 - angle * angle / 8.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z());
    q.normalize();
    return q;
  }
  const double s = std::sin(0.5 * angle) / angle;
  return Eigen::Quaterniond(std::cos(0.5 * angle), s * phi.x(), s * phi.y(), s * phi.z());
}

Eigen::Vector3d quat_log(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in;
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double n = v.norm();
  if (n < 1e-12) return 2.0 / q.w() * v;
  return 2.0 * std::atan2(n, q.w()) / n * v;
}

}  // namespace terrlab::ins
