#pragma once

#include <stdexcept>
#include <string>

namespace terrlab::terrain {

/// Bad terrain input (a file that cannot be read, has no CRS, holds no data, tiles that disagree,
/// a request outside the data). The message names the file or parameter and the reason, on one line.
class TerrainError : public std::runtime_error {
 public:
  explicit TerrainError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace terrlab::terrain
