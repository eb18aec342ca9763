// Rays per second of a 256-beam multibeam with 16 rays per cone over a 4 km x 4 km, 2 m synthetic
// terrain (8 M triangles), one and two threads sharing one BVH; DVL pings per second; the tracer alone.
#include <cmath>
#include <memory>

#include <benchmark/benchmark.h>

#include "common/core/rotations.h"
#include "common/terrain/synthetic_seabed.h"
#include "sensor_sim/sensor_simulator.h"
#include "sensor_sim/terrain_tracer.h"

namespace terrlab::sensor {
namespace {

/// The 4 km x 4 km, 2 m seabed and its BVH, built once (about 5 s).
std::shared_ptr<const TerrainTracer> big_tracer() {
  static const std::shared_ptr<const TerrainTracer> tracer = [] {
    terrain::SyntheticSeabedSpec spec;
    spec.size_north_m = 4000.0;
    spec.size_east_m = 4000.0;
    spec.spacing_m = 2.0;
    spec.base_depth_m = 150.0;
    spec.fractal.amplitude_m = 15.0;
    spec.seamounts.push_back({300.0, -200.0, 60.0, 400.0});
    auto grid = std::make_shared<const terrain::Grid>(
        terrain::make_synthetic_seabed(spec, terrain::GeoPoint{0.6422811, -2.1258846}, 42));
    return std::make_shared<const TerrainTracer>(grid);
  }();
  return tracer;
}

SensorConfig multibeam() {
  SensorConfig c;
  c.name = std::string("mbes");
  c.type = SensorType::kMultibeam;
  c.beam_count = 256;
  c.swath_rad = deg_to_rad(120.0);
  c.beam_width_rad = deg_to_rad(1.5);
  c.rays_per_beam = 16;
  c.max_range_m = 400.0;
  return c;
}

/// The vehicle runs north-east across the terrain at 60-100 m altitude, a ping every 2 m.
VehiclePose pose_at(std::int64_t i) {
  VehiclePose p;
  const double s = static_cast<double>(i % 1000) * 2.0 - 1000.0;
  p.p_N_B_m = Eigen::Vector3d(s, 0.7 * s, 70.0);
  p.R_N_B = R_N_B_from_euler(0.02 * std::sin(0.1 * static_cast<double>(i)), 0.01, deg_to_rad(35.0));
  return p;
}

void BM_MultibeamRays(benchmark::State& state) {
  auto tracer = big_tracer();
  SensorSimulator sim(multibeam(), tracer, static_cast<std::uint64_t>(state.thread_index()));
  std::int64_t i = 0;
  std::int64_t valid = 0;
  std::int64_t beams = 0;
  const std::uint64_t before = sim.rays_traced();
  for (auto _ : state) {
    const SimPing p = sim.ping(SimTime(i), pose_at(i + 500 * state.thread_index()));
    for (const SimBeam& b : p.beams) valid += b.valid;
    beams += static_cast<std::int64_t>(p.beams.size());
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(sim.rays_traced() - before));
  state.counters["pings/s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
  state.counters["valid_beams"] = benchmark::Counter(static_cast<double>(valid) / static_cast<double>(std::max<std::int64_t>(beams, 1)),
                                                    benchmark::Counter::kAvgThreads);
}
BENCHMARK(BM_MultibeamRays)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);

/// The same multibeam through a layered SVP (bent rays traced as 10 m chords).
void BM_MultibeamBentRays(benchmark::State& state) {
  auto tracer = big_tracer();
  SensorConfig c = multibeam();
  c.svp.depth_m = {0.0, 30.0, 80.0, 300.0};
  c.svp.speed_mps = {1510.0, 1495.0, 1485.0, 1488.0};
  SensorSimulator sim(c, tracer, 1);
  std::int64_t i = 0;
  const std::uint64_t before = sim.rays_traced();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.ping(SimTime(i), pose_at(i)));
    ++i;
  }
  state.counters["pings/s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
  state.counters["chords/ping"] = static_cast<double>(sim.rays_traced() - before) / static_cast<double>(std::max<std::int64_t>(i, 1));
}
BENCHMARK(BM_MultibeamBentRays)->Unit(benchmark::kMillisecond);

void BM_DvlPings(benchmark::State& state) {
  auto tracer = big_tracer();
  SensorConfig c;
  c.name = std::string("dvl");
  c.type = SensorType::kDvl;
  c.beam_count = 4;
  c.beam_width_rad = deg_to_rad(3.0);
  c.rays_per_beam = static_cast<int>(state.range(0));
  SensorSimulator sim(c, tracer, 1);
  std::int64_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.ping(SimTime(i), pose_at(i)));
    ++i;
  }
  state.SetItemsProcessed(i);  // pings
}
BENCHMARK(BM_DvlPings)->Arg(1)->Arg(16)->Unit(benchmark::kMicrosecond);

/// The tracer alone on the same fans (no detection, noise or geometry): the Embree + refinement cost.
void BM_TracerFans(benchmark::State& state) {
  auto tracer = big_tracer();
  SensorSimulator sim(multibeam(), tracer, 1);
  std::vector<TraceRay> rays;
  for (std::size_t b = 0; b < sim.beams_B().size(); ++b) {
    for (const ConeRay& k : sim.cone()) {
      const Eigen::Vector3d d_B = beam_frame(unit_vector(sim.beams_B()[b])) * k.direction;
      rays.push_back({Eigen::Vector3d::Zero(), d_B, 400.0});
    }
  }
  std::vector<TraceHit> hits(rays.size());
  std::int64_t i = 0;
  for (auto _ : state) {
    const VehiclePose p = pose_at(i++);
    std::vector<TraceRay> batch = rays;
    for (TraceRay& r : batch) {
      r.origin_N = p.p_N_B_m;
      r.direction_N = p.R_N_B * r.direction_N;
    }
    tracer->trace(batch, hits);
  }
  state.SetItemsProcessed(i * static_cast<std::int64_t>(rays.size()));
}
BENCHMARK(BM_TracerFans)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace terrlab::sensor
