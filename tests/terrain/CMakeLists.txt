# tests/terrain: one GoogleTest executable per unit.
terrlab_test(terrain_map_contract_test SOURCES map_contract_test.cc DEPS terrlab_terrain)
terrlab_test(terrain_gdal_raster_test SOURCES gdal_raster_test.cc DEPS terrlab_terrain GDAL::GDAL)
