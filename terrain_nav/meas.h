#pragma once
/// Meas fusion (TerrLab paper §II.B, §III.A-B): Nav + Bat -> the vehicle reference point and each
/// beam's footprint vector in N, with its covariance (sensor eq. (9), attitude errors, vehicle depth).
///
/// The DTM term of eq. (5) (the Map's std_m, eq. (6)) depends on where the footprint is looked up,
/// so the estimators add it per lookup; everything else of eq. (5) is in MeasBeam::var_depth_m2.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/core/rotations.h"

namespace terrlab::nav {

/// TerrLab's Nav: what the navigation system believes, with its accuracy.
struct Nav {
  std::int64_t stamp_ns = 0;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double depth_m = 0.0;  ///< vehicle reference point, positive down
  Euler attitude;        ///< roll, pitch, heading (ZYX, rad)
  double roll_std_rad = 0.0;
  double pitch_std_rad = 0.0;
  double heading_std_rad = 0.0;
  double depth_std_m = 0.0;
  Eigen::Matrix2d cov_NE_m2 = Eigen::Matrix2d::Zero();  ///< horizontal position covariance
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();    ///< velocity over ground (jump detection)
  std::uint32_t fixes_accepted = 0;  ///< TRN fixes the INS has fused so far (a change: a jump)
  /// Every field finite, stds non-negative.
  bool finite() const;
};

/// How a beam's triple is read (paper §III.A).
enum class BeamGeometry {
  kRangeB,    ///< [range_m, azimuth_rad, zenith_rad] along b = [cos a sin z, sin a sin z, cos z]
  kVectorBM,  ///< [along_m, across_m, depth_rel_m]: footprint relative to the sensor, in BM
};

struct BatBeam {
  Eigen::Vector3d triple = Eigen::Vector3d::Zero();
  bool valid = true;
  /// Cartesian covariance of the footprint vector in the sensor frame (RANGE_B) or BM (VECTOR_BM);
  /// absent: the generic model of SensorModel.
  std::optional<Eigen::Matrix3d> cov_m2;
};

/// TerrLab's Bat: one ping of a bathymetric sensor.
struct Bat {
  std::int64_t stamp_ns = 0;
  std::string sensor;
  BeamGeometry geometry = BeamGeometry::kRangeB;
  std::vector<BatBeam> beams;
};

/// Which return of its cone a beam's range is (SensorInfo.detection; beam_model.h).
enum class ConeDetection { kAxis, kClosest, kCentreOfGravity };

/// Mounting and the generic error model of a sensor (paper §III.B, eq. (7)-(9)).
struct SensorModel {
  Eigen::Vector3d p_B_S_m = Eigen::Vector3d::Zero();   ///< lever arm
  Eigen::Matrix3d R_B_S = Eigen::Matrix3d::Identity();  ///< misalignment (RANGE_B angles are in S)
  double beam_width_rad = 0.0;     ///< full cone width
  double range_std_pct = 0.5;      ///< sigma_r = pct/100 * range
  double angle_std_pct = 10.0;     ///< sigma_alpha = sigma_beta = pct/100 * beam width
  double range_std_floor_m = 0.02; ///< sigma_r never below this (quantisation)
  int rays_per_beam = 1;           ///< rays sampling the cone (common/core/beam_cone.h); 1 = sharp beam
  ConeDetection detection = ConeDetection::kAxis;
};

/// One beam of Meas: the footprint relative to the vehicle reference point, in N.
struct MeasBeam {
  Eigen::Vector3d d_N_m = Eigen::Vector3d::Zero();       ///< north, east, down of footprint - vehicle
  Eigen::Matrix3d cov_N_m2 = Eigen::Matrix3d::Zero();    ///< sensor (eq. 9) + attitude errors, in N
  double var_depth_m2 = 0.0;  ///< cov_N_m2(2,2) + vehicle depth variance: eq. (5) without the DTM term
  std::int64_t stamp_ns = 0;  ///< stamp of the ping the beam came from
  // What the measurement model (beam_model.h) needs of the beam and its ping:
  Eigen::Matrix3d R_N_beam = Eigen::Matrix3d::Identity();  ///< beam frame in N, z along the axis (cone rays)
  double range_m = 0.0;                                    ///< the reported range along the axis
  double beam_width_rad = 0.0;
  int rays_per_beam = 1;
  ConeDetection detection = ConeDetection::kAxis;
  Eigen::Matrix3d J_att_N = Eigen::Matrix3d::Zero();       ///< d d_N / d(roll, pitch, heading)
  Eigen::Vector3d att_var_rad2 = Eigen::Vector3d::Zero();  ///< the ping's attitude variances
  double vehicle_depth_var_m2 = 0.0;                       ///< the ping's vehicle depth variance
  int sensor_slot = 0;        ///< which sensor of the estimator (SensorDecimators::slot; set by PingIntake)
};

/// TerrLab's Meas: vehicle reference point and footprints in N, relative to the navigation
/// solution at stamp_ns (older pings of a batch are translated, see batch_processor.h).
struct Meas {
  std::int64_t stamp_ns = 0;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double depth_m = 0.0;
  std::vector<MeasBeam> beams;
  int pings = 0;
  std::size_t invalid_beams = 0;  ///< beams of the pings that were flagged invalid or not finite
  /// Variance of an error common to every beam (beam_model.h: vehicle depth and the shared part of the
  /// attitude errors); var_depth_m2 then holds only each beam's own part. 0: beams independent.
  double common_var_m2 = 0.0;
  /// Measured bottom depth of beam i (vehicle depth + relative depth), positive down.
  double bottom_depth_m(std::size_t i) const { return depth_m + beams[i].d_N_m.z(); }
};

/// Eq. (7)-(8): A = d f / d(r, alpha, beta) of f = r [cos a sin b, sin a sin b, cos b].
Eigen::Matrix3d range_angle_jacobian(double range_m, double azimuth_rad, double zenith_rad);

/// Footprint vector relative to the vehicle reference point in B (RANGE_B, eq. (1) without R_N_B)
/// and its covariance in B (eq. (9), C_B = R_B_S A C_S A^T R_B_S^T, or the given cov rotated).
void range_beam_in_body(const BatBeam& beam, const SensorModel& sensor, Eigen::Vector3d& d_B_m,
                        Eigen::Matrix3d& cov_B_m2);

/// Fuses Nav and Bat (eq. (1)): footprints in N with covariance carried through the attitude,
/// attitude errors (first order, Jacobian w.r.t. roll/pitch/heading), and the vehicle depth error.
/// Invalid or non-finite beams are counted in Meas::invalid_beams and left out.
Meas fuse_meas(const Nav& nav, const Bat& bat, const SensorModel& sensor);

/// The footprint of beam i as latitude/longitude: horizontal offsets converted to angles by the
/// meridian and prime-vertical radii at the vehicle (paper §II.B).
void beam_lat_lon(const Meas& meas, std::size_t i, double& lat_rad, double& lon_rad);

}  // namespace terrlab::nav
