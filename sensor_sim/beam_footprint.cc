#include "sensor_sim/beam_footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/core/rotations.h"

namespace terrlab::sensor {

Eigen::Vector3d footprint_N(OutputGeometry geometry, const std::array<double, 3>& t, const VehiclePose& pose,
                            const Eigen::Vector3d& p_B_S_m) {
  const Eigen::Vector3d o_N = pose.p_N_B_m + pose.R_N_B * p_B_S_m;
  if (geometry == OutputGeometry::kRangeB) return o_N + pose.R_N_B * (t[0] * unit_vector({t[1], t[2]}));
  return o_N + R_N_BM(euler_from_R_N_B(pose.R_N_B).heading) * Eigen::Vector3d(t[0], t[1], t[2]);
}

ResidualStats residual_stats(std::vector<double> v) {
  ResidualStats s;
  s.count = v.size();
  if (v.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean_m = s.std_m = s.p05_m = s.p50_m = s.p95_m = nan;
    return s;
  }
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean_m = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean_m) * (x - s.mean_m);
  s.std_m = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  std::sort(v.begin(), v.end());
  auto pct = [&v](double q) {
    const double pos = q * static_cast<double>(v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(pos));
    const std::size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
  };
  s.p05_m = pct(0.05);
  s.p50_m = pct(0.50);
  s.p95_m = pct(0.95);
  return s;
}

}  // namespace terrlab::sensor
