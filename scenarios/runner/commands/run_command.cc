/// `terrlab run`: the stages of run_stages.h in order, and what the other commands share with it.
#include "scenarios/runner/commands/run_command.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "scenarios/runner/commands/run_stages.h"
#include "scenarios/runner/secured_discovery.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }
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

/// Secured discovery sometimes fails in Fast DDS 2.9.1 itself before anything has run (secured_discovery.h); the
/// participants are then started again, up to this many times in all. Three were not enough: a clean-clone suite
/// lost the injector test (secured default loop with an unauthenticated participant knocking) to three stalls in
/// a row; about 1 in 10 attempts stalls on an idle machine, more under load and under attack.
constexpr int kSecuredDiscoveryAttempts = 5;

/// The stalled attempt's participant logs stay, in logs/stalled-N/.
void keep_stalled_logs(const fs::path& out_dir, int attempt) {
  const fs::path logs = out_dir / "logs", kept = logs / ("stalled-" + std::to_string(attempt));
  std::error_code ec;
  fs::create_directories(kept, ec);
  for (const auto& e : fs::directory_iterator(logs, ec)) {
    if (e.is_regular_file()) fs::rename(e.path(), kept / e.path().filename(), ec);
  }
}

}  // namespace

int run_scenario(const RunOptions& options) {
  PreparedRun run;
  try {
    run = prepare_run(options);
  } catch (const BadRunInput& e) {
    std::cerr << "terrlab: " << e.what() << "\n";
    return kBadInput;
  }
  for (int attempt = 1;; ++attempt) {
    LaunchedRun launched(claim_domain(options, run));
    ProfileCollection profile = start_profile_collection(options, run.out_dir);
    RunOutcome outcome;
    try {
      launch_participants(options, run, launched);
      coordinate_run(options, run, launched, profile, outcome);
    } catch (const std::exception& e) {
      outcome.failure = e.what();
      outcome.exit_code = kRunFailed;
    }
    launched.discovery_server.reset();  // it ends with the stepping, before the participants are stopped
    if (attempt < kSecuredDiscoveryAttempts && secured_discovery_failed({run.scenario.security.enabled, outcome.exit_code == kRunFailed, outcome.steps_done, outcome.failure}) && !interrupted()) {
      spdlog::warn("secured discovery failed before step 0 ({}); nothing was run: starting the participants again "
                   "(attempt {} of {}, docs/SECURITY.md)",
                   outcome.failure, attempt + 1, kSecuredDiscoveryAttempts);
      launched.children.shutdown(std::chrono::milliseconds(2000));
      keep_stalled_logs(run.out_dir, attempt);
      continue;
    }
    return finish_run(run, launched, profile, outcome);
  }
}

void add_run_command(CLI::App& app, int& exit_code) {
  struct Args {
    RunOptions run;
    std::string transport = "shm";
  };
  auto args = std::make_shared<Args>();
  RunOptions& run = args->run;
  auto* cmd = app.add_subcommand("run", "run a scenario (closed loop, recorded)");
  cmd->add_option("scenario", run.scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--seed", run.seed, "override the scenario seed");
  cmd->add_option("--out", run.out_dir, "output folder (default: the scenario's output.dir)");
  cmd->add_option("--set", run.sets, "override a key: --set a.b.0.c=VALUE (VALUE is YAML)")->take_all();
  cmd->add_option("--domain", run.domain, "DDS domain (default: a free one per run)")->check(CLI::Range(0, 232));
  cmd->add_option("--transport", args->transport, "shm (shared memory + UDP) or udp")->check(CLI::IsMember({"shm", "udp"}));
  cmd->add_option("--cpu", run.cpus, "step on these CPUs (terrlab and every participant, moved there once all are ready)")
      ->delimiter(',');
  cmd->add_flag("--profile", run.profile, "write profile.json and profile.md: CPU, context switches, samples and bytes per topic, time per phase, per step");
  cmd->add_flag("--realtime", run.realtime, "pace the steps against the wall clock (hardware in the loop); late steps are counted");
  cmd->callback([args, &exit_code] {
    args->run.transport = dds::parse_transport(args->transport);
    exit_code = run_scenario(args->run);
  });
}

}  // namespace terrlab::runner
