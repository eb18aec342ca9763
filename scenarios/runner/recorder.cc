#include "scenarios/runner/recorder.h"

#include <algorithm>
#include <set>

#include <spdlog/spdlog.h>

namespace terrlab::runner {

namespace {
/// Topics the coordinator itself reads or writes; the recorder gets their samples through record().
const std::set<std::string> kCoordinatorTopics = {"ClockStep", "ClockAck", "ParticipantStatus", "ScenarioConfig"};
}  // namespace

Recorder::Recorder(dds::Participant& participant, const std::filesystem::path& file) {
  writer_ = std::make_unique<mcap::Writer>(file, mcap::WriterOptions{"", "terrlab", 1 << 20});
  // Channels in the contract's fixed order, so channel ids are the same in every recording.
  for (const auto& topic : dds::all_topics()) {
    const uint16_t schema = writer_->add_schema(topic.type_name, "omgidl", dds::schema_text(topic));
    const uint16_t channel = writer_->add_channel(schema, topic.name, "cdr",
                                                  {{"qos", topic.qos == dds::QosClass::Stream ? "stream" : "durable"}});
    channel_of_[topic.name] = channel;
    topic_of_channel_[channel] = topic.name;
    if (!kCoordinatorTopics.count(topic.name)) readers_.push_back(std::make_unique<dds::UntypedReader>(participant, topic));
  }
}

Recorder::~Recorder() {
  try {
    close();
  } catch (const std::exception& e) {
    spdlog::error("recorder: closing: {}", e.what());
  }
}

std::vector<const dds::UntypedReader*> Recorder::readers() const {
  std::vector<const dds::UntypedReader*> out;
  for (const auto& r : readers_) out.push_back(r.get());
  return out;
}

uint64_t Recorder::rejected() const {
  uint64_t n = 0;
  for (const auto& r : readers_) n += r->rejected();
  return n;
}

void Recorder::buffer(const dds::TopicInfo& topic, const void* sample) {
  const auto& h = topic.header(sample);
  dds::PhaseTimer::Scope timed(serialize_time_);
  pending_.push_back(Pending{h.stamp_ns(), channel_of_.at(topic.name), h.source(), h.seq(), dds::serialize(topic, sample)});
  auto& count = topic_counts_[topic.name];
  ++count.samples;
  count.bytes += pending_.back().payload.size();
}

void Recorder::record(const dds::TopicInfo& topic, const void* sample) {
  if (closed_) return;
  buffer(topic, sample);
}

void Recorder::flush_until(std::chrono::nanoseconds t, const std::vector<msg::WriterCount>& counts,
                           std::chrono::milliseconds timeout) {
  if (closed_) return;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (auto& reader : readers_) {
    std::string missing;
    for (;;) {
      std::vector<std::shared_ptr<void>> taken;
      {
        dds::PhaseTimer::Scope timed(take_time_);
        taken = reader->take_all();
      }
      for (const auto& sample : taken) buffer(reader->topic(), sample.get());
      if (reader->has_all(counts, &missing)) break;
      if (std::chrono::steady_clock::now() > deadline) throw std::runtime_error("recorder: only " + missing);
      dds::PhaseTimer::Scope timed(wait_time_);
      reader->wait_for_data(std::chrono::milliseconds(5));
    }
  }
  // Everything produced up to this step: lockstep writers' samples below their announced counts (a sample may
  // be stamped before the step that wrote it), other writers' samples by stamp.
  dds::PhaseTimer::Scope timed(write_time_);
  std::map<std::pair<std::string, std::string>, uint32_t> announced;
  for (const auto& c : counts) announced[{c.source(), c.topic()}] = c.count();
  auto split = std::stable_partition(pending_.begin(), pending_.end(), [&](const Pending& p) {
    const auto it = announced.find({p.source, topic_of_channel_.at(p.channel)});
    return it != announced.end() ? p.seq < it->second : p.stamp <= t.count();
  });
  std::sort(pending_.begin(), split, [](const Pending& a, const Pending& b) {
    if (a.stamp != b.stamp) return a.stamp < b.stamp;
    if (a.channel != b.channel) return a.channel < b.channel;
    if (a.source != b.source) return a.source < b.source;
    return a.seq < b.seq;
  });
  for (auto it = pending_.begin(); it != split; ++it) {
    const auto time = static_cast<uint64_t>(it->stamp);
    writer_->write(it->channel, channel_sequence_[it->channel]++, time, time, it->payload.data(), it->payload.size());
  }
  pending_.erase(pending_.begin(), split);
}

void Recorder::on_step_sent(const msg::ClockStep& step) { record(dds::topic_info("ClockStep"), &step); }

void Recorder::on_step_done(const msg::ClockStep& step, const std::vector<msg::ClockAck>& acks,
                            const std::vector<msg::WriterCount>& counts) {
  for (const auto& a : acks) record(dds::topic_info("ClockAck"), &a);
  flush_until(std::chrono::nanoseconds(step.t_ns()), counts);
}

void Recorder::on_status(const msg::ParticipantStatus& status) {
  if (status.state() == msg::ParticipantState::STARTING || status.state() == msg::ParticipantState::READY) return;
  record(dds::topic_info("ParticipantStatus"), &status);
}

void Recorder::close() {
  if (closed_) return;
  flush_until(std::chrono::nanoseconds::max());
  closed_ = true;
  writer_->close();
}

}  // namespace terrlab::runner
