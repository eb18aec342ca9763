// Map plug-in throughput: batched depth+std+gradient queries per second on one core, 2000 x 2000
// grid, PMF-like coherent pattern (a lattice of offsets around a moving position).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <ogr_spatialref.h>

#include "common/terrain/bicubic_map.h"
#include "common/terrain/bilinear_map.h"
#include "common/terrain/native_grid.h"
#include "common/terrain/nearest_map.h"
#include "common/terrain/raster_to_grid.h"
#include "common/terrain/synthetic_seabed.h"

namespace terrlab::terrain {
namespace {

std::shared_ptr<Grid> bench_grid(bool per_node_std) {
  static std::shared_ptr<Grid> uniform;
  static std::shared_ptr<Grid> per_node;
  std::shared_ptr<Grid>& g = per_node_std ? per_node : uniform;
  if (!g) {
    SyntheticSeabedSpec s;
    s.size_north_m = s.size_east_m = 3998.0;  // 2000 x 2000 nodes at 2 m
    s.spacing_m = 2.0;
    s.base_depth_m = 300.0;
    s.fractal = {30.0, 0.55, 1500.0};
    g = std::make_shared<Grid>(make_synthetic_seabed(s, GeoPoint{0.64, -2.12}, 1));
    if (per_node_std) {
      std::vector<float> stds(g->depth_data().size());
      for (std::size_t i = 0; i < stds.size(); ++i) stds[i] = 0.3F + 0.001F * static_cast<float>(i % 200);
      g->set_node_std_m(std::move(stds));
    } else {
      g->set_uniform_node_std_m(0.5F);
    }
  }
  return g;
}

/// Centres of successive PMF updates: a random walk over the interior of the grid.
std::vector<NorthEast> centres(int n) {
  std::mt19937_64 rng(9);
  std::vector<NorthEast> c;
  for (int i = 0; i < n; ++i) {
    c.push_back({-1500.0 + 3000.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53,
                 -1500.0 + 3000.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53});
  }
  return c;
}

/// PMF window: side x side cells at 2.5 m (the DTM is at 2 m), around each centre.
OffsetGrid pmf_window(int side) { return OffsetGrid{-1.25 * side, -1.25 * side, 2.5, 2.5, side, side}; }

/// query_offsets of `og` around successive centres, items = lattice points.
void run_offsets(benchmark::State& state, const Map& map, const OffsetGrid& og, MapFields fields) {
  const std::vector<NorthEast> cs = centres(256);
  MapSamples out;
  std::size_t k = 0;
  for (auto _ : state) {
    map.query_offsets(cs[k++ % cs.size()], og, fields, out);
    benchmark::DoNotOptimize(out.depth_m.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(og.size()));
}

/// query_batch of 16384 random points within +- half_m of the centre, items = points.
void run_scattered(benchmark::State& state, const Map& map, double half_m) {
  std::mt19937_64 rng(10);
  std::vector<NorthEast> points(16384);
  for (auto& p : points) {
    p = {-half_m + 2 * half_m * static_cast<double>(rng() >> 11) * 0x1.0p-53,
         -half_m + 2 * half_m * static_cast<double>(rng() >> 11) * 0x1.0p-53};
  }
  MapSamples out;
  for (auto _ : state) {
    map.query_batch(points, MapFields::kAll, out);
    benchmark::DoNotOptimize(out.depth_m.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(points.size()));
}

template <class M>
void offsets_benchmark(benchmark::State& state, bool per_node_std) {
  const M map(bench_grid(per_node_std), MapErrorModel{0.3, 0.0});
  run_offsets(state, map, pmf_window(static_cast<int>(state.range(0))), MapFields::kAll);
}

void BM_BilinearOffsets_UniformStd(benchmark::State& s) { offsets_benchmark<BilinearMap>(s, false); }
void BM_BilinearOffsets_PerNodeStd(benchmark::State& s) { offsets_benchmark<BilinearMap>(s, true); }
void BM_NearestOffsets(benchmark::State& s) { offsets_benchmark<NearestMap>(s, false); }
void BM_BicubicOffsets(benchmark::State& s) { offsets_benchmark<BicubicMap>(s, false); }
BENCHMARK(BM_BilinearOffsets_UniformStd)->Arg(64)->Arg(128)->Arg(256);
BENCHMARK(BM_BilinearOffsets_PerNodeStd)->Arg(128);
BENCHMARK(BM_NearestOffsets)->Arg(128);
BENCHMARK(BM_BicubicOffsets)->Arg(128);

void BM_BilinearScatteredBatch(benchmark::State& state) {
  run_scattered(state, BilinearMap(bench_grid(false), MapErrorModel{0.3, 0.0}), 1990.0);
}
BENCHMARK(BM_BilinearScatteredBatch);

void BM_BilinearSingle(benchmark::State& state) {
  const BilinearMap map(bench_grid(false), MapErrorModel{0.3, 0.0});
  NorthEast p{12.3, -45.6};
  for (auto _ : state) {
    benchmark::DoNotOptimize(map.query(p));
    p.north_m += 0.37;
    if (p.north_m > 1900.0) p.north_m = -1900.0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_BilinearSingle);

/// The same relief as a native UTM 31N survey (2000 x 2000 cells at 2 m), in a local frame at its
/// centre: queries go through the local-to-UTM polynomial and the Jacobian.
const Map& native_bench_map() {
  static std::unique_ptr<Map> map;
  if (!map) {
    const std::shared_ptr<Grid> g = bench_grid(false);
    Raster r;
    r.source = "bench";
    r.width = g->cols();
    r.height = g->rows();
    r.geotransform = {517000.0 - 2000.0, 2.0, 0.0, 4657000.0 + 2000.0, 0.0, -2.0};
    OGRSpatialReference srs;
    srs.importFromEPSG(32631);
    char* wkt = nullptr;
    const char* options[] = {"FORMAT=WKT2_2018", nullptr};
    srs.exportToWkt(&wkt, options);
    r.crs.wkt = wkt;
    CPLFree(wkt);
    r.crs.name = "WGS 84 / UTM zone 31N";
    r.crs.authority = "EPSG:32631";
    r.depth_m = g->depth_data();
    map = make_native_map(r, LocalFrame(raster_centre(r)), Interpolation::kBilinear, MapErrorModel{0.3, 0.0}, 0.5);
  }
  return *map;
}

void BM_NativeBilinearOffsets(benchmark::State& state) {
  run_offsets(state, native_bench_map(), pmf_window(static_cast<int>(state.range(0))), MapFields::kAll);
}
BENCHMARK(BM_NativeBilinearOffsets)->Arg(128);

void BM_NativeBilinearOffsetsDepthStd(benchmark::State& state) {
  // What the PMF's lattice lookup asks (depth and std, no gradient).
  run_offsets(state, native_bench_map(), pmf_window(128), MapFields::kDepth | MapFields::kStd);
}
BENCHMARK(BM_NativeBilinearOffsetsDepthStd);

void BM_BilinearOffsetsDepthStd(benchmark::State& state) {
  run_offsets(state, BilinearMap(bench_grid(false), MapErrorModel{0.3, 0.0}), pmf_window(128),
              MapFields::kDepth | MapFields::kStd);
}
BENCHMARK(BM_BilinearOffsetsDepthStd);

void BM_NativeBilinearScatteredBatch(benchmark::State& state) { run_scattered(state, native_bench_map(), 1900.0); }
BENCHMARK(BM_NativeBilinearScatteredBatch);

}  // namespace
}  // namespace terrlab::terrain
