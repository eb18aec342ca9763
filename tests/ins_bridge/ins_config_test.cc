/// The `ins:` scenario section: defaults, grades with explicit overrides, errors naming key and line.
#include <gtest/gtest.h>

#include "common/core/rotations.h"
#include "ins_bridge/ins_config.h"

namespace terrlab::ins {
namespace {

InsConfig read(const std::string& yaml) {
  auto doc = config::Document::from_string(yaml, "scenario.yaml");
  auto root = doc.root();
  InsConfig c = read_ins_config(root.section("ins"));
  root.finish();
  return c;
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const config::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(InsConfig, DefaultsWhenAbsent) {
  const InsConfig c = read("{}\n");
  EXPECT_EQ(c.model, InsModelKind::kStrapdown);
  EXPECT_TRUE(c.aiding.empty());
  EXPECT_EQ(c.rate_hz, 10.0);
  EXPECT_EQ(c.imu_grade, "tactical");
  EXPECT_DOUBLE_EQ(c.strapdown.imu.gyro_bias_rps, imu_grade("tactical").gyro_bias_rps);
  EXPECT_TRUE(c.strapdown.dvl.enabled);
}

TEST(InsConfig, ReadsEverySection) {
  const InsConfig c = read(
      "ins:\n"
      "  model: strapdown\n"
      "  aiding: [pmf, tercom]\n"
      "  rate_hz: 20\n"
      "  gate_probability: 0.99\n"
      "  history_s: 10\n"
      "  imu: {grade: navigation, rate_hz: 200, gyro_bias_deg_per_h: 0.05, accel_scale_factor_ppm: 100}\n"
      "  initial: {horizontal_std_m: 5, heading_std_deg: 2}\n"
      "  dvl: {rate_hz: 2, max_range_m: 80, scale_factor_std: 0.002}\n"
      "  depth: {formula: saunders1981, noise_std_dbar: 0.1}\n"
      "  heading: {enabled: true, noise_std_deg: 1}\n"
      "  gnss: {enabled: false}\n"
      "  bias: {heading_bias_deg: -1, surge_scale: 0.01}\n");
  EXPECT_EQ(c.aiding, (std::vector<std::string>{"pmf", "tercom"}));
  EXPECT_EQ(c.rate_hz, 20.0);
  EXPECT_EQ(c.strapdown.gate_probability, 0.99);
  EXPECT_EQ(c.bias.history_s, 10.0);
  EXPECT_EQ(c.imu_grade, "navigation");
  EXPECT_EQ(c.strapdown.imu_rate_hz, 200.0);
  EXPECT_NEAR(c.strapdown.imu.gyro_bias_rps, rps_from_deg_per_h(0.05), 1e-18);
  EXPECT_NEAR(c.strapdown.imu.accel_scale_factor, 1e-4, 1e-15);
  EXPECT_DOUBLE_EQ(c.strapdown.imu.arw_rad_per_sqrt_s, imu_grade("navigation").arw_rad_per_sqrt_s);
  EXPECT_EQ(c.strapdown.initial.horizontal_std_m, 5.0);
  EXPECT_NEAR(c.strapdown.initial.heading_std_rad, deg_to_rad(2.0), 1e-15);
  EXPECT_EQ(c.strapdown.dvl.max_range_m, 80.0);
  EXPECT_EQ(c.strapdown.depth.formula, DepthFormula::kSaunders1981);
  EXPECT_TRUE(c.strapdown.heading.enabled);
  EXPECT_FALSE(c.strapdown.gnss.enabled);
  EXPECT_NEAR(c.bias.heading_bias_rad, deg_to_rad(-1.0), 1e-15);
}

TEST(InsConfig, EmptyAidingIsOpenLoop) {
  EXPECT_TRUE(read("ins: {aiding: []}\n").aiding.empty());
}

TEST(InsConfig, ErrorsNameKeyAndLine) {
  EXPECT_EQ(error_of("ins:\n  model: kalman\n"),
            "scenario.yaml:2: key 'ins.model': must be one of [bias, strapdown, external, translation], got 'kalman'");
  EXPECT_NE(error_of("ins:\n  rate_hz: 5\n").find("scenario.yaml:2: key 'ins.rate_hz': must be"), std::string::npos);
  EXPECT_NE(error_of("ins:\n  imu:\n    grade: military\n").find("scenario.yaml:3: key 'ins.imu.grade'"),
            std::string::npos);
  EXPECT_NE(error_of("ins:\n  imu:\n    gyro_bias_deg_per_h: -1\n").find("scenario.yaml:3: key 'ins.imu.gyro_bias_deg_per_h'"),
            std::string::npos);
  EXPECT_NE(error_of("ins:\n  imu:\n    arw_deg_per_sqrt_h: 500\n").find("key 'ins.imu.arw_deg_per_sqrt_h'"),
            std::string::npos);
  EXPECT_NE(error_of("ins:\n  imu:\n    gyro_bias_tau_s: 0\n").find("key 'ins.imu.gyro_bias_tau_s'"), std::string::npos);
  EXPECT_NE(error_of("ins:\n  dvl:\n    noise_std_mps: 0\n").find("scenario.yaml:3: key 'ins.dvl.noise_std_mps'"),
            std::string::npos);
  EXPECT_NE(error_of("ins:\n  dvl: {min_range_m: 5, max_range_m: 1}\n").find("must be >= min_range_m"), std::string::npos);
  EXPECT_NE(error_of("ins:\n  depht: {}\n").find("scenario.yaml:2: key 'ins.depht': unknown key"), std::string::npos);
  EXPECT_NE(error_of("ins:\n  model: external\n").find("key 'ins.external.csv': model: external needs exactly one of csv"),
            std::string::npos);
}

}  // namespace
}  // namespace terrlab::ins
