#pragma once

#include <vector>

#include <Eigen/Core>

namespace terrlab {

/// One ray of a sampled beam cone, in the beam's own frame (z along the beam axis).
struct ConeRay {
  double off_axis_rad = 0.0;  ///< angle from the beam axis, <= half the beam width
  double roll_rad = 0.0;      ///< angle about the axis, 0 towards the beam frame's x (see beam_frame())
  double weight = 1.0;        ///< energy weight: two-way beam pattern times the solid angle the ray stands for; sums to 1
  Eigen::Vector3d direction;  ///< unit vector in the beam frame
};

/// K rays over a cone of full width `beam_width_rad` (rings and sectors): ray 0 on the axis, the others
/// on R rings at off-axis angles (w/2) * i / R, i = 1..R (the last ring on the cone's edge, so a closest
/// detection sees the edge), ring i holding a share of the rays proportional to i, sectors starting at
/// roll 0. R = max(1, round(sqrt((K - 1) / 3))). K = 1 or a zero width: the axis alone.
/// Weights: the Gaussian two-way beam pattern exp(-ln 2 (2 psi / w)^2) (-3 dB at the edge) times the
/// annulus area each ray stands for, normalised to sum to 1.
std::vector<ConeRay> sample_cone(double beam_width_rad, int rays);

/// R_X_beam: the rotation from a beam frame (z along `axis`) to the axis's frame X. Its x axis is
/// X's x (or y when the axis is within 25 deg of x) made orthogonal to the axis: for a nadir axis
/// in B the beam frame is B itself.
Eigen::Matrix3d beam_frame(const Eigen::Vector3d& axis);

}  // namespace terrlab
