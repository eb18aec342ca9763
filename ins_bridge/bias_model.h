#pragma once

/// TerrLab's basic INS simulator (issue 6 part 1): the truth dead-reckoned with a fixed heading bias, a
/// surge (speed scale) bias and a depth bias, plus a random-walk position drift, with the covariance
/// growing accordingly; terrain-navigation fixes correct it.
///
/// The vehicle's velocity sensor reads v_m = (1 + s) R(ψ_b) v_h (v_h the true horizontal velocity); the
/// model dead-reckons v̂ = R(−ψ̂) v_m / (1 + ŝ) plus a random walk w (E[w wᵀ] = q dt I), and keeps a
/// 4-state Kalman filter of its error e = [δN, δE, ψ_b − ψ̂, s − ŝ] (Titterton & Weston 2004 §10.x,
/// dead-reckoning error model):  ė_NE = −δψ [−v_E, v_N]ᵀ − δs v_h − w,  ψ_b and s constant.
/// So the covariance grows with distance (heading and surge) and with √t (random walk), and a fix also
/// estimates the heading and surge biases. Delayed fixes: as AidedIns (epoch_history.h).
/// Heading = true + ψ_b − ψ̂; depth = true + depth bias; roll, pitch, vertical velocity are the truth's.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "common/core/random_stream.h"
#include "ins_bridge/epoch_nav_model.h"

namespace terrlab::ins {

struct BiasModelOptions {
  double heading_bias_rad = 0.0087;          ///< applied heading bias ψ_b (0.5°)
  double surge_scale = 0.002;                ///< applied speed scale error s
  double depth_bias_m = 0.2;                 ///< applied depth bias
  double random_walk_m_per_sqrt_s = 0.01;    ///< position random walk √q
  double heading_std_rad = 0.0175;           ///< what the model believes about ψ_b (1°)
  double surge_scale_std = 0.005;
  double depth_std_m = 0.3;                  ///< reported depth σ
  double initial_std_m = 1.0;                ///< initial horizontal σ (no initial error is applied)
  double gate_probability = 0.999;
  double history_s = 30;
};

/// A navigation epoch of BiasModel: the truth it dead-reckons from, the random-walk draw over the interval
/// before it, the fixes fused there, and the estimate and covariance after them.
struct DeadReckoningEpoch {
  SimTime t{0};
  TruthSample truth;
  Eigen::Vector2d walk_m = Eigen::Vector2d::Zero();  ///< random-walk draw over the interval
  std::vector<KeptFix> fixes;  ///< the fixes that fall in this epoch, each with the gate's decision
  double lat = 0, lon = 0;        ///< dead-reckoned position
  double heading_bias_est = 0;    ///< ψ̂
  double scale_est = 0;           ///< ŝ
  Eigen::Vector2d v_NE = Eigen::Vector2d::Zero();  ///< dead-reckoned velocity
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();     ///< of e = [δN, δE, ψ_b − ψ̂, s − ŝ]
};

class BiasModel final : public EpochNavModel<DeadReckoningEpoch> {
 public:
  /// Throws std::invalid_argument for negative standard deviations, a gate outside (0, 1) or history_s <= 0.
  BiasModel(const BiasModelOptions& options, std::uint64_t seed);

  void add_truth(const TruthSample& truth) override;
  FixOutcome add_fix(const PositionFixSample& fix) override;
  /// Dead-reckons the latest velocity (and grows the covariance) up to t.
  std::optional<NavOutput> predict(SimTime t) const override;
  NavOutput latest() const;

 private:
  using Epoch = DeadReckoningEpoch;
  void propagate(const Epoch& prev, Epoch& next) const;
  /// Decides the gate for a kept fix at epoch e and, when it passes, fuses it (KeptFix).
  void gate(Epoch& e, KeptFix& k) const;
  /// The fix's measurement (fix_measurement.h) at epoch e, gated at gate_probability (1: no gate).
  bool apply_fix(Epoch& e, const PositionFixSample& fix, double gate_probability, double* nis, int* dof = nullptr) const;
  NavOutput output(const Epoch& e) const override;
  Eigen::Vector2d dead_reckoned_velocity(const TruthSample& truth, double heading_bias_est, double scale_est) const;

  BiasModelOptions options_;
  RandomStream walk_stream_;
};

}  // namespace terrlab::ins
