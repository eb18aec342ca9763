#include "ins_bridge/strapdown.h"

#include <cmath>

#include "common/core/wgs84.h"
#include "ins_bridge/so3.h"

namespace terrlab::ins {

void wgs84_radii(double lat_rad, double& R_M_m, double& R_E_m) {
  const double s = std::sin(lat_rad);
  const double d = 1.0 - geo::kEccentricitySq * s * s;
  const double sd = std::sqrt(d);
  R_E_m = geo::kSemiMajorAxis / sd;                                   /// Groves eq. 2.106
  R_M_m = geo::kSemiMajorAxis * (1.0 - geo::kEccentricitySq) / (d * sd);  /// Groves eq. 2.105
}

EarthTerms earth_terms(double lat_rad, double height_m, const Eigen::Vector3d& v_N_mps) {
  EarthTerms e;
  wgs84_radii(lat_rad, e.R_M_m, e.R_E_m);
  const double c = std::cos(lat_rad), s = std::sin(lat_rad);
  e.w_ie_N_rps = Eigen::Vector3d(geo::kEarthRate * c, 0.0, -geo::kEarthRate * s);
  const double re = e.R_E_m + height_m, rm = e.R_M_m + height_m;
  e.w_en_N_rps = Eigen::Vector3d(v_N_mps.y() / re, -v_N_mps.x() / rm, -v_N_mps.y() * s / (c * re));  /// eq. 5.44
  e.g_N_mps2 = Eigen::Vector3d(0.0, 0.0, geo::normal_gravity(lat_rad, height_m));
  return e;
}

Eigen::Quaterniond mid_attitude(const Eigen::Quaterniond& q_N_B, const Eigen::Vector3d& w_in_N_rps,
                                const Eigen::Vector3d& dtheta_B_rad, double dt_s) {
  return quat_exp(-0.5 * dt_s * w_in_N_rps) * q_N_B * quat_exp(0.5 * dtheta_B_rad);
}

void update_position(double& lat, double& lon, double& h, const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                     double dt) {
  double rm0, re0;
  wgs84_radii(lat, rm0, re0);
  const double h1 = h - 0.5 * dt * (v0.z() + v1.z());
  const double lat1 = lat + 0.5 * dt * (v0.x() / (rm0 + h) + v1.x() / (rm0 + h1));
  double rm1, re1;
  wgs84_radii(lat1, rm1, re1);
  lon += 0.5 * dt * (v0.y() / ((re0 + h) * std::cos(lat)) + v1.y() / ((re1 + h1) * std::cos(lat1)));
  lat = lat1;
  h = h1;
}

void strapdown_step(NavState& x, const Eigen::Vector3d& dtheta, const Eigen::Vector3d& dv, double dt) {
  const EarthTerms e = earth_terms(x.lat_rad, x.height_m, x.v_N_mps);
  const Eigen::Vector3d w_in = e.w_ie_N_rps + e.w_en_N_rps;
  const Eigen::Quaterniond q_mid = mid_attitude(x.q_N_B, w_in, dtheta, dt);
  const Eigen::Vector3d v0 = x.v_N_mps;
  x.v_N_mps = v0 + q_mid * dv + (e.g_N_mps2 - (2.0 * e.w_ie_N_rps + e.w_en_N_rps).cross(v0)) * dt;
  x.q_N_B = (quat_exp(-dt * w_in) * x.q_N_B * quat_exp(dtheta)).normalized();
  update_position(x.lat_rad, x.lon_rad, x.height_m, v0, x.v_N_mps, dt);
}

}  // namespace terrlab::ins
