#include "terrain_nav/batch_processor.h"

#include <cmath>

#include "common/core/wgs84.h"

namespace terrlab::nav {

Meas translate_to(const Meas& old, const Meas& now) {
  const geo::NorthEast d = geo::displacement({now.lat_rad, now.lon_rad}, {old.lat_rad, old.lon_rad}, -now.depth_m);
  const Eigen::Vector3d shift(d.north_m, d.east_m, old.depth_m - now.depth_m);
  Meas m = old;
  m.stamp_ns = now.stamp_ns;
  m.lat_rad = now.lat_rad;
  m.lon_rad = now.lon_rad;
  m.depth_m = now.depth_m;
  for (MeasBeam& b : m.beams) b.d_N_m += shift;
  return m;
}

void BatchProcessor::navigation_jump(double north_m, double east_m) {
  for (Meas& m : pending_) {
    const geo::GeoPoint p = geo::offset({m.lat_rad, m.lon_rad}, north_m, east_m, -m.depth_m);
    m.lat_rad = p.lat_rad;
    m.lon_rad = p.lon_rad;
  }
}

std::optional<Meas> BatchProcessor::add(const Meas& ping) {
  if (!pending_.empty()) {
    const Meas& last = pending_.back();
    const geo::NorthEast d = geo::displacement({last.lat_rad, last.lon_rad}, {ping.lat_rad, ping.lon_rad}, -ping.depth_m);
    run_m_ += std::hypot(d.north_m, d.east_m);
  }
  pending_.push_back(ping);
  if (static_cast<int>(pending_.size()) < pings_) return std::nullopt;
  if (distance_m_ > 0 && run_m_ < distance_m_) return std::nullopt;
  const Meas& now = pending_.back();
  Meas batch = now;
  batch.beams.clear();
  batch.pings = 0;
  batch.invalid_beams = 0;
  for (const Meas& p : pending_) {
    const Meas t = translate_to(p, now);
    batch.beams.insert(batch.beams.end(), t.beams.begin(), t.beams.end());
    batch.pings += p.pings;
    batch.invalid_beams += p.invalid_beams;
  }
  clear();
  return batch;
}

}  // namespace terrlab::nav
