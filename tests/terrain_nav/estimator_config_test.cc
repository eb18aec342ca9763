/// The `navigation:` entry reader: defaults, every key, and errors that name the key and line.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/config/config.h"
#include "terrain_nav/estimator_config.h"

namespace terrlab::nav {
namespace {

EstimatorConfig read(const std::string& yaml) {
  auto doc = config::Document::from_string(yaml, "scenario.yaml");
  auto list = doc.root().list("navigation");
  return read_estimator_config(list.at(0));
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

TEST(EstimatorConfig, DefaultsAndEveryKey) {
  const EstimatorConfig d = read("navigation:\n  - {name: pmf}\n");
  EXPECT_EQ(d.algorithm, Algorithm::kPmf2d);
  EXPECT_EQ(d.cells, 201);
  EXPECT_EQ(d.profile, ProfileMode::kAbsolute);
  const EstimatorConfig c = read(R"(navigation:
  - name: pf
    algorithm: pf3d
    sensors: [dvl, mbe]
    prior: {std_m: 50, depth_std_m: 1, from_nav: false}
    grid: {half_width_m: 200, cells: 101, depth_half_width_m: 4, depth_cells: 9}
    profile: relative_median
    measurement: {pdf: student_t, student_nu: 5, extra_std_m: 0.2}
    estimate: ml
    drift: {std_m_per_sqrt_s: 0.1, pct_of_distance: 0.5, convolution: fft}
    map_lookup: lattice
    lattice_max_spacing_m: 2
    batch_pings: 3
    decimation: {min_interval_s: 1, min_spacing_m: 10, memory_s: 20}
    wild_point: {enabled: true, k_sigma: 3}
    adaptive: {cells: 41, sigma_span: 4, min_cell_m: 0.5}
    particles: {count: 2000, resample_ess: 0.3, noise_floor_m: 0.5, roughening_k: 0.1}
    tercom: {metric: msd, covariance: ml_theory}
    status: {converged_std_m: 10, diverged_chi2: 16}
    snapshot_interval_s: 5
)");
  EXPECT_EQ(c.algorithm, Algorithm::kPf3d);
  EXPECT_EQ(c.sensors, (std::vector<std::string>{"dvl", "mbe"}));
  EXPECT_EQ(c.profile, ProfileMode::kRelativeMedian);
  EXPECT_EQ(c.pdf, MeasurementPdf::kStudentT);
  EXPECT_EQ(c.estimate, PointEstimate::kMl);
  EXPECT_EQ(c.convolution, DriftConvolution::kFft);
  EXPECT_EQ(c.map_lookup, MapLookup::kLattice);
  EXPECT_EQ(c.batch_pings, 3);
  EXPECT_DOUBLE_EQ(c.decimation.min_spacing_m, 10);
  EXPECT_TRUE(c.wild_point.enabled);
  EXPECT_EQ(c.particles, 2000);
  EXPECT_DOUBLE_EQ(c.roughening_k, 0.1);
  EXPECT_EQ(c.tercom_metric, TercomMetric::kMsd);
  EXPECT_EQ(c.tercom_covariance, TercomCovariance::kMlTheory);
  EXPECT_DOUBLE_EQ(c.snapshot_interval_s, 5);
}

TEST(EstimatorConfig, WindowSmallerThanThreeSigmaOfThePriorIsAnError) {
  const std::string e = error_of("navigation:\n  - name: pmf\n    prior: {std_m: 100}\n    grid: {half_width_m: 250}\n");
  EXPECT_NE(e.find("scenario.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("navigation.0.grid.half_width_m"), std::string::npos) << e;
  EXPECT_NE(e.find("smaller than 3 sigma of the prior"), std::string::npos) << e;
  const std::string d = error_of("navigation:\n  - name: p3\n    algorithm: pmf3d\n    prior: {depth_std_m: 5}\n");
  EXPECT_NE(d.find("depth_half_width_m"), std::string::npos) << d;
  // Particle filters have no window.
  EXPECT_EQ(error_of("navigation:\n  - name: pf\n    algorithm: pf2d\n    grid: {half_width_m: 10}\n"), "");
}

TEST(EstimatorConfig, BadValuesNameTheKey) {
  EXPECT_NE(error_of("navigation:\n  - {name: x, algorithm: kalman}\n").find("navigation.0.algorithm"), std::string::npos);
  EXPECT_NE(error_of("navigation:\n  - {name: x, profile: relative}\n").find("must be one of"), std::string::npos);
  EXPECT_NE(error_of("navigation:\n  - {name: x, particles: {count: 0}}\n").find("navigation.0.particles.count"), std::string::npos);
  EXPECT_NE(error_of("navigation:\n  - {name: x, gird: {cells: 3}}\n").find("unknown key"), std::string::npos);
  EXPECT_NE(error_of("navigation:\n  - {algorithm: pmf2d}\n").find("missing required key"), std::string::npos);
}

EstimatorConfig read_with(const std::string& yaml, const std::vector<std::string>& scenario_sensors) {
  auto doc = config::Document::from_string(yaml, "scenario.yaml");
  auto list = doc.root().list("navigation");
  return read_estimator_config(list.at(0), scenario_sensors);
}

std::string error_with(const std::string& yaml, const std::vector<std::string>& scenario_sensors) {
  try {
    read_with(yaml, scenario_sensors);
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

TEST(EstimatorConfig, PerSensorDecimationOverridesTheFlatOne) {
  // The old flat form: the same for every sensor.
  const EstimatorConfig flat = read("navigation:\n  - {name: p, sensors: [dvl, mbes], decimation: {min_interval_s: 2, min_spacing_m: 20}}\n");
  EXPECT_TRUE(flat.sensor_decimation.empty());
  EXPECT_DOUBLE_EQ(flat.decimation_for("mbes").min_interval_s, 2.0);
  EXPECT_DOUBLE_EQ(flat.decimation_for("dvl").min_spacing_m, 20.0);
  EXPECT_TRUE(flat.spatial_decimation());
  const EstimatorConfig c = read(
      "navigation:\n  - {name: p, sensors: [dvl, mbes], decimation: {min_interval_s: 2, min_spacing_m: 20, memory_s: 40,\n"
      "     sensors: {mbes: {min_interval_s: 5, min_spacing_m: 10}}}}\n");
  ASSERT_EQ(c.sensor_decimation.size(), 1U);
  EXPECT_DOUBLE_EQ(c.decimation_for("mbes").min_interval_s, 5.0);
  EXPECT_DOUBLE_EQ(c.decimation_for("mbes").min_spacing_m, 10.0);
  EXPECT_DOUBLE_EQ(c.decimation_for("mbes").memory_s, 40.0);  // left out: the flat value
  EXPECT_DOUBLE_EQ(c.decimation_for("dvl").min_interval_s, 2.0);
  EXPECT_DOUBLE_EQ(c.decimation_for("dvl").min_spacing_m, 20.0);
  // Spatial decimation for one sensor only still counts.
  const EstimatorConfig one = read("navigation:\n  - {name: p, sensors: [dvl, mbes], decimation: {sensors: {mbes: {min_spacing_m: 5}}}}\n");
  EXPECT_TRUE(one.spatial_decimation());
  EXPECT_DOUBLE_EQ(one.decimation_for("dvl").min_spacing_m, 0.0);
}

TEST(EstimatorConfig, UnknownSensorInTheDecimationOverridesIsAnErrorNamingTheKey) {
  const std::string e = error_of(
      "navigation:\n  - {name: p, sensors: [dvl, mbes],\n     decimation: {sensors: {mbse: {min_interval_s: 5}}}}\n");
  EXPECT_NE(e.find("navigation.0.decimation.sensors.mbse"), std::string::npos) << e;
  EXPECT_NE(e.find("not one of the estimator's sensors (dvl, mbes)"), std::string::npos) << e;
  EXPECT_NE(e.find("scenario.yaml:"), std::string::npos) << e;
  // With `sensors:` empty, against the scenario's.
  const std::string all = "navigation:\n  - {name: p, decimation: {sensors: {sss: {min_interval_s: 5}}}}\n";
  const std::string e2 = error_with(all, {"dvl", "mbes"});
  EXPECT_NE(e2.find("navigation.0.decimation.sensors.sss"), std::string::npos) << e2;
  EXPECT_NE(e2.find("scenario's sensors (dvl, mbes)"), std::string::npos) << e2;
  EXPECT_EQ(error_with(all, {"dvl", "sss"}), "");
  // A wrong key inside an override, and a bad value.
  EXPECT_NE(error_of("navigation:\n  - {name: p, sensors: [mbes], decimation: {sensors: {mbes: {interval_s: 5}}}}\n")
                .find("navigation.0.decimation.sensors.mbes.interval_s"),
            std::string::npos);
  EXPECT_NE(error_of("navigation:\n  - {name: p, sensors: [mbes], decimation: {sensors: {mbes: {min_spacing_m: -1}}}}\n")
                .find("navigation.0.decimation.sensors.mbes.min_spacing_m"),
            std::string::npos);
}

TEST(EstimatorConfig, BatchDistanceAndTercomGate) {
  const EstimatorConfig d = read("navigation:\n  - {name: t, algorithm: tercom}\n");
  EXPECT_DOUBLE_EQ(d.batch_distance_m, 0.0);
  EXPECT_DOUBLE_EQ(d.tercom_gate_k, 4.0);
  EXPECT_DOUBLE_EQ(d.tercom_min_half_width_m, 30.0);
  const EstimatorConfig c = read(
      "navigation:\n  - {name: t, algorithm: tercom, batch_pings: 10, batch_distance_m: 40,\n"
      "     tercom: {gate_k: 5, min_half_width_m: 25}}\n");
  EXPECT_EQ(c.batch_pings, 10);
  EXPECT_DOUBLE_EQ(c.batch_distance_m, 40.0);
  EXPECT_DOUBLE_EQ(c.tercom_gate_k, 5.0);
  EXPECT_DOUBLE_EQ(c.tercom_min_half_width_m, 25.0);
  EXPECT_NE(error_of("navigation:\n  - {name: t, batch_distance_m: -3}\n").find("navigation.0.batch_distance_m"), std::string::npos);
  EXPECT_NE(error_of("navigation:\n  - {name: t, tercom: {gate_k: 0}}\n").find("navigation.0.tercom.gate_k"), std::string::npos);
}

}  // namespace
}  // namespace terrlab::nav
