# The sensor_sim node: VehicleTruth in, BathyPing and SensorInfo out (lockstep participant).
# Message mapping (core types <-> DDS contract), shared with the residuals tool.
terrlab_library(terrlab_sensor_messages
  SOURCES ping_messages.cc
  DEPS terrlab_sensor terrlab_dds)

terrlab_executable(sensor_sim
  SOURCES sensor_sim_main.cc
  DEPS terrlab_sensor_messages)
