#pragma once
/// Where a run happens: the scenario's `network:` section (how participants discover each other) and its
/// `hosts:` section (which participant runs where). Both describe the run's location, not what it simulates,
/// so they are left out of the published ScenarioConfig like `output:` (the recording does not depend on them).
///
/// Their keys with types, defaults and ranges: `terrlab scenario keys network`, `terrlab scenario keys hosts`
/// (scenario_keys.cc).
///
///   network:
///     discovery: initial_peers      # multicast | initial_peers | server
///     peers: [10.0.0.1, 10.0.0.2]   # initial_peers: the IPv4 address of every host of the run, this one included
///     peer_participants: 16         # initial_peers: participant ids tried on each peer (participants a host holds)
///     server: {address: 10.0.0.1, port: 11811, start: true}
///                                   # server: start: true serves it inside `terrlab run` (the address must be
///                                   # this host's); false: run `fastdds discovery -i 0 -l ADDRESS -p PORT` yourself
///   hosts:
///     - name: sim                   # letters, digits, _ - .
///       netns: tl_sim               # a network namespace of this machine: started with `ip netns exec tl_sim`
///       participants: [vehicle_sim, sensor_sim]
///     - name: navbox                # another machine: not started by the runner but expected; start each there
///       participants: [nav_pmf]     # with `terrlab node ROLE --name NAME --domain ID [discovery options]`
///     - {name: here, local: true, participants: [ins_bridge]}   # this machine (as every participant not placed)
#include <string>
#include <vector>

#include "common/config/config.h"
#include "common/dds/discovery.h"

namespace terrlab::runner {

struct ParticipantSpec;

struct NetworkConfig {
  dds::DiscoveryOptions discovery;
  bool start_server = true;  ///< server: `terrlab run` serves the Discovery Server itself
};

struct HostSpec {
  std::string name;
  std::string netns;                      ///< network namespace of this machine, or empty
  bool local = false;                     ///< this machine (implied by netns)
  std::vector<std::string> participants;  ///< names placed on this host
};

/// Reads and checks `network:` (absent: multicast). Throws config::Error naming the key and its line.
NetworkConfig read_network_config(config::Section root);

/// The `hosts:` section, read; its entries' sections are kept so placement errors can name their line.
class HostPlacement {
 public:
  /// Reads and checks the hosts themselves (names, netns, local). Throws config::Error.
  explicit HostPlacement(config::Section root);
  /// Places every participant: a participant named on a host gets that host, the netns launch prefix, or is
  /// marked as started by hand. Throws config::Error for an unknown or twice-placed name (with its line).
  void place(std::vector<ParticipantSpec>& participants) const;
  const std::vector<HostSpec>& hosts() const { return hosts_; }

 private:
  std::vector<HostSpec> hosts_;
  std::vector<config::Section> sections_;
};

/// The command that starts a participant by hand on its host:
/// `terrlab node ROLE --name NAME --domain ID [discovery options]`.
std::string node_command_line(const ParticipantSpec& participant, int domain_id, const dds::DiscoveryOptions& discovery);

}  // namespace terrlab::runner
