#pragma once

/// The IMU as a real one would sense the truth trajectory on the rotating Earth, as integrated
/// increments (Δθ_B, Δv_B) between consecutive truth samples.
///
/// The ideal increments are the exact inverse of strapdown_step() (strapdown.h): from the true
/// attitudes C_k, C_{k+1} and velocities v_k, v_{k+1},
///   Δθ = Log(C_kᵀ · Exp(ω_in^N dt) · C_{k+1}),   Δv = C_midᵀ (v_{k+1} − v_k − (g^N − (2ω_ie + ω_en) × v_k) dt),
/// so the Earth rate, the transport rate and the WGS84 normal gravity are in them and a perfect IMU
/// through the strapdown reproduces the truth (to the truth's own consistency: its lat/lon/depth must be
/// the ellipsoidal integral of its v_N). This uses the truth's attitude and velocity, not its f_B/w_B
/// (which are instantaneous and in a local non-rotating frame): the increments then carry the coning
/// and sculling of the interval exactly.
///
/// ImuErrorModel then corrupts them (Groves 2013 eq. 4.16 form): measured = (1 + s) ⊙ ideal + b dt + noise,
/// with b the turn-on bias plus a first-order Gauss-Markov bias (exact discretisation), white rate
/// noise of ARW/VRW integrated over the interval, and s a per-axis scale factor error. Every draw comes
/// from RandomStream(seed, "ins/imu/...").

#include <cstdint>

#include <Eigen/Core>

#include "common/core/random_stream.h"
#include "ins_bridge/imu_errors.h"
#include "ins_bridge/nav_types.h"
#include "ins_bridge/strapdown.h"

namespace terrlab::ins {

/// The IMU output over (t − dt, t].
struct ImuIncrement {
  SimTime t{0};
  double dt_s = 0;
  Eigen::Vector3d dtheta_B_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_B_mps = Eigen::Vector3d::Zero();
};

/// The navigation state that a truth sample describes (biases zero).
NavState nav_state_from_truth(const TruthSample& truth);
/// The ideal increments between truth samples a and b (b.stamp > a.stamp).
ImuIncrement ideal_increment(const TruthSample& a, const TruthSample& b);

class ImuErrorModel {
 public:
  /// Validates `params` (throws std::invalid_argument) and draws the turn-on biases, the scale factors
  /// and the initial Gauss-Markov biases (stationary) from RandomStream(seed, "ins/imu/...").
  ImuErrorModel(const ImuErrorParams& params, std::uint64_t seed);

  /// Adds the errors to `inc` in place; advances the bias processes by inc.dt_s.
  void corrupt(ImuIncrement& inc);

  const ImuErrorParams& params() const { return params_; }
  /// The current total biases (turn-on + Gauss-Markov), in B.
  Eigen::Vector3d accel_bias_mps2() const { return accel_turn_on_ + accel_gm_; }
  Eigen::Vector3d gyro_bias_rps() const { return gyro_turn_on_ + gyro_gm_; }
  Eigen::Vector3d accel_scale_factor() const { return accel_sf_; }
  Eigen::Vector3d gyro_scale_factor() const { return gyro_sf_; }

 private:
  ImuErrorParams params_;
  RandomStream bias_stream_;
  RandomStream noise_stream_;
  Eigen::Vector3d accel_turn_on_, gyro_turn_on_, accel_gm_, gyro_gm_, accel_sf_, gyro_sf_;
};

}  // namespace terrlab::ins
