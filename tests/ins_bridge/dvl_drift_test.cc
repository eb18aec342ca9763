/// DVL-aided drift of a tactical-grade INS over a 1-hour lawnmower, as percent of distance travelled
/// (issue 6 acceptance; the literature's figure for DVL-aided INS is about 0.1-0.3 %).
///
/// Setup: tactical IMU (1 deg/h gyro turn-on bias, 0.1 deg/h instability, 0.05 deg/√h ARW, 300 ppm
/// scale factors; 1 mg accelerometers) at 20 Hz (a coarse rate to keep the test fast; the error
/// budget is dominated by the gyro bias and the DVL, not the IMU rate), DVL 5 Hz with 1 cm/s noise and
/// a 0.1 % (1σ) scale factor, pressure depth 1 Hz, no heading reference, no GNSS, no TRN; initial
/// heading σ 0.1° (after an alignment), 1 m horizontal. Three seeds; the drift is the final horizontal
/// error over the distance run.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Cholesky>
#include <iostream>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "ins_bridge/aided_ins.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab::ins {
namespace {

TEST(DvlAidedDrift, TacticalImuOverOneHourLawnmower) {
  const double leg_s = 600.0;
  const auto truth = testing::make_trajectory([&](double t) { return testing::lawnmower(t, leg_s); },
                                              deg_to_rad(59.9), deg_to_rad(10.7), 80.0, 3600.0, 20.0, 1);
  double distance_m = 0;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    const auto d = geo::displacement({truth[k - 1].lat_rad, truth[k - 1].lon_rad}, {truth[k].lat_rad, truth[k].lon_rad});
    distance_m += std::hypot(d.north_m, d.east_m);
  }
  AidedInsOptions o;
  o.imu = imu_grade("tactical");
  o.imu_rate_hz = 20;
  o.dvl.noise_std_mps = 0.01;
  o.dvl.scale_factor = 0.001;
  o.gnss.enabled = false;
  o.initial.heading_std_rad = deg_to_rad(0.1);
  o.initial.horizontal_std_m = 1.0;
  double worst_pct = 0, sum_pct = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    AidedIns ins(o, seed);
    double max_err = 0;
    for (const auto& t : truth) {
      ins.add_truth(t);
      const auto d = geo::displacement({ins.state().lat_rad, ins.state().lon_rad}, {t.lat_rad, t.lon_rad});
      max_err = std::max(max_err, std::hypot(d.north_m, d.east_m));
    }
    const auto d = geo::displacement({ins.state().lat_rad, ins.state().lon_rad},
                                     {truth.back().lat_rad, truth.back().lon_rad});
    const double err = std::hypot(d.north_m, d.east_m);
    const double pct = 100.0 * err / distance_m;
    const double sigma = std::sqrt(ins.covariance().topLeftCorner<2, 2>().trace());
    std::cout << "seed " << seed << ": distance " << distance_m << " m, final horizontal error " << err
 << " m = " << pct << " % of distance (max over the run " << max_err << " m = "
              << 100.0 * max_err / distance_m << " %; filter 1-sigma at the end " << sigma
              << " m); DVL scale factor " << ins.sensors().dvl_scale_factor() * 100 << " %\n";
    worst_pct = std::max(worst_pct, pct);
    sum_pct += pct;
    EXPECT_LT(err, 4.0 * sigma + 5.0) << "error far outside the filter's own covariance";
  }
  std::cout << "DVL-aided drift, tactical IMU, 1 h lawnmower: mean " << sum_pct / 3 << " %, worst " << worst_pct
            << " % of distance\n";
  EXPECT_LT(worst_pct, 1.0);
}

TEST(DvlAidedDrift, HorizontalNeesOverOneHourIsConsistent) {
  // 30 runs of the same tactical, DVL-aided lawnmower at 10 Hz (every error source on: turn-on biases,
  // scale factors, DVL scale factor): the mean horizontal NEES (2 dof) every 10 minutes must lie in its
  // 95% interval [χ²(60)_0.025, χ²(60)_0.975] / 30 = [1.35, 2.78], allowing one miss.
  const auto truth = testing::make_trajectory([](double t) { return testing::lawnmower(t, 600.0); },
                                              deg_to_rad(59.9), deg_to_rad(10.7), 80.0, 3600.0, 10.0, 1);
  AidedInsOptions o;
  o.imu = imu_grade("tactical");
  o.imu_rate_hz = 10;
  o.gnss.enabled = false;
  o.initial.heading_std_rad = deg_to_rad(0.1);
  const int runs = 30;
  std::vector<double> sum(6, 0.0);
  for (int r = 0; r < runs; ++r) {
    AidedIns ins(o, 100 + static_cast<std::uint64_t>(r));
    std::size_t e = 0;
    for (const auto& t : truth) {
      ins.add_truth(t);
      if (t.stamp.count() > 0 && t.stamp.count() % 600'000'000'000 == 0) {
        const auto d = geo::displacement({ins.state().lat_rad, ins.state().lon_rad}, {t.lat_rad, t.lon_rad});
        const Eigen::Vector2d y(d.north_m, d.east_m);
        sum[e++] += y.dot(ins.covariance().topLeftCorner<2, 2>().ldlt().solve(y));
      }
    }
  }
  int inside = 0;
  std::cout << "1 h horizontal NEES (2 dof, " << runs << " runs, 95% interval [1.35, 2.78]):";
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double m = sum[i] / runs;
    std::cout << " " << (i + 1) * 10 << " min " << m;
    inside += (m >= 1.35 && m <= 2.78) ? 1 : 0;
  }
  std::cout << "\n";
  EXPECT_GE(inside, 5);
}

}  // namespace
}  // namespace terrlab::ins
