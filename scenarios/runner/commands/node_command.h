#pragma once
/// `terrlab node ROLE --domain ID [--name NAME] [--transport shm|udp] [discovery options] [--dir DIR] [--wait-s S]`:
/// a participant of a run started by hand on another host. It waits for the run's ScenarioConfig over DDS,
/// picks its participant in it (by NAME, or the only one of ROLE), writes that participant's --config file to
/// DIR and execs the role's node (found beside terrlab or on PATH; a path with '/' from the current folder) with
/// the same domain, transport and discovery options. The coordinator (`terrlab run` with the participant on a host that is not local) waits
/// for it like for any other participant.
#include <filesystem>
#include <string>

#include "common/dds/discovery.h"
#include "common/dds/participant.h"

namespace CLI {
class App;
}

namespace terrlab::msg {
class ScenarioConfig;
class ParticipantConfig;
}  // namespace terrlab::msg

namespace terrlab::runner {

struct NodeCommandOptions {
  std::string role;
  std::string name;             ///< empty: the only participant of `role` in the run
  int domain = 0;
  std::string transport = "shm";
  dds::DiscoveryOptions discovery;
  std::string discovery_mode = "multicast";
  std::filesystem::path dir;    ///< where the config file goes; empty: /tmp/terrlab-node-<domain>-<name>
  double wait_s = 600;          ///< how long to wait for the run's ScenarioConfig; 0: forever
};

/// Adds the `node` subcommand; its callback sets exit_code (2 bad input or no such participant, 1 timeout,
/// 130 interrupted; on success it does not return: the node replaces the process).
void add_node_command(CLI::App& app, int& exit_code);

/// The participant this node is, in a published ScenarioConfig, or an error message (which names what the
/// run does have). Pure: no DDS.
struct NodeChoice {
  const msg::ParticipantConfig* participant = nullptr;
  std::string error;
};
NodeChoice choose_participant(const msg::ScenarioConfig& config, const std::string& role, const std::string& name);

int run_node(const NodeCommandOptions& options);

}  // namespace terrlab::runner
