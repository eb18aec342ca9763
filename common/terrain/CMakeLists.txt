# terrlab_terrain: grids, GDAL I/O, synthetic seabeds, DTM simulator, Map plug-ins, meshes.
terrlab_library(terrlab_terrain
  SOURCES
    local_frame.cc
    grid.cc
    gdal_session.cc
    gdal_raster.cc
    raster_georef.cc
    raster_to_grid.cc
    raster_info.cc
    map.cc
    nearest_map.cc
    bilinear_map.cc
    bicubic_map.cc
    make_map.cc
    synthetic_seabed.cc
    dtm_simulator.cc
    triangle_mesh.cc
    bullet_heightfield.cc
    sounding_grid.cc
    nodata_fill.cc
    terrain_config.cc
  DEPS
    Eigen3::Eigen
    terrlab::geographiclib
    terrlab_config
  PRIVATE_DEPS
    GDAL::GDAL
)

# The `terrlab map info|query` subcommand, linked into the terrlab executable by scenarios/runner.
terrlab_library(terrlab_map_command
  SOURCES
    ../../scenarios/runner/map_command.cc
  DEPS
    terrlab_terrain
    CLI11::CLI11
)
