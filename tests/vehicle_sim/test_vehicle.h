#pragma once
/// Shared helpers of the vehicle_sim tests: the REMUS 100 file and a synthetic truth seabed.
#include <memory>
#include <string>

#include "common/terrain/synthetic_seabed.h"
#include "vehicle_sim/vehicle_params.h"

namespace terrlab::vehicle::testing {

inline std::string remus_file() { return std::string(TERRLAB_SOURCE_DIR) + "/vehicle_sim/vehicles/remus100.yaml"; }
inline VehicleParams remus() { return load_vehicle_params(remus_file()); }

/// A flat seabed at `depth_m`, 2 km square, 10 m spacing, around the Monterey origin.
inline std::shared_ptr<const terrain::Grid> flat_seabed(double depth_m = 100.0, double size_m = 2000.0) {
  terrain::SyntheticSeabedSpec spec;
  spec.size_north_m = size_m;
  spec.size_east_m = size_m;
  spec.spacing_m = 10.0;
  spec.base_depth_m = depth_m;
  spec.fractal.amplitude_m = 0.0;
  return std::make_shared<terrain::Grid>(terrain::make_synthetic_seabed(spec, {0.6422, -2.1262}, 1));
}

/// A rough fractal seabed (about ±10 m around `depth_m`).
inline std::shared_ptr<const terrain::Grid> rough_seabed(double depth_m = 60.0, double size_m = 2000.0) {
  terrain::SyntheticSeabedSpec spec;
  spec.size_north_m = size_m;
  spec.size_east_m = size_m;
  spec.spacing_m = 5.0;
  spec.base_depth_m = depth_m;
  spec.fractal.amplitude_m = 10.0;
  spec.fractal.wavelength_m = 400.0;
  return std::make_shared<terrain::Grid>(terrain::make_synthetic_seabed(spec, {0.6422, -2.1262}, 7));
}

}  // namespace terrlab::vehicle::testing
