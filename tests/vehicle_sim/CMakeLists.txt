# tests/vehicle_sim: one GoogleTest executable per unit.
terrlab_test(vehicle_dynamics_test SOURCES dynamics_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)
terrlab_test(vehicle_autopilot_test SOURCES autopilot_test.cc DEPS terrlab_vehicle LABELS vehicle_sim)
