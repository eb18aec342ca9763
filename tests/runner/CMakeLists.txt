terrlab_test(evaluation_test SOURCES evaluation_test.cc DEPS terrlab_runner LABELS runner)
