#pragma once

/// The navigation model an InsConfig asks for (bias or strapdown; external needs none).

#include <cstdint>
#include <memory>

#include "ins_bridge/ins_config.h"
#include "ins_bridge/nav_model.h"

namespace terrlab::ins {

/// nullptr for model: external. Throws std::invalid_argument for inconsistent options.
std::unique_ptr<NavModel> make_nav_model(const InsConfig& config, std::uint64_t seed);

}  // namespace terrlab::ins
