#include "terrain_nav/meas.h"

#include <cmath>

#include "common/core/beam_cone.h"
#include "common/core/wgs84.h"

namespace terrlab::nav {
namespace {

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

/// Footprint in N from the body-frame lever arm and sensor vector for an attitude.
using FootprintFn = Eigen::Vector3d (*)(const Euler&, const Eigen::Vector3d&, const Eigen::Vector3d&);

Eigen::Vector3d footprint_range_b(const Euler& att, const Eigen::Vector3d& p_B_S, const Eigen::Vector3d& v_B) {
  return R_N_B_from_euler(att) * (p_B_S + v_B);
}

/// VECTOR_BM: the lever arm is in B (turns with roll/pitch), the vector already in BM.
Eigen::Vector3d footprint_vector_bm(const Euler& att, const Eigen::Vector3d& p_B_S, const Eigen::Vector3d& v_BM) {
  return R_N_BM(att.heading) * (R_BM_B(att.roll, att.pitch) * p_B_S + v_BM);
}

/// Generic covariance of a Cartesian footprint vector v: sigma_r along v, r * sigma_angle across.
Eigen::Matrix3d generic_vector_cov(const Eigen::Vector3d& v, const SensorModel& s) {
  const double r = v.norm();
  const double sr = std::max(s.range_std_floor_m, s.range_std_pct / 100.0 * r);
  const double sa = s.angle_std_pct / 100.0 * s.beam_width_rad * r;
  const Eigen::Vector3d u = r > 0 ? Eigen::Vector3d(v / r) : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d uu = u * u.transpose();
  return sr * sr * uu + sa * sa * (Eigen::Matrix3d::Identity() - uu);
}

}  // namespace

bool Nav::finite() const {
  const double v[] = {lat_rad, lon_rad, depth_m, attitude.roll, attitude.pitch, attitude.heading,
                      roll_std_rad, pitch_std_rad, heading_std_rad, depth_std_m};
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return cov_NE_m2.allFinite() && roll_std_rad >= 0 && pitch_std_rad >= 0 && heading_std_rad >= 0 &&
         depth_std_m >= 0;
}

Eigen::Matrix3d range_angle_jacobian(double r, double a, double b) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  Eigen::Matrix3d A;
  A.col(0) << ca * sb, sa * sb, cb;
  A.col(1) << -r * sa * sb, r * ca * sb, 0.0;
  A.col(2) << r * ca * cb, r * sa * cb, -r * sb;
  return A;
}

void range_beam_in_body(const BatBeam& beam, const SensorModel& s, Eigen::Vector3d& d_B_m,
                        Eigen::Matrix3d& cov_B_m2) {
  const double r = beam.triple.x(), a = beam.triple.y(), b = beam.triple.z();
  const Eigen::Matrix3d A = range_angle_jacobian(r, a, b);
  const Eigen::Vector3d v_S = A.col(0) * r;  // f(r, a, b) = r * unit beam vector
  d_B_m = s.p_B_S_m + s.R_B_S * v_S;
  Eigen::Matrix3d cov_S;
  if (beam.cov_m2) {
    cov_S = *beam.cov_m2;
  } else {
    const double sr = std::max(s.range_std_floor_m, s.range_std_pct / 100.0 * r);
    const double sang = s.angle_std_pct / 100.0 * s.beam_width_rad;
    const Eigen::Vector3d c_s(sr * sr, sang * sang, sang * sang);
    cov_S = A * c_s.asDiagonal() * A.transpose();  // eq. (9)
  }
  cov_B_m2 = s.R_B_S * cov_S * s.R_B_S.transpose();
}

Meas fuse_meas(const Nav& nav, const Bat& bat, const SensorModel& sensor) {
  Meas m;
  m.stamp_ns = nav.stamp_ns;
  m.lat_rad = nav.lat_rad;
  m.lon_rad = nav.lon_rad;
  m.depth_m = nav.depth_m;
  m.pings = 1;
  m.beams.reserve(bat.beams.size());
  const Eigen::Vector3d att_var(nav.roll_std_rad * nav.roll_std_rad, nav.pitch_std_rad * nav.pitch_std_rad,
                                nav.heading_std_rad * nav.heading_std_rad);
  const bool range_b = bat.geometry == BeamGeometry::kRangeB;
  const FootprintFn footprint = range_b ? footprint_range_b : footprint_vector_bm;
  const Eigen::Matrix3d R_frame =
      range_b ? R_N_B_from_euler(nav.attitude) : R_N_BM(nav.attitude.heading);
  for (const BatBeam& beam : bat.beams) {
    if (!beam.valid || !finite3(beam.triple) || (beam.cov_m2 && !beam.cov_m2->allFinite())) {
      ++m.invalid_beams;
      continue;
    }
    Eigen::Vector3d v;  // sensor vector in B (RANGE_B, without lever arm) or BM
    Eigen::Matrix3d cov;
    if (range_b) {
      if (beam.triple.x() <= 0.0) {
        ++m.invalid_beams;
        continue;
      }
      Eigen::Vector3d d_B;
      range_beam_in_body(beam, sensor, d_B, cov);
      v = d_B - sensor.p_B_S_m;
    } else {
      v = beam.triple;
      cov = beam.cov_m2 ? *beam.cov_m2 : generic_vector_cov(v, sensor);
    }
    MeasBeam mb;
    mb.stamp_ns = bat.stamp_ns;
    mb.d_N_m = footprint(nav.attitude, sensor.p_B_S_m, v);  // eq. (1)
    // Attitude errors, first order: J = d d_N / d(roll, pitch, heading) by central differences.
    Eigen::Matrix3d J;
    constexpr double kStep = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Euler plus = nav.attitude, minus = nav.attitude;
      double* pp = k == 0 ? &plus.roll : k == 1 ? &plus.pitch : &plus.heading;
      double* pm = k == 0 ? &minus.roll : k == 1 ? &minus.pitch : &minus.heading;
      *pp += kStep;
      *pm -= kStep;
      J.col(k) = (footprint(plus, sensor.p_B_S_m, v) - footprint(minus, sensor.p_B_S_m, v)) / (2 * kStep);
    }
    mb.cov_N_m2 = R_frame * cov * R_frame.transpose() + J * att_var.asDiagonal() * J.transpose();
    mb.var_depth_m2 = mb.cov_N_m2(2, 2) + nav.depth_std_m * nav.depth_std_m;  // eq. (5), first terms
    mb.J_att_N = J;
    mb.att_var_rad2 = att_var;
    mb.vehicle_depth_var_m2 = nav.depth_std_m * nav.depth_std_m;
    mb.range_m = v.norm();
    mb.beam_width_rad = sensor.beam_width_rad;
    mb.rays_per_beam = sensor.rays_per_beam;
    mb.detection = sensor.detection;
    if (mb.range_m > 0) {
      // The cone's rays are laid out about the axis in B (beam_frame), as the sensor samples them.
      const Eigen::Vector3d axis_B = range_b ? v : Eigen::Vector3d(R_BM_B(nav.attitude.roll, nav.attitude.pitch).transpose() * v);
      mb.R_N_beam = R_N_B_from_euler(nav.attitude) * beam_frame(axis_B);
    }
    m.beams.push_back(mb);
  }
  return m;
}

void beam_lat_lon(const Meas& meas, std::size_t i, double& lat_rad, double& lon_rad) {
  const double h = -meas.bottom_depth_m(i);
  const double M = geo::meridian_radius(meas.lat_rad);
  const double N = geo::prime_vertical_radius(meas.lat_rad);
  lat_rad = meas.lat_rad + meas.beams[i].d_N_m.x() / (M + h);
  lon_rad = meas.lon_rad + meas.beams[i].d_N_m.y() / ((N + h) * std::cos(meas.lat_rad));
}

}  // namespace terrlab::nav
