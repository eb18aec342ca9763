/// The posterior Cramér-Rao bound of a 1-hour run (terrain_nav/pcrb.h; target < 2 s): the default
/// scenario's PMF configuration (DVL 4 beams at 2 Hz and multibeam 64 beams at 1 Hz, time decimation 2 s,
/// spatial decimation 20 m, 1 m extra noise) over an hour of lawnmower (6 legs of 900 m at 1.5 m/s) on the
/// rough synthetic seabed with a bilinear 10 m DTM. The pings are simulated once, outside the timing; the
/// timed part is the whole PcrbTracker pass (Meas fusion, decimation, Map queries, recursion).
#include <algorithm>
#include <cmath>

#include <benchmark/benchmark.h>

#include "terrain_nav/pcrb.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

const test::World& world() {
  static const test::World w = test::make_world(test::Seabed::kRough, 1);
  return w;
}

struct Ping {
  test::Sample sample;
  const SensorModel* sensor;
};

const test::SensorSim& dvl() {
  static const test::SensorSim s = test::dvl();
  return s;
}
const test::SensorSim& mbes() {
  static const test::SensorSim s = test::multibeam(64);
  return s;
}

/// One hour of pings, in time order: legs of 600 s alternating north and south, 100 m apart.
const std::vector<Ping>& one_hour() {
  static const std::vector<Ping> pings = [] {
    std::vector<Ping> out;
    constexpr int kLegs = 6;
    constexpr double kLegS = 600.0;
    for (int leg = 0; leg < kLegs; ++leg) {
      test::RunSpec spec;
      spec.speed_mps = 1.5;
      spec.heading_rad = leg % 2 == 0 ? 0.0 : 3.14159265358979323846;
      spec.start_NE_m = Eigen::Vector2d(leg % 2 == 0 ? -450.0 : 450.0, -300.0 + 100.0 * leg);
      spec.depth_m = 80.0;
      const auto offset_ns = static_cast<std::int64_t>(leg * kLegS * 1e9);
      for (const auto& [sensor, name, rate_hz] : {std::tuple{&dvl(), "dvl", 2.0}, std::tuple{&mbes(), "mbes", 1.0}}) {
        spec.rate_hz = rate_hz;
        spec.pings = static_cast<int>(kLegS * rate_hz);
        for (test::Sample s : test::simulate_run(world(), *sensor, spec, 1 + static_cast<std::uint64_t>(leg))) {
          s.nav.stamp_ns += offset_ns;
          s.bat.stamp_ns += offset_ns;
          s.bat.sensor = name;
          out.push_back({s, &sensor->model});
        }
      }
    }
    std::stable_sort(out.begin(), out.end(), [](const Ping& a, const Ping& b) { return a.sample.bat.stamp_ns < b.sample.bat.stamp_ns; });
    return out;
  }();
  return pings;
}

void BM_PcrbOneHour(benchmark::State& state) {
  EstimatorConfig c;
  c.name = "pmf";
  c.sensors = {"dvl", "mbes"};
  c.prior_std_m = 50.0;
  c.half_width_m = 200.0;
  c.extra_std_m = 1.0;
  c.decimation.min_interval_s = 2.0;
  c.decimation.min_spacing_m = 20.0;
  const auto& pings = one_hour();
  const terrain::LocalFrame& frame = world().dtm_map->frame();
  std::size_t beams = 0, epochs = 0;
  double final_sigma_m = 0.0;
  for (auto _ : state) {
    PcrbTracker tracker(c, world().dtm_map);
    beams = epochs = 0;
    for (const Ping& p : pings) {
      const terrain::NorthEast n = frame.to_local({p.sample.nav.lat_rad, p.sample.nav.lon_rad});
      const terrain::NorthEast p_true{n.north_m + p.sample.true_delta_NE_m.x(), n.east_m + p.sample.true_delta_NE_m.y()};
      if (auto e = tracker.process(p.sample.nav, p.sample.bat, *p.sensor, p_true)) {
        beams += e->beams;
        ++epochs;
        final_sigma_m = std::sqrt(e->bound_NE_m2.trace());
      }
    }
    benchmark::DoNotOptimize(final_sigma_m);
  }
  state.counters["pings"] = static_cast<double>(pings.size());
  state.counters["updates"] = static_cast<double>(epochs);
  state.counters["beams_used"] = static_cast<double>(beams);
  state.counters["final_pcrb_sigma_m"] = final_sigma_m;
}
BENCHMARK(BM_PcrbOneHour)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace terrlab::nav
