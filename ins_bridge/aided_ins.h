#pragma once

/// The aided strapdown INS simulation (issue 6 part 2 and 4): from the truth it simulates the IMU
/// (imu_simulator.h) and the aiding sensors (aiding_sensors.h), mechanises the IMU on WGS84
/// (strapdown.h) and runs the error-state Kalman filter (eskf.h) with DVL, depth, heading and GNSS
/// updates, and terrain-navigation fixes.
///
/// Delayed fixes: every navigation epoch (one per IMU interval) is kept for `history_s` (epoch_history.h)
/// with its IMU increment, its aiding measurements, the fixes fused there and the state and covariance
/// after them.
/// A fix stamped t_f is fused at the epoch t_j <= t_f < t_{j+1} (the state extrapolated by its velocity
/// over t_f − t_j), gated on its NIS against the 2-dof χ² quantile of `gate_probability`, and the later
/// epochs are re-propagated with their stored increments and measurements (no new random draws, so
/// the result does not depend on when the fix arrived). Fixes older than the history are rejected.
/// Only the horizontal part of a fix is fused (depth comes from the pressure sensor).

#include <cstdint>
#include <vector>

#include "ins_bridge/aiding_sensors.h"
#include "ins_bridge/epoch_nav_model.h"
#include "ins_bridge/eskf.h"
#include "ins_bridge/imu_simulator.h"

namespace terrlab::ins {

/// Initial errors of the INS (drawn once from RandomStream(seed, "ins/initial")) and the matching
/// initial covariance.
struct InitialUncertainty {
  double horizontal_std_m = 1.0;
  double depth_std_m = 0.1;
  double velocity_std_mps = 0.02;
  double roll_pitch_std_rad = 0.00087;  ///< 0.05°
  double heading_std_rad = 0.0087;      ///< 0.5°
  bool draw_errors = true;              ///< false: start exactly at the truth (P0 still as above)
};

struct AidedInsOptions {
  ImuErrorParams imu;                ///< the simulated IMU, and the filter's model of it
  double imu_rate_hz = 100;          ///< IMU epochs: the first truth sample at or after each tick
  DvlConfig dvl;
  PressureDepthConfig depth;
  HeadingReferenceConfig heading;
  GnssConfig gnss;
  InitialUncertainty initial;
  double gate_probability = 0.999;   ///< NIS gate of the fixes (2 dof: 13.8)
  double history_s = 30;             ///< how far back a fix may be fused
  bool filter_enabled = true;        ///< false: free inertial (no ESKF updates; P still propagated)
};

/// A navigation epoch of AidedIns: the IMU increment that led to it, its aiding measurements, the fixes
/// that fall in it (each with the gate's decision), and the state and covariance after them.
struct StrapdownEpoch {
  SimTime t{0};
  ImuIncrement imu;
  std::vector<AidingMeasurement> measurements;
  std::vector<KeptFix> fixes;
  NavState x;
  ErrorCov P;
};

class AidedIns final : public EpochNavModel<StrapdownEpoch> {
 public:
  /// Throws std::invalid_argument for IMU parameters out of range, non-positive rates or history_s.
  AidedIns(const AidedInsOptions& options, std::uint64_t seed);

  void add_truth(const TruthSample& truth) override;
  FixOutcome add_fix(const PositionFixSample& fix) override;
  /// Holds the latest IMU increment's rates (bias-compensated) through the strapdown and the covariance
  /// prediction; before the second epoch, constant velocity.
  std::optional<NavOutput> predict(SimTime t) const override;

  /// The latest epoch (throws std::logic_error before the first truth sample).
  const NavState& state() const;
  const ErrorCov& covariance() const;
  SimTime latest_time() const;
  NavOutput latest() const;
  /// The simulated IMU (its current true biases), for tests.
  const ImuErrorModel& imu() const { return imu_errors_; }
  const AidingSensors& sensors() const { return sensors_; }
  double last_nis() const { return last_nis_; }

 private:
  using Epoch = StrapdownEpoch;
  void propagate(const Epoch& prev, Epoch& next) const;
  void apply_measurements(Epoch& e) const;
  /// The fix's measurement (fix_measurement.h) at epoch e, gated at gate_probability (1: no gate).
  /// `dof`: set to the measurement's degrees of freedom.
  UpdateResult apply_fix(Epoch& e, const PositionFixSample& fix, double gate_probability, int* dof = nullptr) const;
  /// Decides the gate for a kept fix at epoch e and, when it passes, fuses it (KeptFix).
  void gate(Epoch& e, KeptFix& k) const;
  /// Fuses a checked fix at its epoch (EpochNavModel::fuse_at_epoch).
  FixOutcome fuse(const PositionFixSample& fix);
  NavOutput output(const Epoch& e) const override;

  AidedInsOptions options_;
  EskfNoise noise_;
  ImuErrorModel imu_errors_;
  AidingSensors sensors_;
  RandomStream initial_stream_;
  std::int64_t imu_period_ns_;
  TruthSample last_truth_;
};

/// NavOutput of a state and its covariance (attitude standard deviations through the Jacobian of the
/// ZYX angles with respect to δθ).
NavOutput nav_output(SimTime t, const NavState& x, const ErrorCov& P);

}  // namespace terrlab::ins
