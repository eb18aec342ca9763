# common/core: simulation time, rotations and frames, WGS84 geodesy, seeded random streams.
terrlab_library(terrlab_core
  SOURCES sim_time.cc
  DEPS Eigen3::Eigen terrlab::geographiclib)
