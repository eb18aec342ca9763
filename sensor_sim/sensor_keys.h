#pragma once
/// The keys of one `sensors:` entry (read_sensors_config reads only these): `terrlab scenario keys sensors`.
#include "common/config/key_table.h"

namespace terrlab::sensor {

/// Paths relative to one entry of `sensors:`.
const config::KeyTable& sensor_keys();

}  // namespace terrlab::sensor
