#pragma once
/// How participants of a run find each other (the scenario's `network:` section, the nodes' discovery options):
///   multicast      Fast DDS's simple discovery (the default): announcements to 239.255.0.1, one LAN segment.
///   initial_peers  announcements to the metatraffic unicast ports of the listed addresses (no multicast):
///                  list every host of the run, this one included.
///   server         every participant is a CLIENT of the Fast DDS Discovery Server at address:port, with the
///                  GUID prefix `fastdds discovery -i 0` uses, so either that tool or DiscoveryServer serves.
/// Data always flows directly between participants (unicast); only discovery changes.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}
namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

namespace terrlab::dds {

enum class DiscoveryMode { Multicast, InitialPeers, Server };

DiscoveryMode parse_discovery_mode(const std::string& name);  ///< multicast | initial_peers | server; throws std::invalid_argument
std::string to_string(DiscoveryMode mode);

struct DiscoveryOptions {
  DiscoveryMode mode = DiscoveryMode::Multicast;
  std::vector<std::string> peers;  ///< initial_peers: IPv4 addresses of every host of the run
  std::string server_address;      ///< server: IPv4 address of the Discovery Server
  uint16_t server_port = 11811;
  /// initial_peers: participant ids tried on each peer (Fast DDS's default is 4; a host here may hold more
  /// participants, e.g. three terrain_nav nodes and the `terrlab node` that starts each of them).
  uint32_t peer_participants = 16;

  /// Throws std::invalid_argument naming the problem (an address that is not IPv4, no peers, no server).
  void check() const;
  /// The node options that reproduce these (`--discovery ... --peer ... --discovery-server IP:PORT`; none for multicast).
  std::vector<std::string> args() const;
};

/// --discovery MODE, --peer IP (repeatable, or comma-separated), --discovery-server IP:PORT.
/// `mode_text` receives the mode name; call finish_discovery_options() after parsing.
void add_discovery_options(CLI::App& app, DiscoveryOptions& options, std::string& mode_text);
/// Resolves the parsed mode text and checks the combination; throws std::invalid_argument.
void finish_discovery_options(DiscoveryOptions& options, const std::string& mode_text);

/// Sets the participant QoS for the discovery mode (initial peers list with the peers' metatraffic ports, or
/// CLIENT of the server). Multicast leaves the QoS as the profile made it.
void apply_discovery(const DiscoveryOptions& options, eprosima::fastdds::dds::DomainParticipantQos& qos);

/// A Fast DDS Discovery Server (SERVER participant, prefix of `fastdds discovery -i 0`) listening on
/// address:port of this host, for the lifetime of the object. Throws DdsError when the address is not one of
/// this host's (network namespace's) or the participant cannot be created.
class DiscoveryServer {
 public:
  DiscoveryServer(int domain_id, const std::string& address, uint16_t port);
  ~DiscoveryServer();
  DiscoveryServer(const DiscoveryServer&) = delete;
  DiscoveryServer& operator=(const DiscoveryServer&) = delete;

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
};

}  // namespace terrlab::dds
