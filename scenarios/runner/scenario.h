#pragma once
/// The scenario file (DESIGN.md section 7), read and validated in one place. Sections of components that
/// have not landed yet are not accepted: an unknown key is an error naming it and its line.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/core/sim_time.h"
#include "scenarios/runner/evaluation.h"
#include "scenarios/runner/security_config.h"
#include "scenarios/runner/hosts.h"
#include "scenarios/runner/external_participants.h"

namespace terrlab::runner {

/// A process the launcher starts as a lockstep participant.
struct ParticipantSpec {
  std::string name;                  ///< unique in the run; [A-Za-z0-9_-]+
  std::string role = "custom";
  std::string executable;            ///< absolute, relative to the scenario file, or found beside terrlab / on PATH
  std::vector<std::string> args;     ///< extra command-line arguments
  /// Command put in front of the executable, like ROS 2 launch-prefix: [gdb, -batch, -ex, run, --args],
  /// [valgrind], [ip, netns, exec, NS] (a participant in another network namespace), [taskset, -c, 1].
  std::vector<std::string> launch_prefix;
  YAML::Node config;                 ///< written to the participant's --config file
  std::string host;                  ///< the `hosts:` entry it is placed on (empty: this machine)
  bool by_hand = false;              ///< on another machine: started there with `terrlab node`, not by the runner
};

struct RunSettings {
  double ready_timeout_s = 30.0;     ///< every participant must be READY (and matched) within this
  double step_timeout_s = 5.0;       ///< a step (after step 0, which gets ready_timeout_s) not acknowledged within this aborts the run (5 s: a loaded 2-core machine once took over 1.5 s for a step)
  double finish_timeout_s = 10.0;    ///< participants must report FINISHED within this after STOP (they take ms; the margin is for loaded machines, where a late FINISHED would be missing from the recording)
};

/// `replay:`: data topics of a recording fed into the run in place of their publishers (real navigation
/// and pings recorded on a mission, or an earlier run), see recording_source.h.
///   replay: {recording: RUN/record.mcap, topics: [VehicleTruth, NavSolution, BathyPing, SensorInfo]}
struct ReplaySettings {
  std::filesystem::path recording;   ///< absolute (relative to the scenario file's folder in the file)
  std::vector<std::string> topics;
  std::string where;                 ///< "FILE:LINE: key 'replay.recording'" for errors found loading it
};

struct Scenario {
  std::filesystem::path file;
  std::string name = "scenario";
  uint64_t seed = 1;
  double duration_s = 60.0;
  double step_s = 0.1;
  std::string output_dir;            ///< default runs/<name>-<seed>
  bool report = true;                ///< output.report: make report.html after the run
  RunSettings run;
  eval::EvaluationConfig evaluation; ///< `evaluation:` the referee's burn-in and convergence rules (evaluation.h)
  std::vector<ParticipantSpec> participants;
  std::optional<ReplaySettings> replay;
  SecuritySettings security;         ///< security: DDS Security for every participant and the coordinator
  NetworkConfig network;             ///< `network:` (hosts.h)
  std::vector<HostSpec> hosts;       ///< `hosts:` (hosts.h)
  std::vector<ExternalParticipant> external;  ///< expected in the lockstep, not started (real equipment)

  SimTime step() const { return from_seconds(step_s); }
  uint64_t steps() const;            ///< duration_s / step_s (validated to be an integer)
  YAML::Node resolved;               ///< the whole scenario, every default filled in
};

/// Loads FILE, applies the --set assignments in order, validates. Throws config::Error (one line naming
/// the key and FILE:LINE or the --set argument). check_security: with security enabled, the folder must
/// hold every participant's files (false for `terrlab certs`, which makes them).
Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& sets,
                       bool check_security = true);

/// The resolved scenario as YAML text, without the run location (output, hosts, network), as published in
/// ScenarioConfig.
std::string config_text(const Scenario& scenario);

}  // namespace terrlab::runner
