#include "common/terrain/make_map.h"

#include <stdexcept>
#include <string>

#include "common/terrain/bicubic_map.h"
#include "common/terrain/bilinear_map.h"
#include "common/terrain/nearest_map.h"

namespace terrlab::terrain {

const char* to_string(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::kNearest:
      return "nearest";
    case Interpolation::kBilinear:
      return "bilinear";
    case Interpolation::kBicubic:
      return "bicubic";
  }
  return "unknown";
}

Interpolation parse_interpolation(std::string_view name) {
  if (name == "nearest") return Interpolation::kNearest;
  if (name == "bilinear") return Interpolation::kBilinear;
  if (name == "bicubic") return Interpolation::kBicubic;
  throw std::invalid_argument("unknown interpolation '" + std::string(name) +
                              "' (expected nearest, bilinear or bicubic)");
}

std::unique_ptr<Map> make_map(std::shared_ptr<const Grid> grid, Interpolation interpolation,
                              const MapErrorModel& model) {
  switch (interpolation) {
    case Interpolation::kNearest:
      return std::make_unique<NearestMap>(std::move(grid), model);
    case Interpolation::kBicubic:
      return std::make_unique<BicubicMap>(std::move(grid), model);
    case Interpolation::kBilinear:
      break;
  }
  return std::make_unique<BilinearMap>(std::move(grid), model);
}

}  // namespace terrlab::terrain
