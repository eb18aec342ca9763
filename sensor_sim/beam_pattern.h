#pragma once

#include <vector>

#include <Eigen/Core>

#include "sensor_sim/sensor_config.h"

namespace terrlab::sensor {

/// A beam direction as the TerrLab paper's eq. (7) parametrises it: azimuth alpha from the x axis
/// towards y, zenith beta from the z axis (down).
struct BeamAngles {
  double azimuth_rad = 0.0;
  double zenith_rad = 0.0;
};

/// b = [cos a sin b, sin a sin b, cos b] (eq. (7) with r = 1).
Eigen::Vector3d unit_vector(const BeamAngles& angles);
/// The inverse: azimuth in (-pi, pi], zenith in [0, pi]; azimuth 0 for a vector along +-z.
BeamAngles beam_angles(const Eigen::Vector3d& v);

/// The nominal beam axes of a sensor in its own frame S:
/// - altimeter, sbe: one beam along +z;
/// - dvl: four Janus beams at zenith beam_angle, azimuths rotation + k * 90 deg;
/// - multibeam: beam_count beams in the S y-z plane from port (-swath/2) to starboard (+swath/2),
///   equiangular, or equidistant on a flat seabed (tan of the across angle evenly spaced);
///   across angle theta > 0 is to starboard (azimuth +90 deg), zenith |theta|.
std::vector<BeamAngles> nominal_beams_S(const SensorConfig& config);

/// The across-track angles (from nadir, positive to starboard) of a multibeam's beams.
std::vector<double> multibeam_across_angles_rad(int beam_count, double swath_rad, BeamSpacing spacing);

}  // namespace terrlab::sensor
