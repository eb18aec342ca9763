#pragma once
/// The participant side of the lockstep protocol (DESIGN.md section 4).
///
/// Call order: construct; subscribe<T>() / publish<T>() for every topic; run(on_step). run() announces READY
/// (with matched endpoint counts, so the coordinator starts only when discovery is complete), then for
/// each ClockStep{k, t_k}: every input is gathered (samples stamped <= t_{k-1}, i.e. produced at steps < k,
/// sorted by (stamp, source, seq) whatever their arrival order), on_step computes and publishes the outputs
/// for (t_{k-1}, t_k], then ClockAck{k} is written with the number of samples each output writer has
/// published so far. Step 0 (t = 0) publishes the initial state and sees no input. run() returns after STOP.
///
/// Completeness: instead of DataWriter::wait_for_acknowledgments() after every step (a round trip that waits
/// for the writer's next heartbeat: 5 ms a step measured here), ClockStep{k} carries every writer's count
/// at the end of step k-1 and an input is gathered only once its reader holds that many samples of each
/// source (header.seq runs 0..count-1 per writer, and reliable delivery keeps a writer's samples in order).
/// Same guarantee -- nothing of an earlier step is missed -- without the extra round trip.
/// An exception from on_step is reported as a FAILED status naming the participant and is rethrown.
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/dds/endpoints.h"
#include "common/dds/step_context.h"

namespace terrlab::dds {

/// An input whose samples are released step by step in a deterministic order.
class LockstepInputBase {
 public:
  virtual ~LockstepInputBase() = default;
  /// Waits (up to timeout) until the reader holds every sample announced in counts, then moves newly
  /// arrived samples into the pending buffer and releases those produced at earlier steps: seq below the
  /// announced count for lockstep writers, stamp <= until for writers outside the lockstep. Throws DdsError
  /// on timeout.
  virtual void gather(std::chrono::nanoseconds until, const std::vector<msg::WriterCount>& counts,
                      std::chrono::milliseconds timeout) = 0;
  virtual const UntypedReader& reader() const = 0;
};

template <class T>
class LockstepInput : public LockstepInputBase {
 public:
  explicit LockstepInput(Participant& p) : reader_(p) {}
  /// Samples released for the current step (produced at steps < k), ordered by (stamp, source, seq).
  const std::vector<T>& samples() const { return ready_; }
  const UntypedReader& reader() const override { return reader_; }

  void gather(std::chrono::nanoseconds until, const std::vector<msg::WriterCount>& counts,
              std::chrono::milliseconds timeout) override {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::string missing;
    for (;;) {
      for (auto& s : reader_.take()) pending_.push_back(std::move(s));
      if (reader_.has_all(counts, &missing)) break;
      if (std::chrono::steady_clock::now() > deadline) {
        throw DdsError("input " + reader_.topic().name + ": only " + missing + " within " +
                       std::to_string(timeout.count()) + " ms");
      }
      reader_.wait_for_data(std::chrono::milliseconds(5));
    }
    // Produced at steps < k: a lockstep writer's samples with seq below its announced count (whatever their
    // stamps: a fix may be stamped at its ping, before the step that computes it); samples of writers outside
    // the lockstep (real equipment) by their stamp.
    std::map<std::string, uint32_t> announced;
    for (const auto& c : counts) {
      if (c.topic() == reader_.topic().name) announced[c.source()] = c.count();
    }
    ready_.clear();
    std::vector<T> later;
    for (auto& s : pending_) {
      const auto it = announced.find(s.header().source());
      const bool ready = it != announced.end() ? s.header().seq() < it->second : s.header().stamp_ns() <= until.count();
      (ready ? ready_ : later).push_back(std::move(s));
    }
    pending_ = std::move(later);
    std::stable_sort(ready_.begin(), ready_.end(), [](const T& a, const T& b) {
      const auto& ha = a.header();
      const auto& hb = b.header();
      if (ha.stamp_ns() != hb.stamp_ns()) return ha.stamp_ns() < hb.stamp_ns();
      if (ha.source() != hb.source()) return ha.source() < hb.source();
      return ha.seq() < hb.seq();
    });
  }

 private:
  Reader<T> reader_;
  std::vector<T> pending_;
  std::vector<T> ready_;
};

struct LockstepOptions {
  std::string role;                                        ///< vehicle_sim, sensor_sim, ... or test
  std::chrono::milliseconds ack_timeout{10000};            ///< announced inputs must arrive within this
  std::chrono::milliseconds clock_timeout{600000};         ///< give up when no clock arrives for this long
  const std::atomic<bool>* stop_requested = nullptr;       ///< e.g. set by SIGTERM; run() then returns
};

class LockstepParticipant {
 public:
  LockstepParticipant(Participant& participant, LockstepOptions options);
  ~LockstepParticipant();
  LockstepParticipant(const LockstepParticipant&) = delete;
  LockstepParticipant& operator=(const LockstepParticipant&) = delete;

  template <class T>
  LockstepInput<T>& subscribe() {
    return keep<LockstepInput<T>>(inputs_);
  }

  template <class T>
  Writer<T>& publish() {
    return keep<Writer<T>>(outputs_);
  }

  /// Runs until STOP (returns true) or a stop request / lost clock (returns false).
  bool run(const std::function<void(const StepContext&)>& on_step);

  /// Samples refused by every input so far.
  uint64_t rejected_samples() const;

 private:
  void publish_status(int state, const std::string& message, std::chrono::nanoseconds stamp);
  /// With TERRLAB_PROFILE_DIR set: <dir>/<name>.json with the phase timers (lockstep_profile.h).
  void write_profile(double cpu_at_start) const;

  /// An endpoint of this participant, owned by `owner` (the inputs or outputs) for the run.
  template <class Endpoint, class Base>
  Endpoint& keep(std::vector<std::unique_ptr<Base>>& owner) {
    auto endpoint = std::make_unique<Endpoint>(participant_);
    auto& ref = *endpoint;
    owner.push_back(std::move(endpoint));
    return ref;
  }

  Participant& participant_;
  LockstepOptions options_;
  std::vector<std::unique_ptr<LockstepInputBase>> inputs_;
  std::vector<std::unique_ptr<UntypedWriter>> outputs_;
  std::unique_ptr<Reader<msg::ClockStep>> clock_;
  std::unique_ptr<Writer<msg::ClockAck>> ack_;
  std::unique_ptr<Writer<msg::ParticipantStatus>> status_;
  uint64_t last_step_ = 0;
  uint32_t status_seq_ = 0;
  PhaseTimer wait_clock_;  ///< waiting for the next ClockStep (and taking it)
  PhaseTimer gather_;      ///< waiting for announced inputs, taking and ordering them
  PhaseTimer step_;        ///< on_step: the component's work and its writes
};

}  // namespace terrlab::dds
