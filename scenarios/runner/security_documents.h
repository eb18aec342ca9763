#pragma once
/// The DDS Security governance and permissions documents of a TerrLab run (DDS Security 1.1, sections 9.4.1.2
/// and 9.4.1.3, in the element order Fast DDS 2.9's parser expects). Pure text; `terrlab certs` signs them.
///
/// Who may publish what follows the DDS contract (docs/DDS_CONTRACT.md): the coordinator `terrlab`
/// publishes ClockStep and ScenarioConfig and, as the recorder, subscribes to every topic; every other
/// participant publishes ClockAck and ParticipantStatus and subscribes to ClockStep and ScenarioConfig, plus
///   vehicle_sim  publishes VehicleTruth               subscribes NavSolution
///   sensor_sim   publishes BathyPing, SensorInfo      subscribes VehicleTruth
///   ins_bridge   publishes NavSolution                subscribes VehicleTruth, PositionFix
///   nav_<name>   publishes PositionFix, FilterSnapshot subscribes NavSolution, BathyPing, SensorInfo
///   any other    publishes only what it is granted    subscribes every data topic
#include <string>
#include <vector>

namespace terrlab::runner {

struct TopicGrant {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

/// The topics participant `name` may publish and subscribe to; `extra_publish` adds topics it may publish
/// (for participants outside the components, such as a custom node or real equipment). Throws
/// std::out_of_range naming a topic that is not in the contract.
TopicGrant grant_for(const std::string& name, const std::vector<std::string>& extra_publish = {});

/// Governance for DDS domains 0..232: no unauthenticated participant, join access control, discovery,
/// liveliness and every RTPS message encrypted, every topic with read/write access control and its data and
/// metadata encrypted.
std::string governance_xml();

/// One grant for `name` (subject as common/dds/security.h's subject_name), valid between the two UTC times
/// ("2026-01-01T00:00:00"), default DENY.
std::string permissions_xml(const std::string& name, const TopicGrant& grant, const std::string& not_before_utc,
                            const std::string& not_after_utc);

}  // namespace terrlab::runner
