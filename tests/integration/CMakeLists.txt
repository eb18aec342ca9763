# Integration tests: real processes over real DDS, through the real terrlab command.
terrlab_executable(test_participant SOURCES test_participant.cc DEPS terrlab_dds)
terrlab_executable(injector SOURCES injector.cc DEPS terrlab_dds)

add_library(terrlab_test_command STATIC command.cc)
target_include_directories(terrlab_test_command PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(terrlab_test_command PRIVATE ${TERRLAB_WARNINGS})
target_compile_definitions(terrlab_test_command PRIVATE
  TERRLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TERRLAB_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(terrlab_test_command PUBLIC GTest::gtest)

# Integration tests start terrlab and test_participant: build them first.
function(terrlab_integration_test name)
  terrlab_test(${name} SOURCES ${name}.cc DEPS terrlab_test_command ${ARGN} LABELS integration TIMEOUT 300)
  add_dependencies(${name} terrlab test_participant)
endfunction()

terrlab_integration_test(lockstep_run_test nlohmann_json::nlohmann_json)
terrlab_integration_test(fault_test terrlab_mcap)
terrlab_integration_test(netns_test)
terrlab_integration_test(multihost_test terrlab_dds)
terrlab_integration_test(bad_samples_test)
terrlab_integration_test(replay_test)
terrlab_integration_test(report_test)
terrlab_integration_test(montecarlo_test nlohmann_json::nlohmann_json)
terrlab_integration_test(closed_loop_test nlohmann_json::nlohmann_json)
terrlab_integration_test(pcrb_run_test nlohmann_json::nlohmann_json)
terrlab_integration_test(scenario_files_test nlohmann_json::nlohmann_json)
# Every shipped scenario's recorded files against their digests (behaviour unchanged, issue 19).
terrlab_integration_test(golden_outputs_test)
# Secured discovery in Fast DDS 2.9 stalls now and then when the machine is loaded (issue 17 part 6, not
# root-caused): the secured runs get the machine to themselves rather than a rerun of the suite.
# TIMEOUT: a secured run may need up to 5 attempts of a 30 s ready timeout (docs/SECURITY.md), two runs a test.
terrlab_test(security_test SOURCES security_test.cc DEPS terrlab_test_command terrlab_dds LABELS integration TIMEOUT 900
             SERIAL)
add_dependencies(security_test terrlab test_participant)
add_dependencies(security_test injector)
terrlab_integration_test(external_equipment_test terrlab_dds nlohmann_json::nlohmann_json)
add_dependencies(external_equipment_test example_dvl_publisher)
# The soak test: 2 simulated hours of the closed loop (several minutes of wall time): ctest -L soak.
terrlab_test(soak_test SOURCES soak_test.cc DEPS terrlab_test_command nlohmann_json::nlohmann_json LABELS soak TIMEOUT 2400)
add_dependencies(soak_test terrlab)
terrlab_integration_test(survey_test nlohmann_json::nlohmann_json GDAL::GDAL)
# A campaign as a Slurm job array on a one-node cluster the test starts (skipped where Slurm cannot start).
terrlab_integration_test(slurm_test nlohmann_json::nlohmann_json)
