#include "scenarios/runner/replay_command.h"

#include <iostream>
#include <map>
#include <set>

#include <spdlog/spdlog.h>

#include "common/dds/coordinator.h"
#include "common/mcap/reader.h"
#include "common/dds/domain_lock.h"
#include "scenarios/runner/recorder.h"
#include "scenarios/runner/run_command.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {
const std::set<std::string> kControlTopics = {"ClockStep", "ClockAck", "ParticipantStatus", "ScenarioConfig"};

struct Recorded {
  int64_t stamp;
  const dds::TopicInfo* topic;
  std::shared_ptr<void> sample;
};
}  // namespace

int replay_recording(const ReplayOptions& options) {
  std::vector<Recorded> samples;
  int64_t step_ns = 0;
  uint64_t last_step = 0;
  try {
    mcap::Reader reader(options.file);
    if (reader.recovered()) spdlog::warn("{} has no summary (the run was cut short); replaying what it holds", options.file.string());
    std::map<uint16_t, const dds::TopicInfo*> topic_of;
    for (const auto& [id, ch] : reader.channels()) {
      try {
        const auto& info = dds::topic_info(ch.topic);
        if (ch.message_encoding != "cdr") throw std::runtime_error("channel " + ch.topic + " is not CDR");
        topic_of[id] = &info;
      } catch (const std::out_of_range&) {
        spdlog::warn("{}: channel '{}' is not a TerrLab topic; skipped", options.file.string(), ch.topic);
      }
    }
    const std::set<std::string> wanted(options.topics.begin(), options.topics.end());
    for (const auto& t : wanted) {
      if (kControlTopics.count(t)) throw std::runtime_error("topic " + t + " is lockstep control, not data; it cannot be replayed");
      dds::topic_info(t);  // names an unknown topic
    }
    reader.for_each_message([&](const mcap::Message& m) {
      auto it = topic_of.find(m.channel_id);
      if (it == topic_of.end()) return;
      const auto& info = *it->second;
      if (info.name == "ClockStep") {
        auto s = dds::deserialize(info, m.data.data(), m.data.size());
        const auto& step = *static_cast<const msg::ClockStep*>(s.get());
        if (step.command() == msg::ClockCommand::STEP) {
          step_ns = step.step_ns();
          last_step = std::max<uint64_t>(last_step, step.step());
        }
        return;
      }
      if (kControlTopics.count(info.name)) return;
      if (!wanted.empty() && !wanted.count(info.name)) return;
      samples.push_back(Recorded{static_cast<int64_t>(m.log_time_ns), &info, dds::deserialize(info, m.data.data(), m.data.size())});
    });
  } catch (const std::exception& e) {
    std::cerr << "terrlab replay: " << options.file.string() << ": " << e.what() << "\n";
    return kBadInput;
  }
  if (step_ns <= 0) {
    std::cerr << "terrlab replay: " << options.file.string() << " holds no ClockStep, so its step length is unknown\n";
    return kBadInput;
  }
  std::set<const dds::TopicInfo*> topics;
  for (const auto& s : samples) topics.insert(s.topic);

  install_interrupt_handlers();
  auto domain = options.domain ? dds::DomainLock::fixed(*options.domain) : dds::DomainLock::claim();
  spdlog::info("replaying {} ({} samples, {} steps of {} s) on DDS domain {}", options.file.string(), samples.size(),
               last_step, static_cast<double>(step_ns) * 1e-9, domain.id());
  try {
    dds::Participant participant({domain.id(), "replay", options.transport, dds::default_qos_file()});
    std::map<const dds::TopicInfo*, std::unique_ptr<dds::UntypedWriter>> writers;
    std::vector<const dds::UntypedWriter*> local_writers;
    for (const auto* t : topics) {
      writers[t] = std::make_unique<dds::UntypedWriter>(participant, *t);
      local_writers.push_back(writers[t].get());
    }
    std::unique_ptr<Recorder> recorder;
    std::vector<const dds::UntypedReader*> local_readers;
    if (options.out_dir) {
      fs::create_directories(*options.out_dir);
      recorder = std::make_unique<Recorder>(participant, *options.out_dir / "record.mcap");
      local_readers = recorder->readers();
    }
    std::size_t next = 0;
    dds::Coordinator* coordinator_ptr = nullptr;
    dds::CoordinatorHooks hooks;
    hooks.poll = [&] {
      if (interrupted()) throw dds::RunAborted("interrupted");
    };
    hooks.step_sent = [&](const msg::ClockStep& s) {
      if (recorder) recorder->on_step_sent(s);
      // Publish what the recording holds for (t_{k-1}, t_k], as the original participants did at step k.
      while (next < samples.size() && samples[next].stamp <= s.t_ns()) {
        writers.at(samples[next].topic)->write_raw(samples[next].sample.get());
        ++next;
      }
    };
    hooks.step_done = [&](const msg::ClockStep& s, const std::vector<msg::ClockAck>& acks) {
      if (recorder) recorder->on_step_done(s, acks, coordinator_ptr->written_counts());
    };
    hooks.status = [&](const msg::ParticipantStatus& s) {
      if (recorder) recorder->on_status(s);
    };
    dds::CoordinatorOptions copt;
    copt.step_length = std::chrono::nanoseconds(step_ns);
    copt.steps = last_step;
    copt.expected = options.expect;
    copt.ready_timeout = std::chrono::milliseconds(static_cast<int64_t>(options.ready_timeout_s * 1000));
    copt.step_timeout = std::chrono::milliseconds(static_cast<int64_t>(options.step_timeout_s * 1000));
    dds::Coordinator coordinator(participant, copt, hooks, local_readers, local_writers);
    coordinator_ptr = &coordinator;
    try {
      coordinator.wait_ready();
      coordinator.run();
      coordinator.stop();
    } catch (const dds::RunAborted& e) {
      coordinator.stop(e.participant());
      if (recorder) recorder->close();
      std::cerr << "terrlab replay: " << e.what() << "\n";
      return interrupted() ? kInterrupted : kRunFailed;
    }
    if (recorder) recorder->close();
  } catch (const std::exception& e) {
    std::cerr << "terrlab replay: " << e.what() << "\n";
    return kRunFailed;
  }
  spdlog::info("replay finished: {} samples republished", samples.size());
  return kOk;
}

}  // namespace terrlab::runner
