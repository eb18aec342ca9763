#pragma once
/// A recording as a source of data topics in lockstep: what `terrlab replay` republishes, and what a
/// scenario's `replay:` section feeds into a run in place of simulated (or real) participants. The
/// samples are published unchanged (stamp, source and seq kept) at the step whose interval holds their
/// stamp, by this process's writers, whose per-source counts the coordinator announces like any
/// participant's; consumers cannot tell them from the original publishers.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/dds/endpoints.h"
#include "common/dds/topics.h"

namespace terrlab::runner {

class RecordingSource {
 public:
  /// Reads `file`; `topics` empty = every recorded data topic. Throws std::runtime_error naming the file
  /// (unreadable, not CDR, no ClockStep) or the topic (unknown, or lockstep control).
  RecordingSource(const std::filesystem::path& file, const std::vector<std::string>& topics);

  int64_t step_ns() const { return step_ns_; }
  uint64_t last_step() const { return last_step_; }
  std::size_t samples() const { return samples_.size(); }
  /// The data topics that hold samples.
  std::set<std::string> topic_names() const;
  bool recovered() const { return recovered_; }

  /// Creates this source's writers on `participant` (before the coordinator starts).
  void open(dds::Participant& participant);
  /// Deletes the writers: before their participant goes (open() again may follow).
  void close() { writers_.clear(); }
  std::vector<const dds::UntypedWriter*> writers() const;
  /// Publishes every sample stamped at or before t_ns not yet published (call at each ClockStep).
  void publish_until(int64_t t_ns);

 private:
  struct Sample {
    int64_t stamp;
    const dds::TopicInfo* topic;
    std::shared_ptr<void> sample;
  };
  std::vector<Sample> samples_;
  std::map<const dds::TopicInfo*, std::unique_ptr<dds::UntypedWriter>> writers_;
  std::size_t next_ = 0;
  int64_t step_ns_ = 0;
  uint64_t last_step_ = 0;
  bool recovered_ = false;
};

}  // namespace terrlab::runner
