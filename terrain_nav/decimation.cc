#include "terrain_nav/decimation.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace terrlab::nav {

bool Decimator::accept_ping(std::int64_t stamp_ns) {
  if (config_.min_interval_s > 0 && has_last_ &&
      static_cast<double>(stamp_ns - last_ns_) * 1e-9 < config_.min_interval_s - 1e-9) {
    ++dropped_pings_;
    return false;
  }
  last_ns_ = stamp_ns;
  has_last_ = true;
  return true;
}

void Decimator::thin(Meas& meas, const terrain::NorthEast& p, const std::vector<double>* priority) {
  if (config_.min_spacing_m <= 0) return;
  const auto memory_ns = static_cast<std::int64_t>(config_.memory_s * 1e9);
  while (!kept_.empty() && meas.stamp_ns - kept_.front().stamp_ns > memory_ns) kept_.pop_front();
  std::vector<std::size_t> order(meas.beams.size());
  std::iota(order.begin(), order.end(), 0);
  if (priority) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return (*priority)[a] > (*priority)[b]; });
  }
  const double d2 = config_.min_spacing_m * config_.min_spacing_m;
  std::vector<bool> keep(meas.beams.size(), false);
  for (std::size_t i : order) {
    const double n = p.north_m + meas.beams[i].d_N_m.x(), e = p.east_m + meas.beams[i].d_N_m.y();
    const bool close = std::any_of(kept_.begin(), kept_.end(), [&](const Kept& k) {
      return (k.north_m - n) * (k.north_m - n) + (k.east_m - e) * (k.east_m - e) < d2;
    });
    if (close) {
      ++dropped_beams_;
      continue;
    }
    keep[i] = true;
    kept_.push_back({n, e, meas.beams[i].stamp_ns});
  }
  std::vector<MeasBeam> out;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (keep[i]) out.push_back(meas.beams[i]);
  }
  meas.beams.swap(out);
}

std::size_t filter_wild_points_and_decimate(Meas& meas, const terrain::Map& map, const Estimate& est,
                                            const WildPointConfig& wild, Decimator* decimator) {
  const terrain::NorthEast c = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  const std::size_t nb = meas.beams.size();
  std::vector<terrain::NorthEast> pts(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    pts[b] = {c.north_m + est.delta_NE_m.x() + meas.beams[b].d_N_m.x(), c.east_m + est.delta_NE_m.y() + meas.beams[b].d_N_m.y()};
  }
  terrain::MapSamples s;
  map.query_batch(pts, terrain::MapFields::kAll, s);
  std::vector<double> e, priority(nb, 0.0), sigma(nb, 0.0), res(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    if (s.status[b] != terrain::MapStatus::kOk) continue;
    const Eigen::Vector2d g(s.ddepth_dnorth[b], s.ddepth_deast[b]);
    const double var = meas.beams[b].var_depth_m2 + s.std_m[b] * s.std_m[b];
    res[b] = meas.bottom_depth_m(b) - s.depth_m[b];
    sigma[b] = std::sqrt(var + g.dot(est.cov_NE_m2 * g));
    priority[b] = g.squaredNorm() / var;
    e.push_back(res[b]);
  }
  std::size_t rejected = 0;
  if (wild.enabled && e.size() >= 3) {
    auto mid = e.begin() + static_cast<std::ptrdiff_t>(e.size() / 2);
    std::nth_element(e.begin(), mid, e.end());
    const double level = *mid;
    // The level's own uncertainty (about 1.25 sigma / sqrt(n) for a median) widens the gate a little.
    std::vector<MeasBeam> kept;
    std::vector<double> kp;
    for (std::size_t b = 0; b < nb; ++b) {
      const bool on_map = s.status[b] == terrain::MapStatus::kOk;
      const double gate = wild.k_sigma * sigma[b] * (1.0 + 1.25 / std::sqrt(static_cast<double>(e.size())));
      if (on_map && std::abs(res[b] - level) > gate) {
        ++rejected;
        continue;
      }
      kept.push_back(meas.beams[b]);
      kp.push_back(priority[b]);
    }
    meas.beams.swap(kept);
    priority.swap(kp);
  }
  if (decimator) decimator->thin(meas, c, &priority);
  return rejected;
}

}  // namespace terrlab::nav
