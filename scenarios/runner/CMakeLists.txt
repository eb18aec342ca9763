# The runner: what the terrlab commands share (scenario loading and validation, launcher, recorder, replay source,
# evaluation, report data). The commands themselves and the terrlab executable are in commands/.
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math: chi-square quantiles of the referee
terrlab_library(terrlab_runner
  SOURCES
    scenario.cc
    scenario_keys.cc
    process_group.cc
    stack_dump.cc
    secured_discovery.cc
    progress.cc
    recorder.cc
    run_profile.cc
    recording_source.cc
    evaluation.cc
    ensemble_nees.cc
    run_outputs.cc
    pcrb_outputs.cc
    report_data.cc
    recorded_samples.cc
    components.cc
    security_config.cc
    security_documents.cc
    hosts.cc
    external_participants.cc
  DEPS terrlab_dds terrlab_mcap terrlab_config terrlab_core terrlab_process yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json Boost::headers
       terrlab_terrain terrlab_vehicle terrlab_sensor terrlab_ins terrlab_nav terrlab_nav_node)
configure_file(report.py ${CMAKE_BINARY_DIR}/bin/report.py COPYONLY)

add_subdirectory(commands)
