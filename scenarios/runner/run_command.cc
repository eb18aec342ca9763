/// `terrlab run`: the stages of run_stages.h in order, and what the other commands share with it.
#include "scenarios/runner/run_command.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "scenarios/runner/run_stages.h"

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

int run_scenario(const RunOptions& options) {
  PreparedRun run;
  try {
    run = prepare_run(options);
  } catch (const BadRunInput& e) {
    std::cerr << "terrlab: " << e.what() << "\n";
    return kBadInput;
  }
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
  return finish_run(run, launched, profile, outcome);
}

}  // namespace terrlab::runner
