#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace terrlab::terrain::testing {

/// A fresh directory under the system temp dir, removed with everything in it at scope exit.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() /
              ("terrlab_terrain_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name), std::ios::binary) << content;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

/// Path of a file in ../shared/data, or "" if that folder is missing.
inline std::string shared_data(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(TERRLAB_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

inline const char* kMontereyTiles[4] = {
    "monterey/MontereyBay.R_-121.825_-121.815_36.790_36.800.epsg3857.tif",
    "monterey/MontereyBay.R_-121.815_-121.805_36.790_36.800.epsg3857.tif",
    "monterey/MontereyBay.R_-121.825_-121.815_36.800_36.810.epsg3857.tif",
    "monterey/MontereyBay.R_-121.815_-121.805_36.800_36.810.epsg3857.tif",
};

/// A minimal ESRI ASCII grid (north row first).
inline std::string ascii_grid(int cols, int rows, double value, double nodata = -9999.0) {
  std::string s = "ncols " + std::to_string(cols) + "\nnrows " + std::to_string(rows) +
                  "\nxllcorner 517395.0\nyllcorner 4653795.0\ncellsize 10.0\nNODATA_value " + std::to_string(nodata) +
                  "\n";
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      s += std::to_string(value) + (c + 1 < cols ? " " : "\n");
    }
  }
  return s;
}

}  // namespace terrlab::terrain::testing
