# common/core: crash reports and exit deadlines, numeric CSV tables, simulation time, rotations and frames, WGS84 geodesy,
# seeded random streams, the truth sample and interpolation between timed samples.
# Pure: Eigen and GeographicLib only.
terrlab_library(terrlab_core
  SOURCES
    beam_cone.cc
    crash_report.cc
    exit_deadline.cc
    csv_table.cc
    random_stream.cc
    rotations.cc
    sim_time.cc
    text_file.cc
    time_series.cc
    truth_sample.cc
    wgs84.cc
  DEPS Eigen3::Eigen terrlab::geographiclib)
