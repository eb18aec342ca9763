# common/config: scenario-style YAML loading, --set overrides, validation with file:line.
terrlab_library(terrlab_config
  SOURCES config.cc
  DEPS yaml-cpp terrlab_core)
