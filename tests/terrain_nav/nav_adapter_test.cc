/// terrain_nav's node adapter without DDS (terrain_nav/node/nav_adapter.h): messages in, PositionFix and
/// FilterSnapshot out per step, stamped at their pings and named after the participant and the estimator;
/// the counters as metrics JSON.
#include <gtest/gtest.h>

#include <vector>

#include "common/dds/step_context.h"
#include "terrain_nav/node/nav_adapter.h"
#include "tests/terrain_nav/nav_sim.h"
#include "tests/terrain_nav/sim_messages.h"

namespace terrlab::nav {
namespace {

using test::nav_message;
using test::ping_message;

dds::StepContext step_of(std::uint64_t k) { return dds::uniform_step(k, std::chrono::seconds(1)); }

TEST(NavAdapter, MapsMessagesToFixesAndSnapshotsAndCountsThem) {
  const test::World world = test::make_world(test::Seabed::kRough, 3);
  const test::SensorSim sensor = test::dvl();
  test::RunSpec run;
  run.pings = 25;
  run.nav_error_NE_m = Eigen::Vector2d(10.0, -8.0);
  const auto samples = test::simulate_run(world, sensor, run, 5);

  NavAdapter::Config config;
  config.estimator.name = "pmf";
  config.estimator.prior_std_m = 30.0;
  config.estimator.half_width_m = 120.0;
  config.estimator.cells = 61;
  config.estimator.snapshot_interval_s = 5.0;
  config.map = world.dtm_map;
  NavAdapter adapter(config, "nav_pmf");

  NavAdapter::Outputs out;
  const std::vector<msg::SensorInfo> infos = {test::sensor_info_message(sensor, msg::SensorType::DVL, 1.0)};
  // Step 0 sees nothing and writes nothing, whatever it is given.
  adapter.step(step_of(0), NavAdapter::Inputs({nav_message(samples[0].nav)}, {ping_message(samples[0].bat)}, infos), out);
  EXPECT_TRUE(out.get<msg::PositionFix>().empty());
  EXPECT_EQ(adapter.fusion().counters().pings, 0U);

  // Step k (1 s macro steps) releases sample k - 1 (stamped 1 ns after (k - 1) s).
  std::vector<msg::PositionFix> fixes;
  std::vector<msg::FilterSnapshot> snapshots;
  for (std::uint64_t k = 1; k <= samples.size(); ++k) {
    const auto& s = samples[k - 1];
    adapter.step(step_of(k),
                 NavAdapter::Inputs({nav_message(s.nav)}, {ping_message(s.bat)}, k == 1 ? infos : std::vector<msg::SensorInfo>{}),
                 out);
    for (const auto& f : out.get<msg::PositionFix>()) fixes.push_back(f);
    for (const auto& f : out.get<msg::FilterSnapshot>()) snapshots.push_back(f);
    out.clear();
  }
  ASSERT_GT(fixes.size(), 20U);
  EXPECT_EQ(fixes.size(), adapter.fusion().counters().fixes);
  EXPECT_EQ(snapshots.size(), adapter.fusion().counters().snapshots);
  EXPECT_GE(snapshots.size(), 4U);
  for (const auto& f : fixes) {
    EXPECT_EQ(f.header().source(), "nav_pmf");
    EXPECT_EQ(f.estimator(), "pmf");
    EXPECT_EQ((f.header().stamp_ns() - 1) % 1'000'000'000, 0) << "a fix is stamped at its ping";
  }
  for (const auto& s : snapshots) EXPECT_EQ(s.estimator(), "pmf");

  const auto metrics = adapter.finish();
  ASSERT_TRUE(metrics.contains("terrain_nav")) << metrics.dump(2);
  const auto& m = metrics["terrain_nav"];
  EXPECT_EQ(m["estimator"], "pmf");
  EXPECT_EQ(m["fixes"], fixes.size());
  EXPECT_EQ(m["snapshots"], snapshots.size());
  EXPECT_EQ(m["pings_without_nav"], 0);
  EXPECT_EQ(m["skipped_out_of_order"], 0);
  ASSERT_TRUE(m["beams_used"].contains("sim")) << m.dump(2);
  EXPECT_GT(m["beams_used"]["sim"].get<int>(), 0);
  // The fields in the order the runner's metrics.json has always shown them.
  std::vector<std::string> keys;
  for (const auto& [key, value] : m.items()) keys.push_back(key);
  EXPECT_EQ(keys.front(), "estimator");
  EXPECT_EQ(keys.back(), "beams_used");
  EXPECT_EQ(keys.size(), 21U);
}

}  // namespace
}  // namespace terrlab::nav
