#include "ins_bridge/imu_errors.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/core/rotations.h"

namespace terrlab::ins {

double rps_from_deg_per_h(double v) { return deg_to_rad(v) / 3600.0; }
double deg_per_h_from_rps(double v) { return rad_to_deg(v) * 3600.0; }
double rad_per_sqrt_s_from_deg_per_sqrt_h(double v) { return deg_to_rad(v) / 60.0; }
double mps_per_sqrt_s_from_mps_per_sqrt_h(double v) { return v / 60.0; }
double mps2_from_mg(double v) { return v * 1e-3 * 9.80665; }
double fraction_from_ppm(double v) { return v * 1e-6; }

const std::vector<std::string>& imu_grade_names() {
  static const std::vector<std::string> names = {"perfect", "consumer", "tactical", "navigation"};
  return names;
}

namespace {

ImuErrorParams make(double gb_dph, double gbi_dph, double arw_dpsh, double gsf_ppm, double ab_mg, double abi_mg,
                    double vrw_mpsh, double asf_ppm) {
  ImuErrorParams p;
  p.gyro_bias_rps = rps_from_deg_per_h(gb_dph);
  p.gyro_bias_instability_rps = rps_from_deg_per_h(gbi_dph);
  p.arw_rad_per_sqrt_s = rad_per_sqrt_s_from_deg_per_sqrt_h(arw_dpsh);
  p.gyro_scale_factor = fraction_from_ppm(gsf_ppm);
  p.accel_bias_mps2 = mps2_from_mg(ab_mg);
  p.accel_bias_instability_mps2 = mps2_from_mg(abi_mg);
  p.vrw_mps_per_sqrt_s = mps_per_sqrt_s_from_mps_per_sqrt_h(vrw_mpsh);
  p.accel_scale_factor = fraction_from_ppm(asf_ppm);
  return p;
}

void check(const char* name, double v, double lo, double hi, const char* unit_text) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << "IMU parameter '" << name << "' must be in [" << lo << ", " << hi << "] " << unit_text << ", got " << v;
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

ImuErrorParams imu_grade(std::string_view name) {
  if (name == "perfect") return ImuErrorParams{};
  if (name == "consumer") return make(200, 20, 0.5, 5000, 10, 1, 0.2, 5000);
  if (name == "tactical") return make(1, 0.1, 0.05, 300, 1, 0.1, 0.03, 300);
  if (name == "navigation") return make(0.01, 0.003, 0.002, 10, 0.05, 0.01, 0.005, 50);
  std::string known;
  for (const auto& n : imu_grade_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown IMU grade '" + std::string(name) + "' (known: " + known + ")");
}

void validate(const ImuErrorParams& p) {
  check("gyro_bias", p.gyro_bias_rps, 0, rps_from_deg_per_h(36000), "rad/s");
  check("gyro_bias_instability", p.gyro_bias_instability_rps, 0, rps_from_deg_per_h(36000), "rad/s");
  check("gyro_bias_tau", p.gyro_bias_tau_s, 1, 1e7, "s");
  check("arw", p.arw_rad_per_sqrt_s, 0, rad_per_sqrt_s_from_deg_per_sqrt_h(100), "rad/sqrt(s)");
  check("gyro_scale_factor", p.gyro_scale_factor, 0, 0.1, "(fraction)");
  check("accel_bias", p.accel_bias_mps2, 0, mps2_from_mg(1000), "m/s^2");
  check("accel_bias_instability", p.accel_bias_instability_mps2, 0, mps2_from_mg(1000), "m/s^2");
  check("accel_bias_tau", p.accel_bias_tau_s, 1, 1e7, "s");
  check("vrw", p.vrw_mps_per_sqrt_s, 0, mps_per_sqrt_s_from_mps_per_sqrt_h(10), "m/s/sqrt(s)");
  check("accel_scale_factor", p.accel_scale_factor, 0, 0.1, "(fraction)");
}

}  // namespace terrlab::ins
