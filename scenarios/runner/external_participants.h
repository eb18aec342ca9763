#pragma once
/// Real equipment in the loop (issue 9 part 4): the participants a scenario expects but the launcher does not
/// start. A sensor with `source: external, external: {participant: NAME}` and an INS with
/// `model: external, external: {participant: NAME}` name a process you start yourself (a driver bridging the
/// device, like scenarios/examples/example_dvl_publisher) that joins the lockstep on the run's domain and
/// publishes that sensor's SensorInfo and BathyPing (or NavSolution). The coordinator waits for it like for
/// any participant and names it, with this hint, when it does not come within run.ready_timeout_s.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace terrlab::runner {

struct ExternalParticipant {
  std::string name;        ///< its participant name (--name of the driver)
  std::string stands_for;  ///< "sensor 'dvl'", "sensors 'dvl', 'mbes'", "the INS"
};

/// From the resolved scenario (validated: every name well formed), in order of first mention; a participant
/// standing for several sensors appears once.
std::vector<ExternalParticipant> external_participants(const YAML::Node& resolved);

/// Whether the INS is an external participant (then ins_bridge is not started).
bool ins_is_external_participant(const YAML::Node& resolved);

/// The coordinator's message for a missing one: "external participant for sensor 'dvl', not started by
/// terrlab: start your driver with --name dvl_driver --domain 3".
std::string external_hint(const ExternalParticipant& p, int domain);

}  // namespace terrlab::runner
