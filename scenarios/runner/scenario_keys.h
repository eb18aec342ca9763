#pragma once
/// The keys a scenario file accepts: the runner's own (top level, output, run, evaluation, participants,
/// replay, security, network, hosts) and, linked in place, each component's table. `terrlab scenario keys`
/// prints them; load_scenario reads the file through them.
#include "common/config/key_table.h"

namespace terrlab::runner {

/// The scenario's root: every key of a scenario file, through its links.
const config::KeyTable& scenario_keys();
/// `security:` (read_security_config).
const config::KeyTable& security_keys();
/// `network:` (read_network_config).
const config::KeyTable& network_keys();
/// One entry of `hosts:` (HostPlacement).
const config::KeyTable& host_keys();

}  // namespace terrlab::runner
