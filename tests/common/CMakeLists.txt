# tests/common: one GoogleTest executable per unit of common/core and common/config.
terrlab_test(config_test SOURCES config_test.cc DEPS terrlab_config)
terrlab_test(random_stream_test SOURCES random_stream_test.cc DEPS terrlab_core)
terrlab_test(rotations_test SOURCES rotations_test.cc DEPS terrlab_core)
terrlab_test(sim_time_test SOURCES sim_time_test.cc DEPS terrlab_core)
terrlab_test(wgs84_test SOURCES wgs84_test.cc DEPS terrlab_core)
terrlab_test(crash_report_test SOURCES crash_report_test.cc DEPS terrlab_core)
terrlab_test(exit_deadline_test SOURCES exit_deadline_test.cc DEPS terrlab_core)
