#include "scenarios/runner/external_participants.h"

#include <algorithm>

namespace terrlab::runner {

namespace {
void add(std::vector<ExternalParticipant>& out, const std::string& name, const std::string& what) {
  auto it = std::find_if(out.begin(), out.end(), [&](const ExternalParticipant& p) { return p.name == name; });
  if (it == out.end()) {
    out.push_back({name, what});
  } else {
    it->stands_for += ", " + what;
  }
}
}  // namespace

bool ins_is_external_participant(const YAML::Node& resolved) {
  const auto ins = resolved["ins"];
  return ins && ins["model"] && ins["model"].as<std::string>() == "external" && ins["external"] &&
         ins["external"]["participant"] && !ins["external"]["participant"].as<std::string>().empty();
}

std::vector<ExternalParticipant> external_participants(const YAML::Node& resolved) {
  std::vector<ExternalParticipant> out;
  if (const auto sensors = resolved["sensors"]; sensors && sensors.IsSequence()) {
    for (const auto& s : sensors) {
      if (!s["source"] || s["source"].as<std::string>() != "external") continue;
      add(out, s["external"]["participant"].as<std::string>(), "sensor '" + s["name"].as<std::string>() + "'");
    }
  }
  if (ins_is_external_participant(resolved)) add(out, resolved["ins"]["external"]["participant"].as<std::string>(), "the INS");
  return out;
}

std::string external_hint(const ExternalParticipant& p, int domain) {
  return "external participant for " + p.stands_for + ", not started by terrlab: start your driver with --name " +
         p.name + " --domain " + std::to_string(domain) + " (docs/DDS_CONTRACT.md, Connecting real equipment)";
}

}  // namespace terrlab::runner
