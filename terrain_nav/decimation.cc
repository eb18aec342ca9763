#include "terrain_nav/decimation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>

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

void Decimator::thin_subset(const Meas& meas, const terrain::NorthEast& p, const std::vector<std::size_t>& order,
                            std::vector<bool>& keep, std::int64_t forget_before_ns) {
  if (config_.min_spacing_m <= 0) {
    for (std::size_t i : order) keep[i] = true;
    return;
  }
  const auto memory_ns = static_cast<std::int64_t>(config_.memory_s * 1e9);
  while (!kept_.empty() && (meas.stamp_ns - kept_.front().stamp_ns > memory_ns || kept_.front().stamp_ns < forget_before_ns)) {
    kept_.pop_front();
  }
  // Footprints are remembered in arrival order, not stamp order, within one call: drop the rest of the
  // forgotten ones too.
  if (forget_before_ns != std::numeric_limits<std::int64_t>::min()) {
    kept_.erase(std::remove_if(kept_.begin(), kept_.end(), [&](const Kept& k) { return k.stamp_ns < forget_before_ns; }),
                kept_.end());
  }
  const double d2 = config_.min_spacing_m * config_.min_spacing_m;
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
}

void Decimator::thin(Meas& meas, const terrain::NorthEast& p, const std::vector<double>* priority,
                     std::int64_t forget_before_ns) {
  if (config_.min_spacing_m <= 0) return;
  std::vector<std::size_t> order(meas.beams.size());
  std::iota(order.begin(), order.end(), 0);
  if (priority) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return (*priority)[a] > (*priority)[b]; });
  }
  std::vector<bool> keep(meas.beams.size(), false);
  thin_subset(meas, p, order, keep, forget_before_ns);
  std::vector<MeasBeam> out;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (keep[i]) out.push_back(meas.beams[i]);
  }
  meas.beams.swap(out);
}

SensorDecimators::SensorDecimators(const EstimatorConfig& config)
    : flat_(config.decimation), per_sensor_(config.sensor_decimation) {
  for (const std::string& s : config.sensors) slot(s);
}

int SensorDecimators::slot(std::string_view sensor) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == sensor) return static_cast<int>(i);
  }
  const auto it = per_sensor_.find(sensor);
  names_.emplace_back(sensor);
  decimators_.emplace_back(it == per_sensor_.end() ? flat_ : it->second);
  return static_cast<int>(names_.size() - 1);
}

std::size_t SensorDecimators::dropped_pings() const {
  std::size_t n = 0;
  for (const Decimator& d : decimators_) n += d.dropped_pings();
  return n;
}

std::size_t SensorDecimators::dropped_beams() const {
  std::size_t n = 0;
  for (const Decimator& d : decimators_) n += d.dropped_beams();
  return n;
}

namespace {

/// Each group's beams (less the `skip`ped ones) thinned by its Decimator (null: all kept) in priority
/// order, highest first; the rest removed from `meas`.
void thin_groups(Meas& meas, const terrain::NorthEast& c, int groups, const std::function<int(std::size_t)>& group_of,
                 const std::function<Decimator*(int)>& decimator_of, const std::vector<double>& priority,
                 const std::vector<bool>* skip, std::int64_t forget_before_ns) {
  const std::size_t nb = meas.beams.size();
  std::vector<bool> keep(nb, false);
  for (int g = 0; g < groups; ++g) {
    std::vector<std::size_t> order;
    for (std::size_t b = 0; b < nb; ++b) {
      if (group_of(b) == g && !(skip && (*skip)[b])) order.push_back(b);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return priority[a] > priority[b]; });
    if (Decimator* d = decimator_of(g)) {
      d->thin_subset(meas, c, order, keep, forget_before_ns);
    } else {
      for (std::size_t b : order) keep[b] = true;
    }
  }
  std::vector<MeasBeam> out;
  for (std::size_t b = 0; b < nb; ++b) {
    if (keep[b]) out.push_back(meas.beams[b]);
  }
  meas.beams.swap(out);
}

/// The filter over beams in `groups` groups (group_of(b) in [0, groups)): a robust level and a Decimator
/// (decimator_of(g), may be null: no thinning) per group.
std::size_t wild_and_thin(Meas& meas, const terrain::Map& map, const Estimate& est, const WildPointConfig& wild, int groups,
                          const std::function<int(std::size_t)>& group_of, const std::function<Decimator*(int)>& decimator_of,
                          std::int64_t forget_before_ns) {
  const terrain::NorthEast c = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  const std::size_t nb = meas.beams.size();
  std::vector<terrain::NorthEast> pts(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    pts[b] = {c.north_m + est.delta_NE_m.x() + meas.beams[b].d_N_m.x(), c.east_m + est.delta_NE_m.y() + meas.beams[b].d_N_m.y()};
  }
  terrain::MapSamples s;
  map.query_batch(pts, terrain::MapFields::kAll, s);
  std::vector<double> priority(nb, 0.0), sigma(nb, 0.0), res(nb, 0.0);
  std::vector<std::vector<double>> e(static_cast<std::size_t>(groups));
  for (std::size_t b = 0; b < nb; ++b) {
    if (s.status[b] != terrain::MapStatus::kOk) continue;
    const Eigen::Vector2d g(s.ddepth_dnorth[b], s.ddepth_deast[b]);
    const double var = meas.beams[b].var_depth_m2 + s.std_m[b] * s.std_m[b];
    res[b] = meas.bottom_depth_m(b) - s.depth_m[b];
    sigma[b] = std::sqrt(var + g.dot(est.cov_NE_m2 * g));
    priority[b] = g.squaredNorm() / var;
    e[static_cast<std::size_t>(group_of(b))].push_back(res[b]);
  }
  std::vector<bool> wild_beam(nb, false);
  std::size_t rejected = 0;
  if (wild.enabled) {
    for (int g = 0; g < groups; ++g) {
      std::vector<double>& eg = e[static_cast<std::size_t>(g)];
      if (eg.size() < 3) continue;
      auto mid = eg.begin() + static_cast<std::ptrdiff_t>(eg.size() / 2);
      std::nth_element(eg.begin(), mid, eg.end());
      const double level = *mid;
      // The level's own uncertainty (about 1.25 sigma / sqrt(n) for a median) widens the gate a little.
      const double widen = 1.0 + 1.25 / std::sqrt(static_cast<double>(eg.size()));
      for (std::size_t b = 0; b < nb; ++b) {
        if (group_of(b) != g || s.status[b] != terrain::MapStatus::kOk) continue;
        if (std::abs(res[b] - level) > wild.k_sigma * sigma[b] * widen) {
          wild_beam[b] = true;
          ++rejected;
        }
      }
    }
  }
  thin_groups(meas, c, groups, group_of, decimator_of, priority, &wild_beam, forget_before_ns);
  return rejected;
}

}  // namespace

void SensorDecimators::thin(Meas& meas, const terrain::NorthEast& p_NE, const std::vector<double>& priority,
                            std::int64_t forget_before_ns) {
  thin_groups(
      meas, p_NE, size(), [&](std::size_t b) { return meas.beams[b].sensor_slot; }, [&](int g) { return &at(g); }, priority,
      nullptr, forget_before_ns);
}

std::int64_t decimation_memory_start_ns(const EstimatorConfig& config, const Meas& meas) {
  if (config.algorithm != Algorithm::kTercom || meas.beams.empty()) return std::numeric_limits<std::int64_t>::min();
  return std::min_element(meas.beams.begin(), meas.beams.end(), [](const MeasBeam& a, const MeasBeam& b) {
           return a.stamp_ns < b.stamp_ns;
         })->stamp_ns;
}

std::size_t filter_wild_points_and_decimate(Meas& meas, const terrain::Map& map, const Estimate& est,
                                            const WildPointConfig& wild, Decimator* decimator) {
  return wild_and_thin(
      meas, map, est, wild, 1, [](std::size_t) { return 0; }, [&](int) { return decimator; },
      std::numeric_limits<std::int64_t>::min());
}

std::size_t filter_wild_points_and_decimate(Meas& meas, const terrain::Map& map, const Estimate& est,
                                            const WildPointConfig& wild, SensorDecimators& decimators,
                                            std::int64_t forget_before_ns) {
  for (const MeasBeam& b : meas.beams) {
    if (b.sensor_slot < 0 || b.sensor_slot >= decimators.size()) {
      throw std::out_of_range("filter_wild_points_and_decimate: beam of sensor slot " + std::to_string(b.sensor_slot) +
                              ", " + std::to_string(decimators.size()) + " sensors known");
    }
  }
  return wild_and_thin(
      meas, map, est, wild, decimators.size(), [&](std::size_t b) { return meas.beams[b].sensor_slot; },
      [&](int g) { return &decimators.at(g); }, forget_before_ns);
}

}  // namespace terrlab::nav
