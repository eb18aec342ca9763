/// Real surveys as they come (issue 16) through the real terrlab command and every component process:
/// the Medes survey with its islands as land, a synthetic multibeam swath footprint with most of its
/// raster empty filled for the truth (the filters keep the holes), a vehicle steered into an island,
/// and a truth with holes and no policy refused before anything starts.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"
#include "tests/terrain/survey_rasters.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

std::string medes_scenario() { return std::string(TERRLAB_SOURCE_DIR) + "/scenarios/medes_islands.yaml"; }
bool have_medes() {
  return fs::exists(fs::path(TERRLAB_SOURCE_DIR) / "../shared/data/medes/medes_bathy_10m_utm31n.asc");
}

CommandResult run_scenario(const std::string& scenario, const fs::path& out, std::vector<std::string> extra) {
  // Generous timeouts: the machine is shared (load 40 was seen while these ran).
  std::vector<std::string> argv = {bin("terrlab"), "run", scenario, "--out", out.string(), "--set", "output.report=false",
                                   "--set", "run.step_timeout_s=30", "--set", "run.ready_timeout_s=120"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run(argv, std::chrono::seconds(290));
}

/// Beams in DTM holes over every estimator (terrain_nav's own metrics beside its config file).
long beams_in_holes(const fs::path& out, const std::string& estimator) {
  const fs::path f = out / "config" / ("nav_" + estimator + ".metrics.json");
  if (!fs::exists(f)) return -1;
  return nlohmann::json::parse(read_file(f))["terrain_nav"]["beams_in_dtm_holes"].get<long>();
}

void expect_finite_estimators(const nlohmann::json& m) {
  ASSERT_TRUE(m.contains("estimators")) << m.dump(2);
  for (const auto& [name, e] : m["estimators"].items()) {
    EXPECT_GT(e["fixes"].get<int>(), 0) << name;
    EXPECT_TRUE(e["rms_horizontal_error_m"].is_number()) << name;
    if (e["rms_horizontal_error_m"].is_number()) {
      EXPECT_TRUE(std::isfinite(e["rms_horizontal_error_m"].get<double>())) << name;
    }
  }
}

TEST(Survey, TruthWithHolesAndNoPolicyExitsTwoBeforeStartingAnything) {
  if (!have_medes()) GTEST_SKIP() << "no ../shared/data/medes";
  const auto out = fresh_dir();
  const auto r = run_scenario(medes_scenario(), out, {"--set", "terrain.truth.nodata=error"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'terrain.truth.nodata'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nodes without data"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--set terrain.truth.nodata=error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "logs")) << "a participant was started";
  EXPECT_FALSE(fs::exists(out / "record.mcap"));
}

TEST(Survey, MedesIslandsAsLandRunTheClosedLoop) {
  if (!have_medes()) GTEST_SKIP() << "no ../shared/data/medes";
  const auto out = fresh_dir();
  const auto r = run_scenario(medes_scenario(), out, {"--set", "duration_s=300"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(out / "metrics.json"));
  expect_finite_estimators(m);
  std::cout << "medes: pmf rms " << m["estimators"]["pmf"]["rms_horizontal_error_m"] << " m, pf rms "
            << m["estimators"]["pf"]["rms_horizontal_error_m"] << " m; beams in DTM holes: pmf "
            << beams_in_holes(out, "pmf") << ", pf " << beams_in_holes(out, "pf") << "\n";
  EXPECT_GE(beams_in_holes(out, "pmf"), 0);
}

TEST(Survey, VehicleSteeredIntoAnIslandRecordsContactAndIsWarned) {
  if (!have_medes()) GTEST_SKIP() << "no ../shared/data/medes";
  const auto out = fresh_dir();
  const auto r = run_scenario(
      medes_scenario(), out,
      {"--set", "duration_s=500", "--set",
       "vehicle.guidance={steer_on: truth, depth_m: 6, speed_mps: 1.5, waypoints: [{north_m: -200, east_m: 120}]}",
       "--set", "vehicle.start={north_m: -600, east_m: 420, depth_m: 6, heading_deg: 315, speed_mps: 1.5}"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log = read_file(out / "logs" / "vehicle_sim.log");
  EXPECT_NE(log.find("crosses land"), std::string::npos) << log;
  const auto v = nlohmann::json::parse(read_file(out / "config" / "vehicle_sim.metrics.json"));
  std::cout << "island: " << v.dump() << "\n";
  EXPECT_GE(v["vehicle"]["path_legs_over_land"].get<int>(), 1);
  EXPECT_GE(v["vehicle"]["seabed_contacts"].get<int>(), 1);
}

TEST(Survey, NavoBagWithHalfItsRasterEmptyFilledRunsTheClosedLoop) {
  if (!fs::exists(fs::path(TERRLAB_SOURCE_DIR) / "../shared/data/navo_bag/JD211_public_Release_1-4_UTM.bag")) {
    GTEST_SKIP() << "no ../shared/data/navo_bag";
  }
  const auto out = fresh_dir();
  const auto r = run_scenario(std::string(TERRLAB_SOURCE_DIR) + "/scenarios/navo_swath.yaml", out,
                              {"--set", "duration_s=300", "--set", "evaluation.burn_in_s=100"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(out / "metrics.json"));
  expect_finite_estimators(m);
  const std::string log = read_file(out / "logs" / "vehicle_sim.log");
  EXPECT_NE(log.find("smooth"), std::string::npos) << log;
  // A nearly flat seabed: no fix, but no overconfidence either (the referee: no claimed convergence far
  // off, NEES over 13.8 rare).
  for (const auto& [name, e] : m["estimators"].items()) EXPECT_EQ(e["divergence_events"].get<int>(), 0) << name;
  for (const char* name : {"pmf", "pf"}) {
    ASSERT_TRUE(m["estimators"][name]["nees_over_999_pct"].is_number()) << name;
    EXPECT_LE(m["estimators"][name]["nees_over_999_pct"].get<double>(), 1.0) << name;
  }
}

/// A rough seabed for a swath 400 m wide along the north-east diagonal of a 2.4 km raster (77 % nodata).
double swath_depth_m(double x, double y) {
  return 80.0 + 10.0 * std::sin(x / 150.0) * std::cos(y / 120.0) + 4.0 * std::sin(x / 37.0 + y / 53.0) +
         3.0 * std::cos(x / 23.0 - y / 41.0) + 0.01 * x;
}
bool on_swath(double x, double y) { return std::abs(x - y) / std::sqrt(2.0) < 200.0; }

TEST(Survey, SwathSurveyWithMostlyNodataFilledRunsTheClosedLoopAndTheFiltersSkipTheHoles) {
  const auto out = fresh_dir();
  const fs::path dir = fresh_dir("input");
  const std::string tif =
      terrain::testing::write_utm_raster((dir / "swath.tif").string(), 241, 10.0, swath_depth_m, on_swath);
  ASSERT_FALSE(tif.empty());
  const std::string scenario = read_file(medes_scenario());
  const std::string yaml = (dir / "swath.yaml").string();
  {
    std::ofstream f(yaml);
    f << "name: swath_fill\nseed: 1\nduration_s: 300\nstep_s: 0.1\n"
         "terrain:\n  truth: {source: file, path: swath.tif, nodata: fill}\n"
         "  dtm: {from: truth, spacing_m: 10, node_std_m: 0.3}\n"
         "vehicle:\n  model: remus100\n"
         // Along the swath, 170 m off its centre line: the multibeam's outer beams reach past its edge.
         "  start: {north_m: -620, east_m: -380, depth_m: 60, heading_deg: 45, speed_mps: 1.5}\n"
         "  guidance: {steer_on: nav, altitude_m: 20, speed_mps: 1.5, waypoints: [{north_m: 580, east_m: 820}]}\n";
    // ins, sensors and navigation as in the Medes scenario.
    f << scenario.substr(scenario.find("\nins:") + 1);
  }
  const auto r = run_scenario(yaml, out, {});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(out / "metrics.json"));
  expect_finite_estimators(m);
  const std::string truth_log = read_file(out / "logs" / "vehicle_sim.log");
  EXPECT_NE(truth_log.find("smooth"), std::string::npos) << truth_log;
  const long pmf = beams_in_holes(out, "pmf"), pf = beams_in_holes(out, "pf");
  std::cout << "swath: pmf rms " << m["estimators"]["pmf"]["rms_horizontal_error_m"] << " m, pf rms "
            << m["estimators"]["pf"]["rms_horizontal_error_m"] << " m; beams in DTM holes: pmf " << pmf << ", pf " << pf
            << "\n";
  EXPECT_GT(pmf + pf, 0);
}

}  // namespace
}  // namespace terrlab::testing
