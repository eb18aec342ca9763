#pragma once
/// The keys of the scenario's `vehicle:` section (read_vehicle_config reads only these):
/// `terrlab scenario keys vehicle`.
#include "common/config/key_table.h"

namespace terrlab::vehicle {

/// Paths relative to `vehicle:`.
const config::KeyTable& vehicle_keys();

}  // namespace terrlab::vehicle
