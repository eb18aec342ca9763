#pragma once
/// The true state of the vehicle at one instant, as the VehicleTruth topic carries it
/// (idl/vehicle_truth.idl): what vehicle_sim produces and sensor_sim, ins_bridge and the referee take in.
/// The message mapping is common/node/truth_message.h.
#include <limits>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/core/rotations.h"
#include "common/core/sim_time.h"
#include "common/core/time_series.h"

namespace terrlab {

/// The vehicle reference point's true state: WGS84 position with depth positive down, ZYX attitude of
/// R_N_B, velocity over ground, body rates and specific force, and the range straight down to the seabed.
struct TruthSample {
  SimTime stamp{0};
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double depth_m = 0.0;                                 ///< positive down
  Euler attitude;                                       ///< ZYX Euler angles of R_N_B
  Eigen::Vector3d v_B_mps = Eigen::Vector3d::Zero();    ///< velocity over ground in B
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();    ///< velocity over ground in N
  Eigen::Vector3d w_B_rps = Eigen::Vector3d::Zero();    ///< angular rate of B relative to N, in B
  Eigen::Vector3d f_B_mps2 = Eigen::Vector3d::Zero();   ///< specific force a - g in B (local level frame)
  double altitude_m = std::numeric_limits<double>::quiet_NaN();  ///< range along N's z axis to the seabed
  bool altitude_valid = false;                          ///< false where the seabed is outside the terrain
  bool seabed_contact = false;                          ///< the hull touches the seabed
};

/// The true pose at a time between two samples: position linear in (lat, lon, depth), the short way
/// across ±π in longitude, attitude by quaternion slerp of R_N_B (time_series.h).
struct TruthPose {
  SimTime stamp{0};
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double depth_m = 0.0;
  Eigen::Quaterniond q_N_B = Eigen::Quaterniond::Identity();
};

/// The pose a fraction u of the way from a to b (a itself at u = 0), stamped t.
TruthPose pose_between(const TruthSample& a, const TruthSample& b, double u, SimTime t);

/// The pose at t over truth samples sorted by stamp (a vector or a deque); nothing outside their span.
template <class Samples>
std::optional<TruthPose> truth_pose_at(const Samples& truth, SimTime t) {
  return value_at(truth, t, [](const TruthSample& s) { return s.stamp; }, pose_between);
}

}  // namespace terrlab
