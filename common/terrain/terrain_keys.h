#pragma once
/// The keys of the scenario's `terrain:` section (read_terrain_config reads only these):
/// `terrlab scenario keys terrain`.
#include "common/config/key_table.h"

namespace terrlab::terrain {

/// Paths relative to `terrain:`.
const config::KeyTable& terrain_keys();

}  // namespace terrlab::terrain
