terrlab_test(evaluation_test SOURCES evaluation_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(hosts_test SOURCES hosts_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(ensemble_nees_test SOURCES ensemble_nees_test.cc DEPS terrlab_runner LABELS runner)
terrlab_test(pcrb_outputs_test SOURCES pcrb_outputs_test.cc DEPS terrlab_runner LABELS runner)
