#pragma once
/// The coordinator side of the lockstep protocol (DESIGN.md section 4): waits until every expected
/// participant is READY and discovery is complete, then publishes ClockStep{k, t_k} for k = 0..steps and
/// starts step k+1 only when every participant acknowledged step k. A participant that reports FAILED, or
/// does not acknowledge within the step timeout (hung, frozen, dead on another host), aborts the run with
/// its name (RunAborted); the launcher's poll hook adds the instant check of local child processes.
/// (DDS liveliness was tried for this and not relied on: with Fast DDS 2.9 a frozen writer's AUTOMATIC
/// liveliness did not lapse in the coordinator's reader.)
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/dds/endpoints.h"
#include "common/dds/busy_watch.h"
#include "common/dds/realtime_pacer.h"

namespace terrlab::dds {

/// The run cannot go on; what() names the participant and the reason.
class RunAborted : public std::runtime_error {
 public:
  explicit RunAborted(const std::string& what, std::string participant = {})
      : std::runtime_error(what), participant_(std::move(participant)) {}
  /// The participant at fault, when there is one.
  const std::string& participant() const { return participant_; }

 private:
  std::string participant_;
};

struct CoordinatorOptions {
  std::chrono::nanoseconds step_length{100'000'000};
  uint64_t steps = 0;                          ///< last step index (steps + 1 clock ticks including step 0)
  std::vector<std::string> expected;           ///< participant names that must join
  std::chrono::milliseconds ready_timeout{30000};
  std::chrono::milliseconds step_timeout{1500};   ///< steps >= 1; step 0 gets ready_timeout
  std::chrono::milliseconds finish_timeout{10000};
  /// A step whose late participants are all computing (busy_watch.h: their CPU time grows) waits past
  /// step_timeout, up to this long in all, before the run is aborted; 0 never waits past step_timeout.
  std::chrono::milliseconds busy_step_timeout{0};
  /// Where an expected participant should be running (e.g. "host navbox, started there with `terrlab node ...`"),
  /// added to the message naming those that never announced themselves.
  std::map<std::string, std::string> where;
  /// Pace the steps against the wall clock (realtime_pacer.h); late steps are counted.
  bool realtime = false;
};

struct CoordinatorHooks {
  /// Called about every 20 ms while waiting; may throw RunAborted (e.g. a child process died, Ctrl-C).
  std::function<void()> poll;
  /// After ClockStep k was written (the recorder stores it).
  std::function<void(const msg::ClockStep&)> step_sent;
  /// After every participant acknowledged step k (acks sorted by participant name).
  std::function<void(const msg::ClockStep&, const std::vector<msg::ClockAck>&)> step_done;
  /// Status samples as they arrive (the recorder stores RUNNING/FINISHED/FAILED ones).
  std::function<void(const msg::ParticipantStatus&)> status;
  /// CPU time a participant's process has used so far, where it is known (the runner's children); see
  /// CoordinatorOptions::busy_step_timeout.
  BusyWatch::CpuTime cpu_time;
};

class Coordinator {
 public:
  /// local_readers / local_writers: endpoints of this process (recorder, replay) that take part in the
  /// discovery check alongside the participants'.
  Coordinator(Participant& participant, CoordinatorOptions options, CoordinatorHooks hooks,
              std::vector<const UntypedReader*> local_readers = {},
              std::vector<const UntypedWriter*> local_writers = {});
  ~Coordinator();
  Coordinator(const Coordinator&) = delete;
  Coordinator& operator=(const Coordinator&) = delete;

  /// Blocks until every expected participant is READY with all endpoints matched.
  void wait_ready();
  /// Steps 0..steps. Throws RunAborted.
  void run();
  /// One step: ClockStep{k}, then every acknowledgement. run() is a loop over it.
  void run_step(uint64_t k);
  /// Publishes STOP and waits (up to finish_timeout) for FINISHED statuses of every participant but `gone`
  /// (one known dead). Never throws.
  void stop(const std::string& gone = {});

  uint64_t current_step() const { return step_; }
  /// With options.realtime: the pacer (late steps, worst lateness); nullptr otherwise.
  const RealtimePacer* realtime_pacer() const { return pacer_.get(); }
  /// Every lockstep writer's sample count after the last completed step (from the acks and local writers).
  std::vector<msg::WriterCount> written_counts() const;
  /// Wall time of the stepping: publishing ClockStep, waiting for the acks, the step_sent / step_done hooks.
  std::map<std::string, const PhaseTimer*> phase_timers() const {
    return {{"publish_clock", &publish_time_}, {"wait_acks", &wait_time_}, {"hooks", &hooks_time_}};
  }
  /// Latest status of each participant.
  const std::map<std::string, msg::ParticipantStatus>& statuses() const { return statuses_; }

 private:
  void drain_statuses();
  void check_health();
  /// Past the deadline of step k with `late` still to acknowledge: whether to wait on (every one of them busy,
  /// within busy_step_timeout of `wait_start`); says so once per step in the log.
  bool keep_waiting(uint64_t k, const std::vector<std::string>& late, BusyWatch::Clock::time_point wait_start);
  bool discovery_complete(std::string* missing) const;
  void publish_step(uint64_t k, msg::ClockCommand command);

  Participant& participant_;
  CoordinatorOptions options_;
  CoordinatorHooks hooks_;
  std::vector<const UntypedReader*> local_readers_;
  std::vector<const UntypedWriter*> local_writers_;
  std::set<std::string> expected_;
  std::unique_ptr<Writer<msg::ClockStep>> clock_;
  std::unique_ptr<Reader<msg::ClockAck>> acks_;
  std::unique_ptr<Reader<msg::ParticipantStatus>> status_reader_;
  std::map<std::string, msg::ParticipantStatus> statuses_;
  std::map<std::string, std::string> writer_of_;   ///< status publication handle -> participant name
  std::map<std::pair<std::string, std::string>, uint32_t> written_;  ///< (source, topic) -> count
  uint64_t step_ = 0;
  msg::ClockStep last_step_;
  std::unique_ptr<RealtimePacer> pacer_;
  PhaseTimer publish_time_, wait_time_, hooks_time_;
  BusyWatch busy_;
  bool said_busy_ = false;  ///< the log named this step's busy participants
};

}  // namespace terrlab::dds
