// End-to-end tests of `terrlab map info|query` through the test driver terrain_map_cli.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>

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

/// The number after "key": in a flat JSON text, NaN if absent.
double json_number(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
  std::smatch m;
  return std::regex_search(json, m, re) ? std::stod(m[1]) : std::nan("");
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
  EXPECT_EQ(json_number(r.out, "cols"), 227);
  EXPECT_EQ(json_number(r.out, "rows"), 227);
  EXPECT_NEAR(json_number(r.out, "x"), 8.25, 0.05);
  EXPECT_NEAR(json_number(r.out, "y"), 10.31, 0.05);
  EXPECT_NE(r.out.find("\"id\": \"EPSG:3857\""), std::string::npos) << r.out;
  EXPECT_NEAR(json_number(r.out, "lat_min"), 36.79, 2e-3);
  EXPECT_NEAR(json_number(r.out, "lat_max"), 36.81, 2e-3);
  EXPECT_NEAR(json_number(r.out, "lon_min"), -121.825, 2e-3);
  EXPECT_NEAR(json_number(r.out, "lon_max"), -121.805, 2e-3);
  EXPECT_GT(json_number(r.out, "min"), 10.0);
  EXPECT_LT(json_number(r.out, "max"), 230.0);
  EXPECT_EQ(json_number(r.out, "nodata_count"), 0);
  EXPECT_NE(r.out.find("\"row0\": \"south\""), std::string::npos) << r.out;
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
    EXPECT_NEAR(json_number(r.out, "depth_m"), t.depth_at(60, 40), 3.0) << interp << " " << r.out;
    EXPECT_GT(json_number(r.out, "std_m"), 0.0) << r.out;
    EXPECT_LE(json_number(r.out, "std_m"), 0.5 + 1e-9) << r.out;
    EXPECT_TRUE(std::isfinite(json_number(r.out, "ddepth_dnorth"))) << r.out;
    EXPECT_TRUE(std::isfinite(json_number(r.out, "ddepth_deast"))) << r.out;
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
      EXPECT_NE(q.out.find("\"grid\": \"native\""), std::string::npos) << q.out;
      EXPECT_NEAR(json_number(q.out, "depth_m"), v00, 1e-3) << "col " << col << ", row " << row << ": " << q.out;
      // The middle of the cell: the mean of its four nodes.
      const GeoPoint m = georef.cell_to_geodetic({col + 0.5, 0.5 * (row + row1)});
      std::snprintf(args, sizeof args, " --lat %.12f --lon %.12f", rad_to_deg(m.lat_rad), rad_to_deg(m.lon_rad));
      const CliResult c = run_cli("map query " + medes + args);
      ASSERT_EQ(c.exit_code, 0) << c.err;
      EXPECT_NEAR(json_number(c.out, "depth_m"), 0.25 * (v00 + v10 + v01 + v11), 1e-3) << c.out;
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
  EXPECT_NE(n.out.find("\"native\": true"), std::string::npos) << n.out;
  EXPECT_LT(json_number(n.out, "transform_max_error_m"), 5e-5) << n.out;
  EXPECT_GT(json_number(n.out, "max"), 0.0) << n.out;  // depth range, then the resampling error ...
  const CliResult m = run_cli("map info " + files);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("\"native\": false, \"resampled_because\": \"Web Mercator"), std::string::npos) << m.out;
  const std::regex re("\"resampling_error_m\": \\{\"max\": ([0-9.eE+-]+), \"rms\": ([0-9.eE+-]+)");
  std::smatch sm;
  ASSERT_TRUE(std::regex_search(m.out, sm, re)) << m.out;
  EXPECT_GT(std::stod(sm[1]), 0.0);
  EXPECT_LT(std::stod(sm[2]), 1.0);
  ASSERT_TRUE(std::regex_search(n.out, sm, re)) << n.out;
  EXPECT_GT(std::stod(sm[1]), 0.01);  // Medes resampled: centimetres off at nodes (why native)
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
