#pragma once

/// 6-DOF dynamics of the vehicle: a Bullet rigid body (double precision) at the centre of gravity,
/// integrated at a fixed step, with the forces Bullet lacks applied every tick (hydrodynamics.h):
/// Prestero's combined hydrodynamic terms at the relative velocity, buoyancy at CB (weight is
/// Bullet's gravity at CG), propeller and fins, and added mass as the force -M_A ν̇_r of the
/// model-aided acceleration ν̇ = M⁻¹ τ (never a differentiated velocity). The hull, a capsule,
/// collides with the true terrain (Bullet heightfield from common/terrain/bullet_heightfield.h).
///
/// Inputs per step: Actuators (applied as given; the autopilot saturates). Outputs: VehicleState of
/// the reference point CO. World frame: the truth grid's N frame (x north, y east, z down).
/// Call order: construct, reset(), then step() repeatedly. Not copyable; not thread-safe.

#include <memory>

#include <Eigen/Core>

#include "common/core/rotations.h"
#include "common/terrain/grid.h"
#include "vehicle_sim/hydrodynamics.h"
#include "vehicle_sim/ocean_current.h"
#include "vehicle_sim/vehicle_params.h"

namespace terrlab::vehicle {

/// Kinematics of the reference point CO.
struct VehicleState {
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();    ///< north, east, depth of CO in the terrain frame
  Eigen::Matrix3d R_N_B = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();  ///< velocity of CO over ground, in N
  Eigen::Vector3d w_B_rps = Eigen::Vector3d::Zero();  ///< angular rate of B relative to N, in B
  Eigen::Vector3d a_N_mps2 = Eigen::Vector3d::Zero(); ///< mean acceleration of CO over the last step, in N
  bool seabed_contact = false;                        ///< the hull touched the seabed during the last step

  Eigen::Vector3d v_B_mps() const { return R_N_B.transpose() * v_N_mps; }
  Vector6d nu() const;
  Euler euler() const { return euler_from_R_N_B(R_N_B); }
};

class VehicleDynamics {
 public:
  /// `seabed`: the true terrain the hull collides with (nullptr: open water).
  /// Throws std::invalid_argument for dt_s <= 0 or a terrain with holes.
  VehicleDynamics(const VehicleParams& params, std::shared_ptr<const terrain::Grid> seabed, OceanCurrent current,
                  double dt_s);
  ~VehicleDynamics();
  VehicleDynamics(const VehicleDynamics&) = delete;
  VehicleDynamics& operator=(const VehicleDynamics&) = delete;

  /// Places CO at p_N_m with the attitude and body velocity ν (over ground).
  void reset(const Eigen::Vector3d& p_N_m, const Euler& attitude, const Vector6d& nu);
  /// One fixed step of dt_s.
  void step(const Actuators& act);

  const VehicleState& state() const { return state_; }
  const HydroModel& model() const { return model_; }
  const OceanCurrent& current() const { return current_; }
  double dt_s() const { return dt_s_; }
  /// ν̇ the model predicted for the last step (for tests).
  const Vector6d& predicted_acceleration() const { return nu_dot_; }

 private:
  struct Bullet;
  void read_state(bool contact);

  HydroModel model_;
  OceanCurrent current_;
  double dt_s_;
  std::unique_ptr<Bullet> bullet_;
  VehicleState state_;
  Vector6d nu_dot_ = Vector6d::Zero();
};

}  // namespace terrlab::vehicle
