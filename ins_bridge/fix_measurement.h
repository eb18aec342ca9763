#pragma once

/// What an INS fuses of a PositionFix (issue 14): a horizontal position measurement along 1 or 2
/// directions of the local north/east plane, checked with a tolerance. A recursive estimator's fix
/// gives its information increment (only the directions where it learnt something; often one, along
/// the slope), an independent fix its posterior. Both filters of ins_bridge (AidedIns, BiasModel)
/// project their 2D position innovation y and Jacobian H on the directions: y_r = U y, H_r = U H,
/// R_r = diag(variance); the gate is the χ² quantile of that many degrees of freedom.
/// A feedback fix is not a measurement: its posterior replaces the INS's horizontal position marginal
/// (marginal_replacement.h), the rest of the state following through its correlations.

#include <Eigen/Core>

#include "ins_bridge/nav_types.h"

namespace terrlab::ins {

struct FixMeasurement {
  double lat_rad = 0, lon_rad = 0;  ///< the measured position
  int dof = 0;                      ///< informative directions (rows of U used)
  Eigen::Matrix2d U_NE = Eigen::Matrix2d::Identity();  ///< rows: unit directions in north/east
  Eigen::Vector2d variance_m2 = Eigen::Vector2d::Zero();  ///< measurement variance along each
  bool replaces = false;                    ///< feedback: (lat, lon, cov_NE_m2) is the new marginal
  Eigen::Matrix2d cov_NE_m2 = Eigen::Matrix2d::Zero();
};

/// kAccepted when `m` holds a measurement; otherwise why not (kRejectedInvalid: NaN, a matrix asymmetric
/// beyond 1e-9 of its size or not positive (semi-)definite; kSkippedMultimodal; kNoInformation).
/// Matrices are symmetrised first (sums of outer products come out asymmetric by an ulp).
FixOutcome fix_measurement(const PositionFixSample& fix, FixMeasurement& m);

/// The χ² quantile of probability p for 1 or 2 degrees of freedom (the fix gate).
double chi2_quantile(int dof, double p);

}  // namespace terrlab::ins
