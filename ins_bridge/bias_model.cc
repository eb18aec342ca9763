#include "ins_bridge/bias_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "ins_bridge/eskf.h"
#include "ins_bridge/fix_measurement.h"
#include "ins_bridge/marginal_replacement.h"

namespace terrlab::ins {

BiasModel::BiasModel(const BiasModelOptions& o, std::uint64_t seed)
    : EpochNavModel(o.history_s), options_(o), walk_stream_(seed, "ins/bias/random_walk") {
  for (double v : {o.random_walk_m_per_sqrt_s, o.heading_std_rad, o.surge_scale_std, o.depth_std_m, o.initial_std_m}) {
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("bias model: standard deviations must be >= 0");
  }
  if (!(o.gate_probability > 0 && o.gate_probability < 1)) throw std::invalid_argument("gate_probability must be in (0, 1)");
}

Eigen::Vector2d BiasModel::dead_reckoned_velocity(const TruthSample& truth, double heading_bias_est,
                                                  double scale_est) const {
  const Eigen::Vector2d v_h = truth.v_N_mps.head<2>();
  const Eigen::Rotation2Dd sensed(options_.heading_bias_rad), corrected(-heading_bias_est);
  const Eigen::Vector2d v_m = (1.0 + options_.surge_scale) * (sensed * v_h);
  return (corrected * v_m) / (1.0 + scale_est);
}

void BiasModel::add_truth(const TruthSample& truth) {
  if (history_.empty()) {
    Epoch e;
    e.t = truth.stamp;
    e.truth = truth;
    e.lat = truth.lat_rad;
    e.lon = truth.lon_rad;
    e.v_NE = dead_reckoned_velocity(truth, 0.0, 0.0);
    const double s0 = options_.initial_std_m;
    e.P.diagonal() << s0 * s0, s0 * s0, options_.heading_std_rad * options_.heading_std_rad,
        options_.surge_scale_std * options_.surge_scale_std;
    history_.push(e);
    return;
  }
  if (truth.stamp <= history_.latest().t) return;
  Epoch e;
  e.t = truth.stamp;
  e.truth = truth;
  const double dt = to_seconds(truth.stamp - history_.latest().t);
  const double sw = options_.random_walk_m_per_sqrt_s * std::sqrt(dt);
  const double wn = walk_stream_.normal(0, sw), we = walk_stream_.normal(0, sw);
  e.walk_m = Eigen::Vector2d(wn, we);
  propagate(history_.latest(), e);
  history_.push(std::move(e));
  for (const auto& f : pending_.take_due(truth.stamp)) add_fix(f);
}

void BiasModel::propagate(const Epoch& prev, Epoch& next) const {
  const double dt = to_seconds(next.t - prev.t);
  next.heading_bias_est = prev.heading_bias_est;
  next.scale_est = prev.scale_est;
  next.v_NE = dead_reckoned_velocity(next.truth, next.heading_bias_est, next.scale_est);
  /// Trapezoidal dead reckoning plus the random walk.
  const Eigen::Vector2d d = 0.5 * (prev.v_NE + next.v_NE) * dt + next.walk_m;
  const geo::GeoPoint p = geo::offset({prev.lat, prev.lon}, d.x(), d.y(), -prev.truth.depth_m);
  next.lat = p.lat_rad;
  next.lon = p.lon_rad;
  const Eigen::Vector2d v = 0.5 * (prev.truth.v_N_mps.head<2>() + next.truth.v_N_mps.head<2>());
  Eigen::Matrix4d Phi = Eigen::Matrix4d::Identity();
  Phi(0, 2) = v.y() * dt;
  Phi(1, 2) = -v.x() * dt;
  Phi(0, 3) = -v.x() * dt;
  Phi(1, 3) = -v.y() * dt;
  next.P = Phi * prev.P * Phi.transpose();
  const double q = options_.random_walk_m_per_sqrt_s * options_.random_walk_m_per_sqrt_s * dt;
  next.P(0, 0) += q;
  next.P(1, 1) += q;
  for (auto& k : next.fixes) gate(next, k);  // again: the state they meet may have changed (KeptFix)
}

void BiasModel::gate(Epoch& e, KeptFix& k) const {
  k.accepted = apply_fix(e, k.fix, options_.gate_probability, &k.nis, &k.dof);
}

bool BiasModel::apply_fix(Epoch& e, const PositionFixSample& fix, double gate_probability, double* nis, int* dof) const {
  FixMeasurement m;
  if (fix_measurement(fix, m) != FixOutcome::kAccepted) return false;
  const geo::NorthEast d = geo::displacement({e.lat, e.lon}, {m.lat_rad, m.lon_rad}, -e.truth.depth_m);
  const double ahead = to_seconds(fix.t - e.t);
  // The position innovation along the fix's informative directions (fix_measurement.h).
  const Eigen::Vector2d y2(d.north_m - e.v_NE.x() * ahead, d.east_m - e.v_NE.y() * ahead);
  Eigen::Matrix<double, 2, 4> H2 = Eigen::Matrix<double, 2, 4>::Zero();
  H2(0, 0) = 1;
  H2(1, 1) = 1;
  Eigen::Vector4d dx;
  if (m.replaces) {
    // Feedback: the estimator's posterior becomes the position marginal, not gated (as AidedIns).
    const MarginalReplacement<4> rep = replace_marginal<4>(e.P, y2, H2, m.cov_NE_m2);
    if (!rep.ok) return false;
    if (nis) *nis = rep.nis;
    if (dof) *dof = rep.dof;
    dx = rep.dx;
  } else {
    const int r = m.dof;
    const Eigen::VectorXd y = (m.U_NE * y2).head(r);
    const Eigen::MatrixXd H = (m.U_NE * H2).topRows(r);
    const Eigen::MatrixXd R = m.variance_m2.head(r).asDiagonal();
    const Eigen::MatrixXd S = H * e.P * H.transpose() + R;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
    const double q = y.dot(ldlt.solve(y));
    if (nis) *nis = q;
    if (dof) *dof = r;
    const double gate = gate_probability < 1 ? chi2_quantile(r, gate_probability) : std::numeric_limits<double>::infinity();
    if (!(q <= gate)) return false;
    const Eigen::MatrixXd K = ldlt.solve(H * e.P).transpose();
    dx = K * y;
    const Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity() - K * H;
    e.P = IKH * e.P * IKH.transpose() + K * R * K.transpose();
    e.P = 0.5 * (e.P + e.P.transpose()).eval();
  }
  const geo::GeoPoint p = geo::offset({e.lat, e.lon}, dx(0), dx(1), -e.truth.depth_m);
  e.lat = p.lat_rad;
  e.lon = p.lon_rad;
  e.heading_bias_est += dx(2);
  e.scale_est += dx(3);
  e.v_NE = dead_reckoned_velocity(e.truth, e.heading_bias_est, e.scale_est);
  return true;
}

FixOutcome BiasModel::add_fix(const PositionFixSample& fix) {
  if (const auto outcome = screen(fix)) return *outcome;
  return fuse_at_epoch(
      fix, [this](const Epoch& prev, Epoch& next) { propagate(prev, next); }, [this](Epoch& e, KeptFix& k) { gate(e, k); });
}

std::optional<NavOutput> BiasModel::predict(SimTime t) const {
  if (history_.empty() || t < history_.latest().t) return std::nullopt;
  Epoch e = history_.latest();
  if (t == e.t) return output(e);
  Epoch next;
  next.t = t;
  next.truth = e.truth;
  next.truth.stamp = t;
  propagate(e, next);
  return output(next);
}

NavOutput BiasModel::latest() const {
  if (history_.empty()) throw std::logic_error("BiasModel: no truth yet");
  return output(history_.latest());
}

NavOutput BiasModel::output(const Epoch& e) const {
  NavOutput o;
  o.t = e.t;
  o.lat_rad = e.lat;
  o.lon_rad = e.lon;
  o.depth_m = e.truth.depth_m + options_.depth_bias_m;
  o.roll_rad = e.truth.attitude.roll;
  o.pitch_rad = e.truth.attitude.pitch;
  o.heading_rad = wrap_pi(e.truth.attitude.heading + options_.heading_bias_rad - e.heading_bias_est);
  o.cov_NE_m2 = e.P.topLeftCorner<2, 2>();
  o.north_std_m = std::sqrt(e.P(0, 0));
  o.east_std_m = std::sqrt(e.P(1, 1));
  o.depth_std_m = options_.depth_std_m;
  o.heading_std_rad = std::sqrt(e.P(2, 2));
  o.v_N_mps = Eigen::Vector3d(e.v_NE.x(), e.v_NE.y(), e.truth.v_N_mps.z());
  o.fixes_accepted = counts_.accepted;
  o.fixes_rejected = counts_.rejected();
  return o;
}

}  // namespace terrlab::ins
