/// The terrain_nav node's step logic without DDS (terrain_nav/node/ping_fusion.h): each ping fused at the
/// navigation interpolated to its stamp, held back until the Nav after it (or until the navigation has gone
/// quiet), the pings that cannot be fused counted, navigation jumps handed to the navigator, the snapshot
/// cadence, and the Nav buffer kept short.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "terrain_nav/nav_interpolation.h"
#include "terrain_nav/node/nav_messages.h"
#include "terrain_nav/node/ping_fusion.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

EstimatorConfig pmf_config() {
  EstimatorConfig c;
  c.name = "pmf";
  c.algorithm = Algorithm::kPmf2d;
  c.prior_std_m = 30.0;
  c.half_width_m = 120.0;
  c.cells = 61;
  c.snapshot_interval_s = 5.0;
  return c;
}

class PingFusionTest : public ::testing::Test {
 protected:
  PingFusionTest() : world_(test::make_world(test::Seabed::kRough, 3)), sensor_(test::dvl()) {
    test::RunSpec run;
    run.pings = 30;
    run.nav_error_NE_m = Eigen::Vector2d(10.0, -8.0);
    samples_ = test::simulate_run(world_, sensor_, run, 5);
  }

  /// The Nav of sample i, and ping i stamped half a second after it (between Nav i and Nav i + 1).
  Nav nav(std::size_t i) const { return samples_[i].nav; }
  Bat ping(std::size_t i) const {
    Bat b = samples_[i].bat;
    b.stamp_ns += kSecond / 2;
    return b;
  }

  test::World world_;
  test::SensorSim sensor_;
  std::vector<test::Sample> samples_;
};

TEST_F(PingFusionTest, PingWaitsForTheNavAfterItAndIsFusedAtTheInterpolatedNav) {
  PingFusion fusion(pmf_config(), world_.dtm_map);
  fusion.add_sensor("sim", sensor_.model);
  fusion.add_nav(nav(0));
  fusion.add_ping(ping(0));
  EXPECT_TRUE(fusion.fuse(nav(0).stamp_ns).empty());
  EXPECT_EQ(fusion.held_pings(), 1U);
  EXPECT_EQ(fusion.counters().pings, 0U);

  fusion.add_nav(nav(1));
  const auto fused = fusion.fuse(nav(1).stamp_ns);
  ASSERT_EQ(fused.size(), 1U);
  EXPECT_EQ(fusion.held_pings(), 0U);
  EXPECT_EQ(fused[0].fix.stamp_ns, ping(0).stamp_ns);

  // The same as the navigator given the navigation interpolated to the ping's stamp.
  TerrainNavigator reference(pmf_config(), world_.dtm_map);
  reference.navigation_sample(nav(0), nav(1));
  const auto expected = reference.process(*nav_at(std::vector<Nav>{nav(0), nav(1)}, ping(0).stamp_ns), ping(0), sensor_.model);
  ASSERT_TRUE(expected);
  EXPECT_EQ(fused[0].fix.lat_rad, expected->lat_rad);
  EXPECT_EQ(fused[0].fix.lon_rad, expected->lon_rad);
  EXPECT_EQ(fused[0].fix.cov_NED_m2, expected->cov_NED_m2);
}

TEST_F(PingFusionTest, QuietNavigationReleasesThePingAtTheLatestNav) {
  PingFusion fusion(pmf_config(), world_.dtm_map);
  fusion.add_sensor("sim", sensor_.model);
  fusion.add_nav(nav(0));
  fusion.add_ping(ping(0));
  // Held while the latest Nav is less than kMaxNavGapNs old at the step's input time...
  EXPECT_TRUE(fusion.fuse(nav(0).stamp_ns + PingFusion::kMaxNavGapNs - 1).empty());
  EXPECT_EQ(fusion.held_pings(), 1U);
  // ...then fused with it as is.
  const auto fused = fusion.fuse(nav(0).stamp_ns + PingFusion::kMaxNavGapNs);
  ASSERT_EQ(fused.size(), 1U);
  TerrainNavigator reference(pmf_config(), world_.dtm_map);
  Nav held = nav(0);
  held.stamp_ns = ping(0).stamp_ns;
  const auto expected = reference.process(held, ping(0), sensor_.model);
  ASSERT_TRUE(expected);
  EXPECT_EQ(fused[0].fix.lat_rad, expected->lat_rad);
  EXPECT_EQ(fused[0].fix.lon_rad, expected->lon_rad);
}

TEST_F(PingFusionTest, PingsThatCannotBeFusedAreCountedAndDropped) {
  EstimatorConfig c = pmf_config();
  c.sensors = {"sim"};
  PingFusion fusion(c, world_.dtm_map);
  // No Nav at all, then a ping before the first Nav: both "without nav".
  fusion.add_ping(ping(0));
  EXPECT_TRUE(fusion.fuse(0).empty());
  fusion.add_nav(nav(2));
  fusion.add_nav(nav(3));
  fusion.add_ping(ping(1));
  EXPECT_TRUE(fusion.fuse(nav(3).stamp_ns).empty());
  EXPECT_EQ(fusion.counters().pings_without_nav, 2U);
  // A ping between Navs but of a sensor without SensorInfo.
  fusion.add_ping(ping(2));
  EXPECT_TRUE(fusion.fuse(nav(3).stamp_ns).empty());
  EXPECT_EQ(fusion.counters().pings_unknown_sensor, 1U);
  // A sensor the estimator does not use never enters.
  Bat other = ping(2);
  other.sensor = "mbes";
  fusion.add_ping(other);
  EXPECT_EQ(fusion.held_pings(), 0U);
  EXPECT_EQ(fusion.counters().pings, 3U);
  EXPECT_EQ(fusion.counters().fixes, 0U);
}

TEST_F(PingFusionTest, AFixFusedByTheInsIsANavigationJump) {
  PingFusion fusion(pmf_config(), world_.dtm_map);
  fusion.add_nav(nav(0));
  fusion.add_nav(nav(1));
  EXPECT_EQ(fusion.counters().navigation_jumps, 0U);
  Nav jumped = nav(2);
  jumped.fixes_accepted = 1;
  jumped.lat_rad += 1e-5;  // about 1.1 m north beyond the motion
  fusion.add_nav(jumped);
  EXPECT_EQ(fusion.counters().navigation_jumps, 1U);
}

TEST_F(PingFusionTest, SnapshotsComeWithTheFirstUpdateThenEverySnapshotInterval) {
  PingFusion fusion(pmf_config(), world_.dtm_map);
  fusion.add_sensor("sim", sensor_.model);
  std::vector<std::int64_t> snapshot_stamps;
  std::size_t fixes = 0;
  fusion.add_nav(nav(0));
  for (std::size_t i = 0; i + 1 < samples_.size(); ++i) {
    // One step per second: the Nav of this second and the ping half a second before it.
    fusion.add_nav(nav(i + 1));
    fusion.add_ping(ping(i));
    for (const auto& f : fusion.fuse(nav(i + 1).stamp_ns)) {
      ++fixes;
      if (f.snapshot) {
        EXPECT_TRUE(f.fix.updated);
        snapshot_stamps.push_back(f.fix.stamp_ns);
      }
    }
    // Only the Nav around the oldest held ping (and none older than needed) is kept.
    EXPECT_LE(fusion.kept_navs(), 3U);
  }
  EXPECT_GT(fixes, 20U);
  ASSERT_GE(snapshot_stamps.size(), 4U);
  EXPECT_EQ(fusion.counters().snapshots, snapshot_stamps.size());
  for (std::size_t k = 1; k < snapshot_stamps.size(); ++k) {
    const std::int64_t gap = snapshot_stamps[k] - snapshot_stamps[k - 1];
    EXPECT_GE(gap, 5 * kSecond);
    EXPECT_LT(gap, 6 * kSecond);  // pings at 1 Hz: the first ping at or after the interval
  }
}

}  // namespace
}  // namespace terrlab::nav
