#include "scenarios/runner/run_command.h"

#include <unistd.h>

#include <cstdlib>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <spdlog/spdlog.h>

#include "common/config/config.h"
#include "common/core/exit_deadline.h"
#include "common/dds/coordinator.h"
#include "common/dds/discovery.h"
#include "common/dds/domain_lock.h"
#include "scenarios/runner/process_group.h"
#include "scenarios/runner/progress.h"
#include "scenarios/runner/recorder.h"
#include "scenarios/runner/recording_source.h"
#include "scenarios/runner/report_command.h"
#include "scenarios/runner/report_data.h"
#include "scenarios/runner/run_outputs.h"
#include "scenarios/runner/run_profile.h"
#include "scenarios/runner/scenario.h"
#include "terrlab_msgs/scenario_config.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

/// The participant's --config file: its own config section plus the run-wide keys it may need.
std::string participant_config(const Scenario& sc, const ParticipantSpec& p) {
  YAML::Node node = YAML::Clone(p.config);
  YAML::Node scenario;
  scenario["name"] = sc.name;
  scenario["seed"] = sc.seed;
  scenario["duration_s"] = sc.duration_s;
  scenario["step_s"] = sc.step_s;
  node["scenario"] = scenario;
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

/// What `terrlab node` needs to start the participant on another host (published in ScenarioConfig).
msg::ParticipantConfig published_config(const ParticipantSpec& p, const std::string& config_yaml) {
  msg::ParticipantConfig c;
  c.name(p.name);
  c.role(p.role);
  c.executable(p.executable);
  c.args(p.args);
  c.config_yaml(config_yaml);
  return c;
}

nlohmann::ordered_json phases_json(const std::map<std::string, const dds::PhaseTimer*>& timers) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, t] : timers) j[name] = {{"s", t->seconds()}, {"count", t->count()}};
  return j;
}
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

bool interrupted() { return g_interrupted.load(); }

fs::path resolve_executable(const std::string& name, const fs::path& scenario_dir) {
  if (name.find('/') != std::string::npos) {
    const fs::path p(name);
    return p.is_absolute() ? p : fs::absolute(scenario_dir / p);
  }
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(exe.parent_path() / name)) return exe.parent_path() / name;
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      if (!dir.empty() && access((fs::path(dir) / name).c_str(), X_OK) == 0) return fs::path(dir) / name;
    }
  }
  return exe.parent_path() / name;  // spawn() reports it missing
}

namespace {
/// profile.json and profile.md from what the run collected (run_profile.h).
void write_profile(const fs::path& out_dir, const std::string& scenario, double step_s, const RunProfiler& profiler,
                   nlohmann::ordered_json profile, const double load[3]) {
  const uint64_t steps = profiler.steps();
  nlohmann::ordered_json run;
  run["scenario"] = scenario;
  run["steps"] = steps;
  run["stepping_wall_s"] = profiler.wall_s();
  run["steps_per_s"] = profiler.wall_s() > 0 ? static_cast<double>(steps) / profiler.wall_s() : 0.0;
  run["rtf_stepping"] = profiler.wall_s() > 0 ? static_cast<double>(steps) * step_s / profiler.wall_s() : 0.0;
  run["load_average"] = {load[0], load[1], load[2]};
  nlohmann::ordered_json out;
  out["run"] = run;
  out["processes"] = profiler.processes_json();
  for (auto& [topic, t] : profile["topics"].items()) {
    if (!t.contains("samples")) {
      t["samples"] = 0;
      t["bytes"] = 0;
    }
    t["deliveries_per_step"] = steps ? t["samples"].get<double>() * t["readers"].get<double>() / static_cast<double>(steps) : 0.0;
  }
  out["topics"] = profile["topics"];
  out["phases"] = profile["phases"];
  // The participants' own timers, written at STOP.
  for (const auto& entry : fs::directory_iterator(out_dir / "profile")) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const auto j = nlohmann::ordered_json::parse(in, nullptr, false);
    if (j.is_discarded()) continue;
    out["phases"][entry.path().stem().string()] = j.at("phases");
    out["phases"][entry.path().stem().string()]["main_thread_cpu_s"] = j.at("main_thread_cpu_s");
  }
  write_text(out_dir / "profile.json", out.dump(2) + "\n");
  write_text(out_dir / "profile.md", profile_markdown(out));
  spdlog::info("profile: {} and {}", (out_dir / "profile.json").string(), (out_dir / "profile.md").string());
}
}  // namespace

int run_scenario(const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  Scenario sc;
  std::vector<std::string> sets = options.sets;
  if (options.seed) sets.insert(sets.begin(), "seed=" + std::to_string(*options.seed));
  try {
    sc = load_scenario(options.scenario, sets);
  } catch (const config::Error& e) {
    std::cerr << "terrlab: " << e.what() << "\n";
    return kBadInput;
  }
  const fs::path out_dir = options.out_dir ? *options.out_dir : fs::path(sc.output_dir);
  const fs::path scenario_dir = fs::absolute(options.scenario).parent_path();
  std::unique_ptr<RecordingSource> replay;
  if (sc.replay) {
    // Loaded and checked before anything starts: its step must be the run's, and it must last the run.
    try {
      replay = std::make_unique<RecordingSource>(sc.replay->recording, sc.replay->topics);
    } catch (const std::exception& e) {
      std::cerr << "terrlab: " << sc.replay->where << ": " << e.what() << "\n";
      return kBadInput;
    }
    if (replay->step_ns() != sc.step().count()) {
      std::cerr << "terrlab: " << sc.replay->where << ": the recording's step is " << replay->step_ns() * 1e-9
                << " s, the scenario's step_s " << sc.step_s << " s\n";
      return kBadInput;
    }
    if (replay->last_step() < sc.steps()) {
      std::cerr << "terrlab: " << sc.replay->where << ": the recording lasts " << static_cast<double>(replay->last_step()) * sc.step_s
                << " s, the scenario's duration_s " << sc.duration_s << " s\n";
      return kBadInput;
    }
    if (fs::exists(out_dir) && fs::equivalent(sc.replay->recording.parent_path(), out_dir)) {
      std::cerr << "terrlab: " << sc.replay->where << ": the run would overwrite the recording it replays (output "
                << out_dir.string() << ")\n";
      return kBadInput;
    }
  }
  try {
    fs::create_directories(out_dir / "logs");
    fs::create_directories(out_dir / "config");
  } catch (const std::exception& e) {
    std::cerr << "terrlab: cannot create output folder " << out_dir << ": " << e.what() << "\n";
    return kBadInput;
  }
  {
    YAML::Emitter out;
    out << sc.resolved;
    write_text(out_dir / "scenario.yaml", std::string(out.c_str()) + "\n");
  }
  install_interrupt_handlers();
  auto domain = options.domain ? dds::DomainLock::fixed(*options.domain) : dds::DomainLock::claim();
  spdlog::info("run '{}' seed {} on DDS domain {} ({}), output {}", sc.name, sc.seed, domain.id(),
               dds::to_string(options.transport), out_dir.string());
  if (sc.security.enabled) spdlog::info("DDS Security on (PKI-DH, access control, AES-GCM), files in {}", sc.security.dir.string());

  const auto wall_start = Clock::now();
  ProcessGroup children;
  std::vector<std::string> expected;
  int exit_code = kOk;
  std::string failure;
  uint64_t steps_done = 0;
  uint64_t rejected = 0;
  std::map<std::string, std::string> where;  // participants started by hand on other hosts
  std::vector<msg::ParticipantConfig> published;
  std::optional<uint64_t> realtime_late;
  double realtime_worst_ms = 0;
  // --profile: the participants write their phase timers into out_dir/profile (lockstep_profile.h).
  const fs::path profile_dir = fs::absolute(out_dir / "profile");
  if (options.profile) {
    fs::create_directories(profile_dir);
    setenv("TERRLAB_PROFILE_DIR", profile_dir.c_str(), 1);
  } else {
    unsetenv("TERRLAB_PROFILE_DIR");
  }
  std::optional<RunProfiler> profiler;
  nlohmann::ordered_json profile;
  double load_at_start[3] = {0, 0, 0};
  if (getloadavg(load_at_start, 3) != 3) load_at_start[0] = load_at_start[1] = load_at_start[2] = 0;
  try {
    std::unique_ptr<dds::DiscoveryServer> discovery_server;
    if (sc.network.discovery.mode == dds::DiscoveryMode::Server && sc.network.start_server) {
      discovery_server = std::make_unique<dds::DiscoveryServer>(domain.id(), sc.network.discovery.server_address,
                                                                sc.network.discovery.server_port);
    }
    for (const auto& p : sc.participants) {
      const fs::path config_file = fs::absolute(out_dir / "config" / (p.name + ".yaml"));
      write_text(config_file, participant_config(sc, p));
      published.push_back(published_config(p, participant_config(sc, p)));
      if (p.by_hand) {
        const auto command = node_command_line(p, domain.id(), sc.network.discovery);
        spdlog::info("expecting '{}' on host {}: start it there with `{}`", p.name, p.host, command);
        where[p.name] = "host " + p.host + ": start it there with `" + command + "`";
        expected.push_back(p.name);
        continue;
      }
      ChildSpec spec{p.name, resolve_executable(p.executable, scenario_dir),
                     {"--name", p.name, "--domain", std::to_string(domain.id()), "--transport",
                      dds::to_string(options.transport), "--config", config_file.string(), "--qos",
                      dds::default_qos_file().string()},
                     out_dir / "logs" / (p.name + ".log"), {}};
      if (sc.security.enabled) spec.args.insert(spec.args.end(), {"--security-dir", sc.security.dir.string()});
      for (const auto& a : sc.network.discovery.args()) spec.args.push_back(a);
      for (const auto& a : p.args) spec.args.push_back(a);
      if (!p.launch_prefix.empty()) {
        std::vector<std::string> args(p.launch_prefix.begin() + 1, p.launch_prefix.end());
        args.push_back(spec.executable.string());
        args.insert(args.end(), spec.args.begin(), spec.args.end());
        spec.args = std::move(args);
        spec.executable = resolve_executable(p.launch_prefix.front(), scenario_dir);
      }
      children.spawn(spec);
      expected.push_back(p.name);
    }
    std::map<std::string, std::string> external_hints;
    for (const auto& e : sc.external) {
      expected.push_back(e.name);
      external_hints[e.name] = external_hint(e, domain.id());
      spdlog::info("waiting for {}", external_hints[e.name]);
    }

    dds::Participant participant({domain.id(), "terrlab", options.transport, dds::default_qos_file(),
                                  sc.security.enabled ? sc.security.dir : std::filesystem::path(), sc.network.discovery});
    Recorder recorder(participant, out_dir / "record.mcap");
    if (replay) replay->open(participant);
    // The replay's writers belong to `participant` and must go before it, however this block is left.
    struct CloseReplay {
      RecordingSource* source;
      ~CloseReplay() {
        if (source) source->close();
      }
    } close_replay{replay.get()};
    dds::Writer<msg::ScenarioConfig> config_writer(participant);
    {
      msg::ScenarioConfig cfg;
      cfg.header().stamp_ns(0);
      cfg.name(sc.name);
      cfg.seed(sc.seed);
      cfg.yaml(config_text(sc));
      cfg.participants(published);
      config_writer.write(cfg);
      recorder.record(dds::topic_info("ScenarioConfig"), &cfg);
    }
    Progress progress(sc.duration_s);
    dds::Coordinator* coordinator_ptr = nullptr;
    dds::CoordinatorHooks hooks;
    hooks.poll = [&] {
      if (interrupted()) throw dds::RunAborted("interrupted");
      for (const auto& e : children.reap()) {
        const uint64_t at = coordinator_ptr ? coordinator_ptr->current_step() : 0;
        throw dds::RunAborted("participant '" + e.name + "' (pid " + std::to_string(e.pid) + ") " + e.describe() +
                                  " at step " + std::to_string(at) + "; see " +
                                  (out_dir / "logs" / (e.name + ".log")).string() +
                                  log_ending(out_dir / "logs" / (e.name + ".log")),
                              e.name);
      }
    };
    hooks.step_sent = [&](const msg::ClockStep& s) {
      recorder.on_step_sent(s);
      if (replay) replay->publish_until(s.t_ns());
    };
    hooks.step_done = [&](const msg::ClockStep& s, const std::vector<msg::ClockAck>& acks) {
      recorder.on_step_done(s, acks, coordinator_ptr->written_counts());
      steps_done = s.step() + 1;
      progress.update(static_cast<double>(s.t_ns()) * 1e-9);
    };
    hooks.status = [&](const msg::ParticipantStatus& s) { recorder.on_status(s); };
    dds::CoordinatorOptions copt;
    copt.step_length = sc.step();
    copt.steps = sc.steps();
    copt.expected = expected;
    copt.where = where;
    for (const auto& [name, hint] : external_hints) copt.where[name] = hint;  // real equipment: what to start
    copt.realtime = options.realtime;
    copt.ready_timeout = std::chrono::milliseconds(static_cast<int64_t>(sc.run.ready_timeout_s * 1000));
    copt.step_timeout = std::chrono::milliseconds(static_cast<int64_t>(sc.run.step_timeout_s * 1000));
    copt.finish_timeout = std::chrono::milliseconds(static_cast<int64_t>(sc.run.finish_timeout_s * 1000));
    dds::Coordinator coordinator(participant, copt, hooks, recorder.readers(),
                                 replay ? replay->writers() : std::vector<const dds::UntypedWriter*>{});
    coordinator_ptr = &coordinator;
    try {
      coordinator.wait_ready();
      if (!options.cpus.empty()) {
        bool pinned = pin_threads(getpid(), options.cpus);
        for (const auto& p : sc.participants) {
          if (auto pid = children.pid_of(p.name)) pinned = pin_threads(*pid, options.cpus) && pinned;
        }
        if (!pinned) spdlog::warn("could not move every process of the run onto CPU {}", options.cpus.front());
      }
      Clock::time_point stepping_start;
      if (options.profile) {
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
        for (const auto& [topic, n] : readers) profile["topics"][topic] = {{"readers", n}};
        profiler.emplace(pids);
        profiler->start();
        stepping_start = Clock::now();
      }
      coordinator.run();
      if (profiler) {
        profiler->stop(coordinator.current_step() + 1, std::chrono::duration<double>(Clock::now() - stepping_start).count());
        auto timers = coordinator.phase_timers();
        timers.merge(recorder.phase_timers());
        profile["phases"]["terrlab"] = phases_json(timers);
      }
      coordinator.stop();
      if (const auto* pacer = coordinator.realtime_pacer()) {
        realtime_late = pacer->late_steps();
        realtime_worst_ms = std::chrono::duration<double, std::milli>(pacer->worst_lateness()).count();
      }
    } catch (const dds::RunAborted& e) {
      failure = e.what();
      exit_code = interrupted() ? kInterrupted : kRunFailed;
      progress.finish();
      spdlog::error("{}", failure);  // reported now; the orderly shutdown follows
      coordinator.stop(e.participant());
    }
    progress.finish();
    recorder.close();
    rejected = recorder.rejected();
    if (profiler) {
      for (const auto& [topic, c] : recorder.topic_counts()) {
        auto& t = profile["topics"][topic];
        if (!t.contains("readers")) t["readers"] = 1;
        t["samples"] = c.samples;
        t["bytes"] = c.bytes;
      }
    }
  } catch (const std::exception& e) {
    failure = e.what();
    exit_code = kRunFailed;
  }
  // A participant that reported FINISHED still tears down its DDS participant; under load that took more
  // than the 3 s once given (nav_pf killed 3 s after its last line, at load 6; cause not found). It gets
  // run.finish_timeout_s, as for FINISHED itself.
  // A participant still running after that is a hang nobody expected when the run went well: its stacks go to
  // its log before it is killed.
  const auto finish_grace = std::chrono::milliseconds(static_cast<int64_t>(sc.run.finish_timeout_s * 1000));
  for (const auto& e : children.shutdown(finish_grace, exit_code == kOk)) {
    if (!e.signaled && e.code == core::kExitTeardownAbandoned) {
      spdlog::warn("participant '{}' finished its run, but its DDS teardown hung; it left without it (its threads' "
                   "stacks are in {})", e.name, (out_dir / "logs" / (e.name + ".log")).string());
      continue;
    }
    if (exit_code == kOk && (e.signaled || e.code != 0)) {
      failure = "participant '" + e.name + "' " + e.describe() + " while finishing; see " +
                (out_dir / "logs" / (e.name + ".log")).string() +
                log_ending(out_dir / "logs" / (e.name + ".log"), 150, 24000);  // a hang's stacks included
      exit_code = kRunFailed;
    }
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (profiler && exit_code == kOk) {
    try {
      write_profile(out_dir, sc.name, sc.step_s, *profiler, profile, load_at_start);
    } catch (const std::exception& e) {
      spdlog::warn("profile: {}", e.what());
    }
  }
  const double sim_s = steps_done > 0 ? static_cast<double>(steps_done - 1) * sc.step_s : 0.0;
  RunInfo info;
  info.scenario = sc.name;
  info.seed = sc.seed;
  info.ok = exit_code == kOk;
  info.failure = failure;
  info.sim_duration_s = sim_s;
  info.wall_s = wall_s;
  info.steps = steps_done;
  info.rejected_samples = rejected;
  info.realtime_late_steps = realtime_late;
  info.realtime_worst_late_ms = realtime_worst_ms;
  info.evaluation = sc.evaluation;
  try {
    write_run_outputs(out_dir, info);
    if (sc.report) write_report_data(out_dir, out_dir / "scenario.yaml", scenario_dir);
    if (sc.report && make_report(out_dir) != 0 && exit_code == kOk) exit_code = kRunFailed;
  } catch (const std::exception& e) {
    std::cerr << "terrlab: evaluating the run: " << e.what() << "\n";
    if (exit_code == kOk) exit_code = kRunFailed;
  }
  if (exit_code != kOk) {
    std::cerr << "terrlab: run '" << sc.name << "' failed: " << failure << "\n"
              << "terrlab: what was recorded is in " << (out_dir / "record.mcap").string() << "\n";
  } else {
    spdlog::info("run '{}' finished: {} steps, {:.1f} s simulated in {:.2f} s ({:.0f}x real time)", sc.name, steps_done,
                 sim_s, wall_s, wall_s > 0 ? sim_s / wall_s : 0.0);
    if (realtime_late) {
      spdlog::info("realtime: {} of {} steps finished late (worst by {:.1f} ms)", *realtime_late, steps_done,
                   realtime_worst_ms);
    }
  }
  return exit_code;
}

}  // namespace terrlab::runner
