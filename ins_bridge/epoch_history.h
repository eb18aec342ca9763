#pragma once

/// The navigation epochs a model keeps so that a delayed fix is fused at its own stamp (nav_model.h):
/// the epoch it falls in is updated and every later epoch is re-propagated from its predecessor with
/// what that epoch stored (no new random draws), so the result does not depend on when the fix arrived.
/// Fixes stamped after the latest epoch wait in PendingFixes until the model gets there. The one
/// history of AidedIns, BiasModel and TranslationModel.

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/core/sim_time.h"
#include "ins_bridge/nav_types.h"

namespace terrlab::ins {

/// Epochs in increasing stamp order. `Epoch` is any struct with a `SimTime t` member (its stamp).
template <class Epoch>
class EpochHistory {
 public:
  /// Keeps what a fix up to span_s (a model's `history_s`) before the latest epoch needs. Throws
  /// std::invalid_argument unless span_s is finite and > 0.
  explicit EpochHistory(double span_s) : span_(checked_span(span_s)) {}

  bool empty() const { return epochs_.empty(); }
  std::size_t size() const { return epochs_.size(); }
  const Epoch& oldest() const { return epochs_.front(); }
  const Epoch& latest() const { return epochs_.back(); }
  Epoch& operator[](std::size_t i) { return epochs_[i]; }
  const Epoch& operator[](std::size_t i) const { return epochs_[i]; }

  /// Appends an epoch later than the latest, then forgets the oldest ones while the second oldest is
  /// still more than span before the new latest: what stays covers [latest - span, latest], and at
  /// least two epochs stay.
  void push(Epoch e) {
    assert(epochs_.empty() || e.t > epochs_.back().t);
    epochs_.push_back(std::move(e));
    while (epochs_.size() > 2 && epochs_.back().t - epochs_[1].t > span_) epochs_.pop_front();
  }

  /// The epoch stamped exactly t, or nullptr.
  const Epoch* find(SimTime t) const {
    const auto it = std::lower_bound(epochs_.begin(), epochs_.end(), t, [](const Epoch& e, SimTime s) { return e.t < s; });
    return it != epochs_.end() && it->t == t ? &*it : nullptr;
  }

  /// The index of the epoch a fix stamped t belongs to, t_j <= t < t_{j+1} (the latest for t after it);
  /// nothing for t before the oldest epoch kept (or an empty history).
  std::optional<std::size_t> index_of(SimTime t) const {
    if (epochs_.empty() || t < epochs_.front().t) return std::nullopt;
    const auto it = std::upper_bound(epochs_.begin(), epochs_.end(), t, [](SimTime s, const Epoch& e) { return s < e.t; });
    return static_cast<std::size_t>(std::distance(epochs_.begin(), it)) - 1;
  }

  /// Re-propagates every epoch after j from its predecessor, in order: propagate(const Epoch& prev, Epoch& next).
  template <class Propagate>
  void repropagate_after(std::size_t j, Propagate&& propagate) {
    for (std::size_t i = j + 1; i < epochs_.size(); ++i) propagate(epochs_[i - 1], epochs_[i]);
  }

 private:
  static SimTime checked_span(double span_s) {
    if (!(span_s > 0) || !std::isfinite(span_s)) {
      throw std::invalid_argument("history_s must be > 0, got " + std::to_string(span_s));
    }
    return from_seconds(span_s);
  }

  SimTime span_;
  std::deque<Epoch> epochs_;
};

/// A fix kept at the epoch it falls in, whatever the gate decided: each time the epoch is computed (propagated
/// from its predecessor) the gate decides again against the state that the epoch's earlier fixes (in stamp
/// order) leave, so a fix rejected against a solution that a later-arriving, older fix then corrects is
/// reconsidered. The decision the model's counts hold is kept beside the current one.
struct KeptFix {
  PositionFixSample fix;
  bool accepted = false;  ///< the gate's current decision
  double nis = 0;
  int dof = 0;
  bool counted = false;  ///< the counts hold counted_*
  bool counted_accepted = false;
  double counted_nis = 0;
  int counted_dof = 0;

  /// Stamp order, then the estimator's name: the order the fixes of one epoch are fused in.
  static bool before(const PositionFixSample& a, const PositionFixSample& b) {
    return a.t != b.t ? a.t < b.t : a.estimator < b.estimator;
  }
};

/// Fixes stamped after the latest epoch, in arrival order, until the model's epochs reach them.
class PendingFixes {
 public:
  void hold(PositionFixSample fix) { fixes_.push_back(std::move(fix)); }
  /// Removes and returns the fixes stamped at or before t, in arrival order; the others stay.
  std::vector<PositionFixSample> take_due(SimTime t) {
    std::vector<PositionFixSample> due, later;
    for (auto& f : fixes_) (f.t <= t ? due : later).push_back(std::move(f));
    fixes_ = std::move(later);
    return due;
  }
  std::size_t size() const { return fixes_.size(); }

 private:
  std::vector<PositionFixSample> fixes_;
};

}  // namespace terrlab::ins
