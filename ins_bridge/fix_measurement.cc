#include "ins_bridge/fix_measurement.h"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <boost/math/distributions/chi_squared.hpp>

namespace terrlab::ins {

namespace {

constexpr double kSymmetryTolerance = 1e-9;

/// Symmetric within tolerance (then made exactly so); false otherwise or when not finite.
bool symmetrised(const Eigen::Matrix2d& a, Eigen::Matrix2d& s) {
  if (!a.allFinite()) return false;
  const double scale = a.cwiseAbs().maxCoeff();
  if (std::abs(a(0, 1) - a(1, 0)) > kSymmetryTolerance * scale) return false;
  s = 0.5 * (a + a.transpose());
  return true;
}

}  // namespace

FixOutcome fix_measurement(const PositionFixSample& fix, FixMeasurement& m) {
  m = FixMeasurement{};
  if (fix.multimodal) return FixOutcome::kSkippedMultimodal;
  Eigen::Matrix2d S;
  if (fix.kind == FixKind::kRecursive) {
    if (fix.inc_info_NE_per_m2.isZero(0.0)) return FixOutcome::kNoInformation;
    if (!std::isfinite(fix.inc_lat_rad) || !std::isfinite(fix.inc_lon_rad) || !symmetrised(fix.inc_info_NE_per_m2, S)) {
      return FixOutcome::kRejectedInvalid;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
    const double top = es.eigenvalues().maxCoeff();
    if (!(top > 0) || es.eigenvalues().minCoeff() < -kSymmetryTolerance * top) return FixOutcome::kRejectedInvalid;
    m.lat_rad = fix.inc_lat_rad;
    m.lon_rad = fix.inc_lon_rad;
    for (int i = 1; i >= 0; --i) {  // largest information first
      const double lambda = es.eigenvalues()(i);
      if (lambda <= kSymmetryTolerance * top) continue;
      m.U_NE.row(m.dof) = es.eigenvectors().col(i).transpose();
      m.variance_m2(m.dof) = 1.0 / lambda;
      ++m.dof;
    }
    return FixOutcome::kAccepted;
  }
  if (!std::isfinite(fix.lat_rad) || !std::isfinite(fix.lon_rad) || !symmetrised(fix.cov_NED_m2.topLeftCorner<2, 2>(), S)) {
    return FixOutcome::kRejectedInvalid;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
  if (!(es.eigenvalues().minCoeff() > 0)) return FixOutcome::kRejectedInvalid;
  m.lat_rad = fix.lat_rad;
  m.lon_rad = fix.lon_rad;
  if (fix.kind == FixKind::kFeedback) {
    m.replaces = true;
    m.cov_NE_m2 = S;
    return FixOutcome::kAccepted;
  }
  m.dof = 2;
  m.U_NE = es.eigenvectors().transpose();
  m.variance_m2 = es.eigenvalues();
  return FixOutcome::kAccepted;
}

double chi2_quantile(int dof, double p) {
  return boost::math::quantile(boost::math::chi_squared(static_cast<double>(dof)), p);
}

}  // namespace terrlab::ins
