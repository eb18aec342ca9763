#include "terrain_nav/node/ping_fusion.h"

#include <utility>

#include "terrain_nav/nav_interpolation.h"
#include "terrain_nav/node/nav_messages.h"

namespace terrlab::nav {

PingFusion::PingFusion(const EstimatorConfig& config, std::shared_ptr<const terrain::Map> map)
    : config_(config), map_(map), navigator_(config, std::move(map)),
      snapshot_every_ns_(static_cast<std::int64_t>(config.snapshot_interval_s * 1e9)) {}

void PingFusion::add_sensor(const std::string& sensor, const SensorModel& model) { sensors_[sensor] = model; }

void PingFusion::add_nav(const Nav& nav) {
  // An aided INS that fused a fix moves its solution: the jump is the position change beyond what the
  // velocity explains, and the estimators' navigation errors move by minus that.
  if (!navs_.empty()) {
    navigator_.navigation_sample(navs_.back(), nav);
    if (const auto jump = navigation_jump_between(navs_.back(), nav, map_->frame())) {
      navigator_.navigation_jump(*jump);
      ++counters_.navigation_jumps;
    }
  }
  navs_.push_back(nav);
}

void PingFusion::add_ping(Bat ping) {
  if (config_.uses_sensor(ping.sensor)) pending_.push_back(std::move(ping));
}

std::vector<FusedPing> PingFusion::fuse(std::int64_t t_prev_ns) {
  std::vector<FusedPing> out;
  while (!pending_.empty()) {
    const Bat& ping = pending_.front();
    const std::int64_t t = ping.stamp_ns;
    // Wait for the Nav after the ping, unless the navigation has gone quiet.
    if (!navs_.empty() && navs_.back().stamp_ns < t && t_prev_ns - navs_.back().stamp_ns < kMaxNavGapNs) break;
    ++counters_.pings;
    const std::optional<Nav> nav = nav_at(navs_, t);
    const auto sensor = sensors_.find(ping.sensor);
    if (!nav) {
      ++counters_.pings_without_nav;
    } else if (sensor == sensors_.end()) {
      ++counters_.pings_unknown_sensor;
    } else if (auto fix = navigator_.process(*nav, ping, sensor->second)) {
      FusedPing f{std::move(*fix), std::nullopt};
      ++counters_.fixes;
      if (f.fix.updated && (last_snapshot_ns_ < 0 || f.fix.stamp_ns - last_snapshot_ns_ >= snapshot_every_ns_)) {
        f.snapshot = navigator_.estimator().snapshot();
        last_snapshot_ns_ = f.fix.stamp_ns;
        ++counters_.snapshots;
      }
      out.push_back(std::move(f));
    }
    pending_.pop_front();
  }
  // Keep the Nav needed to interpolate the oldest held ping (and one before it).
  const std::int64_t keep_from = pending_.empty() ? t_prev_ns : pending_.front().stamp_ns;
  while (navs_.size() > 2 && navs_[1].stamp_ns < keep_from) navs_.pop_front();
  return out;
}

}  // namespace terrlab::nav
