#pragma once

#include <cstdint>
#include <vector>

#include "common/terrain/grid.h"
#include "common/terrain/raster_to_grid.h"

namespace terrlab::terrain {

/// Fractal relief: fractional Brownian motion of gradient noise (octaves of halving wavelength).
struct FractalRelief {
  double amplitude_m = 10.0;     ///< relief stays within about +-amplitude_m (0 = no fractal)
  double roughness = 0.5;        ///< amplitude ratio between octaves, in [0, 1): 0.5 smooth seabed, 0.7 rough
  double wavelength_m = 1500.0;  ///< wavelength of the first octave
};

/// A Gaussian seamount: depth decreases by height_m * exp(-r^2 / (2 radius_m^2)).
struct Seamount {
  double north_m = 0.0;
  double east_m = 0.0;
  double height_m = 100.0;
  double radius_m = 400.0;
};

/// A canyon along a segment: depth increases by depth_m * (1 + cos(pi d / half width)) / 2 within
/// half a width of the segment (d: distance to it).
struct Canyon {
  NorthEast start;
  NorthEast end;
  double depth_m = 50.0;
  double width_m = 300.0;
};

/// A field of `count` straight ridges with positions, azimuths and lengths drawn from the seed,
/// inside `region`; each rises height_m with a Gaussian cross-section of std width_m / 4.
struct RidgeField {
  NorthEastBounds region;
  int count = 8;
  double height_m = 20.0;
  double width_m = 150.0;
};

/// A flat plain (a known hard case: no information for TRN): inside `region` every other relief is
/// replaced by depth_m, blended over taper_m at the border.
struct FlatPlain {
  NorthEastBounds region;
  double depth_m = 100.0;
  double taper_m = 100.0;
};

/// Self-similar terrain (a known hard case: ambiguous along the ridges): inside `region` the relief
/// is replaced by parallel ridges depth_m + amplitude_m * sin(2 pi x / wavelength_m), x measured
/// along azimuth_rad (from north towards east; the ridges run perpendicular to it).
struct ParallelRidges {
  NorthEastBounds region;
  double depth_m = 100.0;
  double amplitude_m = 5.0;
  double wavelength_m = 200.0;
  double azimuth_rad = 0.0;
  double taper_m = 100.0;
};

/// A synthetic seabed, centred on the frame origin. Depth positive down. Layers in order: base depth
/// and regional slope, fractal, seamounts, canyons, ridge fields, then the plains and parallel-ridge
/// regions (which replace what is under them).
struct SyntheticSeabedSpec {
  double size_north_m = 4000.0;  ///< up to 10 km
  double size_east_m = 4000.0;   ///< up to 10 km
  double spacing_m = 10.0;
  double base_depth_m = 100.0;
  double slope_north = 0.0;  ///< d(depth)/d(north) of the regional trend
  double slope_east = 0.0;
  FractalRelief fractal;
  std::vector<Seamount> seamounts;
  std::vector<Canyon> canyons;
  std::vector<RidgeField> ridge_fields;
  std::vector<FlatPlain> plains;
  std::vector<ParallelRidges> parallel_ridges;
  double node_std_m = 0.0;  ///< stored as the grid's node std (a truth terrain has none)
};

/// Generate the seabed. Deterministic: the same spec and seed give the same bytes on every run and
/// platform (std::mt19937_64 seeded with `seed` and hashed noise; no std distributions, no time).
/// The caller derives `seed` from the scenario seed and a stream name.
/// Throws std::invalid_argument naming the field for sizes above 10 km, non-positive spacing,
/// roughness outside [0, 1), or depths that would come out negative (above the surface).
Grid make_synthetic_seabed(const SyntheticSeabedSpec& spec, const GeoPoint& origin, std::uint64_t seed);

}  // namespace terrlab::terrain
