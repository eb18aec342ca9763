#include "vehicle_sim/vehicle_params.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "common/config/readers.h"
#include "common/core/rotations.h"
#include "vehicle_sim/hydrodynamics.h"

namespace terrlab::vehicle {
namespace {

using config::Check;
using config::Section;

Check at_most(double hi) {
  Check c;
  c.max = hi;
  return c;
}
Check below(double hi) {
  Check c;
  c.max = hi;
  c.max_exclusive = true;
  return c;
}
Check above(double lo, double hi) {
  Check c;
  c.min = lo;
  c.min_exclusive = true;
  c.max = hi;
  return c;
}

Eigen::Vector3d require_vector3(Section& s, std::string_view key, const Check& check = {}) {
  std::vector<double> v;
  s.require(key, v, check);
  if (v.size() != 3) s.fail(key, "must be a list of 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

/// Added mass derivatives are <= 0 as published (M_A = -diag(...) positive semi-definite).
void read_added_mass(Section s, AddedMass& a) {
  const Check non_positive = at_most(0.0);
  s.require("X_udot", a.X_udot, non_positive);
  s.require("Y_vdot", a.Y_vdot, non_positive);
  s.require("Y_rdot", a.Y_rdot);
  s.require("Z_wdot", a.Z_wdot, non_positive);
  s.require("Z_qdot", a.Z_qdot);
  s.require("K_pdot", a.K_pdot, non_positive);
  s.require("M_wdot", a.M_wdot);
  s.require("M_qdot", a.M_qdot, non_positive);
  s.require("N_vdot", a.N_vdot);
  s.require("N_rdot", a.N_rdot, non_positive);
  s.finish();
}

void read_hydro(Section s, HydroCoefficients& h) {
  const Check drag = below(0.0);  // < 0: quadratic drag must dissipate
  const Check non_positive = at_most(0.0);
  s.require("X_uu", h.X_uu, drag);
  s.require("X_wq", h.X_wq);
  s.require("X_qq", h.X_qq);
  s.require("X_vr", h.X_vr);
  s.require("X_rr", h.X_rr);
  s.require("Y_vv", h.Y_vv, drag);
  s.require("Y_rr", h.Y_rr);
  s.require("Y_uv", h.Y_uv);
  s.require("Y_wp", h.Y_wp);
  s.require("Y_ur", h.Y_ur);
  s.require("Y_pq", h.Y_pq);
  s.require("Y_uudr", h.Y_uudr);
  s.require("Z_ww", h.Z_ww, drag);
  s.require("Z_qq", h.Z_qq);
  s.require("Z_uw", h.Z_uw);
  s.require("Z_uq", h.Z_uq);
  s.require("Z_vp", h.Z_vp);
  s.require("Z_rp", h.Z_rp);
  s.require("Z_uuds", h.Z_uuds);
  s.require("K_pp", h.K_pp, non_positive);
  s.get("K_p", h.K_p, non_positive);
  s.require("M_ww", h.M_ww);
  s.require("M_qq", h.M_qq, drag);
  s.require("M_uw", h.M_uw);
  s.require("M_uq", h.M_uq);
  s.require("M_vp", h.M_vp);
  s.require("M_rp", h.M_rp);
  s.require("M_uuds", h.M_uuds);
  s.require("N_vv", h.N_vv);
  s.require("N_rr", h.N_rr, drag);
  s.require("N_uv", h.N_uv);
  s.require("N_ur", h.N_ur);
  s.require("N_wp", h.N_wp);
  s.require("N_pq", h.N_pq);
  s.require("N_uudr", h.N_uudr);
  if (h.Y_uudr == 0.0 && h.N_uudr == 0.0) s.fail("N_uudr", "the rudder has no effect (Y_uudr = N_uudr = 0)");
  if (h.M_uuds == 0.0) s.fail("M_uuds", "the stern planes have no pitch effect (M_uuds = 0)");
  if (h.N_uudr == 0.0) s.fail("N_uudr", "the rudder has no yaw effect (N_uudr = 0)");
  s.finish();
}

}  // namespace

VehicleParams read_vehicle_params(Section root) {
  VehicleParams p;
  root.require("name", p.name);
  root.require("source", p.source);
  root.require("mass_kg", p.mass_kg, Check::positive());
  root.require("buoyancy_N", p.buoyancy_N, Check::positive());
  root.get("gravity_mps2", p.gravity_mps2, Check::range(9.7, 9.9));
  p.r_B_G_m = require_vector3(root, "centre_of_gravity_m", Check::range(-10, 10));
  p.r_B_B_m = require_vector3(root, "centre_of_buoyancy_m", Check::range(-10, 10));
  p.inertia_G_kgm2 = require_vector3(root, "inertia_kgm2", Check::positive());
  {
    const Eigen::Vector3d& I = p.inertia_G_kgm2;
    for (int i = 0; i < 3; ++i) {
      if (I[i] > I[(i + 1) % 3] + I[(i + 2) % 3]) {
        root.fail("inertia_kgm2", "principal moments violate the triangle inequality (I" + std::string(1, "xyz"[i]) +
                                      " > sum of the other two): not a physical body");
      }
    }
  }
  read_added_mass(root.section("added_mass"), p.added_mass);
  read_hydro(root.section("hydrodynamics"), p.hydro);
  {
    auto s = root.section("propeller");
    s.require("thrust_per_rpm2", p.propeller.thrust_per_rpm2, Check::positive());
    s.get("thrust_speed_per_rpm", p.propeller.thrust_speed_per_rpm, Check::non_negative());
    s.get("wake_fraction", p.propeller.wake_fraction, Check::range(0.0, 0.95));
    s.require("torque_per_rpm2", p.propeller.torque_per_rpm2);
    s.require("max_rpm", p.propeller.max_rpm, Check::positive());
    s.finish();
  }
  {
    auto s = root.section("fins");
    double max_deg = 0;
    s.require("max_angle_deg", max_deg, above(0.0, 45.0));
    p.fins.max_angle_rad = deg_to_rad(max_deg);
    s.finish();
  }
  {
    auto s = root.section("hull");
    s.require("length_m", p.hull.length_m, Check::positive());
    s.require("diameter_m", p.hull.diameter_m, Check::positive());
    if (p.hull.diameter_m >= p.hull.length_m) s.fail("diameter_m", "must be smaller than length_m");
    s.finish();
  }
  {
    auto s = root.section("autopilot");
    AutopilotGains& g = p.autopilot;
    s.get("reference_speed_mps", g.reference_speed_mps, Check::positive());
    s.get("speed_kp", g.speed_kp, Check::non_negative());
    s.get("speed_ki", g.speed_ki, Check::non_negative());
    s.get("heading_kp", g.heading_kp, Check::positive());
    s.get("heading_ki", g.heading_ki, Check::non_negative());
    s.get("heading_kd", g.heading_kd, Check::non_negative());
    s.get("pitch_kp", g.pitch_kp, Check::positive());
    s.get("pitch_ki", g.pitch_ki, Check::non_negative());
    s.get("pitch_kd", g.pitch_kd, Check::non_negative());
    s.get("depth_kp", g.depth_kp, Check::positive());
    s.get("depth_ki", g.depth_ki, Check::non_negative());
    config::get_deg(s, "max_pitch_deg", g.max_pitch_rad, above(0.0, 60.0));
    s.finish();
  }
  // The whole inertia (rigid body at CO plus added mass) must be symmetric positive definite.
  const Matrix6d M = rigid_body_mass_matrix(p) + added_mass_matrix(p.added_mass);
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * M.cwiseAbs().maxCoeff()) {
    root.fail("added_mass", "M_A must be symmetric (Y_rdot = N_vdot, Z_qdot = M_wdot)");
  }
  Eigen::LLT<Matrix6d> llt(M);
  if (llt.info() != Eigen::Success) {
    root.fail("added_mass", "the mass matrix M_RB + M_A is not positive definite");
  }
  root.finish();
  return p;
}

VehicleParams load_vehicle_params(const std::filesystem::path& file) {
  auto doc = config::Document::from_file(file);
  return read_vehicle_params(doc.root());
}

}  // namespace terrlab::vehicle
