# tests/sensor_sim: one GoogleTest executable per unit, plus the run through the real terrlab command.
terrlab_test(sensor_config_test SOURCES sensor_config_test.cc DEPS terrlab_sensor LABELS sensor_sim)
terrlab_test(sensor_beam_geometry_test SOURCES beam_geometry_test.cc DEPS terrlab_sensor LABELS sensor_sim)
terrlab_test(sensor_simulator_test SOURCES sensor_simulator_test.cc DEPS terrlab_sensor LABELS sensor_sim)
terrlab_test(sensor_contract_test SOURCES sensor_contract_test.cc DEPS terrlab_sensor LABELS sensor_sim)
terrlab_test(sensor_error_model_contract_test SOURCES error_model_contract_test.cc DEPS terrlab_sensor LABELS sensor_sim)
terrlab_test(sensor_svp_test SOURCES svp_test.cc DEPS terrlab_sensor LABELS sensor_sim)
terrlab_test(sensor_truth_track_test SOURCES truth_track_test.cc DEPS terrlab_sensor LABELS sensor_sim)

# A test-only truth source: VehicleTruth along a straight line at constant depth and heading.
terrlab_executable(sensor_test_truth SOURCES test_truth_main.cc DEPS terrlab_dds terrlab_core)
# Test-only driver of the `sensor residuals` subcommand (the terrlab executable belongs to scenarios/runner).
terrlab_executable(sensor_residuals_cli SOURCES residuals_cli_main.cc DEPS terrlab_sensor_command)
terrlab_test(sensor_footprint_test SOURCES footprint_test.cc DEPS terrlab_sensor LABELS sensor_sim)
# The node's adapter without DDS (sensor_sim/node/sensor_adapter.h).
terrlab_test(sensor_adapter_test SOURCES sensor_adapter_test.cc DEPS terrlab_sensor_node LABELS sensor_sim)
if(TARGET terrlab_test_command)
  terrlab_test(sensor_sim_run_test SOURCES sensor_sim_run_test.cc
    DEPS terrlab_test_command terrlab_dds terrlab_mcap nlohmann_json::nlohmann_json LABELS sensor_sim TIMEOUT 300)
  target_compile_definitions(sensor_sim_run_test PRIVATE
    TERRLAB_SENSOR_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
  add_dependencies(sensor_sim_run_test terrlab sensor_sim sensor_test_truth sensor_residuals_cli)
endif()
