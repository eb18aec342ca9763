#pragma once

#include <cstdint>

#include "common/terrain/grid.h"

namespace terrlab::terrain {

/// TerrLab's basic DTM simulator: what the vehicle carries, made from the true terrain.
struct DtmSimSpec {
  double spacing_m = 10.0;        ///< node spacing of the DTM (north and east)
  double node_std_m = 0.5;        ///< std of the Gaussian node error, kept as the DTM accuracy
  double node_correlation = 0.0;  ///< correlation between neighbouring node errors, [0, 1) (0 = white)
};

/// Resample the truth bilinearly onto a `spacing_m` lattice over the same frame and extent
/// (anchored at the truth's south-west node; nodes touching truth holes stay holes), then add
/// Gaussian node errors with std node_std_m and correlation node_correlation^|drow| *
/// node_correlation^|dcol| (the error model the Map plug-ins assume with the same correlation),
/// and store node_std_m as the grid's node std. Deterministic from `seed` (std::mt19937_64).
/// Throws std::invalid_argument naming the bad field.
Grid simulate_dtm(const Grid& truth, const DtmSimSpec& spec, std::uint64_t seed);

/// Adds the node errors of simulate_dtm to an existing grid (any valid node), and sets its node std.
void add_node_noise(Grid& grid, double node_std_m, double node_correlation, std::uint64_t seed);

}  // namespace terrlab::terrain
