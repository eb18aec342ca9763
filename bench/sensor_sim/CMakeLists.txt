# bench/sensor_sim: ray-tracing throughput of the simulated sensors (not run by ctest).
terrlab_benchmark(sensor_sim_bench SOURCES sensor_sim_bench.cc DEPS terrlab_sensor)
