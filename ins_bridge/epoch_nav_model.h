#pragma once

/// What the navigation models that keep epochs share (AidedIns, BiasModel, TranslationModel): the epoch
/// history and the fixes waiting for it (epoch_history.h), the fix bookkeeping, the NavModel queries
/// answered from them, and the first look at a fix; a model adds how epochs are made and fixes fused
/// (add_truth, add_fix, predict) and what an epoch outputs.

#include <optional>

#include "ins_bridge/epoch_history.h"
#include "ins_bridge/fix_measurement.h"
#include "ins_bridge/nav_model.h"

namespace terrlab::ins {

/// `Epoch`: a struct with a `SimTime t` member (EpochHistory).
template <class Epoch>
class EpochNavModel : public NavModel {
 public:
  std::optional<NavOutput> nav_at(SimTime t) const final {
    const Epoch* e = history_.find(t);
    if (!e) return std::nullopt;
    return output(*e);
  }
  bool is_epoch(SimTime t) const final { return history_.find(t) != nullptr; }
  const FixCounts& fix_counts() const final { return counts_; }

 protected:
  /// Throws std::invalid_argument unless history_s is finite and > 0.
  explicit EpochNavModel(double history_s) : history_(history_s) {}
  /// The navigation solution at an epoch (or at one predicted from the latest).
  virtual NavOutput output(const Epoch& e) const = 0;

  /// What becomes of a fix before it is fused: one fix_measurement() refuses is counted with that
  /// outcome; one stamped after the latest epoch (or before any) is held in pending_ (kPending). Nothing:
  /// fuse it now, at its epoch.
  std::optional<FixOutcome> screen(const PositionFixSample& fix) {
    FixMeasurement m;
    const FixOutcome check = fix_measurement(fix, m);
    if (check != FixOutcome::kAccepted) {
      counts_.count(check, 0);
      return check;
    }
    if (history_.empty() || fix.t > history_.latest().t) {
      pending_.hold(fix);
      return FixOutcome::kPending;
    }
    return std::nullopt;
  }

  EpochHistory<Epoch> history_;
  PendingFixes pending_;
  FixCounts counts_;
};

}  // namespace terrlab::ins
