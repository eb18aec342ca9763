#pragma once
/// Navigation drift between updates applied to a point-mass PDF by convolution (paper §V.A):
/// x_k+1 = x_k + v, v ~ N(0, Q), so p_k+1|k = p_k|k * N(0, Q). Zero padding at the edges (mass
/// that leaves the window is lost; callers renormalise).
#include <vector>

#include <Eigen/Core>

#include "terrain_nav/estimator_config.h"

namespace terrlab::nav {

/// Separable Gaussian (Q diagonal): one 1D pass along each axis. Kernels: sampled Gaussian for
/// sigma >= 1 cell; for smaller sigma the 3-tap kernel [a, 1-2a, a], a = sigma^2 / 2, whose
/// variance is exactly sigma^2 (a sampled Gaussian would have the wrong variance there).
/// sigma in cells; p row-major rows x cols.
void convolve_separable(std::vector<double>& p, int rows, int cols, double sigma_rows, double sigma_cols);

/// 1D pass along a strided axis, exposed for the 3D filter's depth axis.
void convolve_axis(std::vector<double>& p, int count, int stride, int lines, int line_stride, double sigma);

/// General Gaussian (any 2x2 Q in cells^2, correlated axes) by FFT (Eigen's kissfft): linear
/// convolution with a sampled kernel out to 4 sigma. Accurate for sigma_min >= 1 cell only.
void convolve_fft(std::vector<double>& p, int rows, int cols, const Eigen::Matrix2d& Q_cells2);

/// A correlated drift smaller than one cell along an axis, where a sampled kernel has the wrong
/// covariance: k passes of the 3 x 3 kernel of zero mean and covariance Q/k exactly (weights
/// (q_nn - |q_ne|)/2 on the north neighbours, (q_ee - |q_ne|)/2 on the east ones, |q_ne|/2 on the two
/// corners along the correlation's sign, the rest at the centre), k = ceil(q_nn + q_ee) so that the
/// centre stays non-negative. A correlation beyond |q_ne| = min(q_nn, q_ee) per pass cannot be put on
/// a 3 x 3 kernel: it is clipped there (the marginal variances stay exact).
void convolve_small(std::vector<double>& p, int rows, int cols, const Eigen::Matrix2d& Q_cells2);

/// The drift of one prediction on a rows x cols point-mass grid, Q in cells^2, applied now whatever its
/// size (a drift held back until it spans a cell left the updates in between on a prior too narrow:
/// the PMF's NEES on Monterey): separable for a diagonal Q (or when asked), else FFT from one cell
/// up and convolve_small below.
void convolve_drift(std::vector<double>& p, int rows, int cols, const Eigen::Matrix2d& Q_cells2, DriftConvolution how);

}  // namespace terrlab::nav
