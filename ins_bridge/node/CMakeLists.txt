# The ins_bridge node: step logic (ins_node), its adapter (ins_adapter, no DDS) + main (common/node/node_main.h).
terrlab_library(terrlab_ins_node
  SOURCES ins_node.cc ins_adapter.cc
  DEPS terrlab_ins terrlab_msgs terrlab_node_ports nlohmann_json::nlohmann_json spdlog::spdlog)
terrlab_executable(ins_bridge SOURCES main.cc DEPS terrlab_ins_node terrlab_node)
