# Integration tests: real processes over real DDS, through the real terrlab command.
terrlab_executable(test_participant SOURCES test_participant.cc DEPS terrlab_dds)
