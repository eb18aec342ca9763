# tests/common: one GoogleTest executable per unit of common/core and common/config.
terrlab_test(config_test SOURCES config_test.cc DEPS terrlab_config)
terrlab_test(sim_time_test SOURCES sim_time_test.cc DEPS terrlab_core)
