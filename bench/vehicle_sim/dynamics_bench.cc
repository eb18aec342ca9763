/// Dynamics steps per second: Bullet rigid body + hydrodynamic model, in open water and over a Bullet
/// heightfield seabed (near it, so the narrow phase has triangles to test), and the whole vehicle
/// (autopilot, guidance, truth sample with geodetic position and altitude).
///   build/<dir>/bin/vehicle_dynamics_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>

#include "common/terrain/synthetic_seabed.h"
#include "vehicle_sim/dynamics.h"
#include "vehicle_sim/vehicle_simulator.h"

namespace terrlab::vehicle {
namespace {

VehicleParams params() {
  VehicleParams p = load_vehicle_params(std::string(TERRLAB_SOURCE_DIR) + "/vehicle_sim/vehicles/remus100.yaml");
  p.buoyancy_N = p.weight_N();  // stays at its depth while circling
  return p;
}

std::shared_ptr<const terrain::Grid> seabed(double size_m, double spacing_m) {
  terrain::SyntheticSeabedSpec spec;
  spec.size_north_m = size_m;
  spec.size_east_m = size_m;
  spec.spacing_m = spacing_m;
  spec.base_depth_m = 60;
  spec.fractal.amplitude_m = 2.0;
  spec.fractal.wavelength_m = 200;
  return std::make_shared<terrain::Grid>(terrain::make_synthetic_seabed(spec, {0.6422, -2.1262}, 3));
}

/// Full rudder, 1500 rpm: a steady 9 m circle, so the vehicle stays over the same seabed.
void run_dynamics(benchmark::State& state, std::shared_ptr<const terrain::Grid> grid, double depth_m) {
  VehicleDynamics dyn(params(), grid, OceanCurrent(0.1, 0.05), 0.01);
  Vector6d nu = Vector6d::Zero();
  nu[0] = 1.5;
  dyn.reset({0, 0, depth_m}, Euler{}, nu);
  const Actuators act{-0.2, 0.0, 1500};
  for (auto _ : state) {
    dyn.step(act);
    benchmark::DoNotOptimize(dyn.state());
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DynamicsOpenWater(benchmark::State& state) { run_dynamics(state, nullptr, 30); }
BENCHMARK(BM_DynamicsOpenWater);

/// 1001 x 1001 node heightfield (5 km at 5 m), vehicle 4 m above the mean seabed.
void BM_DynamicsHeightfield1001(benchmark::State& state) {
  static const auto grid = seabed(5000, 5);
  run_dynamics(state, grid, 56);
}
BENCHMARK(BM_DynamicsHeightfield1001);

/// Worst case: a heavy vehicle dragging along the seabed under thrust (contacts every step).
void BM_DynamicsSeabedContact(benchmark::State& state) {
  static const auto grid = seabed(5000, 5);
  VehicleParams p = params();
  p.buoyancy_N = p.weight_N() - 30.0;
  VehicleDynamics dyn(p, grid, OceanCurrent(), 0.01);
  dyn.reset({0, 0, 50}, Euler{}, Vector6d::Zero());
  for (int i = 0; i < 3000; ++i) dyn.step({-0.2, 0.0, 1500});  // settle onto the seabed
  int contacts = 0;
  for (auto _ : state) {
    dyn.step({-0.2, 0.0, 1500});
    contacts += dyn.state().seabed_contact ? 1 : 0;
  }
  state.counters["contact_fraction"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DynamicsSeabedContact);

/// The whole vehicle: autopilot, LOS guidance around a square, truth sample (lat/lon, altitude, f_B).
void BM_VehicleSimulatorStep(benchmark::State& state) {
  static const auto grid = seabed(5000, 5);
  VehicleConfig c;
  c.start.north_m = 0;
  c.start.east_m = 0;
  c.start.depth_m = 40;
  c.guidance.steer_on = SteerOn::kTruth;
  c.guidance.altitude_m = 10;
  for (int lap = 0; lap < 200; ++lap) {
    for (const Waypoint w : {Waypoint{400, 0}, Waypoint{400, 400}, Waypoint{0, 400}, Waypoint{0, 0}}) {
      c.guidance.waypoints.push_back(w);
    }
  }
  VehicleSimulator sim(c, params(), grid, 1);
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VehicleSimulatorStep);

}  // namespace
}  // namespace terrlab::vehicle
