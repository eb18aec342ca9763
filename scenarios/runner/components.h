#pragma once
/// The simulated parts a scenario asks for through its own sections (DESIGN.md section 7): `vehicle` starts
/// vehicle_sim, simulated `sensors` start sensor_sim, `ins` starts ins_bridge, each `navigation` entry starts
/// one terrain_nav. Each section is validated by its component's own reader (docs/COMPONENTS.md) when the
/// scenario loads, so a bad key is reported before anything starts.
#include <filesystem>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/config/config.h"
#include "scenarios/runner/scenario.h"

namespace terrlab::runner {

/// Validates the component sections present under root (reads them through the components' readers);
/// duration_s is the scenario's, its default included (trajectory files must cover it).
void read_component_sections(config::Section root, const std::filesystem::path& scenario_dir, double duration_s);

/// The participants those sections call for, each with its --config content (the sections it needs, as
/// resolved, relative file paths made absolute). Call after the whole scenario was read.
std::vector<ParticipantSpec> component_participants(const YAML::Node& resolved, const std::filesystem::path& scenario_dir);

}  // namespace terrlab::runner
