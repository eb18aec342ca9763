# bench/terrain: Google Benchmark executables (not run by ctest).
terrlab_benchmark(terrain_map_bench SOURCES map_bench.cc DEPS terrlab_terrain GDAL::GDAL)
terrlab_benchmark(terrain_mesh_bench SOURCES mesh_bench.cc DEPS terrlab_terrain embree)
terrlab_benchmark(terrain_raster_bench SOURCES raster_bench.cc DEPS terrlab_terrain)
