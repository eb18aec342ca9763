#pragma once
/// `terrlab run` in stages (run_scenario in run_command.cc calls them in this order):
/// 1. prepare (run_prepare.cc): load and validate the scenario and a replayed recording, resolve the paths,
///    make the output folder, write the resolved scenario.yaml;
/// 2. launch (run_launch.cc): claim the DDS domain, serve the discovery server, start the participants, say
///    which participants are started elsewhere (by hand, real equipment);
/// 3. coordinate (run_coordinate.cc): the lockstep run, the recorder, the replay and the progress line
///    observing the coordinator through its hooks;
/// 4. finish (run_finish.cc): the participants stopped within run.finish_timeout_s, the evaluation (CSV files,
///    metrics.json), profile.json, report.html, the closing message.
/// Each stage hands the next what it made in a struct below.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/dds/discovery.h"
#include "common/dds/domain_lock.h"
#include "scenarios/runner/process_group.h"
#include "scenarios/runner/recording_source.h"
#include "scenarios/runner/commands/run_command.h"
#include "scenarios/runner/run_profile.h"
#include "scenarios/runner/scenario.h"
#include "terrlab_msgs/scenario_config.h"

namespace terrlab::runner {

/// Bad input found while preparing (exit 2): what() is the message after "terrlab: ".
class BadRunInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What prepare hands on: the validated scenario and where the run's files go.
struct PreparedRun {
  Scenario scenario;
  std::filesystem::path out_dir;       ///< --out, else the scenario's output.dir
  std::filesystem::path scenario_dir;  ///< the scenario file's folder (relative executables)
  std::unique_ptr<RecordingSource> replay;  ///< the recording `replay:` names, loaded and checked; null without
};

/// What launch hands on: the run's DDS domain and the participants, started or expected.
struct LaunchedRun {
  /// The run's wall clock starts once the domain is claimed.
  explicit LaunchedRun(dds::DomainLock lock) : domain(std::move(lock)), wall_start(std::chrono::steady_clock::now()) {}

  dds::DomainLock domain;
  std::chrono::steady_clock::time_point wall_start;
  ProcessGroup children;
  std::unique_ptr<dds::DiscoveryServer> discovery_server;  ///< network.discovery: server with server.start
  std::vector<std::string> expected;                  ///< every participant the coordinator waits for
  /// Participants not started here, by name: where and how they are started (by hand on another host, real
  /// equipment), for the coordinator's messages.
  std::map<std::string, std::string> where;
  std::vector<msg::ParticipantConfig> published;      ///< every participant's config, in ScenarioConfig
};

/// --profile: what the stages collect for profile.json (run_profile.h).
struct ProfileCollection {
  bool enabled = false;
  double load_at_start[3] = {0, 0, 0};      ///< the load average before the participants start
  std::optional<RunProfiler> profiler;      ///< set once every participant is ready
  std::chrono::steady_clock::time_point stepping_start;
  nlohmann::ordered_json profile;           ///< "topics" and "phases" so far
};

/// What coordinate hands on: how the run went.
struct RunOutcome {
  int exit_code = kOk;
  std::string failure;                      ///< why the run failed; empty when it did not
  uint64_t steps_done = 0;                  ///< steps every participant acknowledged
  uint64_t rejected_samples = 0;            ///< samples the recorder refused (Recorder::rejected)
  std::optional<uint64_t> realtime_late_steps;  ///< --realtime: steps that finished late
  double realtime_worst_late_ms = 0;
};

/// Stage 1. Throws BadRunInput for a scenario or recording that cannot be run, or an output folder that
/// cannot be made; std::runtime_error when scenario.yaml cannot be written.
PreparedRun prepare_run(const RunOptions& options);

/// Stage 2a: installs the interrupt handlers, claims the DDS domain (--domain, else a free one) and says so.
dds::DomainLock claim_domain(const RunOptions& options, const PreparedRun& run);
/// --profile: the participants' phase timers go to out_dir/profile (lockstep_profile.h); the load average now.
ProfileCollection start_profile_collection(const RunOptions& options, const std::filesystem::path& out_dir);
/// Stage 2b: serves the discovery server, writes every participant's --config file and starts those of this
/// host; the others are expected. Throws std::runtime_error (a participant that cannot be started, ...).
void launch_participants(const RunOptions& options, const PreparedRun& run, LaunchedRun& launched);

/// Stage 3: the lockstep run, recorded. A run the coordinator aborts (a participant failed, Ctrl-C) sets
/// outcome's failure and exit code; other errors throw std::runtime_error.
void coordinate_run(const RunOptions& options, PreparedRun& run, LaunchedRun& launched, ProfileCollection& profile,
                    RunOutcome& outcome);

/// Stage 4: stops the participants, writes the run's outputs and says how it went. Returns the exit code.
int finish_run(const PreparedRun& run, LaunchedRun& launched, const ProfileCollection& profile, RunOutcome& outcome);

/// Writes `text` to `file`; throws std::runtime_error("cannot write FILE").
void write_text(const std::filesystem::path& file, const std::string& text);

}  // namespace terrlab::runner
