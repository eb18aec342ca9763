# bench/terrain_nav: estimator update times (figures in terrain_nav/README.md).
terrlab_benchmark(terrain_nav_bench SOURCES nav_bench.cc ../../tests/terrain_nav/nav_sim.cc DEPS terrlab_nav terrlab_terrain GDAL::GDAL)
terrlab_benchmark(pcrb_bench SOURCES pcrb_bench.cc ../../tests/terrain_nav/nav_sim.cc DEPS terrlab_nav terrlab_terrain)
