# The sensor_sim node: VehicleTruth in, BathyPing and SensorInfo out (lockstep participant).
terrlab_executable(sensor_sim
  SOURCES
    sensor_sim_main.cc
    ping_messages.cc
  DEPS
    terrlab_sensor
    terrlab_dds
)
