#pragma once
/// TerrLab's second simulator (paper section IV): the true trajectory comes from a file instead of the
/// dynamics, typically a post-processed navigation of a real mission. Position and attitude may come in
/// separate files at different rates (a navigation post-processor at 1 Hz, an attitude sensor at
/// 10-100 Hz); they are synchronised on import onto the dynamics rate:
///   - position: cubic Hermite in the terrain's local north/east/down with tangents from the quadratic
///     through each record and its neighbours, so the velocity is continuous; velocity and acceleration are
///     the interpolant's derivatives;
///   - attitude: spherical linear interpolation of the attitude quaternions (heading wraps correctly);
///     the angular rate is the constant rate of each attitude interval.
/// Files (common/core/csv_table.h format):
///   position: time_s, lat_deg, lon_deg, depth_m
///   attitude: time_s, roll_deg, pitch_deg, heading_deg
/// Times strictly increase; a gap longer than max_gap_s in either file is an error naming the lines.
/// Simulation time 0 is trajectory time `start_time_s` (default: where both files have begun).
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/core/csv_table.h"
#include "common/terrain/grid.h"
#include "vehicle_sim/seabed_surface.h"
#include "vehicle_sim/vehicle_config.h"
#include "vehicle_sim/vehicle_simulator.h"

namespace terrlab::vehicle {


/// Reads both files and checks them (rows, times, gaps, overlap, start) and that they cover duration_s
/// from the start, without a terrain: what the runner validates before anything starts. Throws
/// config::Error at files.where naming the file and line.
void check_trajectory_files(const TrajectoryFiles& files, double duration_s);

class TrueTrajectory {
 public:
  /// Reads and checks both files; positions are placed in the grid's frame. Throws CsvError naming
  /// file:line (bad rows, non-increasing time, gaps, no overlap, start outside the overlap).
  TrueTrajectory(const TrajectoryFiles& files, std::shared_ptr<const terrain::Grid> grid);

  /// The overlap of both files, in simulation time (0 = start_time_s).
  double end_s() const { return end_s_; }
  /// Trajectory time of simulation time 0.
  double start_time_s() const { return start_time_s_; }
  std::size_t position_records() const { return t_pos_.size(); }
  std::size_t attitude_records() const { return t_att_.size(); }

  /// The true state at simulation time t (0 <= t <= end_s(); outside: std::out_of_range).
  TruthSample at(SimTime t) const;

 private:
  std::shared_ptr<const terrain::Grid> grid_;
  SeabedSurface seabed_;
  double start_time_s_ = 0, end_s_ = 0;
  std::vector<double> t_pos_;             ///< trajectory time of each position record
  std::vector<Eigen::Vector3d> p_N_m_;    ///< north, east (grid frame), depth
  std::vector<Eigen::Vector3d> tangent_;  ///< dp/dt at each record (m/s)
  std::vector<double> t_att_;
  std::vector<Eigen::Quaterniond> q_N_B_;
  double gravity_mps2_ = 9.81;
};

}  // namespace terrlab::vehicle
