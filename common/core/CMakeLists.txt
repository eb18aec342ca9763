# common/core: simulation time, rotations and frames, WGS84 geodesy, seeded random streams.
# Pure: Eigen and GeographicLib only.
terrlab_library(terrlab_core
  SOURCES
    random_stream.cc
    rotations.cc
    sim_time.cc
    wgs84.cc
  DEPS Eigen3::Eigen terrlab::geographiclib)
