/// Writes the binary seeds of the fuzz corpora (tests/fuzz/corpus/): one valid CDR sample of every topic
/// (wire_sample_fuzzer, first byte = topic index) and a small GeoTIFF and netCDF DTM (dtm_fuzzer, first
/// byte 't' / 'n'). The text seeds are written by hand. Usage: make_fuzz_seeds CORPUS_DIR
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <cpl_vsi.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include "common/dds/endpoints.h"
#include "common/dds/topics.h"

namespace fs = std::filesystem;

namespace {
void write_file(const fs::path& file, char prefix, const std::vector<std::byte>& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.put(prefix);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<std::byte> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<char> c((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> out(c.size());
  std::memcpy(out.data(), c.data(), c.size());
  return out;
}

/// A 5 x 4 float grid in WGS84 degrees (about 55 m cells at 60 N), depths 100-119 m as elevations.
void write_raster(const char* driver_name, const fs::path& file) {
  GDALDriverH driver = GDALGetDriverByName(driver_name);
  GDALDatasetH ds = GDALCreate(driver, file.c_str(), 5, 4, 1, GDT_Float32, nullptr);
  double gt[6] = {5.0, 0.001, 0.0, 60.004, 0.0, -0.0005};
  GDALSetGeoTransform(ds, gt);
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  OSRImportFromEPSG(srs, 4326);
  GDALSetSpatialRef(ds, srs);
  OSRDestroySpatialReference(srs);
  std::vector<float> z(20);
  for (int i = 0; i < 20; ++i) z[i] = -100.0f - static_cast<float>(i);
  if (GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Write, 0, 0, 5, 4, z.data(), 5, 4, GDT_Float32, 0, 0) != CE_None) {
    std::cerr << "cannot write " << file << "\n";
  }
  GDALClose(ds);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_fuzz_seeds CORPUS_DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir / "wire_sample_fuzzer");
  fs::create_directories(dir / "dtm_fuzzer");
  const auto& topics = terrlab::dds::all_topics();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    auto sample = topics[i].make_sample();
    auto& header = const_cast<terrlab::msg::Header&>(topics[i].header(sample.get()));
    header.stamp_ns(100'000'000);
    header.source("seed");
    header.seq(3);
    if (topics[i].name == "BathyPing") {
      auto* ping = static_cast<terrlab::msg::BathyPing*>(sample.get());
      ping->sensor("dvl");
      for (int b = 0; b < 4; ++b) {
        terrlab::msg::Beam beam;
        beam.triple({20.0 + b, 0.785 + 1.571 * b, 0.436});
        beam.valid(true);
        ping->beams().push_back(beam);
      }
    }
    write_file(dir / "wire_sample_fuzzer" / (topics[i].name + ".cdr"), static_cast<char>(i),
               terrlab::dds::serialize(topics[i], sample.get()));
  }
  GDALAllRegister();
  const fs::path tmp = fs::temp_directory_path();
  write_raster("GTiff", tmp / "terrlab_seed.tif");
  write_file(dir / "dtm_fuzzer" / "small.tif", 't', read_bytes(tmp / "terrlab_seed.tif"));
  write_raster("netCDF", tmp / "terrlab_seed.nc");
  write_file(dir / "dtm_fuzzer" / "small.nc", 'n', read_bytes(tmp / "terrlab_seed.nc"));
  fs::remove(tmp / "terrlab_seed.tif");
  fs::remove(tmp / "terrlab_seed.nc");
  std::cout << "seeds written to " << dir << "\n";
  return 0;
}
