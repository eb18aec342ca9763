# Every terrlab subcommand, one file pair each with its add_<name>_command (main.cc wires them into the terrlab
# executable); the libraries they use stay with their components and in scenarios/runner.
terrlab_library(terrlab_commands
  SOURCES
    run_command.cc
    run_prepare.cc
    run_launch.cc
    run_coordinate.cc
    run_finish.cc
    replay_command.cc
    evaluate_command.cc
    report_command.cc
    montecarlo_command.cc
    certs_command.cc
    keys_command.cc
    node_command.cc
  DEPS terrlab_runner terrlab_process CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
target_compile_definitions(terrlab_commands PRIVATE
  TERRLAB_REPORT_SOURCE_FILE="${PROJECT_SOURCE_DIR}/scenarios/runner/report.py")

# The component tools, each a library of its own for the tests that drive it alone.
# `terrlab map info|query` (GDAL rasters).
terrlab_library(terrlab_map_command SOURCES map_command.cc DEPS terrlab_terrain CLI11::CLI11
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
# `terrlab depth ...` (ins_bridge's pressure-to-depth formulas).
terrlab_library(terrlab_depth_command SOURCES depth_command.cc DEPS terrlab_ins CLI11::CLI11)
# `terrlab sensor residuals RUN_DIR`: the sensor evaluation tool; its plot script is sensor_sim/tools'.
terrlab_library(terrlab_sensor_command
  SOURCES residuals_command.cc
  DEPS terrlab_sensor_messages terrlab_node_ports terrlab_mcap CLI11::CLI11
  PRIVATE_DEPS terrlab_process nlohmann_json::nlohmann_json)
target_compile_definitions(terrlab_sensor_command PRIVATE
  TERRLAB_SENSOR_PLOT_SOURCE_FILE="${PROJECT_SOURCE_DIR}/sensor_sim/tools/plot_sensor_residuals.py")

terrlab_executable(terrlab SOURCES main.cc
  DEPS terrlab_commands terrlab_map_command terrlab_depth_command terrlab_sensor_command CLI11::CLI11)
# `terrlab run` starts the component nodes: build them with it.
foreach(node vehicle_sim sensor_sim ins_bridge terrain_nav)
  if(TARGET ${node})
    add_dependencies(terrlab ${node})
  endif()
endforeach()
