/// Real equipment in the loop (issue 9 part 4) through the real terrlab command: a sensor with
/// `source: external` is published by a process the launcher does not start (the documented example,
/// scenarios/examples/example_dvl_publisher, started here by the test on the run's domain), and the
/// estimator consumes its pings; a missing driver is named; `--realtime` paces the run against the wall clock.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/dds/domain_lock.h"
#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

/// A ping log of the flat seabed 20 m below: 4 Janus beams at 25 deg, 2 Hz, t = 0 .. 30 s.
fs::path write_ping_csv(const fs::path& dir, int pings) {
  const fs::path file = dir / "pings.csv";
  std::ofstream out(file);
  out << "time_s,range_1_m,range_2_m,range_3_m,range_4_m\n";
  const double r = 20.0 / std::cos(25.0 * M_PI / 180.0);
  for (int j = 0; j < pings; ++j) out << j * 0.5 << ',' << r << ',' << r << ',' << r << ',' << r << '\n';
  return file;
}

TEST(ExternalEquipment, ExamplePublisherFeedsTheEstimatorItsPings) {
  const auto out = fresh_dir();
  auto domain = dds::DomainLock::claim();
  const auto csv = write_ping_csv(out, 61);
  // The driver first (it waits for the clock), then the run on the same domain.
  Command driver({bin("example_dvl_publisher"), "--name", "dvl_driver", "--domain", std::to_string(domain.id()), "--csv",
                  csv.string()});
  const auto r = run({bin("terrlab"), "run", scenario("external_dvl.yaml"), "--out", (out / "run").string(), "--domain",
                      std::to_string(domain.id())},
                     std::chrono::seconds(240));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto d = driver.wait(std::chrono::seconds(30));
  EXPECT_EQ(d.exit_code, 0) << d.output;
  EXPECT_NE(d.output.find("published 61 pings of sensor 'dvl'"), std::string::npos) << d.output;
  // sensor_sim is not started: every sensor is external.
  EXPECT_FALSE(fs::exists(out / "run" / "logs" / "sensor_sim.log"));
  const auto m = nlohmann::json::parse(read_file(out / "run" / "metrics.json"));
  const auto& nav = m["components"]["nav_pmf"]["terrain_nav"];
  // Pings stamped up to t_{k-1} of the last step reach the estimator: 0 .. 29.5 s, 60 of them.
  EXPECT_EQ(nav["pings"].get<int>(), 60) << m.dump(2);
  EXPECT_EQ(nav["pings_unknown_sensor"].get<int>(), 0);
  // The first ping (t = 0) has no navigation before it to interpolate from, as with a simulated sensor; every
  // other ping gives a fix.
  EXPECT_LE(nav["pings_without_nav"].get<int>(), 1);
  EXPECT_EQ(nav["fixes"].get<int>(), 60 - nav["pings_without_nav"].get<int>());
  EXPECT_EQ(m["estimators"]["pmf"]["fixes"].get<int>(), nav["fixes"].get<int>()) << m.dump(2);
}

TEST(ExternalEquipment, MissingDriverIsNamedAfterTheReadyTimeout) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", scenario("external_dvl.yaml"), "--out", out.string(), "--set",
                      "run.ready_timeout_s=2"},
                     std::chrono::seconds(120));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("participants have not announced themselves: 'dvl_driver' (external participant for sensor 'dvl', "
                          "not started by terrlab: start your driver with --name dvl_driver --domain"),
            std::string::npos)
      << r.output;
}

TEST(ExternalEquipment, ExternalSourceNeedsAParticipantName) {
  const auto out = fresh_dir();
  auto r = run({bin("terrlab"), "run", scenario("external_dvl.yaml"), "--out", out.string(), "--set",
                "sensors.0.external={}"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'sensors.0.external.participant': missing required key"), std::string::npos) << r.output;
  r = run({bin("terrlab"), "run", scenario("external_dvl.yaml"), "--out", out.string(), "--set",
           "sensors.0.external.participant=vehicle_sim"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("external participant name 'vehicle_sim' (sensor 'dvl') is taken"), std::string::npos) << r.output;
}

TEST(Realtime, RunTakesItsSimulatedDurationAndReportsLateSteps) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", scenario("four_participants.yaml"), "--out", out.string(), "--set",
                      "duration_s=3", "--realtime"},
                     std::chrono::seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(out / "metrics.json"));
  ASSERT_TRUE(m["run"].contains("realtime_late_steps")) << m.dump(2);
  const auto late = m["run"]["realtime_late_steps"].get<int>();
  EXPECT_GE(late, 0);
  EXPECT_LE(late, 30);
  EXPECT_NE(r.output.find("realtime: " + std::to_string(late) + " of 31 steps finished late"), std::string::npos) << r.output;
  // Steps 1..30 are paced 0.1 s apart: at least 3 s of wall time; without --realtime this scenario runs
  // 30 steps in well under a second. Startup and shutdown add a few seconds at most.
  std::cout << "wall " << m["run"]["wall_s"] << " s for 3 s simulated, " << late << " late steps\n";
  EXPECT_GE(m["run"]["wall_s"].get<double>(), 2.9);
  EXPECT_LT(m["run"]["wall_s"].get<double>(), 3.0 + 10.0);
}

}  // namespace
}  // namespace terrlab::testing
