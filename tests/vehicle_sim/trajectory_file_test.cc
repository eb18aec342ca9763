/// TerrLab's simulator 2: the true trajectory from a position file and an attitude file at different
/// rates, synchronised on import (Hermite position, slerp attitude), and its errors.
#include "vehicle_sim/trajectory_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/core/rotations.h"
#include "common/terrain/synthetic_seabed.h"

namespace terrlab::vehicle {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

std::shared_ptr<const terrain::Grid> flat_seabed() {
  terrain::SyntheticSeabedSpec spec;
  spec.size_north_m = 1000;
  spec.size_east_m = 1000;
  spec.spacing_m = 5;
  spec.base_depth_m = 100;
  spec.fractal.amplitude_m = 0;
  return std::make_shared<terrain::Grid>(terrain::make_synthetic_seabed(spec, {0.6422, -2.1262}, 1));
}

class TrajectoryFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("terrlab_traj_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  /// A circle of radius 60 m about the grid centre at 1.5 m/s counter-clockwise seen from above
  /// (north -> west), depth 50 + 2 sin(t/20); heading along the track; position at 1 Hz from t0, attitude
  /// at 7 Hz from t0 + 0.05 s, for `seconds`.
  TrajectoryFiles circle(double t0, double seconds) {
    const auto grid = flat_seabed();
    std::string pos = "# position\ntime_s,lat_deg,lon_deg,depth_m\n";
    for (int k = 0; k <= static_cast<int>(seconds); ++k) {
      const double t = k;
      const auto g = grid->frame().to_geodetic({r_ * std::cos(w_ * t), r_ * std::sin(-w_ * t)});
      char line[200];
      std::snprintf(line, sizeof line, "%.6f,%.12f,%.12f,%.6f\n", t0 + t, g.lat_rad / kDeg, g.lon_rad / kDeg,
                    50 + 2 * std::sin(t / 20));
      pos += line;
    }
    std::string att = "time_s,roll_deg,pitch_deg,heading_deg,extra\n";
    for (int k = 0; k <= static_cast<int>(seconds * 7); ++k) {
      const double t = 0.05 + k / 7.0;
      char line[200];
      std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.9f,0\n", t0 + t, 5.0, -2.0, heading_deg(t));
      att += line;
    }
    TrajectoryFiles f;
    f.position_csv = write("pos.csv", pos);
    f.attitude_csv = write("att.csv", att);
    f.where = "scenario.yaml:7";
    return f;
  }
  /// Tangent of the circle: north -> west is a heading decreasing from 270 deg, wrapped to [0, 360).
  double heading_deg(double t) const { return std::fmod(270.0 - w_ * t / kDeg + 720.0, 360.0); }

  fs::path dir_;
  const double r_ = 60, w_ = 1.5 / 60;
};

TEST_F(TrajectoryFile, SynchronisesPositionAndAttitudeOntoAnyTime) {
  const auto grid = flat_seabed();
  const TrueTrajectory traj(circle(43200.0, 120), grid);
  EXPECT_NEAR(traj.start_time_s(), 43200.05, 1e-9);  // where both files have begun
  EXPECT_NEAR(traj.end_s(), 120.0 - 0.05, 1e-9);
  double worst_pos = 0, worst_vel = 0, worst_heading = 0;
  for (int i = 0; i <= 11000; i += 7) {
    const SimTime t(int64_t{i} * 10'000'000);  // 100 Hz
    const auto s = traj.at(t);
    const double x = 0.05 + to_seconds(t);
    const Eigen::Vector3d p(r_ * std::cos(w_ * x), -r_ * std::sin(w_ * x), 50 + 2 * std::sin(x / 20));
    const Eigen::Vector3d v(-r_ * w_ * std::sin(w_ * x), -r_ * w_ * std::cos(w_ * x), 0.1 * std::cos(x / 20));
    const auto ne = grid->frame().to_local({s.lat_rad, s.lon_rad});
    worst_pos = std::max(worst_pos, (Eigen::Vector3d(ne.north_m, ne.east_m, s.depth_m) - p).norm());
    worst_vel = std::max(worst_vel, (s.v_N_mps - v).norm());
    worst_heading = std::max(worst_heading, std::abs(wrap_pi(s.attitude.heading - heading_deg(x) * kDeg)));
    EXPECT_NEAR(s.attitude.roll, 5 * kDeg, 1e-9);
    EXPECT_NEAR(s.attitude.pitch, -2 * kDeg, 1e-9);
    EXPECT_TRUE(s.altitude_valid);
    EXPECT_NEAR(s.altitude_m, 100 - s.depth_m, 1e-6);
  }
  // 1 Hz records of a 60 m circle (1.4 deg of arc a record): millimetres in position, mm/s in velocity.
  EXPECT_LT(worst_pos, 0.005);
  EXPECT_LT(worst_vel, 0.002);
  // Heading from slerp between 7 Hz records (heading wraps through 0/360 on the way): chord vs arc, tiny.
  EXPECT_LT(worst_heading, 1e-4);
  // Body rate: the turn rate about the body z axis of a rolled, pitched vehicle, w_B = R^T [0 0 -w].
  const auto s = traj.at(SimTime(50'000'000'000));
  const Eigen::Vector3d w_N(0, 0, -w_);
  EXPECT_NEAR((s.w_B_rps - R_N_B_from_euler(s.attitude).transpose() * w_N).norm(), 0.0, 1e-5);
  EXPECT_THROW(traj.at(SimTime(125'000'000'000)), std::out_of_range);
}

TEST_F(TrajectoryFile, ErrorsNameFileAndLine) {
  auto f = circle(0.0, 20);
  auto message = [&](const TrajectoryFiles& files, double duration) {
    try {
      check_trajectory_files(files, duration);
    } catch (const config::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(f, 19.0), "no error");
  EXPECT_NE(message(f, 30.0).find("the run lasts 30.000 s"), std::string::npos) << message(f, 30.0);
  EXPECT_NE(message(f, 30.0).find("scenario.yaml:7: key 'vehicle.trajectory'"), std::string::npos);

  auto bad = f;
  bad.position_csv = write("p1.csv", "time_s,lat_deg,lon_deg,depth_m\n0,36.8,-121.8,10\n2,36.8,-121.8,10\n1,36.8,-121.8,10\n");
  EXPECT_NE(message(bad, 1).find("p1.csv:4: time_s 1.000 s is not after 2.000 s (line 3)"), std::string::npos) << message(bad, 1);
  bad.position_csv = write("p2.csv", "time_s,lat_deg,depth_m\n0,36.8,10\n");
  EXPECT_NE(message(bad, 1).find("p2.csv:1: missing column 'lon_deg'"), std::string::npos) << message(bad, 1);
  bad.position_csv = write("p3.csv", "time_s,lat_deg,lon_deg,depth_m\n0,36.8,-121.8,10\n10,36.8,nan,10\n");
  EXPECT_NE(message(bad, 1).find("p3.csv:3: column 'lon_deg' is not finite"), std::string::npos) << message(bad, 1);
  bad.position_csv = write("p4.csv", "time_s,lat_deg,lon_deg,depth_m\n0,36.8,-121.8,10\n9,36.8,-121.8,10\n");
  bad.max_gap_s = 5;
  EXPECT_NE(message(bad, 1).find("p4.csv:3: a gap of 9.000 s after line 2"), std::string::npos) << message(bad, 1);
  bad.position_csv = write("p5.csv", "time_s,lat_deg,lon_deg,depth_m\n100,36.8,-121.8,10\n101,36.8,-121.8,10\n");
  EXPECT_NE(message(bad, 1).find("do not overlap in time"), std::string::npos) << message(bad, 1);
  bad = f;
  bad.start_time_s = 50;
  EXPECT_NE(message(bad, 1).find("start_time_s 50.000 s is outside"), std::string::npos) << message(bad, 1);
}

}  // namespace
}  // namespace terrlab::vehicle
