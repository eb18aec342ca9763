#pragma once

/// The interface of every navigation model of ins_bridge (bias model, aided strapdown INS; the external
/// bridge only replays a file and does not need one).
///
/// Call order: add_truth() with truth samples in increasing stamp order; add_fix() at any time with
/// fixes stamped at or before the latest truth (a delayed fix is fused at its own stamp: the model
/// rewinds to it and re-propagates); nav_at() for any epoch still in the history, which reflects every
/// fix fused so far; predict() for a time at or after the latest epoch (what a lockstep node publishes
/// for the current macro step, whose truth it does not have yet). Counts include every fix ever offered.

#include <cstdint>
#include <optional>

#include "ins_bridge/nav_types.h"

namespace terrlab::ins {

class NavModel {
 public:
  virtual ~NavModel() = default;
  /// The next truth sample (stamps strictly increasing; others are ignored).
  virtual void add_truth(const TruthSample& truth) = 0;
  /// A position fix, fused at fix.t; the outcome is also counted.
  virtual FixOutcome add_fix(const PositionFixSample& fix) = 0;
  /// The navigation solution at navigation epoch t (a truth stamp the model used), if still kept.
  virtual std::optional<NavOutput> nav_at(SimTime t) const = 0;
  /// The solution extrapolated from the latest epoch to t >= that epoch (zero-order hold of the latest
  /// inputs, no measurements); nothing before the first truth sample or for t before the latest epoch.
  virtual std::optional<NavOutput> predict(SimTime t) const = 0;
  /// Whether t is a navigation epoch (the model may decimate the truth).
  virtual bool is_epoch(SimTime t) const = 0;
  /// Every fix offered so far, by outcome.
  virtual const FixCounts& fix_counts() const = 0;
  std::uint32_t fixes_accepted() const { return fix_counts().accepted; }
  std::uint32_t fixes_rejected() const { return fix_counts().rejected(); }
};

}  // namespace terrlab::ins
