#pragma once
/// Tells a participant that is computing from one that is hung, by the CPU time its process uses.
///
/// A step's timeout is there to catch a hung participant. A participant that takes longer than the timeout
/// because it computes (a wide PMF window on a machine running three builds) is not hung, and aborting the
/// run for it throws away a good run. The coordinator samples the CPU time of the participants it waits for
/// (where it can know it: the runner's own children, /proc) about every `window`; a late participant that used
/// at least `busy_share` of one core over the last `window` or more is busy. A blocked or stopped process, or
/// one sleeping in a loop, uses next to nothing (its DDS threads' heartbeats are far below 10 % of a core).
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace terrlab::dds {

class BusyWatch {
 public:
  using Clock = std::chrono::steady_clock;
  /// CPU time (user + system) a participant's process has used so far; nullopt where it is not known.
  using CpuTime = std::function<std::optional<std::chrono::nanoseconds>(const std::string& participant)>;

  explicit BusyWatch(CpuTime cpu_time, double busy_share = 0.1,
                     std::chrono::nanoseconds window = std::chrono::seconds(1));

  /// Forgets every sample (a new step: what a participant did before it says nothing about it now).
  void reset() {
    samples_.clear();
    last_sample_.reset();
  }
  /// Records the CPU time of `names` at `now`, at most every window / 2 (so it may be called often).
  void sample(Clock::time_point now, const std::vector<std::string>& names);
  /// Whether `name` used at least busy_share of a core between its newest sample at least `window` before
  /// `now` and now. False when its CPU time is unknown or no sample is old enough.
  bool busy(Clock::time_point now, const std::string& name);

 private:
  struct Sample {
    Clock::time_point t;
    std::chrono::nanoseconds cpu;
  };
  CpuTime cpu_time_;
  double busy_share_;
  std::chrono::nanoseconds window_;
  std::optional<Clock::time_point> last_sample_;
  std::map<std::string, std::deque<Sample>> samples_;
};

}  // namespace terrlab::dds
