// The sensors: section: defaults per type, every key, and clear errors naming key and line.
#include "sensor_sim/sensor_config.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/core/rotations.h"

namespace terrlab::sensor {
namespace {

std::vector<SensorConfig> parse(const std::string& yaml) {
  auto doc = config::Document::from_string(yaml, "s.yaml");
  auto root = doc.root();
  auto out = read_sensors_config(root);
  root.finish();
  return out;
}

std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

TEST(SensorConfig, DefaultsPerType) {
  const auto s = parse(
      "sensors:\n"
      "  - {name: alt, type: altimeter}\n"
      "  - {name: dvl, type: dvl}\n"
      "  - {name: mbes, type: multibeam}\n"
      "  - {name: sbe, type: sbe}\n");
  ASSERT_EQ(s.size(), 4U);
  EXPECT_EQ(s[0].type, SensorType::kAltimeter);
  EXPECT_EQ(s[0].beam_count, 1);
  EXPECT_NEAR(s[0].beam_width_rad, deg_to_rad(10.0), 1e-15);
  EXPECT_EQ(s[1].beam_count, 4);
  EXPECT_NEAR(s[1].dvl_beam_angle_rad, deg_to_rad(25.0), 1e-15);
  EXPECT_EQ(s[2].beam_count, 256);
  EXPECT_EQ(s[2].spacing, BeamSpacing::kEquiangular);
  EXPECT_EQ(s[3].type, SensorType::kSingleBeam);
  EXPECT_EQ(s[3].geometry, OutputGeometry::kRangeB);
  EXPECT_EQ(s[3].error.model, ErrorModelKind::kGeneric);
  auto doc = config::Document::from_string("other: 1\n", "s.yaml");
  EXPECT_TRUE(read_sensors_config(doc.root()).empty());
}

TEST(SensorConfig, ReadsEveryKey) {
  const auto s = parse(R"(
sensors:
  - name: mbes
    type: multibeam
    source: simulated
    rate_hz: 2.5
    geometry: vector_bm
    lever_arm_m: [0.5, -0.1, 0.2]
    misalignment_deg: [1, 2, 3]
    max_range_m: 150
    beam_width_deg: 2
    rays_per_beam: 16
    detection: centre_of_gravity
    beam_count: 64
    swath_deg: 130
    spacing: equidistant
    sound_speed_mps: 1490
    svp: {depth_m: [0, 100], speed_mps: [1500, 1490]}
    error: {model: hare1995, range_std_pct: 0.1, angle_std_pct: 3, incidence_gain: 0.5, outlier_rate: 0.01,
            no_detection_prob: 0.02, range_resolution_m: 0.05, phase_switch_deg: 15, pulse_length_s: 0.0002}
  - {name: dvl, type: dvl, beam_angle_deg: 30, rotation_deg: 0}
)");
  ASSERT_EQ(s.size(), 2U);
  const SensorConfig& m = s[0];
  EXPECT_EQ(m.rate_hz, 2.5);
  EXPECT_EQ(m.geometry, OutputGeometry::kVectorBm);
  EXPECT_EQ(m.p_B_S_m, Eigen::Vector3d(0.5, -0.1, 0.2));
  EXPECT_NEAR(m.rpy_B_S_rad.z(), deg_to_rad(3.0), 1e-15);
  EXPECT_EQ(m.max_range_m, 150);
  EXPECT_NEAR(m.beam_width_rad, deg_to_rad(2.0), 1e-15);
  EXPECT_EQ(m.rays_per_beam, 16);
  EXPECT_EQ(m.detection, Detection::kCentreOfGravity);
  EXPECT_EQ(m.beam_count, 64);
  EXPECT_NEAR(m.swath_rad, deg_to_rad(130.0), 1e-15);
  EXPECT_EQ(m.spacing, BeamSpacing::kEquidistant);
  EXPECT_EQ(m.svp.depth_m.size(), 2U);
  EXPECT_EQ(m.error.model, ErrorModelKind::kHare1995);
  EXPECT_EQ(m.error.outlier_rate, 0.01);
  EXPECT_NEAR(m.error.phase_switch_rad, deg_to_rad(15.0), 1e-15);
  EXPECT_NEAR(s[1].dvl_beam_angle_rad, deg_to_rad(30.0), 1e-15);
  EXPECT_EQ(s[1].dvl_rotation_rad, 0.0);
}

TEST(SensorConfig, BadInputGivesClearErrors) {
  EXPECT_EQ(error_of("sensors:\n  - {name: d, type: dvl,\n     beam_angle_deg: 95}\n"),
            "s.yaml:3: key 'sensors.0.beam_angle_deg': must be in (0, 60], got 95");
  EXPECT_EQ(error_of("sensors:\n  - {name: d, type: dvl, beam_angle_deg: 0}\n"),
            "s.yaml:2: key 'sensors.0.beam_angle_deg': must be in (0, 60], got 0");
  EXPECT_EQ(error_of("sensors:\n  - {name: m, type: multibeam, swath_deg: 200}\n"),
            "s.yaml:2: key 'sensors.0.swath_deg': must be in [0, 170], got 200");
  EXPECT_NE(error_of("sensors:\n  - {name: m, type: multibeam, swath_deg: 160, beam_width_deg: 20}\n")
                .find("beam cones reach the horizontal"),
            std::string::npos);
  EXPECT_EQ(error_of("sensors:\n  - {name: a, type: altimeter, beam_width_deg: 0, rays_per_beam: 4}\n"),
            "s.yaml:2: key 'sensors.0.rays_per_beam': is 4 but beam_width_deg is 0: a zero-width beam has one ray");
  EXPECT_EQ(error_of("sensors:\n  - {name: a, type: altimeter, lever_arm_m: [2, 0, 0]}\n"),
            "s.yaml:2: key 'sensors.0.lever_arm_m': puts the sensor 2.000000 m from the vehicle reference point, "
            "outside a vehicle of length 1.600000 m");
  EXPECT_EQ(error_of("sensors:\n  - {name: a, type: altimeter, rate_hz: 0}\n"),
            "s.yaml:2: key 'sensors.0.rate_hz': must be in (0, 1000], got 0");
  EXPECT_EQ(error_of("sensors:\n  - {name: a, type: sonar}\n"),
            "s.yaml:2: key 'sensors.0.type': must be one of [altimeter, sbe, dvl, multibeam], got 'sonar'");
  EXPECT_EQ(error_of("sensors:\n  - {name: a, type: altimeter}\n  - {name: a, type: dvl}\n"),
            "s.yaml:3: key 'sensors.1.name': sensor 'a' is defined twice");
  EXPECT_EQ(error_of("sensors:\n  - {name: a, type: altimeter, misalignment_deg: [0, 0]}\n"),
            "s.yaml:2: key 'sensors.0.misalignment_deg': expected 3 numbers, got 2");
  EXPECT_EQ(error_of("sensors:\n  - {name: a, type: altimeter, misalignment_deg: [0, 0, 400]}\n"), "s.yaml:2: key 'sensors.0.misalignment_deg.2': must be in [-180, 180], got 400");
  EXPECT_NE(error_of("sensors:\n  - {name: a, type: altimeter, error: {model: hare1995}}\n").find("hare1995 is a multibeam model"),
            std::string::npos);
  EXPECT_NE(error_of("sensors:\n  - {name: a, type: altimeter, svp: {depth_m: [0, 0], speed_mps: [1500, 1500]}}\n")
                .find("key 'sensors.0.svp.depth_m': depths must increase"),
            std::string::npos);
  EXPECT_NE(error_of("sensors:\n  - {name: a, type: altimeter, svp: {depth_m: [0, 10], speed_mps: [1500]}}\n")
                .find("needs one speed per depth"),
            std::string::npos);
  EXPECT_NE(error_of("sensors:\n  - {name: a, type: altimeter, beam_widht_deg: 3}\n").find("key 'sensors.0.beam_widht_deg': unknown key"),
            std::string::npos);
}

TEST(SensorConfig, VehicleLengthIsAParameter) {
  auto doc = config::Document::from_string("sensors:\n  - {name: a, type: altimeter, lever_arm_m: [2, 0, 0]}\n", "s.yaml");
  EXPECT_EQ(read_sensors_config(doc.root(), 3.0).size(), 1U);
}

}  // namespace
}  // namespace terrlab::sensor
