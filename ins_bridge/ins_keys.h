#pragma once
/// The keys of the scenario's `ins:` section (read_ins_config reads only these): `terrlab scenario keys ins`.
#include "common/config/key_table.h"

namespace terrlab::ins {

/// Paths relative to `ins:`.
const config::KeyTable& ins_keys();

}  // namespace terrlab::ins
