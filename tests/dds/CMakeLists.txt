terrlab_test(validate_test SOURCES validate_test.cc DEPS terrlab_dds LABELS dds)
terrlab_test(topics_test SOURCES topics_test.cc DEPS terrlab_dds LABELS dds)
terrlab_test(lockstep_input_test SOURCES lockstep_input_test.cc DEPS terrlab_dds LABELS dds)
terrlab_test(discovery_test SOURCES discovery_test.cc DEPS terrlab_dds LABELS dds)
