# bench/vehicle_sim: dynamics steps per second with the heightfield seabed (target >= 50,000/s).
terrlab_benchmark(vehicle_dynamics_bench SOURCES dynamics_bench.cc DEPS terrlab_vehicle)
