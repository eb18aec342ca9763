// Real surveys with holes: land, swath gaps, background maps (nodata_fill.h and terrain.truth.nodata,
// terrain.dtm.background), on synthetic islands and swath footprints written by GDAL and on the
// Medes survey of ../shared/data (islands as nodata).
#include "common/terrain/nodata_fill.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "common/config/config.h"
#include "common/terrain/bullet_heightfield.h"
#include "common/terrain/gdal_raster.h"
#include "common/terrain/terrain_config.h"
#include "common/terrain/terrain_error.h"
#include "common/terrain/triangle_mesh.h"
#include "tests/terrain/survey_rasters.h"
#include "tests/terrain/temp_dir.h"
#include "tests/terrain/test_grids.h"

namespace terrlab::terrain {
namespace {

namespace fs = std::filesystem;
using testing::SurveyShape;
using testing::TempDir;

TerrainConfig parse(const std::string& yaml) {
  auto doc = config::Document::from_string(yaml, "survey.yaml");
  auto root = doc.root();
  TerrainConfig c = read_terrain_config(root.section("terrain"));
  root.finish();
  return c;
}

std::string config_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

std::size_t count_below(const Grid& g, float depth_m) {
  std::size_t n = 0;
  for (float d : g.depth_data()) n += d < depth_m ? 1 : 0;
  return n;
}

TEST(NodataFill, ConstantFillsOnlyTheHoles) {
  auto g = testing::make_grid(20, 30, 5.0, 5.0, testing::smooth_surface);
  for (int r = 5; r < 9; ++r) {
    for (int c = 10; c < 15; ++c) g->set_depth_m(r, c, Grid::kNoData);
  }
  const float before = g->depth_m(0, 0);
  EXPECT_EQ(fill_nodata_constant(*g, -2.0F), 20U);
  EXPECT_EQ(g->nodata_count(), 0U);
  EXPECT_FLOAT_EQ(g->depth_m(6, 12), -2.0F);
  EXPECT_FLOAT_EQ(g->depth_m(0, 0), before);
}

TEST(NodataFill, SmoothFillOfASwathFootprintIsCompleteDeterministicAndBounded) {
  // 70 % of the raster empty: a 12-node diagonal band of data.
  auto g = testing::make_grid(60, 60, 10.0, 10.0, testing::smooth_surface);
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 60; ++c) {
      if (std::abs(r - c) > 6) g->set_depth_m(r, c, Grid::kNoData);
    }
  }
  const double share = static_cast<double>(g->nodata_count()) / static_cast<double>(g->geometry().node_count());
  ASSERT_GT(share, 0.5);
  const auto [lo, hi] = g->depth_range_m();
  Grid a = *g, b = *g;
  const std::size_t holes = g->nodata_count();
  EXPECT_EQ(fill_nodata_smooth(a), holes);
  fill_nodata_smooth(b);
  EXPECT_EQ(a.nodata_count(), 0U);
  EXPECT_EQ(a.depth_data(), b.depth_data());
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 60; ++c) {
      if (std::abs(r - c) <= 6) {
        EXPECT_EQ(a.depth_m(r, c), g->depth_m(r, c));
      }
      EXPECT_GE(a.depth_m(r, c), lo - 1e-3);
      EXPECT_LE(a.depth_m(r, c), hi + 1e-3);
    }
  }
  Grid empty = *g;
  for (float& d : empty.depth_data()) d = Grid::kNoData;
  EXPECT_THROW(fill_nodata_smooth(empty), TerrainError);
}

TEST(NodataFill, BackgroundInAnotherCrsFillsTheHolesWithItsStd) {
  TempDir dir("nodata_bg");
  const std::string survey = testing::write_utm_survey(dir.file("swath.tif"), SurveyShape::kSwath);
  const std::string background = testing::write_geographic_background(dir.file("regional.tif"), 5.0);
  ASSERT_FALSE(survey.empty());
  ASSERT_FALSE(background.empty());
  const TerrainConfig c = parse("terrain:\n  truth: {source: file, path: " + survey + ", nodata: fill}\n");
  Grid g = *build_truth_as_surveyed(c, 1);
  g.set_uniform_node_std_m(0.5F);
  const std::size_t holes = g.nodata_count();
  ASSERT_GT(holes, g.geometry().node_count() / 2);
  const Grid surveyed = g;
  EXPECT_EQ(fill_nodata_from_background(g, read_raster(background), 3.0F), holes);
  EXPECT_EQ(g.nodata_count(), 0U);
  ASSERT_TRUE(g.has_node_std_per_node());
  // The background is the same seabed 5 m deeper on 40 m geographic cells: compare with the seabed
  // function at the node's UTM position (PROJ through OGR).
  OGRSpatialReference utm, geo;
  utm.importFromEPSG(32631);
  geo.importFromEPSG(4326);
  utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> to_utm(OGRCreateCoordinateTransformation(&geo, &utm));
  ASSERT_TRUE(to_utm);
  double worst = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (int r = 0; r < g.rows(); ++r) {
    for (int col = 0; col < g.cols(); ++col) {
      if (std::isnan(surveyed.depth_m(r, col))) {
        EXPECT_FLOAT_EQ(g.node_std_m(r, col), 3.0F);
        const GeoPoint q = g.frame().to_geodetic(g.node_position(r, col));
        double x = q.lon_rad * 180.0 / M_PI, y = q.lat_rad * 180.0 / M_PI;
        ASSERT_TRUE(to_utm->Transform(1, &x, &y));
        const double expected = testing::survey_depth_m(x - 517000.0, y - 4657000.0) + 5.0;
        worst = std::max(worst, std::abs(g.depth_m(r, col) - expected));
        sum2 += (g.depth_m(r, col) - expected) * (g.depth_m(r, col) - expected);
        ++n;
      } else {
        EXPECT_EQ(g.depth_m(r, col), surveyed.depth_m(r, col));
        EXPECT_FLOAT_EQ(g.node_std_m(r, col), 0.5F);
      }
    }
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(n));
  // Bilinear on 40 m cells: largest at the kinks of the seabed where it shoals toward the islands.
  std::cout << "background fill: " << n << " nodes, difference to the seabed RMS " << rms << " m, worst " << worst
            << " m (40 m background cells)\n";
  EXPECT_LT(rms, 0.5);
  EXPECT_LT(worst, 5.0);
}

TEST(TruthNodata, HolesWithoutAPolicyAreAnErrorNamingTheKeyAndTheCount) {
  TempDir dir("nodata_error");
  const std::string survey = testing::write_utm_survey(dir.file("islands.tif"), SurveyShape::kIslands);
  const TerrainConfig c = parse("terrain:\n  truth:\n    source: file\n    path: " + survey + "\n");
  EXPECT_EQ(c.truth.nodata, NodataPolicy::kError);
  const std::size_t holes = build_truth_as_surveyed(c, 1)->nodata_count();
  ASSERT_GT(holes, 100U);
  const std::string e = config_error([&] { build_truth(c, 1); });
  EXPECT_NE(e.find("survey.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'terrain.truth.nodata'"), std::string::npos) << e;
  EXPECT_NE(e.find(std::to_string(holes) + " of "), std::string::npos) << e;
  EXPECT_NE(e.find("land"), std::string::npos) << e;
  // The scenario loader's check is the same.
  EXPECT_EQ(config_error([&] { validate_terrain(c); }), e);
  // A survey without holes needs no policy.
  const std::string full = testing::write_utm_survey(dir.file("full.tif"), SurveyShape::kFull);
  EXPECT_NO_THROW(validate_terrain(parse("terrain:\n  truth: {source: file, path: " + full + "}\n")));
}

TEST(TruthNodata, LandIsSolidForTheMeshAndTheHeightfield) {
  TempDir dir("nodata_land");
  const std::string survey = testing::write_utm_survey(dir.file("islands.tif"), SurveyShape::kIslands);
  const TerrainConfig c = parse("terrain:\n  truth: {source: file, path: " + survey + ", nodata: land}\n");
  const auto surveyed = build_truth_as_surveyed(c, 1);
  const auto truth = build_truth(c, 1);
  EXPECT_EQ(truth->nodata_count(), 0U);
  EXPECT_EQ(count_below(*truth, -1.999F), surveyed->nodata_count());
  EXPECT_FLOAT_EQ(truth->depth_range_m().first, -2.0F);
  EXPECT_NE(truth->source().find("land"), std::string::npos) << truth->source();
  // Every cell gives two triangles (the coast is a wall, not a hole) and Bullet needs no hole fill.
  const TriangleMesh mesh = build_triangle_mesh(*truth);
  EXPECT_EQ(mesh.triangle_count(), 2U * static_cast<std::size_t>((truth->rows() - 1) * (truth->cols() - 1)));
  const BulletHeightfield h = build_bullet_heightfield(*truth);
  EXPECT_DOUBLE_EQ(h.min_height, -2.0);
  // land_elevation_m moves it.
  const TerrainConfig high =
      parse("terrain:\n  truth: {source: file, path: " + survey + ", nodata: land, land_elevation_m: 5}\n");
  EXPECT_FLOAT_EQ(build_truth(high, 1)->depth_range_m().first, -5.0F);
}

TEST(TruthNodata, FillMakesASwathSurveyUsableAndTheDtmKeepsItsHoles) {
  TempDir dir("nodata_fill");
  const std::string survey = testing::write_utm_survey(dir.file("swath.tif"), SurveyShape::kSwath);
  const std::string background = testing::write_geographic_background(dir.file("regional.tif"), 5.0);
  // Smooth fill alone.
  const TerrainConfig smooth = parse("terrain:\n  truth: {source: file, path: " + survey + ", nodata: fill}\n"
                                     "  dtm: {from: truth, spacing_m: 10, node_std_m: 0}\n");
  const auto surveyed = build_truth_as_surveyed(smooth, 1);
  ASSERT_GT(surveyed->nodata_count(), surveyed->geometry().node_count() / 2);
  const auto truth = build_truth(smooth, 1);
  EXPECT_EQ(truth->nodata_count(), 0U);
  EXPECT_NO_THROW(build_bullet_heightfield(*truth));
  // The filters' DTM is made from the survey, not from the fill: same holes.
  const auto dtm = build_dtm(smooth, *truth, 1);
  EXPECT_GT(dtm->nodata_count(), dtm->geometry().node_count() / 2);
  // With a background: filled from it where it has data (5 m deeper there, so visible).
  const TerrainConfig bg = parse("terrain:\n  truth: {source: file, path: " + survey +
                                 ", nodata: fill, background: {path: " + background + "}}\n");
  const auto truth_bg = build_truth(bg, 1);
  EXPECT_EQ(truth_bg->nodata_count(), 0U);
  EXPECT_NE(truth_bg->source().find("from background"), std::string::npos) << truth_bg->source();
  std::size_t deeper = 0;
  for (std::size_t i = 0; i < surveyed->depth_data().size(); ++i) {
    if (std::isnan(surveyed->depth_data()[i])) deeper += truth_bg->depth_data()[i] > truth->depth_data()[i] + 2.0F ? 1 : 0;
  }
  EXPECT_GT(deeper, surveyed->nodata_count() / 2);
}

TEST(DtmBackground, FillsTheFiltersHolesWithTheLargerStd) {
  TempDir dir("dtm_bg");
  const std::string survey = testing::write_utm_survey(dir.file("islands.tif"), SurveyShape::kIslands);
  const std::string background = testing::write_geographic_background(dir.file("regional.tif"));
  const std::string head = "terrain:\n  truth: {source: file, path: " + survey + ", nodata: land}\n";
  const TerrainConfig plain = parse(head + "  dtm: {from: file, path: " + survey + ", node_std_m: 0.5}\n");
  const auto truth = build_truth(plain, 1);
  const auto holes = build_dtm(plain, *truth, 1);
  ASSERT_GT(holes->nodata_count(), 100U);
  const TerrainConfig c = parse(head + "  dtm: {from: file, path: " + survey +
                                ", node_std_m: 0.5, background: {path: " + background + ", node_std_m: 4}}\n");
  EXPECT_DOUBLE_EQ(c.dtm.background_node_std_m, 4.0);
  const auto dtm = build_dtm(c, *truth, 1);
  EXPECT_EQ(dtm->nodata_count(), 0U);
  ASSERT_TRUE(dtm->has_node_std_per_node());
  for (std::size_t i = 0; i < dtm->depth_data().size(); ++i) {
    EXPECT_FLOAT_EQ(dtm->node_std_data()[i], std::isnan(holes->depth_data()[i]) ? 4.0F : 0.5F);
  }
  EXPECT_NO_THROW(validate_terrain(c));
}

TEST(TruthNodata, KeysOutOfPlaceAreErrors) {
  TempDir dir("nodata_keys");
  const std::string survey = testing::write_utm_survey(dir.file("islands.tif"), SurveyShape::kIslands);
  const std::string p = "terrain:\n  truth: {source: file, path: " + survey;
  auto err = [&](const std::string& yaml) { return config_error([&] { parse(yaml); }); };
  EXPECT_NE(err(p + ", nodata: sea}\n").find("key 'terrain.truth.nodata'"), std::string::npos);
  EXPECT_NE(err(p + ", nodata: fill, land_elevation_m: 3}\n").find("only with nodata: land"), std::string::npos);
  EXPECT_NE(err(p + ", nodata: land, background: {path: " + survey + "}}\n").find("only with nodata: fill"),
            std::string::npos);
  EXPECT_NE(err("terrain:\n  truth: {source: synthetic, nodata: land}\n").find("only with source: file"),
            std::string::npos);
  EXPECT_NE(err(p + ", nodata: fill, background: {path: missing.tif}}\n").find("key 'terrain.truth.background.path'"),
            std::string::npos);
  const TerrainConfig junk_bg = parse(p + ", nodata: fill, background: {path: " + dir.write("junk.tif", "junk") + "}}\n");
  EXPECT_NE(config_error([&] { validate_terrain(junk_bg); }).find("terrain.truth.background.path"), std::string::npos);
}

TEST(TruthNodata, TheResolvedSectionReadsBackAsIs) {
  // What the runner hands each participant: the section with every default filled in.
  TempDir dir("nodata_resolved");
  const std::string survey = testing::write_utm_survey(dir.file("swath.tif"), SurveyShape::kSwath);
  for (const char* policy : {"error", "land", "fill"}) {
    auto doc = config::Document::from_string(
        "terrain:\n  truth: {source: file, path: " + survey + ", nodata: " + policy + "}\n", "survey.yaml");
    auto root = doc.root();
    read_terrain_config(root.section("terrain"));
    root.finish();
    const std::string resolved = doc.resolved_text();
    EXPECT_EQ(resolved.find("land_elevation_m") != std::string::npos, std::string(policy) == "land") << resolved;
    EXPECT_NO_THROW(parse(resolved)) << policy << ":\n" << resolved;
  }
}

TEST(TruthNodata, MedesIslandsAsLand) {
  const std::string medes = testing::shared_data("medes/medes_bathy_10m_utm31n.asc");
  if (medes.empty()) GTEST_SKIP() << "no ../shared/data/medes";
  const std::string e = config_error([&] { validate_terrain(parse("terrain:\n  truth: {source: file, path: " + medes + "}\n")); });
  EXPECT_NE(e.find("key 'terrain.truth.nodata'"), std::string::npos) << e;
  const TerrainConfig c = parse("terrain:\n  truth: {source: file, path: " + medes + ", nodata: land}\n"
                                "  dtm: {from: truth, spacing_m: 10, node_std_m: 0.3}\n");
  const auto surveyed = build_truth_as_surveyed(c, 1);
  const auto truth = build_truth(c, 1);
  std::cout << "Medes: " << surveyed->nodata_count() << " of " << surveyed->geometry().node_count()
            << " nodes without data (land), " << truth->source() << "\n";
  EXPECT_GT(surveyed->nodata_count(), 100U);
  EXPECT_EQ(truth->nodata_count(), 0U);
  EXPECT_NO_THROW(build_bullet_heightfield(*truth));
  const auto dtm = build_dtm(c, *truth, 1);
  EXPECT_GT(dtm->nodata_count(), 0U);
  // Smooth fill of the islands as well.
  const auto filled = build_truth(parse("terrain:\n  truth: {source: file, path: " + medes + ", nodata: fill}\n"), 1);
  EXPECT_EQ(filled->nodata_count(), 0U);
}

TEST(TruthNodata, NavoBagSwathWithMostlyNodataIsFilled) {
  // The NAVOCEANO BAG: a multibeam survey whose raster is more than half empty. Gridded at 10 m as in
  // scenarios/navo_swath.yaml (at its native 2 m, 2.3 M nodes, the fill took 21-31 s on this machine).
  const std::string bag = testing::shared_data("navo_bag/JD211_public_Release_1-4_UTM.bag");
  if (bag.empty()) GTEST_SKIP() << "no ../shared/data/navo_bag";
  const TerrainConfig c = parse("terrain:\n  truth: {source: file, path: " + bag + ", spacing_m: 10, nodata: fill}\n"
                                "  dtm: {from: truth, spacing_m: 10, node_std_m: 0.3}\n");
  const auto surveyed = build_truth_as_surveyed(c, 1);
  const double share = static_cast<double>(surveyed->nodata_count()) / static_cast<double>(surveyed->geometry().node_count());
  const auto t0 = std::chrono::steady_clock::now();
  const auto truth = build_truth(c, 1);
  const double fill_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "NAVO BAG: " << surveyed->rows() << " x " << surveyed->cols() << " nodes, " << 100.0 * share
            << " % without data; truth with the fill built in " << fill_s << " s (read + grid + fill)\n";
  EXPECT_GT(share, 0.5);
  EXPECT_EQ(truth->nodata_count(), 0U);
  const auto [lo, hi] = truth->depth_range_m();
  const auto [slo, shi] = surveyed->depth_range_m();
  EXPECT_GE(lo, slo - 1e-3);  // inverse-distance fill stays within the data's range
  EXPECT_LE(hi, shi + 1e-3);
  const auto dtm = build_dtm(c, *truth, 1);
  EXPECT_GT(static_cast<double>(dtm->nodata_count()) / static_cast<double>(dtm->geometry().node_count()), 0.4);
}

}  // namespace
}  // namespace terrlab::terrain
