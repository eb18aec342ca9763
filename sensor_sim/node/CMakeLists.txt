# The sensor_sim node: VehicleTruth in, BathyPing and SensorInfo out (lockstep participant).
# Message mapping (core types <-> DDS contract), shared with the residuals tool, and the adapter (no DDS);
# main is common/node/node_main.h.
terrlab_library(terrlab_sensor_messages
  SOURCES ping_messages.cc
  DEPS terrlab_sensor terrlab_dds)
terrlab_library(terrlab_sensor_node
  SOURCES sensor_adapter.cc
  DEPS terrlab_sensor_messages terrlab_node_ports spdlog::spdlog)

terrlab_executable(sensor_sim
  SOURCES sensor_sim_main.cc
  DEPS terrlab_sensor_node terrlab_node)
