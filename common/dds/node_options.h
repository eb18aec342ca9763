#pragma once
/// What every participant process is told by the launcher (or by a user starting it by hand):
///   NODE --name NAME --domain ID [--transport shm|udp] [--config FILE.yaml] [--qos FILE.xml] [--log-level L]
///        [--security-dir DIR]   (DDS Security with the files `terrlab certs` made for NAME)
///        [--discovery multicast|initial_peers|server] [--peer IP ...] [--discovery-server IP:PORT]  (discovery.h)
/// plus SIGINT/SIGTERM turned into a stop request that LockstepParticipant::run() honours.
#include <atomic>
#include <filesystem>
#include <string>

#include "common/dds/participant.h"

namespace CLI {
class App;
}

namespace terrlab::dds {

struct NodeOptions {
  ParticipantOptions participant;
  std::string transport = "shm";      ///< parsed into participant.transport by start_node()
  std::filesystem::path config_file;  ///< this participant's part of the scenario (may be empty)
  std::string log_level = "info";
  std::string discovery = "multicast";  ///< parsed into participant.discovery by start_node()
};

/// Adds the common options to a CLI11 app (the node may add its own before parsing).
void add_node_options(CLI::App& app, NodeOptions& options);
/// Resolves the transport, applies the log level and installs the signal handlers; call after parsing.
void start_node(NodeOptions& options);
/// Set by SIGINT/SIGTERM.
const std::atomic<bool>& stop_requested();

}  // namespace terrlab::dds
