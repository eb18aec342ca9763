#pragma once
/// Real-time mode of the lockstep (`terrlab run --realtime`, for hardware in the loop): step k is not started
/// before t0 + k * step_length of wall time. Step 0 (the initial state, whose first exchange of data takes
/// discovery time) is not paced: t0 is set when it is done, as if it had taken one step. The schedule is absolute: a late
/// step does not shift the later ones, so the run catches up when it can and the simulated time never drifts
/// from the wall clock by more than the lateness of the current step. A step is late when it finishes (every
/// participant acknowledged it) after the wall time at which the next step is due.
#include <chrono>
#include <cstdint>
#include <functional>

namespace terrlab::dds {

class RealtimePacer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RealtimePacer(std::chrono::nanoseconds step_length) : step_length_(step_length) {}

  /// Blocks until step k is due (step 0 and the first step after it: at once), calling poll about every
  /// 20 ms meanwhile (it may throw to abort the wait).
  void wait_until_due(uint64_t k, const std::function<void()>& poll = {});
  /// Step k was acknowledged by everyone: counts it late when that is after step k+1 was due. The first call
  /// sets t0.
  void finished(uint64_t k);

  uint64_t late_steps() const { return late_; }
  /// How late the latest step finished, worst over the run (zero when none was late).
  std::chrono::nanoseconds worst_lateness() const { return worst_; }

 private:
  Clock::time_point due(uint64_t k) const;

  std::chrono::nanoseconds step_length_;
  Clock::time_point t0_{};
  bool started_ = false;
  uint64_t late_ = 0;
  std::chrono::nanoseconds worst_{0};
};

}  // namespace terrlab::dds
