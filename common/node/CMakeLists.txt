# common/node: the one shape of every node (node_main.h). Two libraries, so that an adapter and its tests
# need no DDS runtime: terrlab_node_ports (the --config file, the typed ports, the VehicleTruth mapping) and
# terrlab_node (main).
terrlab_library(terrlab_node_ports
  SOURCES node_file.cc truth_message.cc
  DEPS terrlab_config terrlab_core terrlab_msgs nlohmann_json::nlohmann_json)
terrlab_library(terrlab_node
  SOURCES node_main.cc
  DEPS terrlab_node_ports terrlab_dds CLI11::CLI11 spdlog::spdlog)
