#include "sensor_sim/sound_velocity_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace terrlab::sensor {

SoundVelocityProfile::SoundVelocityProfile(double speed_mps) : depth_m_{0.0}, speed_mps_{speed_mps} {
  if (!(speed_mps > 0.0)) throw std::invalid_argument("sound velocity profile: speed must be > 0");
}

SoundVelocityProfile::SoundVelocityProfile(std::vector<double> depth_m, std::vector<double> speed_mps)
    : depth_m_(std::move(depth_m)), speed_mps_(std::move(speed_mps)) {
  if (depth_m_.empty() || depth_m_.size() != speed_mps_.size()) {
    throw std::invalid_argument("sound velocity profile: needs as many speeds as depths, at least one");
  }
  for (std::size_t i = 0; i < depth_m_.size(); ++i) {
    if (!(speed_mps_[i] > 0.0)) throw std::invalid_argument("sound velocity profile: speed " + std::to_string(i) + " must be > 0");
    if (i > 0 && !(depth_m_[i] > depth_m_[i - 1])) {
      throw std::invalid_argument("sound velocity profile: depths must increase (index " + std::to_string(i) + ")");
    }
  }
}

double SoundVelocityProfile::speed(double z) const {
  if (z <= depth_m_.front()) return speed_mps_.front();
  if (z >= depth_m_.back()) return speed_mps_.back();
  const auto it = std::upper_bound(depth_m_.begin(), depth_m_.end(), z);
  const std::size_t i = static_cast<std::size_t>(it - depth_m_.begin());
  const double u = (z - depth_m_[i - 1]) / (depth_m_[i] - depth_m_[i - 1]);
  return speed_mps_[i - 1] + u * (speed_mps_[i] - speed_mps_[i - 1]);
}

std::vector<double> SoundVelocityProfile::boundaries(double z_lo, double z_hi) const {
  std::vector<double> out;
  for (double z : depth_m_) {
    if (z > z_lo && z < z_hi) out.push_back(z);
  }
  return out;
}

bool SoundVelocityProfile::advance(double p, double za, double zb, RayPoint& point) const {
  if (zb <= za) return true;
  const double ca = speed(za);
  const double cb = speed(zb);
  const double sa = p * ca;
  const double sb = p * cb;
  if (sb >= 1.0 || sa >= 1.0) return false;
  const double cos_a = std::sqrt(1.0 - sa * sa);
  const double cos_b = std::sqrt(1.0 - sb * sb);
  const double g = (cb - ca) / (zb - za);
  if (std::abs(g) < 1e-12) {
    const double dz = zb - za;
    point.x_m += dz * sa / cos_a;
    point.t_s += dz / (ca * cos_a);
  } else {
    point.x_m += p > 0.0 ? (cos_a - cos_b) / (p * g) : 0.0;
    point.t_s += std::log((cb / ca) * (1.0 + cos_a) / (1.0 + cos_b)) / g;
  }
  point.z_m = zb;
  return true;
}

std::optional<RayPoint> SoundVelocityProfile::at_depth(double z0, double beta0, double z) const {
  const double p = std::sin(beta0) / speed(z0);
  RayPoint point{0.0, z0, 0.0};
  double za = z0;
  std::vector<double> stops = boundaries(z0, z);
  stops.push_back(z);
  for (double zb : stops) {
    if (!advance(p, za, zb, point)) return std::nullopt;
    za = zb;
  }
  return point;
}

std::optional<RayPoint> SoundVelocityProfile::at_time(double z0, double beta0, double t) const {
  const double p = std::sin(beta0) / speed(z0);
  RayPoint point{0.0, z0, 0.0};
  // Layer by layer until the layer holding t; the last layer (below the profile) is homogeneous.
  std::vector<double> stops = boundaries(z0, depth_m_.back());
  if (depth_m_.back() > z0) stops.push_back(depth_m_.back());
  double za = z0;
  for (double zb : stops) {
    RayPoint next = point;
    if (!advance(p, za, zb, next)) {
      // Turns inside this layer (p c = 1 at z_turn): the time may still be reached before it.
      const double ca = speed(za);
      const double g = (speed(zb) - ca) / (zb - za);
      if (!(g > 0.0) || p * ca >= 1.0) return std::nullopt;
      const double z_turn = za + (1.0 / p - ca) / g * (1.0 - 1e-12);
      RayPoint turn = point;
      if (!advance(p, za, z_turn, turn) || turn.t_s < t) return std::nullopt;
      next = turn;
      zb = z_turn;
    }
    if (next.t_s >= t) {
      double lo = za;
      double hi = zb;
      for (int i = 0; i < 100 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        RayPoint m = point;
        advance(p, za, mid, m);
        (m.t_s < t ? lo : hi) = mid;
      }
      RayPoint out = point;
      advance(p, za, 0.5 * (lo + hi), out);
      return out;
    }
    point = next;
    za = zb;
  }
  // Below the profile: homogeneous.
  const double c = speed(za);
  const double s = p * c;
  if (s >= 1.0) return std::nullopt;
  const double cos_b = std::sqrt(1.0 - s * s);
  const double d = (t - point.t_s) * c;
  point.x_m += d * s;
  point.z_m += d * cos_b;
  point.t_s = t;
  return point;
}

std::vector<RayPoint> SoundVelocityProfile::path(double z0, double beta0, double z_end, double max_sagitta_m) const {
  const double p = std::sin(beta0) / speed(z0);
  std::vector<RayPoint> out{RayPoint{0.0, z0, 0.0}};
  std::vector<double> stops = boundaries(z0, z_end);
  stops.push_back(z_end);
  double za = z0;
  RayPoint point = out.front();
  for (double zb : stops) {
    if (zb <= za) continue;
    // Chord length L for a sagitta s on an arc of radius R = 1 / (p |g|): L = sqrt(8 R s); in depth
    // that is L cos(beta) at the steeper (smaller cos) end of the layer.
    const double ca = speed(za);
    const double cb = speed(zb);
    const double g = (cb - ca) / (zb - za);
    int n = 1;
    if (p > 0.0 && std::abs(g) > 1e-12) {
      const double s_max = std::min(1.0 - 1e-12, p * std::max(ca, cb));
      const double cos_min = std::sqrt(1.0 - s_max * s_max);
      const double dz = std::max(0.1, cos_min * std::sqrt(8.0 / (p * std::abs(g)) * max_sagitta_m));
      n = std::max(1, static_cast<int>(std::ceil((zb - za) / dz)));
    }
    for (int i = 1; i <= n; ++i) {
      const double z = i == n ? zb : za + (zb - za) * i / n;
      if (!advance(p, point.z_m, z, point)) return out;
      out.push_back(point);
    }
    za = zb;
  }
  return out;
}

}  // namespace terrlab::sensor
