# The terrlab command: launcher, coordinator, recorder, replay, and the tools.
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math: chi-square quantiles of the referee
terrlab_library(terrlab_runner
  SOURCES
    scenario.cc
    scenario_keys.cc
    keys_command.cc
    process_group.cc
    progress.cc
    recorder.cc
    run_command.cc
    run_prepare.cc
    run_launch.cc
    run_coordinate.cc
    run_finish.cc
    run_profile.cc
    replay_command.cc
    recording_source.cc
    evaluation.cc
    ensemble_nees.cc
    run_outputs.cc
    evaluate_command.cc
    pcrb_outputs.cc
    report_data.cc
    recorded_samples.cc
    report_command.cc
    montecarlo_command.cc
    components.cc
    security_config.cc
    security_documents.cc
    certs_command.cc
    hosts.cc
    node_command.cc
    external_participants.cc
  DEPS terrlab_dds terrlab_mcap terrlab_config terrlab_core yaml-cpp CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json Boost::headers
       terrlab_terrain terrlab_vehicle terrlab_sensor terrlab_ins terrlab_nav terrlab_nav_node)

terrlab_executable(terrlab SOURCES main.cc DEPS terrlab_runner terrlab_map_command terrlab_depth_command terrlab_sensor_command CLI11::CLI11)
# `terrlab run` starts the component nodes: build them with it.
foreach(node vehicle_sim sensor_sim ins_bridge terrain_nav)
  if(TARGET ${node})
    add_dependencies(terrlab ${node})
  endif()
endforeach()
target_compile_definitions(terrlab_runner PRIVATE TERRLAB_REPORT_SOURCE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/report.py")
configure_file(report.py ${CMAKE_BINARY_DIR}/bin/report.py COPYONLY)
