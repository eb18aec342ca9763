#include "scenarios/runner/recording_source.h"

#include <stdexcept>

#include <spdlog/spdlog.h>

#include "common/dds/recording_walk.h"
#include "common/mcap/reader.h"

namespace terrlab::runner {

namespace {
const std::set<std::string> kControlTopics = {"ClockStep", "ClockAck", "ParticipantStatus", "ScenarioConfig"};
}  // namespace

RecordingSource::RecordingSource(const std::filesystem::path& file, const std::vector<std::string>& topics) {
  const std::set<std::string> wanted(topics.begin(), topics.end());
  for (const auto& t : wanted) {
    if (kControlTopics.count(t)) throw std::runtime_error("topic " + t + " is lockstep control, not data; it cannot be replayed");
    try {
      dds::topic_info(t);
    } catch (const std::out_of_range&) {
      throw std::runtime_error("'" + t + "' is not a TerrLab topic");
    }
  }
  try {
    mcap::Reader reader(file);
    recovered_ = reader.recovered();
    if (recovered_) spdlog::warn("{} has no summary (the run was cut short); replaying what it holds", file.string());
    const auto skipped = [&](const mcap::Channel& ch) {
      spdlog::warn("{}: channel '{}' is not a TerrLab topic; skipped", file.string(), ch.topic);
    };
    dds::for_each_recorded_sample(
        reader,
        [&](const dds::TopicInfo& info, const mcap::Message& m) {
          if (info.name == "ClockStep") {
            auto s = dds::deserialize(info, m.data.data(), m.data.size());
            const auto& step = *static_cast<const msg::ClockStep*>(s.get());
            if (step.command() == msg::ClockCommand::STEP) {
              step_ns_ = step.step_ns();
              last_step_ = std::max<uint64_t>(last_step_, step.step());
            }
            return;
          }
          if (kControlTopics.count(info.name)) return;
          if (!wanted.empty() && !wanted.count(info.name)) return;
          samples_.push_back(
              Sample{static_cast<int64_t>(m.log_time_ns), &info, dds::deserialize(info, m.data.data(), m.data.size())});
        },
        skipped);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  if (step_ns_ <= 0) throw std::runtime_error(file.string() + " holds no ClockStep, so its step length is unknown");
}

std::set<std::string> RecordingSource::topic_names() const {
  std::set<std::string> out;
  for (const auto& s : samples_) out.insert(s.topic->name);
  return out;
}

void RecordingSource::open(dds::Participant& participant) {
  for (const auto& s : samples_) {
    if (!writers_.count(s.topic)) writers_[s.topic] = std::make_unique<dds::UntypedWriter>(participant, *s.topic);
  }
}

std::vector<const dds::UntypedWriter*> RecordingSource::writers() const {
  std::vector<const dds::UntypedWriter*> out;
  for (const auto& [t, w] : writers_) out.push_back(w.get());
  return out;
}

void RecordingSource::publish_until(int64_t t_ns) {
  // What the recording holds for (t_{k-1}, t_k], as the original participants published it at step k.
  while (next_ < samples_.size() && samples_[next_].stamp <= t_ns) {
    writers_.at(samples_[next_].topic)->write_raw(samples_[next_].sample.get());
    ++next_;
  }
}

}  // namespace terrlab::runner
