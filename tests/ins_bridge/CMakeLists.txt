# ins_bridge tests (ctest label ins_bridge).
add_library(terrlab_ins_test_trajectory STATIC trajectory.cc)
target_include_directories(terrlab_ins_test_trajectory PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(terrlab_ins_test_trajectory PRIVATE ${TERRLAB_WARNINGS})
target_link_libraries(terrlab_ins_test_trajectory PUBLIC terrlab_ins)

terrlab_test(ins_strapdown_test SOURCES strapdown_test.cc DEPS terrlab_ins_test_trajectory LABELS ins_bridge)
terrlab_test(ins_eskf_test SOURCES eskf_test.cc DEPS terrlab_ins_test_trajectory LABELS ins_bridge)
terrlab_test(ins_marginal_replacement_test SOURCES marginal_replacement_test.cc DEPS terrlab_ins LABELS ins_bridge)
terrlab_test(ins_aided_ins_test SOURCES aided_ins_test.cc DEPS terrlab_ins_test_trajectory LABELS ins_bridge)
terrlab_test(ins_dvl_drift_test SOURCES dvl_drift_test.cc DEPS terrlab_ins_test_trajectory LABELS ins_bridge)
terrlab_test(ins_depth_formula_test SOURCES depth_formula_test.cc DEPS terrlab_depth_command LABELS ins_bridge)
terrlab_test(ins_imu_errors_test SOURCES imu_errors_test.cc DEPS terrlab_ins LABELS ins_bridge)
terrlab_test(ins_bias_model_test SOURCES bias_model_test.cc DEPS terrlab_ins_test_trajectory LABELS ins_bridge)
terrlab_test(ins_epoch_history_test SOURCES epoch_history_test.cc DEPS terrlab_ins LABELS ins_bridge)
terrlab_test(ins_epoch_nav_model_test SOURCES epoch_nav_model_test.cc DEPS terrlab_ins LABELS ins_bridge)
terrlab_test(ins_translation_model_test SOURCES translation_model_test.cc DEPS terrlab_ins_test_trajectory LABELS ins_bridge)
terrlab_test(ins_external_nav_test SOURCES external_nav_test.cc DEPS terrlab_ins LABELS ins_bridge)
terrlab_test(ins_config_test SOURCES ins_config_test.cc DEPS terrlab_ins LABELS ins_bridge)
terrlab_test(ins_nav_model_contract_test SOURCES nav_model_contract_test.cc DEPS terrlab_ins_test_trajectory LABELS ins_bridge)

# The node: core <-> message mapping, and `terrlab run` with ins_bridge beside a test truth publisher.
terrlab_test(ins_node_test SOURCES ins_node_test.cc DEPS terrlab_ins_node terrlab_ins_test_trajectory LABELS ins_bridge)
terrlab_executable(ins_truth_publisher SOURCES ins_truth_publisher.cc DEPS terrlab_ins_test_trajectory terrlab_dds terrlab_node_ports)
terrlab_test(ins_bridge_run_test SOURCES ins_bridge_run_test.cc
  DEPS terrlab_test_command terrlab_ins_node terrlab_dds LABELS ins_bridge integration TIMEOUT 300)
add_dependencies(ins_bridge_run_test terrlab ins_bridge ins_truth_publisher)
