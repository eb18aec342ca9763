#include "vehicle_sim/hydrodynamics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "common/core/rotations.h"

namespace terrlab::vehicle {
namespace {

double sq_signed(double x) { return x * std::abs(x); }

}  // namespace

Matrix6d rigid_body_mass_matrix(const VehicleParams& p) {
  const double m = p.mass_kg;
  const Eigen::Matrix3d S = skew(p.r_B_G_m);
  // Parallel axis: I_O = I_G - m S(r_g)² (Fossen 2011, rigid-body kinetics).
  const Eigen::Matrix3d I_O = Eigen::Matrix3d(p.inertia_G_kgm2.asDiagonal()) - m * S * S;
  Matrix6d M = Matrix6d::Zero();
  M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() = -m * S;
  M.bottomLeftCorner<3, 3>() = m * S;
  M.bottomRightCorner<3, 3>() = I_O;
  return M;
}

Matrix6d added_mass_matrix(const AddedMass& a) {
  Matrix6d M = Matrix6d::Zero();
  M(0, 0) = -a.X_udot;
  M(1, 1) = -a.Y_vdot;
  M(1, 5) = -a.Y_rdot;
  M(2, 2) = -a.Z_wdot;
  M(2, 4) = -a.Z_qdot;
  M(3, 3) = -a.K_pdot;
  M(4, 2) = -a.M_wdot;
  M(4, 4) = -a.M_qdot;
  M(5, 1) = -a.N_vdot;
  M(5, 5) = -a.N_rdot;
  return M;
}

double propeller_thrust_N(const Propeller& prop, double rpm, double u_mps) {
  const double u_a = (1.0 - prop.wake_fraction) * u_mps;
  return prop.thrust_per_rpm2 * sq_signed(rpm) - prop.thrust_speed_per_rpm * std::abs(rpm) * u_a;
}

double propeller_torque_Nm(const Propeller& prop, double rpm) { return prop.torque_per_rpm2 * sq_signed(rpm); }

double analytic_surge_speed_mps(const VehicleParams& p, double rpm) {
  // kt n² - kt_u n (1-w) u + X_uu u² = 0 for n >= 0, u >= 0: a u² + b u - c = 0 with a = -X_uu.
  const double n = std::max(rpm, 0.0);
  const double a = -p.hydro.X_uu;
  const double b = p.propeller.thrust_speed_per_rpm * n * (1.0 - p.propeller.wake_fraction);
  const double c = p.propeller.thrust_per_rpm2 * n * n;
  return (-b + std::sqrt(b * b + 4.0 * a * c)) / (2.0 * a);
}

double rpm_for_surge_speed(const VehicleParams& p, double u_mps) {
  // kt n² - kt_u (1-w) u n - |X_uu| u² = 0 for n >= 0.
  const double u = std::max(u_mps, 0.0);
  const double a = p.propeller.thrust_per_rpm2;
  const double b = p.propeller.thrust_speed_per_rpm * (1.0 - p.propeller.wake_fraction) * u;
  const double c = -p.hydro.X_uu * u * u;
  return (b + std::sqrt(b * b + 4.0 * a * c)) / (2.0 * a);
}

HydroModel::HydroModel(const VehicleParams& params)
    : params_(params),
      M_RB_(rigid_body_mass_matrix(params)),
      M_A_(added_mass_matrix(params.added_mass)),
      M_(M_RB_ + M_A_),
      M_inv_(M_.inverse()),
      I_O_(M_RB_.bottomRightCorner<3, 3>()) {}

Vector6d HydroModel::hydro_wrench(const Vector6d& nu_r, const Actuators& act) const {
  const HydroCoefficients& h = params_.hydro;
  const double u = nu_r[0], v = nu_r[1], w = nu_r[2], p = nu_r[3], q = nu_r[4], r = nu_r[5];
  const double uu = sq_signed(u);
  Vector6d tau;
  // Prestero 2001 (combined nonlinear equations), fin terms with u|u| for reverse motion.
  tau[0] = h.X_uu * uu + h.X_wq * w * q + h.X_qq * q * q + h.X_vr * v * r + h.X_rr * r * r +
           propeller_thrust_N(params_.propeller, act.rpm, u);
  tau[1] = h.Y_vv * sq_signed(v) + h.Y_rr * sq_signed(r) + h.Y_uv * u * v + h.Y_wp * w * p + h.Y_ur * u * r +
           h.Y_pq * p * q + h.Y_uudr * uu * act.rudder_rad;
  tau[2] = h.Z_ww * sq_signed(w) + h.Z_qq * sq_signed(q) + h.Z_uw * u * w + h.Z_uq * u * q + h.Z_vp * v * p +
           h.Z_rp * r * p + h.Z_uuds * uu * act.stern_rad;
  tau[3] = h.K_pp * sq_signed(p) + h.K_p * p + propeller_torque_Nm(params_.propeller, act.rpm);
  tau[4] = h.M_ww * sq_signed(w) + h.M_qq * sq_signed(q) + h.M_uw * u * w + h.M_uq * u * q + h.M_vp * v * p +
           h.M_rp * r * p + h.M_uuds * uu * act.stern_rad;
  tau[5] = h.N_vv * sq_signed(v) + h.N_rr * sq_signed(r) + h.N_uv * u * v + h.N_ur * u * r + h.N_wp * w * p +
           h.N_pq * p * q + h.N_uudr * uu * act.rudder_rad;
  return tau;
}

Vector6d HydroModel::weight_wrench(const Eigen::Matrix3d& R_N_B) const {
  const Eigen::Vector3d f_B = R_N_B.transpose() * Eigen::Vector3d(0, 0, params_.weight_N());
  Vector6d tau;
  tau << f_B, params_.r_B_G_m.cross(f_B);
  return tau;
}

Vector6d HydroModel::buoyancy_wrench(const Eigen::Matrix3d& R_N_B) const {
  const Eigen::Vector3d f_B = R_N_B.transpose() * Eigen::Vector3d(0, 0, -params_.buoyancy_N);
  Vector6d tau;
  tau << f_B, params_.r_B_B_m.cross(f_B);
  return tau;
}

Vector6d HydroModel::rigid_body_coriolis(const Vector6d& nu) const {
  const double m = params_.mass_kg;
  const Eigen::Vector3d v = nu.head<3>();
  const Eigen::Vector3d w = nu.tail<3>();
  const Eigen::Vector3d& rg = params_.r_B_G_m;
  Vector6d c;
  c.head<3>() = m * (w.cross(v) + w.cross(w.cross(rg)));
  c.tail<3>() = m * rg.cross(w.cross(v)) + w.cross(I_O_ * w);
  return c;
}

Vector6d HydroModel::predict_acceleration(const Vector6d& nu, const Vector6d& tau,
                                          const Eigen::Vector3d& vdot_c_B) const {
  Vector6d cur = Vector6d::Zero();
  cur.head<3>() = vdot_c_B;
  return M_inv_ * (tau - rigid_body_coriolis(nu) + M_A_ * cur);
}

Vector6d HydroModel::added_mass_wrench(const Vector6d& nu_dot, const Eigen::Vector3d& vdot_c_B) const {
  Vector6d nu_r_dot = nu_dot;
  nu_r_dot.head<3>() -= vdot_c_B;
  return -(M_A_ * nu_r_dot);
}

double HydroModel::energy_J(const Vector6d& nu, const Eigen::Matrix3d& R_N_B, double z_m) const {
  const double kinetic = 0.5 * nu.dot(M_ * nu);
  const double z_G = z_m + (R_N_B * params_.r_B_G_m).z();
  const double z_B = z_m + (R_N_B * params_.r_B_B_m).z();
  return kinetic - params_.weight_N() * z_G + params_.buoyancy_N * z_B;
}

}  // namespace terrlab::vehicle
