# The vehicle_sim node: message mapping (truth_messages) and the adapter (vehicle_adapter), no DDS; main is
# common/node/node_main.h.
terrlab_library(terrlab_vehicle_node
  SOURCES truth_messages.cc vehicle_adapter.cc
  DEPS terrlab_vehicle terrlab_msgs terrlab_node_ports spdlog::spdlog)
terrlab_executable(vehicle_sim SOURCES main.cc DEPS terrlab_vehicle_node terrlab_node)
