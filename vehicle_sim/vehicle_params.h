#pragma once

/// The physical description of a vehicle (a YAML vehicle file such as vehicles/remus100.yaml):
/// mass properties, added mass, hydrodynamic coefficients in Prestero's combined form, propeller and
/// fins, collision hull and autopilot gains. Read in one place and validated once.
///
/// Frames and conventions (Fossen 2011; Prestero 2001): body frame B, x forward,
/// y starboard, z down, origin CO at the centre of buoyancy; coefficients are Prestero's dimensional
/// derivatives (X_uu [kg/m] multiplies u|u|, X_udot [kg] multiplies u̇, ...), signs as published.

#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "common/config/config.h"

namespace terrlab::vehicle {

/// Added mass derivatives (Prestero 2001; negative as published).
struct AddedMass {
  double X_udot = 0, Y_vdot = 0, Y_rdot = 0, Z_wdot = 0, Z_qdot = 0, K_pdot = 0;
  double M_wdot = 0, M_qdot = 0, N_vdot = 0, N_rdot = 0;
};

/// Prestero's combined nonlinear force and moment coefficients (Prestero 2001, combined nonlinear equations: the sum of
/// cross-flow drag, body lift and Munk moment, added-mass Coriolis terms and fin lift).
struct HydroCoefficients {
  double X_uu = 0, X_wq = 0, X_qq = 0, X_vr = 0, X_rr = 0;
  double Y_vv = 0, Y_rr = 0, Y_uv = 0, Y_wp = 0, Y_ur = 0, Y_pq = 0, Y_uudr = 0;
  double Z_ww = 0, Z_qq = 0, Z_uw = 0, Z_uq = 0, Z_vp = 0, Z_rp = 0, Z_uuds = 0;
  double K_pp = 0, K_p = 0;  ///< K_p: optional linear roll damping [kg m²/s] (0 in Prestero)
  double M_ww = 0, M_qq = 0, M_uw = 0, M_uq = 0, M_vp = 0, M_rp = 0, M_uuds = 0;
  double N_vv = 0, N_rr = 0, N_uv = 0, N_ur = 0, N_wp = 0, N_pq = 0, N_uudr = 0;
};

/// Propeller: thrust T = kt n|n| - kt_u |n| u_a and torque on the hull Q = kq n|n| (n in rpm,
/// u_a = (1 - w) u the advance speed), a quadratic open-water model (Fossen 2011, propeller
/// models, K_T linear in the advance ratio; Blanke 1981).
struct Propeller {
  double thrust_per_rpm2 = 0;         ///< kt [N/rpm²]
  double thrust_speed_per_rpm = 0;    ///< kt_u [N s/(m rpm)]
  double wake_fraction = 0;           ///< w in [0, 1)
  double torque_per_rpm2 = 0;         ///< kq [N m/rpm²] (signed: the torque the hull feels)
  double max_rpm = 0;
};

struct Fins {
  double max_angle_rad = 0;  ///< rudder and stern plane saturation
};

/// The collision hull: a capsule along x (hemispherical ends), centred on CO.
struct Hull {
  double length_m = 0;
  double diameter_m = 0;
};

/// Gains of the autopilot loops (autopilot.h). Fin gains are in rad of fin per rad (or rad/s)
/// of error at the reference speed; they are scheduled with (reference_speed / u)².
struct AutopilotGains {
  double reference_speed_mps = 1.5;
  double speed_kp = 200, speed_ki = 40;                 ///< [rpm/(m/s)], [rpm/m]
  double heading_kp = 1.0, heading_ki = 0.02, heading_kd = 1.0;
  double pitch_kp = 2.0, pitch_ki = 0.2, pitch_kd = 1.5;
  double depth_kp = 0.13, depth_ki = 0.005;             ///< [rad/m], [rad/(m s)]
  double max_pitch_rad = 0.35;
};

struct VehicleParams {
  std::string name;
  std::string source;       ///< where the numbers come from
  double mass_kg = 0;
  double buoyancy_N = 0;
  double gravity_mps2 = 9.81;
  Eigen::Vector3d r_B_G_m = Eigen::Vector3d::Zero();  ///< centre of gravity from CO, in B
  Eigen::Vector3d r_B_B_m = Eigen::Vector3d::Zero();  ///< centre of buoyancy from CO, in B
  Eigen::Vector3d inertia_G_kgm2 = Eigen::Vector3d::Zero();  ///< principal moments about CG (Ixx, Iyy, Izz)
  AddedMass added_mass;
  HydroCoefficients hydro;
  Propeller propeller;
  Fins fins;
  Hull hull;
  AutopilotGains autopilot;

  double weight_N() const { return mass_kg * gravity_mps2; }
};

/// Reads a vehicle file (the document's root). Every physical parameter is required; an unknown key,
/// a wrong type or a non-physical value (mass, inertia, buoyancy, hull size <= 0; positive definite
/// mass matrix violated; ...) is a config::Error "FILE:LINE: key 'mass_kg': must be > 0, got -1".
VehicleParams read_vehicle_params(terrlab::config::Section root);
/// Loads and reads a vehicle file.
VehicleParams load_vehicle_params(const std::filesystem::path& file);

}  // namespace terrlab::vehicle
