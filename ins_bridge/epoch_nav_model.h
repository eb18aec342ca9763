#pragma once

/// What the navigation models that keep epochs share (AidedIns, BiasModel, TranslationModel): the epoch
/// history and the fixes waiting for it (epoch_history.h), the fix bookkeeping, the NavModel queries
/// answered from them, and the first look at a fix; a model adds how epochs are made and fixes fused
/// (add_truth, add_fix, predict) and what an epoch outputs.

#include <algorithm>
#include <cstddef>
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

  /// Fuses a screened fix at its epoch j (t_j <= t < t_{j+1}): it joins epoch j's kept fixes in stamp order, and
  /// epoch j and every later one are computed again from their predecessors with propagate(const Epoch& prev,
  /// Epoch& next), which gates each kept fix with gate(Epoch&, KeptFix&). The counts follow the decisions, so the
  /// solution and the counts do not depend on the order the fixes arrived in. The oldest epoch kept has no
  /// predecessor to compute it from: a fix there is gated against its current state and applied on top (arrival
  /// order, as before the first propagation). A fix before it is too old.
  template <class Propagate, class Gate>
  FixOutcome fuse_at_epoch(const PositionFixSample& fix, Propagate&& propagate, Gate&& gate) {
    const auto j = history_.index_of(fix.t);
    if (!j) {
      counts_.count(FixOutcome::kRejectedTooOld, 0);
      return FixOutcome::kRejectedTooOld;
    }
    auto& kept = history_[*j].fixes;
    std::size_t index = kept.size();
    if (*j == 0) {
      kept.push_back(KeptFix{fix});
      gate(history_[0], kept.back());
    } else {
      const auto at = std::upper_bound(kept.begin(), kept.end(), fix,
                                       [](const PositionFixSample& f, const KeptFix& k) { return KeptFix::before(f, k.fix); });
      index = static_cast<std::size_t>(at - kept.begin());
      kept.insert(at, KeptFix{fix});
    }
    history_.repropagate_after(*j == 0 ? 0 : *j - 1, propagate);
    for (std::size_t i = *j; i < history_.size(); ++i) {
      for (auto& k : history_[i].fixes) recount(k);
    }
    const KeptFix& fused = history_[*j].fixes[index];
    last_nis_ = fused.nis;
    return fused.accepted ? FixOutcome::kAccepted : FixOutcome::kRejectedGate;
  }

  EpochHistory<Epoch> history_;
  PendingFixes pending_;
  FixCounts counts_;
  double last_nis_ = 0;  ///< the NIS of the latest fix fuse_at_epoch decided

  /// A fix the model has no filter for (TranslationModel, a free-inertial AidedIns): counted, not fused.
  FixOutcome reject_no_filter() {
    ++counts_.rejected_no_filter;
    return FixOutcome::kRejectedInvalid;
  }

 private:
  void recount(KeptFix& k) {
    if (k.counted && k.counted_accepted == k.accepted) return;
    if (k.counted) counts_.uncount(k.counted_accepted ? FixOutcome::kAccepted : FixOutcome::kRejectedGate, k.counted_nis, k.counted_dof);
    counts_.count(k.accepted ? FixOutcome::kAccepted : FixOutcome::kRejectedGate, k.nis, k.dof);
    k.counted = true;
    k.counted_accepted = k.accepted;
    k.counted_nis = k.nis;
    k.counted_dof = k.dof;
  }
};

}  // namespace terrlab::ins
