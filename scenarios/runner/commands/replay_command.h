#pragma once
/// `terrlab replay FILE.mcap`: republishes a recording on the same topics, in lockstep, preserving stamps
/// (and each sample's source and seq). Participants named with --expect (started separately, e.g. a
/// terrain_nav under test) consume it exactly as they would the live run. --out records the replayed run.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/participant.h"

namespace CLI {
class App;
}

namespace terrlab::runner {

struct ReplayOptions {
  std::filesystem::path file;
  std::vector<std::string> topics;      ///< data topics to republish; empty = all recorded data topics
  std::vector<std::string> expect;      ///< participants that must join the lockstep
  std::optional<std::filesystem::path> out_dir;
  std::optional<int> domain;
  dds::Transport transport = dds::Transport::Shm;
  double ready_timeout_s = 30.0;
  double step_timeout_s = 2.0;
};

int replay_recording(const ReplayOptions& options);

/// Adds `replay` to app; when it runs it sets exit_code (replay_recording's result). exit_code must outlive app.
void add_replay_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::runner
