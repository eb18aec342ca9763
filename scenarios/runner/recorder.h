#pragma once
/// Records every sample of every topic into record.mcap: CDR payloads, the IDL text as omgidl schema,
/// one channel per topic, log time = publish time = sample stamp (simulation time).
///
/// Samples arrive in any order; at the end of each step k (when every participant acknowledged and the recorder's
/// readers hold every announced sample) the recorder writes what was produced up to step k -- seq below the
/// announced count per lockstep writer, stamp <= t_k for others -- sorted by (stamp, channel, source, seq).
/// Two runs of the same scenario and seed thus give the same file bytes. (Log times are then non-decreasing
/// within a step's batch; a sample stamped before the step that wrote it, such as a fix stamped at its ping,
/// comes after later-stamped samples of earlier steps. MCAP readers order by log time.)
/// Chunks are flushed as they fill: when the run dies, what was recorded stays readable.
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "common/dds/endpoints.h"
#include "common/mcap/writer.h"
#include "terrlab_msgs/participant_status.h"

namespace terrlab::runner {

class Recorder {
 public:
  /// Subscribes to every topic the coordinator does not handle itself (data and durable topics).
  Recorder(dds::Participant& participant, const std::filesystem::path& file);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Readers the coordinator must see matched before the clock starts.
  std::vector<const dds::UntypedReader*> readers() const;
  /// Records a sample this process produced or consumed itself (ClockStep, ClockAck, status, config).
  void record(const dds::TopicInfo& topic, const void* sample);
  /// Waits until the readers hold every sample announced in counts (throws std::runtime_error naming what is
  /// missing after timeout), then writes every buffered sample stamped <= t, in the deterministic order.
  void flush_until(std::chrono::nanoseconds t, const std::vector<msg::WriterCount>& counts = {},
                   std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));
  /// The coordinator's own traffic, recorded the same way by every command that coordinates:
  /// ClockStep k as it is sent; at the end of step k the acknowledgements, then everything produced up to k;
  /// participant statuses of the run (RUNNING, FINISHED, FAILED) but not the discovery-time STARTING/READY
  /// announcements, whose number depends on timing.
  void on_step_sent(const msg::ClockStep& step);
  void on_step_done(const msg::ClockStep& step, const std::vector<msg::ClockAck>& acks,
                    const std::vector<msg::WriterCount>& counts);
  void on_status(const msg::ParticipantStatus& status);
  /// Writes everything still buffered and closes the file (summary and footer).
  void close();

  uint64_t rejected() const;
  /// Wall time in the recorder: taking samples from DDS (deserialising), serialising them again for the file,
  /// waiting for announced samples, ordering and writing MCAP.
  std::map<std::string, const dds::PhaseTimer*> phase_timers() const {
    return {{"recorder_take", &take_time_}, {"recorder_serialize", &serialize_time_}, {"recorder_wait", &wait_time_},
            {"recorder_write", &write_time_}};
  }
  /// Samples and CDR bytes recorded per topic.
  struct TopicCount {
    uint64_t samples = 0, bytes = 0;
  };
  const std::map<std::string, TopicCount>& topic_counts() const { return topic_counts_; }

 private:
  struct Pending {
    int64_t stamp;
    uint16_t channel;
    std::string source;
    uint32_t seq;
    std::vector<std::byte> payload;
  };
  void buffer(const dds::TopicInfo& topic, const void* sample);

  std::unique_ptr<mcap::Writer> writer_;
  std::map<std::string, uint16_t> channel_of_;
  std::vector<std::unique_ptr<dds::UntypedReader>> readers_;
  std::vector<Pending> pending_;
  std::map<uint16_t, std::string> topic_of_channel_;
  std::map<uint16_t, uint32_t> channel_sequence_;
  bool closed_ = false;
  dds::PhaseTimer take_time_, serialize_time_, wait_time_, write_time_;
  std::map<std::string, TopicCount> topic_counts_;
};

}  // namespace terrlab::runner
