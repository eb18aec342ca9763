# The terrain_nav node: message mapping (nav_messages), its file (node_config), the step logic (ping_fusion)
# and the adapter (nav_adapter), none of them DDS; main is common/node/node_main.h. One process per estimator.
terrlab_library(terrlab_nav_node
  SOURCES nav_messages.cc node_config.cc ping_fusion.cc nav_adapter.cc
  DEPS terrlab_nav terrlab_msgs terrlab_node_ports spdlog::spdlog)
terrlab_executable(terrain_nav SOURCES main.cc DEPS terrlab_nav_node terrlab_node)
