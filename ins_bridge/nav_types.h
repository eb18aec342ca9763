#pragma once

/// The typed inputs and outputs of the ins_bridge core (no DDS): the true vehicle state it simulates
/// sensors from, the terrain-navigation fixes it fuses, and the navigation solution it produces
/// (TerrLab's Nav). The node maps them to VehicleTruth, PositionFix and NavSolution.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "common/core/sim_time.h"

namespace terrlab::ins {

/// One true vehicle state (VehicleTruth), radians and metres.
struct TruthSample {
  SimTime t{0};
  double lat_rad = 0;
  double lon_rad = 0;
  double depth_m = 0;                                  ///< positive down
  double roll_rad = 0, pitch_rad = 0, heading_rad = 0;  ///< ZYX Euler angles of R_N_B
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();   ///< velocity over ground in N
  double altitude_m = 0;                               ///< range straight down to the seabed
  bool altitude_valid = false;
};

/// A terrain-navigation position estimate (PositionFix), valid at its own stamp t.
struct PositionFixSample {
  SimTime t{0};
  std::string estimator;
  double lat_rad = 0;
  double lon_rad = 0;
  double depth_m = 0;
  Eigen::Matrix3d cov_NED_m2 = Eigen::Matrix3d::Identity();
};

/// What became of a fix.
enum class FixOutcome {
  kAccepted,
  kRejectedGate,     ///< NIS above the gate
  kRejectedTooOld,   ///< older than the kept history
  kRejectedInvalid,  ///< NaN, or a covariance that is not positive definite
  kPending,          ///< newer than the latest navigation epoch; fused when the INS gets there
};

/// The navigation solution at one epoch (NavSolution).
struct NavOutput {
  SimTime t{0};
  double lat_rad = 0, lon_rad = 0, depth_m = 0;
  double roll_rad = 0, pitch_rad = 0, heading_rad = 0;
  double north_std_m = 0, east_std_m = 0, depth_std_m = 0;
  double roll_std_rad = 0, pitch_std_rad = 0, heading_std_rad = 0;
  Eigen::Matrix2d cov_NE_m2 = Eigen::Matrix2d::Zero();
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();
  std::uint32_t fixes_accepted = 0;
  std::uint32_t fixes_rejected = 0;
};

}  // namespace terrlab::ins
