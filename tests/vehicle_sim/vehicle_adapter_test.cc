/// vehicle_sim's node adapter without DDS (vehicle_sim/node/vehicle_adapter.h): in both modes the initial
/// state at step 0 and every dynamics sample of (t_{k-1}, t_k] at step k, exactly stamped; NavSolution
/// subscribed only when the dynamics steer on it; the metrics.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/dds/step_context.h"
#include "common/core/rotations.h"
#include "tests/vehicle_sim/test_vehicle.h"
#include "vehicle_sim/node/vehicle_adapter.h"

namespace terrlab::vehicle {
namespace {

namespace fs = std::filesystem;

dds::StepContext step_of(std::uint64_t k) { return dds::uniform_step(k, std::chrono::milliseconds(100)); }

VehicleAdapter::Config dynamics_config(SteerOn steer_on) {
  VehicleAdapter::Config c;
  c.vehicle.start.north_m = 0;
  c.vehicle.start.east_m = 0;
  c.vehicle.start.depth_m = 20;
  c.vehicle.start.where = "test.yaml:1";
  c.vehicle.guidance.steer_on = steer_on;
  c.vehicle.guidance.depth_m = 20;
  c.truth = testing::flat_seabed();
  c.params = testing::remus();
  c.params_file = testing::remus_file();
  return c;
}

/// The stamps of the samples an adapter writes at steps 0..last.
std::vector<std::int64_t> stamps(VehicleAdapter& adapter, std::uint64_t last) {
  std::vector<std::int64_t> out;
  VehicleAdapter::Outputs ports;
  for (std::uint64_t k = 0; k <= last; ++k) {
    adapter.step(step_of(k), VehicleAdapter::Inputs(), ports);
    for (const auto& s : ports.get<msg::VehicleTruth>()) out.push_back(s.header().stamp_ns());
    ports.clear();
  }
  return out;
}

TEST(VehicleAdapter, DynamicsWriteTheInitialStateThenEverySampleOfTheStep) {
  VehicleAdapter on_truth(dynamics_config(SteerOn::kTruth), "vehicle_sim");
  EXPECT_FALSE(on_truth.subscribes(0));
  VehicleAdapter on_nav(dynamics_config(SteerOn::kNav), "vehicle_sim");
  EXPECT_TRUE(on_nav.subscribes(0));

  const auto t = stamps(on_truth, 3);
  ASSERT_EQ(t.size(), 31U);  // the initial state, then 100 Hz over three 0.1 s steps
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i], static_cast<std::int64_t>(i) * 10'000'000) << i;

  const auto m = on_truth.finish();
  ASSERT_TRUE(m.contains("vehicle")) << m.dump(2);
  EXPECT_EQ(m["vehicle"]["seabed_contacts"], 0);
  EXPECT_EQ(m["vehicle"]["path_legs_over_land"], 0);
  EXPECT_TRUE(m["vehicle"]["path_finished"].is_boolean());
}

class VehicleAdapterTrajectory : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("terrlab_vehicle_adapter_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // 10 s standing still at the grid centre, position at 1 Hz, attitude at 5 Hz.
    const auto grid = testing::flat_seabed();
    const auto g = grid->frame().to_geodetic({0.0, 0.0});
    std::ofstream pos(dir_ / "pos.csv");
    pos << "time_s,lat_deg,lon_deg,depth_m\n";
    for (int k = 0; k <= 10; ++k) {
      char line[128];
      std::snprintf(line, sizeof line, "%d,%.12f,%.12f,30\n", k, g.lat_rad / kDegToRad, g.lon_rad / kDegToRad);
      pos << line;
    }
    std::ofstream att(dir_ / "att.csv");
    att << "time_s,roll_deg,pitch_deg,heading_deg\n";
    for (int k = 0; k <= 50; ++k) att << k / 5.0 << ",0,0,90\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  VehicleAdapter::Config config(double duration_s) const {
    VehicleAdapter::Config c;
    TrajectoryFiles f;
    f.position_csv = dir_ / "pos.csv";
    f.attitude_csv = dir_ / "att.csv";
    f.where = "scenario.yaml:7";
    c.vehicle.trajectory = f;
    c.truth = testing::flat_seabed();
    c.duration_s = duration_s;
    return c;
  }

  fs::path dir_;
};

TEST_F(VehicleAdapterTrajectory, WritesTheFilesTruthAtTheDynamicsRateAndSubscribesToNothing) {
  VehicleAdapter adapter(config(5.0), "vehicle_sim");
  EXPECT_FALSE(adapter.subscribes(0));
  const auto t = stamps(adapter, 2);
  ASSERT_EQ(t.size(), 21U);  // t = 0 at step 0, then 100 Hz
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i], static_cast<std::int64_t>(i) * 10'000'000) << i;
  const auto m = adapter.finish();
  EXPECT_EQ(m["vehicle"]["path_finished"], true);
  EXPECT_FALSE(m["vehicle"].contains("cross_track"));
}

TEST_F(VehicleAdapterTrajectory, ARunLongerThanTheFilesIsAConfigurationError) {
  try {
    VehicleAdapter adapter(config(60.0), "vehicle_sim");
    FAIL() << "accepted";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.yaml:7: key 'vehicle.trajectory': the files cover 10.000000 s"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace terrlab::vehicle
