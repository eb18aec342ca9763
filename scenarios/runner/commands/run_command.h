#pragma once
/// `terrlab run`: load and validate the scenario, write the resolved scenario.yaml, start every participant,
/// coordinate the lockstep run while recording it, shut everything down, write metrics.json (in stages:
/// run_stages.h).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/participant.h"

namespace CLI {
class App;
}

namespace terrlab::runner {

struct RunOptions {
  std::filesystem::path scenario;
  std::optional<uint64_t> seed;
  std::optional<std::filesystem::path> out_dir;
  std::vector<std::string> sets;
  std::optional<int> domain;
  dds::Transport transport = dds::Transport::Shm;
  /// When set, once every participant is ready (discovery done on every core), terrlab and its participants
  /// move onto these CPUs for the stepping (`terrlab montecarlo` pins each run to a CPU of its own).
  std::vector<int> cpus;
  bool profile = false;   ///< --profile: profile.json and profile.md, a per-step cost breakdown (run_profile.h)
  bool realtime = false;  ///< --realtime: pace the lockstep against the wall clock (common/dds/realtime_pacer.h)
};

/// Exit codes of the terrlab command.
enum ExitCode : int { kOk = 0, kRunFailed = 1, kBadInput = 2, kInterrupted = 130 };

int run_scenario(const RunOptions& options);

/// Adds `run` to app; when it runs it sets exit_code (run_scenario's result). exit_code must outlive app.
void add_run_command(CLI::App& app, int& exit_code);

/// Installs SIGINT/SIGTERM handlers that set interrupted().
void install_interrupt_handlers();
bool interrupted();

/// Where a participant executable named in a scenario is found (see ParticipantSpec::executable).
std::filesystem::path resolve_executable(const std::string& name, const std::filesystem::path& scenario_dir);

}  // namespace terrlab::runner
