/// TerrLab's simulator-2 navigation: the truth moved by a constant 3D translation, with the declared
/// covariance; fixes are not fused; the `ins.translation` section and its errors.
#include "ins_bridge/translation_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/wgs84.h"
#include "ins_bridge/ins_config.h"
#include "ins_bridge/make_nav_model.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab::ins {
namespace {

TEST(TranslationModel, EveryEpochIsTheTruthMovedByTheOffset) {
  TranslationOptions o;
  o.north_m = 40;
  o.east_m = -25;
  o.down_m = 1.5;
  o.horizontal_std_m = 30;
  TranslationModel model(o);
  const auto truth = testing::make_trajectory(testing::turns_and_dives, 1.04, 0.18, 60, 120, 10);
  for (const auto& t : truth) model.add_truth(t);
  for (std::size_t i = truth.size() - 200; i < truth.size(); i += 37) {
    const auto nav = model.nav_at(truth[i].stamp);
    ASSERT_TRUE(nav.has_value());
    const auto d = geo::displacement({truth[i].lat_rad, truth[i].lon_rad}, {nav->lat_rad, nav->lon_rad}, -truth[i].depth_m);
    EXPECT_NEAR(d.north_m, 40.0, 1e-6);
    EXPECT_NEAR(d.east_m, -25.0, 1e-6);
    EXPECT_NEAR(nav->depth_m - truth[i].depth_m, 1.5, 1e-12);
    EXPECT_DOUBLE_EQ(nav->heading_rad, truth[i].attitude.heading);
    EXPECT_DOUBLE_EQ(nav->cov_NE_m2(0, 0), 900.0);
    EXPECT_DOUBLE_EQ(nav->cov_NE_m2(0, 1), 0.0);
    EXPECT_DOUBLE_EQ(nav->north_std_m, 30.0);
  }
  EXPECT_FALSE(model.nav_at(truth.front().stamp).has_value()) << "older than history_s (30 s)";
}

TEST(TranslationModel, PredictionMovesOnWithTheLatestVelocity) {
  TranslationModel model(TranslationOptions{});
  const auto truth = testing::make_trajectory([](double) { return testing::Motion{2.0, 0, 0, 0}; }, 1.0, 0.2, 50, 10, 10);
  for (const auto& t : truth) model.add_truth(t);
  const auto later = model.predict(truth.back().stamp + from_seconds(0.5));
  ASSERT_TRUE(later.has_value());
  const auto d = geo::displacement({truth.back().lat_rad, truth.back().lon_rad}, {later->lat_rad, later->lon_rad}, -50.0);
  EXPECT_NEAR(d.north_m, 1.0, 1e-6);  // 2 m/s north for 0.5 s
  EXPECT_FALSE(model.predict(truth.back().stamp - from_seconds(0.1)).has_value());
}

TEST(TranslationModel, FixesAreCountedAsRejected) {
  TranslationModel model(TranslationOptions{});
  PositionFixSample fix;
  EXPECT_EQ(model.add_fix(fix), FixOutcome::kRejectedInvalid);
  EXPECT_EQ(model.fixes_rejected(), 1u);
  EXPECT_EQ(model.fixes_accepted(), 0u);
}

InsConfig read(const std::string& yaml) {
  auto doc = config::Document::from_string(yaml, "scenario.yaml");
  auto root = doc.root();
  InsConfig c = read_ins_config(root.section("ins"));
  root.finish();
  return c;
}

TEST(TranslationModel, ConfigSectionAndErrors) {
  const auto c = read("ins:\n  model: translation\n  translation: {north_m: 30, east_m: -20, horizontal_std_m: 40}\n");
  EXPECT_EQ(c.model, InsModelKind::kTranslation);
  EXPECT_EQ(c.translation.north_m, 30.0);
  EXPECT_EQ(c.translation.horizontal_std_m, 40.0);
  EXPECT_NE(make_nav_model(c, 1), nullptr);
  try {
    read("ins:\n  model: translation\n  aiding: [pmf]\n");
    FAIL() << "aiding with a translation must be refused";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("aiding"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read("ins:\n  model: translation\n  translation: {horizontal_std_m: -1}\n"), config::Error);
}

}  // namespace
}  // namespace terrlab::ins
