#pragma once
/// Is a belief one blob? A fix is fused by the INS as a Gaussian, so a posterior with several modes
/// (parallel ridges, a repeated pattern, the first pings over a wide prior) must be recognised and held
/// back (issue 14 part 2). The measure: the probability outside the main mode, where the modes are the
/// connected parts (8-neighbour) of the highest-density region holding `hdr_mass` of the probability
/// and the main mode is the part holding the most. A Gaussian gives 0 (one convex region); a second
/// peak with a share p of the mass gives about p. Particles are binned first (64 x 64 over their extent).
#include "terrain_nav/estimator.h"

namespace terrlab::nav {

/// Density grid (rows x cols, any non-negative values): share of the total outside the main mode.
double mass_outside_main_mode(const std::vector<float>& density, int rows, int cols, double hdr_mass = 0.99);
/// Of a snapshot (grid or particles).
double mass_outside_main_mode(const Snapshot& s, double hdr_mass = 0.99);

}  // namespace terrlab::nav
