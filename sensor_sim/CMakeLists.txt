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

# `terrlab sensor residuals RUN_DIR`: the sensor evaluation tool, for the terrlab executable to link
# (add_sensor_command in sensor_sim/tools/residuals_command.h).
terrlab_library(terrlab_sensor_command
  SOURCES
    tools/residuals_command.cc
  DEPS
    terrlab_sensor_messages
    terrlab_node_ports
    terrlab_mcap
    CLI11::CLI11
  PRIVATE_DEPS
    terrlab_process
    nlohmann_json::nlohmann_json
)
target_compile_definitions(terrlab_sensor_command PRIVATE
  TERRLAB_SENSOR_PLOT_SOURCE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/tools/plot_sensor_residuals.py")
configure_file(tools/plot_sensor_residuals.py ${CMAKE_BINARY_DIR}/bin/plot_sensor_residuals.py COPYONLY)
