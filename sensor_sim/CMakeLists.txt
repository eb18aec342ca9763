# sensor_sim: bathymetric sensors by Embree beam-cone ray tracing against the true terrain.
# Core library terrlab_sensor (no DDS); the node in node/.
terrlab_library(terrlab_sensor
  SOURCES
    sensor_config.cc
    sensor_keys.cc
    beam_pattern.cc
    terrain_tracer.cc
    sound_velocity_profile.cc
    error_model.cc
    sensor_simulator.cc
    truth_track.cc
    beam_footprint.cc
  DEPS
    terrlab_core
    terrlab_config
    terrlab_terrain
    Eigen3::Eigen
  PRIVATE_DEPS
    embree
)

add_subdirectory(node)

# The plot script of `terrlab sensor residuals` (scenarios/runner/commands/residuals_command.h), beside terrlab.
configure_file(tools/plot_sensor_residuals.py ${CMAKE_BINARY_DIR}/bin/plot_sensor_residuals.py COPYONLY)
