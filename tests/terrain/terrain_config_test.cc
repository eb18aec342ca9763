// The scenario's terrain: section: defaults, every key read, file:line errors, relative paths and
// globs, determinism of the truth and the DTM from the seed, and the Monterey tiles as a truth.
#include "common/terrain/terrain_config.h"

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/config/config.h"
#include "tests/terrain/temp_dir.h"

namespace terrlab::terrain {
namespace {

namespace fs = std::filesystem;

TerrainConfig parse(const std::string& yaml, const std::string& name = "scenario.yaml") {
  auto doc = config::Document::from_string(yaml, name);
  auto root = doc.root();
  TerrainConfig c = read_terrain_config(root.section("terrain"));
  root.finish();
  return c;
}

/// The message of the config::Error that parsing throws ("" if none).
std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

const char* kSmall = R"(
terrain:
  truth:
    source: synthetic
    origin: {lat_deg: 59.4, lon_deg: 10.5}
    synthetic:
      size_north_m: 400
      size_east_m: 300
      spacing_m: 5
      base_depth_m: 120
      fractal: {amplitude_m: 4, roughness: 0.6, wavelength_m: 200}
      seamounts: [{north_m: 10, east_m: -20, height_m: 30, radius_m: 50}]
      canyons: [{start: {north_m: -100, east_m: 0}, end: {north_m: 100, east_m: 50}, depth_m: 10, width_m: 40}]
      ridge_fields: [{region: {north_min_m: -150, north_max_m: -50, east_min_m: -100, east_max_m: 100}, count: 3, height_m: 5, width_m: 30}]
      plains: [{region: {north_min_m: 120, north_max_m: 190, east_min_m: -140, east_max_m: -60}, depth_m: 140, taper_m: 10}]
      parallel_ridges: [{region: {north_min_m: 120, north_max_m: 190, east_min_m: 60, east_max_m: 140}, depth_m: 130, amplitude_m: 3, wavelength_m: 40, azimuth_deg: 90, taper_m: 10}]
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.3, node_correlation: 0.2, interpolation: bicubic}
)";

TEST(TerrainConfig, DefaultsAreASyntheticTruthAndASimulatedDtm) {
  const TerrainConfig c = parse("terrain: {}\n");
  EXPECT_EQ(c.truth.source, TruthSource::kSynthetic);
  EXPECT_EQ(c.dtm.from, DtmSource::kTruth);
  EXPECT_EQ(c.dtm.spacing_m.value(), 10.0);
  EXPECT_EQ(c.dtm.node_std_m, 0.5);
  EXPECT_EQ(c.dtm.node_correlation, 0.0);
  EXPECT_EQ(c.dtm.interpolation, Interpolation::kBilinear);
  EXPECT_EQ(c.truth.synthetic.size_north_m, SyntheticSeabedSpec{}.size_north_m);
  EXPECT_FALSE(c.truth.origin_lat_deg.has_value());
}

TEST(TerrainConfig, ReadsEveryKey) {
  const TerrainConfig c = parse(kSmall);
  const SyntheticSeabedSpec& s = c.truth.synthetic;
  EXPECT_EQ(*c.truth.origin_lat_deg, 59.4);
  EXPECT_EQ(*c.truth.origin_lon_deg, 10.5);
  EXPECT_EQ(s.size_north_m, 400);
  EXPECT_EQ(s.size_east_m, 300);
  EXPECT_EQ(s.spacing_m, 5);
  EXPECT_EQ(s.base_depth_m, 120);
  EXPECT_EQ(s.fractal.roughness, 0.6);
  ASSERT_EQ(s.seamounts.size(), 1U);
  EXPECT_EQ(s.seamounts[0].east_m, -20);
  ASSERT_EQ(s.canyons.size(), 1U);
  EXPECT_EQ(s.canyons[0].end.east_m, 50);
  ASSERT_EQ(s.ridge_fields.size(), 1U);
  EXPECT_EQ(s.ridge_fields[0].count, 3);
  EXPECT_EQ(s.ridge_fields[0].region.north_min_m, -150);
  ASSERT_EQ(s.plains.size(), 1U);
  EXPECT_EQ(s.plains[0].depth_m, 140);
  ASSERT_EQ(s.parallel_ridges.size(), 1U);
  EXPECT_NEAR(s.parallel_ridges[0].azimuth_rad, M_PI / 2, 1e-15);
  EXPECT_EQ(c.dtm.interpolation, Interpolation::kBicubic);
  EXPECT_EQ(c.dtm.node_correlation, 0.2);
}

TEST(TerrainConfig, ErrorsNameTheKeyAndTheLine) {
  EXPECT_EQ(error_of("terrain:\n  truth: {source: lidar}\n"),
            "scenario.yaml:2: key 'terrain.truth.source': must be one of [synthetic, file], got 'lidar'");
  EXPECT_EQ(error_of("terrain:\n  dtm:\n    node_std_m: -1\n"),
            "scenario.yaml:3: key 'terrain.dtm.node_std_m': must be >= 0, got -1");
  EXPECT_EQ(error_of("terrain:\n  dtm: {interpolation: cubic}\n"),
            "scenario.yaml:2: key 'terrain.dtm.interpolation': must be one of [nearest, bilinear, bicubic], got 'cubic'");
  EXPECT_NE(error_of("terrain:\n  dtm: {node_correlation: 1}\n").find("terrain.dtm.node_correlation"), std::string::npos);
  EXPECT_NE(error_of("terrain:\n  truth:\n    synthetic: {size_north_m: 20000}\n").find("scenario.yaml:3: key 'terrain.truth.synthetic.size_north_m'"),
            std::string::npos);
  EXPECT_NE(error_of("terrain:\n  truth:\n    synthetic:\n      fractal: {roughness: 1}\n").find("scenario.yaml:4: key 'terrain.truth.synthetic.fractal.roughness'"),
            std::string::npos);
  EXPECT_NE(error_of("terrain:\n  truth:\n    synthetic:\n      plains: [{depth_m: 3}]\n").find("key 'terrain.truth.synthetic.plains.0.region': missing required key"),
            std::string::npos);
  EXPECT_NE(error_of("terrain:\n  truth:\n    synthtic: {}\n").find("scenario.yaml:3: key 'terrain.truth.synthtic': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("terrain:\n  truth: {source: file}\n").find("key 'terrain.truth.path': missing required key"), std::string::npos);
  EXPECT_NE(error_of("terrain:\n  truth: {source: synthetic, path: a.tif}\n").find("key 'terrain.truth.path': only with source: file"),
            std::string::npos);
  EXPECT_NE(error_of("terrain:\n  truth:\n    origin: {lat_deg: 95, lon_deg: 0}\n").find("terrain.truth.origin.lat_deg"), std::string::npos);
}

TEST(TerrainConfig, MissingFileIsAnErrorNamingIt) {
  const std::string e = error_of("terrain:\n  truth:\n    source: file\n    path: /nonexistent/seabed.tif\n");
  EXPECT_EQ(e, "scenario.yaml:4: key 'terrain.truth.path': no such file: /nonexistent/seabed.tif");
  const std::string g = error_of("terrain:\n  dtm:\n    from: file\n    path: [/tmp/terrlab_no_such_dir_xyz/*.tif]\n");
  EXPECT_NE(g.find("scenario.yaml:4: key 'terrain.dtm.path': no such folder: /tmp/terrlab_no_such_dir_xyz"), std::string::npos) << g;
}

TEST(TerrainConfig, RelativePathsAreRelativeToTheScenarioFileFolder) {
  testing::TempDir dir("terrain_config_rel");
  fs::create_directories(dir.file("data"));
  dir.write("data/b.tif", "x");
  dir.write("data/a.tif", "x");
  dir.write("data/c.asc", "x");
  fs::create_directories(dir.file("scenarios"));
  const std::string scenario = dir.write("scenarios/s.yaml",
                                         "terrain:\n  truth: {source: file, path: [../data/*.tif, ../data/c.asc, ../data/a.tif]}\n");
  auto doc = config::Document::from_file(scenario);
  const TerrainConfig c = read_terrain_config(doc.root().section("terrain"));
  ASSERT_EQ(c.truth.paths.size(), 3U);  // glob sorted, duplicates dropped
  EXPECT_EQ(c.truth.paths[0], fs::path(dir.file("data/a.tif")));
  EXPECT_EQ(c.truth.paths[1], fs::path(dir.file("data/b.tif")));
  EXPECT_EQ(c.truth.paths[2], fs::path(dir.file("data/c.asc")));

  // An explicit base directory wins over the file's folder.
  auto doc2 = config::Document::from_string("terrain:\n  dtm: {from: file, path: data/c.asc}\n", "generated.yaml");
  const TerrainConfig c2 = read_terrain_config(doc2.root().section("terrain"), dir.file(""));
  ASSERT_EQ(c2.dtm.paths.size(), 1U);
  EXPECT_EQ(c2.dtm.paths[0], fs::path(dir.file("data/c.asc")));
  EXPECT_FALSE(c2.dtm.spacing_m.has_value());  // a survey keeps its native spacing by default
}

TEST(TerrainConfig, SyntheticTruthAndDtmAreDeterministicFromTheSeed) {
  const TerrainConfig c = parse(kSmall);
  const auto a = build_truth(c, 42);
  const auto b = build_truth(c, 42);
  const auto other = build_truth(c, 43);
  EXPECT_EQ(a->depth_data(), b->depth_data());
  EXPECT_NE(a->depth_data(), other->depth_data());
  EXPECT_EQ(a->rows(), 81);
  EXPECT_EQ(a->cols(), 61);
  EXPECT_NEAR(a->frame().origin().lat_rad, deg_to_rad(59.4), 1e-15);

  const auto d1 = build_dtm(c, *a, 42);
  const auto d2 = build_dtm(c, *a, 42);
  EXPECT_EQ(d1->depth_data(), d2->depth_data());
  EXPECT_NE(d1->depth_data(), build_dtm(c, *a, 7)->depth_data());
  EXPECT_DOUBLE_EQ(d1->geometry().dnorth_m, 10.0);
  EXPECT_FLOAT_EQ(d1->uniform_node_std_m(), 0.3F);

  const auto map = build_dtm_map(c, d1);
  EXPECT_EQ(map->name(), "bicubic");
  const MapSample s = map->query(NorthEast{0.0, 0.0});
  ASSERT_TRUE(s.ok());
  EXPECT_GT(s.std_m, 0.0);
}

TEST(TerrainConfig, NoiseFreeDtmAtTheTruthSpacingIsTheTruth) {
  const TerrainConfig c = parse(
      "terrain:\n  truth:\n    synthetic: {size_north_m: 200, size_east_m: 200, spacing_m: 10}\n"
      "  dtm: {spacing_m: 10, node_std_m: 0}\n");
  const auto truth = build_truth(c, 1);
  const auto dtm = build_dtm(c, *truth, 1);
  ASSERT_EQ(dtm->rows(), truth->rows());
  for (std::size_t i = 0; i < truth->depth_data().size(); ++i) {
    EXPECT_NEAR(dtm->depth_data()[i], truth->depth_data()[i], 1e-4);
  }
}

TEST(TerrainConfig, SyntheticReliefAboveTheSurfaceIsAConfigError) {
  const TerrainConfig c = parse(
      "terrain:\n  truth:\n    synthetic:\n      size_north_m: 200\n      size_east_m: 200\n      base_depth_m: 5\n"
      "      seamounts: [{height_m: 50, radius_m: 40}]\n");
  try {
    build_truth(c, 1);
    FAIL() << "expected config::Error";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.yaml:3: key 'terrain.truth.synthetic': synthetic seabed: depth"),
              std::string::npos)
        << e.what();
  }
}

TEST(TerrainConfig, MontereyTilesAsTruthWithADtmFromTheSameFiles) {
  const fs::path scenarios = fs::path(TERRLAB_SOURCE_DIR) / "scenarios";
  const fs::path tiles = fs::path(TERRLAB_SHARED_DATA_DIR) / "monterey";
  if (!fs::exists(tiles)) GTEST_SKIP() << "no " << tiles;
  // The scenario's spelling, relative to scenarios/ (../../shared/data/monterey/*.tif).
  const std::string rel = fs::relative(tiles, scenarios).string();
  auto doc = config::Document::from_string(
      "terrain:\n  truth: {source: file, path: [" + rel + "/*.tif]}\n"
      "  dtm: {from: file, path: " + rel + "/*.tif, node_std_m: 1.0, interpolation: nearest}\n",
      "monterey.yaml");
  const TerrainConfig c = read_terrain_config(doc.root().section("terrain"), scenarios);
  ASSERT_EQ(c.truth.paths.size(), 4U);
  const auto truth = build_truth(c, 5);
  const auto [lo, hi] = truth->depth_range_m();
  EXPECT_GT(lo, 10.0);
  EXPECT_LT(hi, 230.0);
  EXPECT_GT(truth->rows(), 200);
  // Truth from a file does not depend on the seed.
  EXPECT_EQ(truth->depth_data(), build_truth(c, 6)->depth_data());
  const auto dtm = build_dtm(c, *truth, 5);
  EXPECT_NEAR(dtm->frame().origin().lat_rad, truth->frame().origin().lat_rad, 1e-15);
  EXPECT_FLOAT_EQ(dtm->uniform_node_std_m(), 1.0F);
  const auto map = build_dtm_map(c, dtm);
  EXPECT_EQ(map->name(), "nearest");
  EXPECT_TRUE(map->query(NorthEast{0.0, 0.0}).ok());
}

TEST(TerrainConfig, UnreadableFileIsAConfigErrorAtBuild) {
  testing::TempDir dir("terrain_config_bad");
  const std::string f = dir.write("junk.tif", "not a raster");
  const TerrainConfig c = parse("terrain:\n  truth: {source: file, path: " + f + "}\n");
  try {
    build_truth(c, 1);
    FAIL() << "expected config::Error";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("key 'terrain.truth.path'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("junk.tif"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace terrlab::terrain
