#include "common/core/time_series.h"

namespace terrlab {

double lerp_longitude(double a_rad, double b_rad, double u) { return a_rad + u * wrap_pi(b_rad - a_rad); }

double lerp_angle(double a_rad, double b_rad, double u) { return wrap_pi(a_rad + u * wrap_pi(b_rad - a_rad)); }

Euler lerp_euler(const Euler& a, const Euler& b, double u) {
  return Euler{lerp_angle(a.roll, b.roll, u), lerp_angle(a.pitch, b.pitch, u), lerp_angle(a.heading, b.heading, u)};
}

Eigen::Quaterniond slerp_attitude(const Euler& a, const Euler& b, double u) {
  return Eigen::Quaterniond(R_N_B_from_euler(a)).slerp(u, Eigen::Quaterniond(R_N_B_from_euler(b)));
}

}  // namespace terrlab
