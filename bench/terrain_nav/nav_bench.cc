/// Update times of the estimators on a rough synthetic seabed (bilinear DTM at 10 m, 0.3 m node std):
/// PMF 2D 201 x 201 with 4 (DVL) and 128 (multibeam) beams (target <= 1 ns per cell-beam), PF 2D
/// with 10,000 particles and 4 beams (target < 1 ms), the TERCOM correlation surface. The *SensorModel
/// variants time the whole update with the beam model (beam_model.h: apply, shared DTM nodes, then the
/// estimator with the ping-common level) side by side with the axis model's bare update.
#include <benchmark/benchmark.h>

#include <cmath>

#include <ogr_spatialref.h>

#include "common/terrain/native_grid.h"
#include "common/terrain/raster_to_grid.h"
#include "terrain_nav/estimator.h"
#include "terrain_nav/batch_processor.h"
#include "terrain_nav/beam_model.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

const test::World& world() {
  static const test::World w = test::make_world(test::Seabed::kRough, 1);
  return w;
}

Meas make_meas(int beams, int pings) {
  const test::SensorSim s = beams == 4 ? test::dvl() : test::multibeam(beams);
  test::RunSpec spec;
  spec.pings = pings;
  BatchProcessor batch(pings);
  std::optional<Meas> m;
  for (const test::Sample& smp : test::simulate_run(world(), s, spec, 1)) m = batch.add(fuse_meas(smp.nav, smp.bat, s.model));
  return *m;
}

/// The world's DTM values laid on a native UTM lattice (same spacing) centred at the world's origin:
/// the PMF then asks a NativeGridMap (local N/E to UTM by polynomial, gradients by its Jacobian).
const terrain::Map& native_dtm_map() {
  static std::unique_ptr<terrain::Map> map;
  if (!map) {
    const terrain::Grid& g = *world().dtm;
    const terrain::GeoPoint o = g.frame().origin();
    const double lon_deg = terrain::rad_to_deg(o.lon_rad), lat_deg = terrain::rad_to_deg(o.lat_rad);
    const int zone = static_cast<int>(std::floor((lon_deg + 180.0) / 6.0)) + 1;
    OGRSpatialReference utm, geo;
    utm.importFromEPSG((lat_deg >= 0 ? 32600 : 32700) + zone);
    utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    geo.SetWellKnownGeogCS("WGS84");
    geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&geo, &utm));
    double x = lon_deg, y = lat_deg;
    ct->Transform(1, &x, &y);
    terrain::Raster r;
    r.source = "bench";
    r.width = g.cols();
    r.height = g.rows();
    const double d = g.geometry().dnorth_m;
    r.geotransform = {x - 0.5 * r.width * d, d, 0.0, y - 0.5 * r.height * d, 0.0, d};  // south-up, as the grid
    char* wkt = nullptr;
    const char* options[] = {"FORMAT=WKT2_2018", nullptr};
    utm.exportToWkt(&wkt, options);
    r.crs.wkt = wkt;
    CPLFree(wkt);
    r.depth_m = g.depth_data();
    map = terrain::make_native_map(r, g.frame(), terrain::Interpolation::kBilinear, {}, g.uniform_node_std_m());
  }
  return *map;
}

/// The beams of an update and the time per cell-beam (cells: grid cells or particles).
void report_cell_beams(benchmark::State& state, const Meas& meas, double cells) {
  state.counters["beams"] = static_cast<double>(meas.beams.size());
  state.counters["ns_per_cell_beam"] = benchmark::Counter(
      cells * static_cast<double>(meas.beams.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void run_updates(benchmark::State& state, EstimatorConfig c, const Meas& meas0, double cells,
                 const terrain::Map* map = nullptr) {
  std::unique_ptr<Estimator> e = make_estimator(c);
  e->reset(Prior{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity() * 1e4, 1.0});
  Meas meas = meas0;
  const terrain::Map& m = map != nullptr ? *map : *world().dtm_map;
  for (auto _ : state) {
    meas.stamp_ns += 1;
    benchmark::DoNotOptimize(e->update(meas, m));
  }
  report_cell_beams(state, meas, cells);
}

EstimatorConfig pmf(MapLookup lookup) {
  EstimatorConfig c;
  c.name = "bench";
  c.algorithm = Algorithm::kPmf2d;
  c.half_width_m = 300.0;  // 3 m cells
  c.cells = 201;
  c.map_lookup = lookup;
  return c;
}

void BM_Pmf2dUpdate(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  const MapLookup lookup = state.range(1) == 0 ? MapLookup::kAuto : MapLookup::kExact;
  run_updates(state, pmf(lookup), make_meas(beams, 1), 201.0 * 201.0);
  state.SetLabel(lookup == MapLookup::kAuto ? "auto (lattice)" : "exact");
}
BENCHMARK(BM_Pmf2dUpdate)->Args({4, 0})->Args({128, 0})->Args({4, 1})->Args({128, 1})->Unit(benchmark::kMillisecond);

/// The beam model and the estimator's update, every iteration from the fused Meas.
void run_sensor_model_updates(benchmark::State& state, EstimatorConfig c, const Meas& meas0, double cells) {
  std::unique_ptr<Estimator> e = make_estimator(c);
  e->reset(Prior{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity() * 1e4, 1.0});
  BeamModel model;
  const terrain::Map& m = *world().dtm_map;
  Meas meas = meas0;
  for (auto _ : state) {
    // One ping a second, the vehicle 1.5 m further north each (60 s of footprints kept, as in a run).
    const std::int64_t stamp = meas.stamp_ns + 1'000'000'000;
    const double lat = meas.lat_rad + 1.5 / 6.37e6;
    meas = meas0;
    meas.stamp_ns = stamp;
    meas.lat_rad = lat;
    for (MeasBeam& b : meas.beams) b.stamp_ns = stamp;
    model.apply(meas, m, e->estimate());
    model.account_for_shared_nodes(meas, m, e->estimate(), c.shared_nodes_memory_s);
    benchmark::DoNotOptimize(e->update(meas, m));
  }
  report_cell_beams(state, meas, cells);
}

void BM_Pmf2dUpdateSensorModel(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  run_sensor_model_updates(state, pmf(MapLookup::kAuto), make_meas(beams, 1), 201.0 * 201.0);
  state.SetLabel("auto (lattice), beam model");
}
BENCHMARK(BM_Pmf2dUpdateSensorModel)->Arg(4)->Arg(128)->Unit(benchmark::kMillisecond);

void BM_Pmf2dUpdateNativeMap(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  run_updates(state, pmf(MapLookup::kAuto), make_meas(beams, 1), 201.0 * 201.0, &native_dtm_map());
  state.SetLabel("auto (lattice), native UTM grid");
}
BENCHMARK(BM_Pmf2dUpdateNativeMap)->Arg(4)->Arg(128)->Unit(benchmark::kMillisecond);

void BM_Pf2dUpdate(benchmark::State& state) {
  EstimatorConfig c;
  c.name = "bench";
  c.algorithm = Algorithm::kPf2d;
  c.particles = static_cast<int>(state.range(0));
  c.resample_ess = 0.0;  // time the weighting; resampling is O(N) and cheap
  run_updates(state, c, make_meas(4, 1), static_cast<double>(c.particles));
}
BENCHMARK(BM_Pf2dUpdate)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_Pf2dUpdateSensorModel(benchmark::State& state) {
  EstimatorConfig c;
  c.name = "bench";
  c.algorithm = Algorithm::kPf2d;
  c.particles = static_cast<int>(state.range(0));
  c.resample_ess = 0.0;
  run_sensor_model_updates(state, c, make_meas(4, 1), static_cast<double>(c.particles));
  state.SetLabel("beam model");
}
BENCHMARK(BM_Pf2dUpdateSensorModel)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_TercomSurface(benchmark::State& state) {
  EstimatorConfig c;
  c.name = "bench";
  c.algorithm = Algorithm::kTercom;
  c.half_width_m = 300.0;
  c.cells = 201;
  const int pings = static_cast<int>(state.range(0));
  run_updates(state, c, make_meas(4, pings), 201.0 * 201.0);
  state.SetLabel("DVL batch of " + std::to_string(pings) + " pings");
}
BENCHMARK(BM_TercomSurface)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace terrlab::nav
