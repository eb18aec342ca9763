#pragma once
/// Where a lockstep process's wall time goes, for `terrlab run --profile` (scenarios/runner/run_profile.h).
/// Phase timers are always counted (two steady_clock reads per phase, well under a microsecond a step) and
/// written as JSON at the end of the run only when TERRLAB_PROFILE_DIR names a folder (`terrlab run
/// --profile` sets it for the participants it starts).
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace terrlab::dds {

/// The accumulated wall time of one phase and how often it was entered.
class PhaseTimer {
 public:
  using Clock = std::chrono::steady_clock;
  /// Adds the time from its construction to its destruction to the timer.
  class Scope {
   public:
    explicit Scope(PhaseTimer& timer) : timer_(timer), start_(Clock::now()) {}
    ~Scope() { timer_.add(Clock::now() - start_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseTimer& timer_;
    Clock::time_point start_;
  };
  void add(Clock::duration d) {
    total_ += d;
    ++count_;
  }
  void add(const PhaseTimer& other) {
    total_ += other.total_;
    count_ += other.count_;
  }
  double seconds() const { return std::chrono::duration<double>(total_).count(); }
  uint64_t count() const { return count_; }

 private:
  Clock::duration total_{0};
  uint64_t count_ = 0;
};

/// The folder named by TERRLAB_PROFILE_DIR, or empty when profiling is off.
std::filesystem::path profile_dir();

/// CPU time of the calling thread so far (CLOCK_THREAD_CPUTIME_ID), in seconds.
double thread_cpu_seconds();

/// Writes {"main_thread_cpu_s": .., "phases": {NAME: {"s": .., "count": ..}, ...}} to file.
void write_phase_profile(const std::filesystem::path& file, const std::map<std::string, const PhaseTimer*>& phases,
                         double main_thread_cpu_s);

}  // namespace terrlab::dds
