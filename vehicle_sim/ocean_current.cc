#include "vehicle_sim/ocean_current.h"

#include <stdexcept>
#include <string>

namespace terrlab::vehicle {

OceanCurrent::OceanCurrent(double north_mps, double east_mps) : profile_{{0.0, north_mps, east_mps}} {}

OceanCurrent::OceanCurrent(std::vector<CurrentNode> profile) : profile_(std::move(profile)) {
  for (std::size_t i = 1; i < profile_.size(); ++i) {
    if (!(profile_[i].depth_m > profile_[i - 1].depth_m)) {
      throw std::invalid_argument("current profile: depths must increase strictly (node " + std::to_string(i) + ")");
    }
  }
}

Eigen::Vector3d OceanCurrent::v_N_mps(double depth_m) const {
  if (profile_.empty()) return Eigen::Vector3d::Zero();
  if (depth_m <= profile_.front().depth_m) return {profile_.front().north_mps, profile_.front().east_mps, 0.0};
  if (depth_m >= profile_.back().depth_m) return {profile_.back().north_mps, profile_.back().east_mps, 0.0};
  std::size_t i = 1;
  while (profile_[i].depth_m < depth_m) ++i;
  const CurrentNode& a = profile_[i - 1];
  const CurrentNode& b = profile_[i];
  const double s = (depth_m - a.depth_m) / (b.depth_m - a.depth_m);
  return {a.north_mps + s * (b.north_mps - a.north_mps), a.east_mps + s * (b.east_mps - a.east_mps), 0.0};
}

Eigen::Vector3d OceanCurrent::dv_N_ddepth(double depth_m) const {
  if (profile_.size() < 2 || depth_m <= profile_.front().depth_m || depth_m >= profile_.back().depth_m) {
    return Eigen::Vector3d::Zero();
  }
  std::size_t i = 1;
  while (profile_[i].depth_m < depth_m) ++i;
  const CurrentNode& a = profile_[i - 1];
  const CurrentNode& b = profile_[i];
  const double dz = b.depth_m - a.depth_m;
  return {(b.north_mps - a.north_mps) / dz, (b.east_mps - a.east_mps) / dz, 0.0};
}

}  // namespace terrlab::vehicle
