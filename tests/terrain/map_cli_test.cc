// End-to-end tests of `terrlab map info|query` through the test driver terrain_map_cli.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/terrain/gdal_raster.h"
#include "common/terrain/raster_georef.h"
#include "tests/terrain/temp_dir.h"

namespace terrlab::terrain {
namespace {

using testing::TempDir;

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CliResult run_cli(const std::string& args) {
  const TempDir dir("map_cli");
  const std::string out = dir.file("stdout.txt");
  const std::string err = dir.file("stderr.txt");
  const std::string cmd = std::string(TERRLAB_BINARY_DIR) + "/bin/terrain_map_cli " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream o(out);
  r.out.assign(std::istreambuf_iterator<char>(o), {});
  std::ifstream e(err);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

/// The command's JSON output (parse errors fail the test with the text).
nlohmann::json parsed(const CliResult& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << e.what() << "\n" << r.out;
    return {};
  }
}

std::string monterey_args() {
  std::string args;
  for (const char* t : testing::kMontereyTiles) {
    const std::string p = testing::shared_data(t);
    if (p.empty()) return {};
    args += p + " ";
  }
  return args;
}

TEST(MapCli, InfoPrintsJsonForTheMontereyMosaic) {
  const std::string files = monterey_args();
  if (files.empty()) GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR "/monterey";
  const CliResult r = run_cli("map info " + files);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const nlohmann::json j = parsed(r);
  EXPECT_EQ(j["size"]["cols"], 227);
  EXPECT_EQ(j["size"]["rows"], 227);
  EXPECT_NEAR(j["spacing_m"]["x"].get<double>(), 8.25, 0.05);
  EXPECT_NEAR(j["spacing_m"]["y"].get<double>(), 10.31, 0.05);
  EXPECT_EQ(j["crs"]["id"], "EPSG:3857") << r.out;
  EXPECT_NEAR(j["bounds_deg"]["lat_min"].get<double>(), 36.79, 2e-3);
  EXPECT_NEAR(j["bounds_deg"]["lat_max"].get<double>(), 36.81, 2e-3);
  EXPECT_NEAR(j["bounds_deg"]["lon_min"].get<double>(), -121.825, 2e-3);
  EXPECT_NEAR(j["bounds_deg"]["lon_max"].get<double>(), -121.805, 2e-3);
  EXPECT_GT(j["depth_m"]["min"].get<double>(), 10.0);
  EXPECT_LT(j["depth_m"]["max"].get<double>(), 230.0);
  EXPECT_EQ(j["nodata_count"], 0);
  EXPECT_EQ(j["row0"], "south") << r.out;
}

TEST(MapCli, QueryAnswersDepthStdAndGradient) {
  const std::string files = monterey_args();
  if (files.empty()) GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR "/monterey";
  // At a cell centre of the second tile, the answer is close to the file's value there.
  const std::string tile = testing::shared_data(testing::kMontereyTiles[1]);
  const Raster t = read_raster(tile);
  const RasterGeoref georef(t);
  const GeoPoint p = georef.cell_to_geodetic({60.0, 40.0});
  char args[256];
  std::snprintf(args, sizeof args, "--lat %.10f --lon %.10f", rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad));
  for (const char* interp : {"nearest", "bilinear", "bicubic"}) {
    const CliResult r = run_cli("map query " + files + args + " --interp " + interp + " --node-std-m 0.5");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = parsed(r);
    EXPECT_EQ(j["interp"], interp);
    EXPECT_NEAR(j["depth_m"].get<double>(), t.depth_at(60, 40), 3.0) << interp << " " << r.out;
    EXPECT_GT(j["std_m"].get<double>(), 0.0) << r.out;
    EXPECT_LE(j["std_m"].get<double>(), 0.5 + 1e-9) << r.out;
    EXPECT_TRUE(j["ddepth_dnorth"].is_number()) << r.out;
    EXPECT_TRUE(j["ddepth_deast"].is_number()) << r.out;
  }
}

TEST(MapCli, QueryOutsideIsAnErrorNamingTheReason) {
  const std::string files = monterey_args();
  if (files.empty()) GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR "/monterey";
  const CliResult r = run_cli("map query " + files + "--lat 36.9 --lon -121.81");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("outside the DTM coverage"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(MapCli, QueryInAHoleIsAnErrorNamingTheReason) {
  const std::string medes = testing::shared_data("medes/medes_bathy_10m_utm31n.asc");
  if (medes.empty()) GTEST_SKIP() << "medes/ not found under " TERRLAB_SHARED_DATA_DIR;
  const Raster r = read_raster(medes);
  // A land (nodata) cell well inside the raster, with nodata all around it.
  int hole_col = -1;
  int hole_row = -1;
  for (int row = 10; row < r.height - 10 && hole_col < 0; ++row) {
    for (int col = 10; col < r.width - 10 && hole_col < 0; ++col) {
      bool all = true;
      for (int dr = -3; dr <= 3; ++dr)
        for (int dc = -3; dc <= 3; ++dc) all = all && std::isnan(r.depth_at(col + dc, row + dr));
      if (all) {
        hole_col = col;
        hole_row = row;
      }
    }
  }
  ASSERT_GE(hole_col, 0) << "no land block in the Medes grid";
  const RasterGeoref georef(r);
  const GeoPoint p = georef.cell_to_geodetic({static_cast<double>(hole_col), static_cast<double>(hole_row)});
  char args[256];
  std::snprintf(args, sizeof args, " --lat %.10f --lon %.10f", rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad));
  const CliResult q = run_cli("map query " + medes + args);
  EXPECT_EQ(q.exit_code, 1);
  EXPECT_NE(q.err.find("nodata hole"), std::string::npos) << q.err;
}

TEST(MapCli, QueryOnAProjectedSurveyAnswersTheFilesValueAtItsNodes) {
  // Acceptance of issue 16 part 3 through the command itself: the Medes survey (UTM 31N) at nodes
  // spread over it (the library test checks every node), to the file's value within 1 mm; between
  // four nodes, their bilinear.
  const std::string medes = testing::shared_data("medes/medes_bathy_10m_utm31n.asc");
  if (medes.empty()) GTEST_SKIP() << "medes/ not found under " TERRLAB_SHARED_DATA_DIR;
  const Raster r = read_raster(medes);
  const RasterGeoref georef(r);
  int checked = 0;
  for (int row = 0; row < r.height && checked < 12; row += 37) {
    for (int col = 5; col + 1 < r.width && checked < 12; col += 41) {
      const float v00 = r.depth_at(col, row), v10 = r.depth_at(col + 1, row);
      const int row1 = row + 1 < r.height ? row + 1 : row - 1;
      const float v01 = r.depth_at(col, row1), v11 = r.depth_at(col + 1, row1);
      if (std::isnan(v00) || std::isnan(v10) || std::isnan(v01) || std::isnan(v11)) continue;
      const GeoPoint p = georef.cell_to_geodetic({static_cast<double>(col), static_cast<double>(row)});
      char args[256];
      std::snprintf(args, sizeof args, " --lat %.12f --lon %.12f", rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad));
      const CliResult q = run_cli("map query " + medes + args);
      ASSERT_EQ(q.exit_code, 0) << q.err;
      EXPECT_EQ(parsed(q)["grid"], "native") << q.out;
      EXPECT_NEAR(parsed(q)["depth_m"].get<double>(), v00, 1e-3) << "col " << col << ", row " << row << ": " << q.out;
      // The middle of the cell: the mean of its four nodes.
      const GeoPoint m = georef.cell_to_geodetic({col + 0.5, 0.5 * (row + row1)});
      std::snprintf(args, sizeof args, " --lat %.12f --lon %.12f", rad_to_deg(m.lat_rad), rad_to_deg(m.lon_rad));
      const CliResult c = run_cli("map query " + medes + args);
      ASSERT_EQ(c.exit_code, 0) << c.err;
      EXPECT_NEAR(parsed(c)["depth_m"].get<double>(), 0.25 * (v00 + v10 + v01 + v11), 1e-3) << c.out;
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
}

TEST(MapCli, InfoSaysNativeOrResampledWithTheErrors) {
  const std::string medes = testing::shared_data("medes/medes_bathy_10m_utm31n.asc");
  const std::string files = monterey_args();
  if (medes.empty() || files.empty()) GTEST_SKIP() << "data not found under " TERRLAB_SHARED_DATA_DIR;
  const CliResult n = run_cli("map info " + medes);
  ASSERT_EQ(n.exit_code, 0) << n.err;
  const nlohmann::json native = parsed(n)["grid"];
  EXPECT_EQ(native["native"], true) << n.out;
  EXPECT_LT(native["transform_max_error_m"].get<double>(), 5e-5) << n.out;
  EXPECT_GT(native["resampling_error_m"]["max"].get<double>(), 0.01) << n.out;  // Medes resampled: centimetres off at nodes (why native)
  EXPECT_GT(native["resampling_error_m"]["nodes_checked"].get<int>(), 0) << n.out;
  const CliResult m = run_cli("map info " + files);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const nlohmann::json resampled = parsed(m)["grid"];
  EXPECT_EQ(resampled["native"], false) << m.out;
  EXPECT_EQ(resampled["resampled_because"].get<std::string>().rfind("Web Mercator", 0), 0U) << m.out;
  EXPECT_GT(resampled["resampling_error_m"]["max"].get<double>(), 0.0) << m.out;
  EXPECT_LT(resampled["resampling_error_m"]["rms"].get<double>(), 1.0) << m.out;
}

// Issue 19: the JSON is nlohmann's, so names that need escaping come out as valid JSON holding them.
TEST(MapCli, InfoEscapesFileNames) {
  const std::string medes = testing::shared_data("medes/medes_bathy_10m_utm31n.asc");
  if (medes.empty()) GTEST_SKIP() << "medes/ not found under " TERRLAB_SHARED_DATA_DIR;
  const TempDir dir("map_cli_names");
  const std::string stem = "quote\" and\ttab";  // not a backslash: GDAL reads it as a folder separator
  std::filesystem::copy_file(medes, dir.file(stem + ".asc"));
  std::filesystem::copy_file(medes.substr(0, medes.size() - 4) + ".prj", dir.file(stem + ".prj"));
  const CliResult r = run_cli("map info '" + dir.file(stem + ".asc") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = parsed(r);
  ASSERT_EQ(j["files"].size(), 1U) << r.out;
  EXPECT_EQ(j["files"][0], dir.file(stem + ".asc"));
}

TEST(MapCli, UsageErrorsAreNonZero) {
  EXPECT_NE(run_cli("map query --lat 1").exit_code, 0);
  EXPECT_NE(run_cli("map").exit_code, 0);
  const std::string files = monterey_args();
  if (!files.empty()) {
    EXPECT_NE(run_cli("map query " + files + "--lat 36.8 --lon -121.81 --interp cubic").exit_code, 0);
  }
}

}  // namespace
}  // namespace terrlab::terrain
