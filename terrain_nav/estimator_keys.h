#pragma once
/// The keys of one `navigation:` entry (read_estimator_config reads only these):
/// `terrlab scenario keys navigation`.
#include "common/config/key_table.h"

namespace terrlab::nav {

/// Paths relative to one entry of `navigation:` (terrain_nav's `estimator:` section).
const config::KeyTable& estimator_keys();

}  // namespace terrlab::nav
