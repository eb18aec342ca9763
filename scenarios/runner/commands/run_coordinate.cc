/// Stage 3 of `terrlab run`: the coordinator steps the run; the recorder, the replay and the progress line
/// observe it through its hooks.
#include <unistd.h>

#include <algorithm>

#include <spdlog/spdlog.h>

#include "common/dds/coordinator.h"
#include "scenarios/runner/progress.h"
#include "scenarios/runner/recorder.h"
#include "scenarios/runner/commands/run_stages.h"

namespace terrlab::runner {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// Who watches the coordinator, for its hooks. `coordinator` is set once it exists.
struct Observers {
  const fs::path& out_dir;
  ProcessGroup& children;
  Recorder& recorder;
  RecordingSource* replay;
  Progress& progress;
  RunOutcome& outcome;
  const dds::Coordinator* coordinator = nullptr;
};

/// Polling: Ctrl-C and a participant that ended abort the run; each sent step is recorded and the replay
/// publishes up to it; each acknowledged step is recorded and counted and moves the progress line.
dds::CoordinatorHooks observer_hooks(Observers& o) {
  dds::CoordinatorHooks hooks;
  hooks.poll = [&o] {
    if (interrupted()) throw dds::RunAborted("interrupted");
    for (const auto& e : o.children.reap()) {
      const uint64_t at = o.coordinator ? o.coordinator->current_step() : 0;
      const fs::path log = o.out_dir / "logs" / (e.name + ".log");
      throw dds::RunAborted("participant '" + e.name + "' (pid " + std::to_string(e.pid) + ") " + e.describe() +
                                " at step " + std::to_string(at) + "; see " + log.string() + log_ending(log),
                            e.name);
    }
  };
  hooks.step_sent = [&o](const msg::ClockStep& s) {
    o.recorder.on_step_sent(s);
    if (o.replay) o.replay->publish_until(s.t_ns());
  };
  hooks.step_done = [&o](const msg::ClockStep& s, const std::vector<msg::ClockAck>& acks) {
    o.recorder.on_step_done(s, acks, o.coordinator->written_counts());
    o.outcome.steps_done = s.step() + 1;
    o.progress.update(static_cast<double>(s.t_ns()) * 1e-9);
  };
  hooks.status = [&o](const msg::ParticipantStatus& s) { o.recorder.on_status(s); };
  hooks.cpu_time = [&o](const std::string& name) { return o.children.cpu_time_of(name); };
  return hooks;
}

dds::CoordinatorOptions coordinator_options(const RunOptions& options, const Scenario& sc, const LaunchedRun& launched) {
  auto ms = [](double s) { return std::chrono::milliseconds(static_cast<int64_t>(s * 1000)); };
  dds::CoordinatorOptions copt;
  copt.step_length = sc.step();
  copt.steps = sc.steps();
  copt.expected = launched.expected;
  copt.where = launched.where;
  copt.realtime = options.realtime;
  copt.ready_timeout = ms(sc.run.ready_timeout_s);
  copt.step_timeout = ms(sc.run.step_timeout_s);
  copt.finish_timeout = ms(sc.run.finish_timeout_s);
  // A participant still computing a step is not hung (busy_watch.h): it gets up to 12 step timeouts, and at
  // least a minute, before the run gives up on it. A hung or stopped one is still named at step_timeout.
  copt.busy_step_timeout = std::max(std::chrono::milliseconds(60000), 12 * copt.step_timeout);
  return copt;
}

/// The resolved scenario and every participant's config, for `terrlab node` on other hosts; recorded too.
void publish_scenario_config(dds::Writer<msg::ScenarioConfig>& writer, Recorder& recorder, const Scenario& sc,
                             const std::vector<msg::ParticipantConfig>& published) {
  msg::ScenarioConfig cfg;
  cfg.header().stamp_ns(0);
  cfg.name(sc.name);
  cfg.seed(sc.seed);
  cfg.yaml(config_text(sc));
  cfg.participants(published);
  writer.write(cfg);
  recorder.record(dds::topic_info("ScenarioConfig"), &cfg);
}

/// --cpu: terrlab and every participant it started move onto those CPUs once all are ready.
void pin_run(const std::vector<int>& cpus, const Scenario& sc, const ProcessGroup& children) {
  bool pinned = pin_threads(getpid(), cpus);
  for (const auto& p : sc.participants) {
    if (auto pid = children.pid_of(p.name)) pinned = pin_threads(*pid, cpus) && pinned;
  }
  if (!pinned) spdlog::warn("could not move every process of the run onto CPU {}", cpus.front());
}

/// --profile, once every participant is ready: the processes to watch, the readers of each topic.
void start_profiling(ProfileCollection& c, const Scenario& sc, const ProcessGroup& children,
                     const dds::Coordinator& coordinator, const Recorder& recorder) {
  std::map<std::string, pid_t> pids{{"terrlab", getpid()}};
  for (const auto& p : sc.participants) {
    if (auto pid = children.pid_of(p.name)) pids[p.name] = *pid;
  }
  // Readers per topic, from the READY announcements (the recorder reads every topic it records).
  std::map<std::string, int> readers;
  for (const auto& [name, status] : coordinator.statuses()) {
    for (const auto& m : status.reads()) ++readers[m.topic()];
  }
  for (const auto* r : recorder.readers()) ++readers[r->topic().name];
  ++readers["ClockAck"];  // the coordinator
  for (const auto& [topic, n] : readers) c.profile["topics"][topic] = {{"readers", n}};
  c.profiler.emplace(pids);
  c.profiler->start();
  c.stepping_start = Clock::now();
}

nlohmann::ordered_json phases_json(const std::map<std::string, const dds::PhaseTimer*>& timers) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, t] : timers) j[name] = {{"s", t->seconds()}, {"count", t->count()}};
  return j;
}

/// --profile, after the last step: the processes' counters and terrlab's phase timers.
void stop_profiling(ProfileCollection& c, const dds::Coordinator& coordinator, const Recorder& recorder) {
  c.profiler->stop(coordinator.current_step() + 1, std::chrono::duration<double>(Clock::now() - c.stepping_start).count());
  auto timers = coordinator.phase_timers();
  timers.merge(recorder.phase_timers());
  c.profile["phases"]["terrlab"] = phases_json(timers);
}

/// --profile, once the recording is closed: samples and bytes per topic.
void add_topic_counts(ProfileCollection& c, const Recorder& recorder) {
  for (const auto& [topic, counts] : recorder.topic_counts()) {
    auto& t = c.profile["topics"][topic];
    if (!t.contains("readers")) t["readers"] = 1;
    t["samples"] = counts.samples;
    t["bytes"] = counts.bytes;
  }
}

}  // namespace

void coordinate_run(const RunOptions& options, PreparedRun& run, LaunchedRun& launched, ProfileCollection& profile,
                    RunOutcome& outcome) {
  const Scenario& sc = run.scenario;
  dds::Participant participant({launched.domain.id(), "terrlab", options.transport, dds::default_qos_file(),
                                sc.security.enabled ? sc.security.dir : std::filesystem::path(), sc.network.discovery,
                                /*deferred_enable=*/sc.security.enabled});
  Recorder recorder(participant, run.out_dir / "record.mcap");
  if (run.replay) run.replay->open(participant);
  // The replay's writers belong to `participant` and must go before it, however this function is left.
  struct CloseReplay {
    RecordingSource* source;
    ~CloseReplay() {
      if (source) source->close();
    }
  } close_replay{run.replay.get()};
  dds::Writer<msg::ScenarioConfig> config_writer(participant);
  Progress progress(sc.duration_s);
  Observers observers{run.out_dir, launched.children, recorder, run.replay.get(), progress, outcome};
  dds::Coordinator coordinator(participant, coordinator_options(options, sc, launched), observer_hooks(observers),
                               recorder.readers(),
                               run.replay ? run.replay->writers() : std::vector<const dds::UntypedWriter*>{});
  observers.coordinator = &coordinator;
  participant.enable();  // secured: with every endpoint of this process created (ParticipantOptions::deferred_enable)
  publish_scenario_config(config_writer, recorder, sc, launched.published);
  try {
    coordinator.wait_ready();
    if (!options.cpus.empty()) pin_run(options.cpus, sc, launched.children);
    if (profile.enabled) start_profiling(profile, sc, launched.children, coordinator, recorder);
    coordinator.run();
    if (profile.profiler) stop_profiling(profile, coordinator, recorder);
    coordinator.stop();
    if (const auto* pacer = coordinator.realtime_pacer()) {
      outcome.realtime_late_steps = pacer->late_steps();
      outcome.realtime_worst_late_ms = std::chrono::duration<double, std::milli>(pacer->worst_lateness()).count();
    }
  } catch (const dds::RunAborted& e) {
    outcome.failure = e.what();
    outcome.exit_code = interrupted() ? kInterrupted : kRunFailed;
    progress.finish();
    spdlog::error("{}", outcome.failure);  // reported now; the orderly shutdown follows
    coordinator.stop(e.participant());
  }
  progress.finish();
  recorder.close();
  outcome.rejected_samples = recorder.rejected();
  if (profile.profiler) add_topic_counts(profile, recorder);
}

}  // namespace terrlab::runner
