# The vehicle_sim node: DDS mapping (truth_messages) + main.
terrlab_library(terrlab_vehicle_node
  SOURCES truth_messages.cc
  DEPS terrlab_vehicle terrlab_dds)
terrlab_executable(vehicle_sim SOURCES main.cc DEPS terrlab_vehicle_node CLI11::CLI11 spdlog::spdlog)
