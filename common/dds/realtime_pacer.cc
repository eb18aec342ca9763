#include "common/dds/realtime_pacer.h"

#include <algorithm>
#include <thread>

namespace terrlab::dds {

RealtimePacer::Clock::time_point RealtimePacer::due(uint64_t k) const {
  return t0_ + std::chrono::duration_cast<Clock::duration>(step_length_ * static_cast<int64_t>(k));
}

void RealtimePacer::wait_until_due(uint64_t k, const std::function<void()>& poll) {
  if (!started_) return;
  const auto at = due(k);
  for (auto now = Clock::now(); now < at; now = Clock::now()) {
    std::this_thread::sleep_until(std::min(at, now + std::chrono::milliseconds(20)));
    if (poll && Clock::now() < at) poll();
  }
}

void RealtimePacer::finished(uint64_t k) {
  if (!started_) {
    t0_ = Clock::now() - std::chrono::duration_cast<Clock::duration>(step_length_ * static_cast<int64_t>(k + 1));
    started_ = true;
    return;
  }
  const auto lateness = Clock::now() - due(k + 1);
  if (lateness > Clock::duration::zero()) {
    ++late_;
    if (lateness > worst_) worst_ = std::chrono::duration_cast<std::chrono::nanoseconds>(lateness);
  }
}

}  // namespace terrlab::dds
