#pragma once

#include <memory>
#include <string_view>

#include "common/terrain/grid.h"
#include "common/terrain/map.h"

namespace terrlab::terrain {

enum class Interpolation { kNearest, kBilinear, kBicubic };

const char* to_string(Interpolation interpolation);
/// "nearest" | "bilinear" | "bicubic"; throws std::invalid_argument naming the bad value.
Interpolation parse_interpolation(std::string_view name);

/// The Map plug-in for an interpolation over a grid (shared, never copied).
std::unique_ptr<Map> make_map(std::shared_ptr<const Grid> grid, Interpolation interpolation = Interpolation::kBilinear,
                              const MapErrorModel& model = {});

}  // namespace terrlab::terrain
