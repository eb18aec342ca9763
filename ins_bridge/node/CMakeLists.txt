# The ins_bridge node: DDS adapter (ins_node) + main.
terrlab_library(terrlab_ins_node
  SOURCES ins_node.cc
  DEPS terrlab_ins terrlab_dds nlohmann_json::nlohmann_json)
terrlab_executable(ins_bridge SOURCES main.cc DEPS terrlab_ins_node CLI11::CLI11 spdlog::spdlog)
