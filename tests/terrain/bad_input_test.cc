// Bad terrain files: each gives one clear error (library) and one error line + exit 1 (CLI).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <ogr_spatialref.h>

#include "common/terrain/gdal_raster.h"
#include "common/terrain/terrain_error.h"
#include "tests/terrain/temp_dir.h"

namespace terrlab::terrain {
namespace {

using testing::TempDir;

std::string utm31n_esri_prj() {
  OGRSpatialReference srs;
  srs.importFromEPSG(32631);
  char* wkt = nullptr;
  const char* opts[] = {"FORMAT=WKT1_ESRI", nullptr};
  srs.exportToWkt(&wkt, opts);
  std::string s = wkt;
  CPLFree(wkt);
  return s;
}

/// Creates the bad files of the acceptance list in a temp dir.
struct BadFiles {
  TempDir dir{"bad_input"};
  std::string missing = dir.file("does_not_exist.tif");
  std::string not_raster = dir.write("notes.tif", "this is not a raster, just some text\n");
  std::string truncated;
  std::string no_crs = dir.write("no_crs.asc", testing::ascii_grid(5, 4, -20.0));
  std::string all_nodata;

  BadFiles() {
    all_nodata = dir.write("all_nodata.asc", testing::ascii_grid(5, 4, -9999.0));
    dir.write("all_nodata.prj", utm31n_esri_prj());
    // A GeoTIFF cut short: the header promises data that is not there.
    const std::string source = testing::shared_data(testing::kMontereyTiles[0]);
    std::string bytes;
    if (!source.empty()) {
      std::ifstream in(source, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
      bytes.resize(bytes.size() / 3);
    } else {
      // Without the shared data: a TIFF header alone (little-endian, IFD offset past the end).
      bytes = std::string("II*\0\x08\0\0\0", 8) + std::string("\x0e\0", 2);
    }
    truncated = dir.write("truncated.tif", bytes);
  }
};

void expect_terrain_error(const std::string& path, const char* reason) {
  try {
    read_raster(path);
    FAIL() << "expected an error for " << path;
  } catch (const TerrainError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(reason), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(BadInput, LibraryNamesTheFileAndTheReason) {
  BadFiles f;
  expect_terrain_error(f.missing, "cannot open");
  expect_terrain_error(f.not_raster, "cannot open as a raster");
  expect_terrain_error(f.no_crs, "no coordinate reference system");
  expect_terrain_error(f.all_nodata, "every cell is nodata");
  try {
    read_raster(f.truncated);
    FAIL() << "expected an error for the truncated file";
  } catch (const TerrainError& e) {
    EXPECT_NE(std::string(e.what()).find(f.truncated), std::string::npos) << e.what();
  }
}

/// The header of an ESRI ASCII grid that claims cols x rows, followed by only `rows_written` rows of data.
std::string short_ascii_grid(int cols, int rows, int rows_written) {
  std::string s = "ncols " + std::to_string(cols) + "\nnrows " + std::to_string(rows) +
                  "\nxllcorner 517395.0\nyllcorner 4653795.0\ncellsize 10.0\nNODATA_value -9999\n";
  for (int r = 0; r < rows_written; ++r) {
    for (int c = 0; c < cols; ++c) s += (c + 1 < cols ? "-20 " : "-20\n");
  }
  return s;
}

// A corrupt header must not take the machine's memory: 60000 x 54900 cells (13 GB as float32) from a file
// of 100 bytes was allocated before the read failed (dtm_fuzzer, CI). It is refused by its size alone.
TEST(BadInput, HeaderClaimingMoreCellsThanTheLimitIsRefusedByName) {
  TempDir dir{"bad_input_huge"};
  const std::string path = dir.write("huge.asc", short_ascii_grid(60000, 54900, 0) + "-20 -21 -22\n");
  dir.write("huge.prj", utm31n_esri_prj());
  expect_terrain_error(path, "60000 x 54900 cells");
  RasterReadOptions small;
  small.max_cells = 99;
  const std::string ok = dir.write("ten_by_ten.asc", testing::ascii_grid(10, 10, -20.0));
  dir.write("ten_by_ten.prj", utm31n_esri_prj());
  EXPECT_THROW(read_raster(ok, small), TerrainError);
  small.max_cells = 100;
  EXPECT_NO_THROW(read_raster(ok, small));
}

// Under the limit, a file that holds fewer rows than it claims fails at the strip that runs past its end,
// named.
TEST(BadInput, TextGridWithFewerRowsThanItsHeaderFailsOnTheLastRow) {
  TempDir dir{"bad_input_short"};
  const std::string path = dir.write("short.asc", short_ascii_grid(20, 1000, 3));
  dir.write("short.prj", utm31n_esri_prj());
  expect_terrain_error(path, "rows 0-999");
}

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

CliResult run_cli(const TempDir& dir, const std::string& args) {
  const std::string out = dir.file("stdout.txt");
  const std::string err = dir.file("stderr.txt");
  const std::string cmd = std::string(TERRLAB_BINARY_DIR) + "/bin/terrain_map_cli " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

TEST(BadInput, CliGivesOneErrorLineAndExitOne) {
  BadFiles f;
  for (const std::string& path : {f.missing, f.not_raster, f.truncated, f.no_crs, f.all_nodata}) {
    for (const std::string& sub : {std::string("info "), std::string("query --lat 42.05 --lon 3.22 ")}) {
      const CliResult r = run_cli(f.dir, "map " + sub + path);
      EXPECT_EQ(r.exit_code, 1) << sub << path << "\n" << r.err;
      EXPECT_EQ(count_lines(r.err), 1) << sub << path << ": '" << r.err << "'";
      EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
}

}  // namespace
}  // namespace terrlab::terrain
