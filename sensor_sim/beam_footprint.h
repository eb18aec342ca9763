#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensor_sim/sensor_config.h"
#include "sensor_sim/sensor_simulator.h"

namespace terrlab::sensor {

/// The footprint of a measured beam in the terrain's N/E/D frame (TerrLab paper eq. (1)):
///   range_b:   p_N_B + R_N_B (p_B_S + r b_B(alpha, beta))   (R_B_S already applied: the angles are in B)
///   vector_bm: p_N_B + R_N_B p_B_S + R_N_BM(heading) [along, across, depth]
Eigen::Vector3d footprint_N(OutputGeometry geometry, const std::array<double, 3>& triple, const VehiclePose& pose,
                            const Eigen::Vector3d& p_B_S_m);

/// Summary statistics of a set of residuals (metres): percentiles by linear interpolation between order
/// statistics; all NaN when empty.
struct ResidualStats {
  std::size_t count = 0;
  double mean_m = 0.0;
  double std_m = 0.0;  ///< sample std (n - 1)
  double p05_m = 0.0;
  double p50_m = 0.0;
  double p95_m = 0.0;
};
ResidualStats residual_stats(std::vector<double> residuals_m);

}  // namespace terrlab::sensor
