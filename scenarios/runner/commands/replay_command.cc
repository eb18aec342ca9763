#include "scenarios/runner/commands/replay_command.h"

#include <iostream>
#include <map>
#include <set>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/dds/coordinator.h"
#include "common/mcap/reader.h"
#include "common/dds/domain_lock.h"
#include "scenarios/runner/recorder.h"
#include "scenarios/runner/recording_source.h"
#include "scenarios/runner/commands/run_command.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

int replay_recording(const ReplayOptions& options) {
  std::unique_ptr<RecordingSource> source;
  try {
    source = std::make_unique<RecordingSource>(options.file, options.topics);
  } catch (const std::exception& e) {
    std::cerr << "terrlab replay: " << e.what() << "\n";
    return kBadInput;
  }
  install_interrupt_handlers();
  auto domain = options.domain ? dds::DomainLock::fixed(*options.domain) : dds::DomainLock::claim();
  spdlog::info("replaying {} ({} samples, {} steps of {} s) on DDS domain {}", options.file.string(), source->samples(),
               source->last_step(), static_cast<double>(source->step_ns()) * 1e-9, domain.id());
  try {
    dds::Participant participant({domain.id(), "replay", options.transport, dds::default_qos_file()});
    source->open(participant);
    // The source's writers belong to this participant: delete them before it (at scope exit, in reverse
    // order), else ~UntypedWriter runs on a deleted participant (a SIGSEGV after every replay).
    struct CloseSource {
      RecordingSource& source;
      ~CloseSource() { source.close(); }
    } close_source{*source};
    const auto local_writers = source->writers();
    std::unique_ptr<Recorder> recorder;
    std::vector<const dds::UntypedReader*> local_readers;
    if (options.out_dir) {
      fs::create_directories(*options.out_dir);
      recorder = std::make_unique<Recorder>(participant, *options.out_dir / "record.mcap");
      local_readers = recorder->readers();
    }
    dds::Coordinator* coordinator_ptr = nullptr;
    dds::CoordinatorHooks hooks;
    hooks.poll = [&] {
      if (interrupted()) throw dds::RunAborted("interrupted");
    };
    hooks.step_sent = [&](const msg::ClockStep& s) {
      if (recorder) recorder->on_step_sent(s);
      source->publish_until(s.t_ns());
    };
    hooks.step_done = [&](const msg::ClockStep& s, const std::vector<msg::ClockAck>& acks) {
      if (recorder) recorder->on_step_done(s, acks, coordinator_ptr->written_counts());
    };
    hooks.status = [&](const msg::ParticipantStatus& s) {
      if (recorder) recorder->on_status(s);
    };
    dds::CoordinatorOptions copt;
    copt.step_length = std::chrono::nanoseconds(source->step_ns());
    copt.steps = source->last_step();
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
  spdlog::info("replay finished: {} samples republished", source->samples());
  return kOk;
}

void add_replay_command(CLI::App& app, int& exit_code) {
  struct Args {
    ReplayOptions replay;
    std::string transport = "shm";
  };
  auto args = std::make_shared<Args>();
  ReplayOptions& replay = args->replay;
  auto* cmd = app.add_subcommand("replay", "republish a recording in lockstep");
  cmd->add_option("file", replay.file, "record.mcap")->required()->check(CLI::ExistingFile);
  cmd->add_option("--topics", replay.topics, "data topics to republish (default: all)")->delimiter(',');
  cmd->add_option("--expect", replay.expect, "participants that must join the lockstep")->delimiter(',');
  cmd->add_option("--out", replay.out_dir, "record the replayed run into this folder");
  cmd->add_option("--domain", replay.domain, "DDS domain")->check(CLI::Range(0, 232));
  cmd->add_option("--transport", args->transport, "shm or udp")->check(CLI::IsMember({"shm", "udp"}));
  cmd->add_option("--ready-timeout-s", replay.ready_timeout_s, "wait this long for --expect participants");
  cmd->add_option("--step-timeout-s", replay.step_timeout_s, "per-step acknowledgement timeout");
  cmd->callback([args, &exit_code] {
    args->replay.transport = dds::parse_transport(args->transport);
    exit_code = replay_recording(args->replay);
  });
}

}  // namespace terrlab::runner
