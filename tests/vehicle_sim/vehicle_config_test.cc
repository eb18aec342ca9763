/// The scenario's vehicle: section: defaults, every key, and errors naming key and file:line.
#include "vehicle_sim/vehicle_config.h"

#include <gtest/gtest.h>

#include <regex>

namespace terrlab::vehicle {
namespace {

VehicleConfig read(const std::string& yaml) {
  auto doc = config::Document::from_string(yaml, "scenario.yaml");
  auto root = doc.root();
  VehicleConfig c = read_vehicle_config(root.section("vehicle"));
  root.finish();
  return c;
}

TEST(VehicleConfig, DefaultsFromAnEmptySection) {
  const VehicleConfig c = read("vehicle: {}\n");
  EXPECT_EQ(c.model, "remus100");
  EXPECT_EQ(c.guidance.steer_on, SteerOn::kNav);
  EXPECT_DOUBLE_EQ(c.rate_hz, 100);
  EXPECT_EQ(c.period_ns(), 10'000'000);
  EXPECT_FALSE(c.guidance.lawnmower);
  EXPECT_TRUE(c.guidance.waypoints.empty());
  EXPECT_TRUE(vehicle_file(c).filename() == "remus100.yaml");
}

TEST(VehicleConfig, EveryKey) {
  const VehicleConfig c = read(R"(vehicle:
  model: remus100
  start: {lat_deg: 36.8, lon_deg: -121.82, depth_m: 15, heading_deg: 45, speed_mps: 1.2}
  guidance:
    steer_on: truth
    altitude_m: 20
    speed_mps: 1.4
    lawnmower: {north_m: -100, east_m: 50, heading_deg: 90, leg_length_m: 300, spacing_m: 40, legs: 6, turn: port}
    lookahead_m: 12
    acceptance_radius_m: 8
    integral_gain: 0.1
    altimeter_noise_std_m: 0.1
    altitude_filter_s: 3
  current: {profile: [{depth_m: 0, north_mps: 0.2, east_mps: 0}, {depth_m: 100, north_mps: 0.0, east_mps: 0.1}]}
  dynamics: {rate_hz: 200}
)");
  EXPECT_DOUBLE_EQ(*c.start.lat_deg, 36.8);
  EXPECT_FALSE(c.start.north_m);
  EXPECT_DOUBLE_EQ(c.start.heading_deg, 45);
  EXPECT_EQ(c.guidance.steer_on, SteerOn::kTruth);
  EXPECT_DOUBLE_EQ(*c.guidance.altitude_m, 20);
  EXPECT_FALSE(c.guidance.depth_m);
  ASSERT_TRUE(c.guidance.lawnmower);
  EXPECT_EQ(c.guidance.lawnmower->legs, 6);
  EXPECT_FALSE(c.guidance.lawnmower->to_starboard);
  EXPECT_EQ(c.current.profile.size(), 2u);
  EXPECT_NEAR(c.current.make().v_N_mps(50).x(), 0.1, 1e-12);
  EXPECT_EQ(c.period_ns(), 5'000'000);
  EXPECT_NE(c.start.where.find("scenario.yaml:3"), std::string::npos) << c.start.where;
}

class VehicleConfigError : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(VehicleConfigError, NamesKeyAndLine) {
  try {
    read(GetParam().first);
    FAIL() << "accepted";
  } catch (const config::Error& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(GetParam().second))) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, VehicleConfigError,
    ::testing::Values(
        std::pair<std::string, std::string>{"vehicle:\n  colour: yellow\n", "scenario.yaml:2: key 'vehicle.colour': unknown key"},
        std::pair<std::string, std::string>{"vehicle:\n  guidance: {steer_on: dvl}\n", "scenario.yaml:2: key 'vehicle.guidance.steer_on': must be one of"},
        std::pair<std::string, std::string>{"vehicle:\n  guidance: {depth_m: 10, altitude_m: 5}\n", "key 'vehicle.guidance.altitude_m': give depth_m or altitude_m"},
        std::pair<std::string, std::string>{"vehicle:\n  start: {lat_deg: 36, north_m: 5}\n", "key 'vehicle.start.lat_deg': give lat_deg/lon_deg or north_m/east_m"},
        std::pair<std::string, std::string>{"vehicle:\n  start: {lat_deg: 36}\n", "key 'vehicle.start.lon_deg': missing required key"},
        std::pair<std::string, std::string>{"vehicle:\n  start: {depth_m: -3}\n", "scenario.yaml:2: key 'vehicle.start.depth_m': must be in"},
        std::pair<std::string, std::string>{"vehicle:\n  dynamics: {rate_hz: 0}\n", "key 'vehicle.dynamics.rate_hz': must be in"},
        std::pair<std::string, std::string>{"vehicle:\n  dynamics: {rate_hz: 300}\n", "key 'vehicle.dynamics.rate_hz': must give a whole number of nanoseconds"},
        std::pair<std::string, std::string>{"vehicle:\n  guidance:\n    waypoints: [{north_m: 1}]\n", "scenario.yaml:3: key 'vehicle.guidance.waypoints.0.east_m': missing"},
        std::pair<std::string, std::string>{"vehicle:\n  guidance:\n    lawnmower: {legs: 0}\n", "key 'vehicle.guidance.lawnmower.legs': must be in"},
        std::pair<std::string, std::string>{"vehicle:\n  current:\n    profile: [{depth_m: 10, north_mps: 0, east_mps: 0}, {depth_m: 5, north_mps: 0, east_mps: 0}]\n",
                                            "key 'vehicle.current.profile.1.depth_m': profile depths must increase"}));

TEST(VehicleConfig, UnknownModelHasNoVehicleFile) {
  const VehicleConfig c = read("vehicle:\n  model: no_such_auv\n");
  try {
    vehicle_file(c);
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("scenario.yaml:2: key 'vehicle.model': no vehicle file no_such_auv.yaml"))) << e.what();
  }
}

}  // namespace
}  // namespace terrlab::vehicle
