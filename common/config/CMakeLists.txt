# common/config: scenario-style YAML loading, --set overrides, validation with file:line, declared keys.
terrlab_library(terrlab_config
  SOURCES config.cc key_table.cc readers.cc
  DEPS yaml-cpp terrlab_core)
