# tests/vehicle_sim: one GoogleTest executable per unit.
terrlab_test(vehicle_dynamics_test SOURCES dynamics_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)
terrlab_test(vehicle_autopilot_test SOURCES autopilot_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)
terrlab_test(vehicle_params_test SOURCES vehicle_params_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)
terrlab_test(vehicle_config_test SOURCES vehicle_config_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)
terrlab_test(vehicle_simulator_test SOURCES vehicle_simulator_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)

# Through the real terrlab command (needs terrlab, vehicle_sim and the test participant built).
if(TARGET terrlab_test_command AND TARGET terrlab AND TARGET test_participant)
  terrlab_test(vehicle_run_test SOURCES vehicle_run_test.cc
    DEPS terrlab_test_command terrlab_dds terrlab_vehicle terrlab_terrain nlohmann_json::nlohmann_json
    LABELS "vehicle_sim;integration" TIMEOUT 300)
  add_dependencies(vehicle_run_test terrlab vehicle_sim test_participant)
endif()
terrlab_test(vehicle_trajectory_file_test SOURCES trajectory_file_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)
terrlab_test(vehicle_cross_track_test SOURCES cross_track_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)
# The node's adapter without DDS (vehicle_sim/node/vehicle_adapter.h): both modes.
terrlab_test(vehicle_adapter_test SOURCES vehicle_adapter_test.cc DEPS terrlab_vehicle_node LABELS vehicle_sim)
