terrlab_test(evaluation_test SOURCES evaluation_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(hosts_test SOURCES hosts_test.cc DEPS terrlab_commands LABELS runner)
terrlab_test(ensemble_nees_test SOURCES ensemble_nees_test.cc DEPS terrlab_commands LABELS runner)
terrlab_test(pcrb_outputs_test SOURCES pcrb_outputs_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(scenario_keys_test SOURCES scenario_keys_test.cc DEPS terrlab_commands LABELS runner)
terrlab_test(trajectory_duration_test SOURCES trajectory_duration_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(log_ending_test SOURCES log_ending_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(stack_dump_test SOURCES stack_dump_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(secured_discovery_test SOURCES secured_discovery_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(component_paths_test SOURCES component_paths_test.cc DEPS terrlab_runner LABELS runner)
# Issue 19's acceptance: no function in scenarios/ longer than 80 lines (tools/function_lengths.py lists them).
add_test(NAME function_lengths_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/function_lengths.py --max 80 ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties(function_lengths_test PROPERTIES LABELS runner)
