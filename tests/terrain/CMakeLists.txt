# tests/terrain: one GoogleTest executable per unit.
terrlab_test(terrain_map_contract_test SOURCES map_contract_test.cc DEPS terrlab_terrain LABELS terrain)
terrlab_test(terrain_gdal_raster_test SOURCES gdal_raster_test.cc DEPS terrlab_terrain GDAL::GDAL LABELS terrain)
terrlab_test(terrain_raster_to_grid_test SOURCES raster_to_grid_test.cc DEPS terrlab_terrain LABELS terrain)

# Test-only driver for the `map` subcommand (the terrlab executable belongs to scenarios/runner).
terrlab_executable(terrain_map_cli SOURCES map_cli_main.cc DEPS terrlab_map_command)
terrlab_test(terrain_bad_input_test SOURCES bad_input_test.cc DEPS terrlab_terrain GDAL::GDAL LABELS terrain)
add_dependencies(terrain_bad_input_test terrain_map_cli)
terrlab_test(terrain_map_cli_test SOURCES map_cli_test.cc DEPS terrlab_terrain LABELS terrain)
add_dependencies(terrain_map_cli_test terrain_map_cli)
terrlab_test(terrain_synthetic_seabed_test SOURCES synthetic_seabed_test.cc DEPS terrlab_terrain LABELS terrain)
terrlab_test(terrain_dtm_simulator_test SOURCES dtm_simulator_test.cc DEPS terrlab_terrain LABELS terrain)
terrlab_test(terrain_meshes_test SOURCES meshes_test.cc DEPS terrlab_terrain embree PkgConfig::BULLET64 LABELS terrain)
terrlab_test(terrain_gdal_formats_test SOURCES gdal_formats_test.cc DEPS terrlab_terrain GDAL::GDAL LABELS terrain)
terrlab_test(terrain_sounding_grid_test SOURCES sounding_grid_test.cc DEPS terrlab_terrain LABELS terrain)
terrlab_test(terrain_config_test SOURCES terrain_config_test.cc DEPS terrlab_terrain LABELS terrain)
terrlab_test(terrain_nodata_test SOURCES nodata_test.cc DEPS terrlab_terrain GDAL::GDAL LABELS terrain)
terrlab_test(terrain_native_grid_test SOURCES native_grid_test.cc DEPS terrlab_terrain GDAL::GDAL LABELS terrain)
