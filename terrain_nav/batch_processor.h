#pragma once
/// Batch or recursive processing outside the algorithms (paper §III.D): pings are collected and
/// each older ping is translated along the navigation displacement between it and the newest
/// ping, so the Meas is always relative to the current navigation solution. With one ping a batch
/// this is recursive processing. The algorithms cannot tell a batch from a single profile.
#include <optional>
#include <vector>

#include "terrain_nav/meas.h"

namespace terrlab::nav {

class BatchProcessor {
 public:
  /// `pings` >= 1 per batch; `distance_m` > 0: a batch is complete only once the navigation solution has
  /// also run this far (path length between its pings) since the batch's first ping.
  explicit BatchProcessor(int pings, double distance_m = 0.0) : pings_(pings < 1 ? 1 : pings), distance_m_(distance_m) {}
  /// Adds one ping's Meas; returns the batch when it is complete (then starts anew).
  std::optional<Meas> add(const Meas& ping);
  int pending() const { return static_cast<int>(pending_.size()); }
  /// Path length of the navigation solution over the pending pings, m.
  double pending_distance_m() const { return run_m_; }
  /// The navigation solution jumped: the pending pings' navigation moves with it, so the jump is
  /// not mistaken for vehicle motion when they are translated.
  void navigation_jump(double north_m, double east_m);
  void clear() {
    pending_.clear();
    run_m_ = 0;
  }

 private:
  int pings_;
  double distance_m_;
  double run_m_ = 0.0;
  std::vector<Meas> pending_;
};

/// `old` re-expressed relative to the navigation solution of `now`: footprints shifted by the
/// vehicle displacement (WGS84 radii at `now`) and the depth difference.
Meas translate_to(const Meas& old, const Meas& now);

}  // namespace terrlab::nav
