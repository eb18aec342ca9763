#pragma once

/// The hydrodynamic model of the vehicle, in Fossen's vector form at CO (Fossen 2011, 6-DOF
/// equations of motion, with the relative velocity for an irrotational current):
///
///   (M_RB + M_A) ν̇ + C_RB(ν) ν = τ_hydro(ν_r, δ, n) + τ_restoring(R_N_B) + M_A [v̇_c; 0]
///
/// where τ_hydro gathers Prestero's combined nonlinear terms (Prestero 2001, combined nonlinear equations: cross-flow drag,
/// body lift and Munk moment, added-mass Coriolis, fin lift, propeller). Bullet integrates the rigid
/// body; this class gives the forces Bullet lacks and the model-aided acceleration that turns added
/// mass into a force (-M_A ν̇_r) without differentiating a velocity.
///
/// ν = [u v w p q r] is the velocity of CO over ground and the angular rate, in B; ν_r the velocity
/// relative to the water. Wrenches are [force; moment about CO] in B.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vehicle_sim/vehicle_params.h"

namespace terrlab::vehicle {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Actuator positions as applied (after saturation).
struct Actuators {
  double rudder_rad = 0;  ///< positive: trailing edge to port (Prestero's δr sign)
  double stern_rad = 0;   ///< positive: trailing edge down (Prestero's δs sign)
  double rpm = 0;
};

/// M_RB at CO (Fossen 2011, rigid-body kinetics) with the inertia about CG moved by the parallel-axis theorem.
Matrix6d rigid_body_mass_matrix(const VehicleParams& p);
/// M_A = -[X_udot ...] (Fossen 2011; Prestero 2001, added mass), positive semi-definite.
Matrix6d added_mass_matrix(const AddedMass& a);

/// Propeller thrust [N] at `rpm` and surge speed through the water `u_mps` (Propeller's model).
double propeller_thrust_N(const Propeller& prop, double rpm, double u_mps);
/// Propeller torque on the hull [N m].
double propeller_torque_Nm(const Propeller& prop, double rpm);
/// The analytic steady surge speed for a propeller command, straight and level, fins at zero:
/// T(n, u) + X_uu u|u| = 0 solved for u (Prestero 2001 surge equation with all other terms zero).
double analytic_surge_speed_mps(const VehicleParams& p, double rpm);
/// Its inverse: the rpm that holds `u_mps` (the autopilot's feed-forward).
double rpm_for_surge_speed(const VehicleParams& p, double u_mps);

class HydroModel {
 public:
  explicit HydroModel(const VehicleParams& params);

  const VehicleParams& params() const { return params_; }
  /// M = M_RB + M_A.
  const Matrix6d& mass_matrix() const { return M_; }
  const Matrix6d& added_mass() const { return M_A_; }
  const Matrix6d& rigid_body_mass() const { return M_RB_; }

  /// τ_hydro: Prestero's combined terms at ν_r (no acceleration terms), fins and propeller.
  Vector6d hydro_wrench(const Vector6d& nu_r, const Actuators& act) const;
  /// Weight at CG and buoyancy at CB in B for the attitude R_N_B (= -g(η), Fossen 2011, hydrostatics).
  Vector6d weight_wrench(const Eigen::Matrix3d& R_N_B) const;
  Vector6d buoyancy_wrench(const Eigen::Matrix3d& R_N_B) const;
  /// C_RB(ν) ν (Fossen 2011, rigid-body kinetics, velocity-independent
  /// parametrisation with CG at r_g).
  Vector6d rigid_body_coriolis(const Vector6d& nu) const;

  /// The model-aided acceleration ν̇ = M⁻¹ (τ - C_RB(ν) ν + M_A [v̇_c; 0]) for the sum τ of every
  /// external wrench except added mass; v̇_c_B the rate of the current's body components.
  Vector6d predict_acceleration(const Vector6d& nu, const Vector6d& tau, const Eigen::Vector3d& vdot_c_B) const;
  /// The added-mass wrench -M_A ν̇_r for the predicted ν̇.
  Vector6d added_mass_wrench(const Vector6d& nu_dot, const Eigen::Vector3d& vdot_c_B) const;

  /// Mechanical energy of vehicle plus entrained water in still water [J]: ½ νᵀ M ν + potential of
  /// weight and buoyancy (z down) with CO at depth z_m.
  double energy_J(const Vector6d& nu, const Eigen::Matrix3d& R_N_B, double z_m) const;

 private:
  VehicleParams params_;
  Matrix6d M_RB_;
  Matrix6d M_A_;
  Matrix6d M_;
  Matrix6d M_inv_;
  Eigen::Matrix3d I_O_;
};

}  // namespace terrlab::vehicle
