#pragma once
/// The participant processes a run starts: each in its own process group, killed when the launcher dies
/// (PR_SET_PDEATHSIG), output to a log file, reaped and reported by name. No orphans: the destructor
/// terminates whatever is still running (SIGTERM, then SIGKILL after a grace period).
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace terrlab::runner {

struct ChildSpec {
  std::string name;                 ///< participant name, for messages
  std::filesystem::path executable;
  std::vector<std::string> args;
  std::filesystem::path log_file;   ///< stdout and stderr; empty: inherit
  /// When set, the child and everything it starts run on these CPUs only (sched_setaffinity).
  std::vector<int> cpus;
  bool append_to_log = false;  ///< add to log_file instead of starting it anew
};

/// How a child ended.
struct ChildExit {
  std::string name;
  pid_t pid = 0;
  bool signaled = false;
  int code = 0;  ///< exit status, or the signal number when signaled
  std::string describe() const;  ///< "exited with status 3" / "killed by signal 9 (Killed)"
};

/// "; it ends:" and the last `lines` lines of a child's log (from its last `bytes`), one per line indented by
/// two spaces; empty when the log is missing or empty. A failure message ends with it, so that what a
/// crashed child wrote last (its crash report, an error) reaches the user without opening the log.
std::string log_ending(const std::filesystem::path& log_file, int lines = 12, std::streamoff bytes = 4096);

/// Moves every thread of process pid onto these CPUs (threads it starts later inherit it). False when pid is
/// gone or the kernel refused.
bool pin_threads(pid_t pid, const std::vector<int>& cpus);

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// Starts a child; throws std::runtime_error naming the executable when it cannot be started.
  pid_t spawn(const ChildSpec& spec);
  /// Reaps children that ended since the last call (non-blocking).
  std::vector<ChildExit> reap();
  /// Waits up to grace for every child to end, then SIGTERMs, then SIGKILLs the rest. Returns all exits.
  /// With dump_stacks_of_hung, a child still running after grace first gets its threads' stacks written to
  /// its log (dump_stacks), so that a hang nobody expected leaves its evidence.
  std::vector<ChildExit> shutdown(std::chrono::milliseconds grace, bool dump_stacks_of_hung = false);
  /// Sends a signal to every running child's process group.
  void signal_all(int sig);
  std::size_t running() const;
  std::optional<pid_t> pid_of(const std::string& name) const;
  /// CPU time (user + system, all threads) the running child `name` has used so far (/proc/PID/stat);
  /// nullopt for an unknown name or an unreadable entry.
  std::optional<std::chrono::nanoseconds> cpu_time_of(const std::string& name) const;

 private:
  struct Child {
    ChildSpec spec;
    pid_t pid = 0;
    bool done = false;
  };
  std::vector<Child> children_;
};

}  // namespace terrlab::runner
