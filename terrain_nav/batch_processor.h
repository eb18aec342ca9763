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
  /// `pings` >= 1 per batch.
  explicit BatchProcessor(int pings) : pings_(pings < 1 ? 1 : pings) {}
  /// Adds one ping's Meas; returns the batch when `pings` have been collected (then starts anew).
  std::optional<Meas> add(const Meas& ping);
  int pending() const { return static_cast<int>(pending_.size()); }
  /// The navigation solution jumped: the pending pings' navigation moves with it, so the jump is
  /// not mistaken for vehicle motion when they are translated.
  void navigation_jump(double north_m, double east_m);
  void clear() { pending_.clear(); }

 private:
  int pings_;
  std::vector<Meas> pending_;
};

/// `old` re-expressed relative to the navigation solution of `now`: footprints shifted by the
/// vehicle displacement (WGS84 radii at `now`) and the depth difference.
Meas translate_to(const Meas& old, const Meas& now);

}  // namespace terrlab::nav
