#pragma once

/// Ocean current over ground in N: constant, or a depth profile interpolated linearly (held
/// constant above the first and below the last node). It acts on the vehicle through the relative
/// velocity ν_r = ν - [R_N_Bᵀ v_c; 0] (Fossen 2011, ocean currents), irrotational and horizontal.

#include <vector>

#include <Eigen/Core>

namespace terrlab::vehicle {

struct CurrentNode {
  double depth_m = 0;
  double north_mps = 0;
  double east_mps = 0;
};

class OceanCurrent {
 public:
  OceanCurrent() = default;
  /// Constant current.
  OceanCurrent(double north_mps, double east_mps);
  /// Profile; nodes must have strictly increasing depth (std::invalid_argument otherwise).
  explicit OceanCurrent(std::vector<CurrentNode> profile);

  /// Current velocity in N at `depth_m` (z component 0).
  Eigen::Vector3d v_N_mps(double depth_m) const;
  /// d(v_c)/d(depth) [1/s] at `depth_m` (0 for a constant current).
  Eigen::Vector3d dv_N_ddepth(double depth_m) const;

 private:
  std::vector<CurrentNode> profile_;
};

}  // namespace terrlab::vehicle
