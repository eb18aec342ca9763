# ins_bridge: INS error simulation (bias model, strapdown IMU + aided ESKF), pressure to depth, and the
# bridge from external navigation systems. Pure core terrlab_ins (Eigen, no DDS); the node in node/.
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math: the fix gate's chi-square quantiles
terrlab_library(terrlab_ins
  SOURCES
    aided_ins.cc
    aiding_sensors.cc
    bias_model.cc
    depth_formula.cc
    eskf.cc
    external_nav.cc
    fix_measurement.cc
    imu_errors.cc
    imu_simulator.cc
    ins_config.cc
    ins_keys.cc
    make_nav_model.cc
    translation_model.cc
    so3.cc
    strapdown.cc
  DEPS terrlab_core terrlab_config Eigen3::Eigen Boost::headers)

add_subdirectory(node)
