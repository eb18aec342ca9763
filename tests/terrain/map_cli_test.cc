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
