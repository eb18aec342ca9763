/// The navigation solution at a ping's stamp, as terrain_nav, the report and the PCRB all take it.
#include "terrain_nav/nav_interpolation.h"

#include <gtest/gtest.h>

#include <deque>
#include <numbers>
#include <vector>

namespace terrlab::nav {
namespace {

Nav at(std::int64_t stamp_ns, double lat, double heading, double north_std) {
  Nav n;
  n.stamp_ns = stamp_ns;
  n.lat_rad = lat;
  n.lon_rad = -2.1;
  n.depth_m = 30.0;
  n.attitude = Euler{0.0, 0.0, heading};
  n.cov_NE_m2 = Eigen::Matrix2d::Identity() * north_std * north_std;
  n.fixes_accepted = static_cast<std::uint32_t>(stamp_ns / 100);
  return n;
}

const std::deque<Nav> kNavs = {at(0, 0.6, 3.1, 1.0), at(100, 0.6000001, -3.1, 2.0), at(200, 0.6000002, -3.0, 3.0)};

TEST(NavInterpolation, BetweenSamplesLinearTheShortWayWithTheNearerSamplesStatistics) {
  const auto n = nav_at(kNavs, 25);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->stamp_ns, 25);
  EXPECT_NEAR(n->lat_rad, 0.600000025, 1e-15);
  EXPECT_NEAR(n->attitude.heading, 3.1 + 0.25 * (2 * std::numbers::pi - 6.2), 1e-12) << "across pi";
  EXPECT_EQ(n->cov_NE_m2(0, 0), 1.0) << "the nearer sample's";
  EXPECT_EQ(n->fixes_accepted, 0U);
  const auto later = nav_at(kNavs, 75);
  ASSERT_TRUE(later);
  EXPECT_EQ(later->cov_NE_m2(0, 0), 4.0);
  EXPECT_EQ(later->fixes_accepted, 1U);
}

TEST(NavInterpolation, OnASampleItselfAfterTheLastItHeldNothingBeforeTheFirst) {
  // On a sample: the end of the interval before it (fraction 1), so the sample up to the last bits.
  for (const Nav& s : kNavs) {
    const auto n = nav_at(kNavs, s.stamp_ns);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->lat_rad, s.lat_rad);
    EXPECT_NEAR(n->attitude.heading, s.attitude.heading, 1e-15);
    EXPECT_EQ(n->cov_NE_m2, s.cov_NE_m2);
    EXPECT_EQ(n->fixes_accepted, s.fixes_accepted);
  }
  const auto held = nav_at(std::vector<Nav>(kNavs.begin(), kNavs.end()), 260);
  ASSERT_TRUE(held);
  EXPECT_EQ(held->stamp_ns, 260) << "restamped";
  EXPECT_EQ(held->lat_rad, kNavs.back().lat_rad);
  EXPECT_FALSE(nav_at(kNavs, -1));
  EXPECT_FALSE(nav_at(std::vector<Nav>{}, 0));
}

}  // namespace
}  // namespace terrlab::nav
