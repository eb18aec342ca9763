#pragma once
/// `terrlab run --profile`: a per-step cost breakdown of the run, written to the run folder as profile.json and
/// profile.md (a table to read or paste).
///
/// What it measures, over the stepping (from the end of discovery to the last step, so start-up such as
/// terrain loading and BVH builds is left out):
/// - per process (each participant and terrlab itself), from /proc/PID/task/TID: CPU user and kernel time
///   (stat, clock ticks), CPU time and run-queue wait in ns (schedstat), voluntary and involuntary context
///   switches (status), split into the main thread and the other threads (Fast DDS's receive and event threads);
/// - per topic: samples and CDR bytes (what the recorder received), readers (from the READY announcements plus
///   the recorder), deliveries a step;
/// - wall time per phase: in every lockstep participant waiting for the clock, gathering inputs, computing the
///   step, writing outputs (serialisation and delivery) and the ack (lockstep_profile.h); in terrlab publishing
///   the clock, waiting for the acks, and the recorder taking samples from DDS, serialising them, waiting for
///   announced samples and writing MCAP.
/// Reading /proc twice costs nothing during the run; the phase timers are always on.
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace terrlab::runner {

/// One thread's counters from /proc.
struct ThreadCounters {
  pid_t tid = 0;
  std::string comm;
  double user_s = 0, sys_s = 0;          ///< stat utime, stime
  double cpu_s = 0, runqueue_s = 0;      ///< schedstat: on CPU, waiting on a run queue
  uint64_t voluntary = 0, involuntary = 0;  ///< context switches
};

/// Every thread of process pid (empty when it is gone).
std::vector<ThreadCounters> read_threads(pid_t pid);

class RunProfiler {
 public:
  /// processes: name -> pid (terrlab itself included).
  explicit RunProfiler(std::map<std::string, pid_t> processes);
  /// Snapshots every process's threads at the start of the stepping, and at its end.
  void start();
  void stop(uint64_t steps, double wall_s);
  /// The breakdown; `phases` and `topics` are added by the caller (terrlab's phases, the participants' JSON
  /// files, the recorder's per-topic counts).
  nlohmann::ordered_json processes_json() const;
  uint64_t steps() const { return steps_; }
  double wall_s() const { return wall_s_; }

 private:
  std::map<std::string, pid_t> processes_;
  std::map<std::string, std::vector<ThreadCounters>> start_, end_;
  uint64_t steps_ = 0;
  double wall_s_ = 0;
};

/// profile.md: the tables of profile.json, per step.
std::string profile_markdown(const nlohmann::ordered_json& profile);

}  // namespace terrlab::runner
