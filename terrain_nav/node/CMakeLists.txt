# The terrain_nav node: DDS mapping (nav_messages) + main. One process per configured estimator.
terrlab_library(terrlab_nav_node
  SOURCES nav_messages.cc node_config.cc
  DEPS terrlab_nav terrlab_dds)
terrlab_executable(terrain_nav SOURCES main.cc DEPS terrlab_nav_node CLI11::CLI11 spdlog::spdlog)
