#include "ins_bridge/aiding_sensors.h"

#include <cmath>
#include <stdexcept>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"

namespace terrlab::ins {

RateClock::RateClock(double rate_hz) : period_ns_(static_cast<std::int64_t>(std::llround(1e9 / rate_hz))) {
  if (!(rate_hz > 0) || period_ns_ <= 0) throw std::invalid_argument("RateClock: rate must be > 0");
}

bool RateClock::due(SimTime t) {
  if (t.count() < next_ns_) return false;
  next_ns_ = (t.count() / period_ns_ + 1) * period_ns_;
  return true;
}

AidingSensors::AidingSensors(const DvlConfig& dvl, const PressureDepthConfig& depth,
                             const HeadingReferenceConfig& heading, const GnssConfig& gnss, std::uint64_t seed)
    : dvl_(dvl),
      depth_(depth),
      heading_(heading),
      gnss_(gnss),
      dvl_clock_(dvl.rate_hz),
      depth_clock_(depth.rate_hz),
      heading_clock_(heading.rate_hz),
      gnss_clock_(gnss.rate_hz),
      dvl_noise_(seed, "ins/dvl/noise"),
      depth_noise_(seed, "ins/depth/noise"),
      heading_noise_(seed, "ins/heading/noise"),
      gnss_noise_(seed, "ins/gnss/noise") {
  RandomStream sf(seed, "ins/dvl/scale_factor");
  dvl_scale_ = sf.normal(0.0, dvl_.scale_factor);
}

void AidingSensors::sample(const TruthSample& truth, std::vector<AidingMeasurement>& out) {
  using Kind = AidingMeasurement::Kind;
  if (dvl_.enabled && dvl_clock_.due(truth.stamp)) {
    const bool lock = truth.altitude_valid && truth.altitude_m >= dvl_.min_range_m && truth.altitude_m <= dvl_.max_range_m;
    if (lock) {
      const Eigen::Matrix3d R_N_B = R_N_B_from_euler(truth.attitude);
      const Eigen::Vector3d v_B = R_N_B.transpose() * truth.v_N_mps;
      AidingMeasurement m;
      m.kind = Kind::kDvlVelocity;
      const double nx = dvl_noise_.normal(0, dvl_.noise_std_mps), ny = dvl_noise_.normal(0, dvl_.noise_std_mps),
                   nz = dvl_noise_.normal(0, dvl_.noise_std_mps);
      m.value = (1.0 + dvl_scale_) * v_B + Eigen::Vector3d(nx, ny, nz);
      m.std = dvl_.noise_std_mps;
      out.push_back(m);
    } else {
      ++dvl_lock_lost_;
    }
  }
  if (depth_.enabled && depth_clock_.due(truth.stamp)) {
    /// Pressure from true depth by the inverse formula, noise in pressure, converted back (§3 of issue 6).
    const double p = depth_to_pressure(std::max(0.0, truth.depth_m), truth.lat_rad, depth_.formula) +
                     depth_noise_.normal(0, depth_.noise_std_dbar);
    AidingMeasurement m;
    m.kind = Kind::kDepth;
    m.value.x() = pressure_to_depth(p, truth.lat_rad, depth_.formula);
    m.std = depth_.noise_std_dbar * depth_per_dbar(std::max(p, 0.0), truth.lat_rad, depth_.formula);
    out.push_back(m);
  }
  if (heading_.enabled && heading_clock_.due(truth.stamp)) {
    AidingMeasurement m;
    m.kind = Kind::kHeading;
    m.value.x() = wrap_pi(truth.attitude.heading + heading_noise_.normal(0, heading_.noise_std_rad));
    m.std = heading_.noise_std_rad;
    out.push_back(m);
  }
  if (gnss_.enabled && gnss_clock_.due(truth.stamp) && truth.depth_m <= gnss_.max_depth_m) {
    const double dn = gnss_noise_.normal(0, gnss_.noise_std_m), de = gnss_noise_.normal(0, gnss_.noise_std_m);
    const geo::GeoPoint p = geo::offset({truth.lat_rad, truth.lon_rad}, dn, de, -truth.depth_m);
    AidingMeasurement m;
    m.kind = Kind::kGnss;
    m.value = Eigen::Vector3d(p.lat_rad, p.lon_rad, 0.0);
    m.std = gnss_.noise_std_m;
    out.push_back(m);
  }
}

}  // namespace terrlab::ins
