#include "ins_bridge/aided_ins.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "common/core/rotations.h"
#include "ins_bridge/fix_measurement.h"
#include "ins_bridge/marginal_replacement.h"
#include "ins_bridge/so3.h"

namespace terrlab::ins {

namespace {

Euler euler_of(const Eigen::Quaterniond& q) { return euler_from_R_N_B(q.toRotationMatrix()); }

}  // namespace

NavOutput nav_output(SimTime t, const NavState& x, const ErrorCov& P) {
  NavOutput o;
  o.t = t;
  o.lat_rad = x.lat_rad;
  o.lon_rad = x.lon_rad;
  o.depth_m = x.depth_m();
  const Euler e = euler_of(x.q_N_B);
  o.roll_rad = e.roll;
  o.pitch_rad = e.pitch;
  o.heading_rad = e.heading;
  o.north_std_m = std::sqrt(P(err::kPos, err::kPos));
  o.east_std_m = std::sqrt(P(err::kPos + 1, err::kPos + 1));
  o.depth_std_m = std::sqrt(P(err::kPos + 2, err::kPos + 2));
  o.cov_NE_m2 = P.block<2, 2>(err::kPos, err::kPos);
  o.v_N_mps = x.v_N_mps;
  /// Σ_euler = J P_θθ Jᵀ, J by central differences of the ZYX angles under Exp(δθ).
  Eigen::Matrix3d J;
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(i) = h;
    const Euler a = euler_of(quat_exp(d) * x.q_N_B);
    const Euler b = euler_of(quat_exp(-d) * x.q_N_B);
    J(0, i) = wrap_pi(a.roll - b.roll) / (2 * h);
    J(1, i) = wrap_pi(a.pitch - b.pitch) / (2 * h);
    J(2, i) = wrap_pi(a.heading - b.heading) / (2 * h);
  }
  const Eigen::Matrix3d S = J * P.block<3, 3>(err::kAtt, err::kAtt) * J.transpose();
  o.roll_std_rad = std::sqrt(std::max(0.0, S(0, 0)));
  o.pitch_std_rad = std::sqrt(std::max(0.0, S(1, 1)));
  o.heading_std_rad = std::sqrt(std::max(0.0, S(2, 2)));
  return o;
}

AidedIns::AidedIns(const AidedInsOptions& options, std::uint64_t seed)
    : EpochNavModel(options.history_s),
      options_(options),
      noise_(EskfNoise::from(options.imu)),
      imu_errors_(options.imu, seed),
      sensors_(options.dvl, options.depth, options.heading, options.gnss, seed),
      initial_stream_(seed, "ins/initial"),
      imu_period_ns_(static_cast<std::int64_t>(std::llround(1e9 / options.imu_rate_hz))) {
  if (!(options.imu_rate_hz > 0) || imu_period_ns_ <= 0) throw std::invalid_argument("imu_rate_hz must be > 0");
  if (!(options.gate_probability > 0 && options.gate_probability < 1)) {
    throw std::invalid_argument("gate_probability must be in (0, 1)");
  }
}

void AidedIns::add_truth(const TruthSample& truth) {
  if (history_.empty()) {
    Epoch e;
    e.t = truth.stamp;
    e.x = nav_state_from_truth(truth);
    const InitialUncertainty& u = options_.initial;
    ErrorVector sd;
    sd << u.horizontal_std_m, u.horizontal_std_m, u.depth_std_m, u.velocity_std_mps, u.velocity_std_mps,
        u.velocity_std_mps, u.roll_pitch_std_rad, u.roll_pitch_std_rad, u.heading_std_rad,
        Eigen::Vector3d::Constant(noise_.accel_bias_sigma_mps2), Eigen::Vector3d::Constant(noise_.gyro_bias_sigma_rps),
        Eigen::Vector3d::Constant(options_.imu.gyro_scale_factor);
    e.P = sd.cwiseProduct(sd).asDiagonal();
    if (u.draw_errors) {
      /// Estimate = truth − error: inject the negated draw (the bias estimates start at zero, their
      /// errors are the IMU's own biases).
      ErrorVector dx = ErrorVector::Zero();
      for (int i = 0; i < 9; ++i) dx(i) = initial_stream_.normal(0.0, sd(i));
      eskf_inject(e.x, -dx);
    }
    sensors_.sample(truth, e.measurements);
    if (options_.filter_enabled) apply_measurements(e);
    history_.push(std::move(e));
    last_truth_ = truth;
    return;
  }
  if (truth.stamp <= last_truth_.stamp) return;
  if ((truth.stamp - last_truth_.stamp).count() < imu_period_ns_ - imu_period_ns_ / 1000) return;  // decimate
  Epoch e;
  e.t = truth.stamp;
  e.imu = ideal_increment(last_truth_, truth);
  imu_errors_.corrupt(e.imu);
  sensors_.sample(truth, e.measurements);
  propagate(history_.latest(), e);
  history_.push(std::move(e));
  last_truth_ = truth;
  // Fixes that waited for the INS to reach their stamp.
  for (const auto& f : pending_.take_due(truth.stamp)) fuse(f);
}

void AidedIns::propagate(const Epoch& prev, Epoch& next) const {
  next.x = prev.x;
  next.P = prev.P;
  const double dt = next.imu.dt_s;
  const Eigen::Vector3d dtheta = prev.x.corrected_dtheta(next.imu.dtheta_B_rad, dt);
  const Eigen::Vector3d dv = prev.x.corrected_dv(next.imu.dv_B_mps, dt);
  eskf_predict(prev.x, dv / dt, dtheta / dt, dt, noise_, next.P);
  strapdown_step(next.x, dtheta, dv, dt);
  if (options_.filter_enabled) {
    apply_measurements(next);
    for (auto& k : next.fixes) gate(next, k);  // again: the state they meet may have changed (KeptFix)
  }
}

void AidedIns::gate(Epoch& e, KeptFix& k) const {
  const UpdateResult r = apply_fix(e, k.fix, options_.gate_probability, &k.dof);
  k.accepted = r.accepted;
  k.nis = r.nis;
}

void AidedIns::apply_measurements(Epoch& e) const {
  constexpr double kNoGate = std::numeric_limits<double>::infinity();
  using Kind = AidingMeasurement::Kind;
  for (const auto& m : e.measurements) {
    switch (m.kind) {
      case Kind::kDvlVelocity: {
        Eigen::Vector3d y;
        Eigen::Matrix<double, 3, kErrorStates> H;
        Eigen::Matrix3d R;
        velocity_B_model(e.x, m.value, m.std, y, H, R);
        eskf_update<3>(e.x, e.P, y, H, R, kNoGate);
        break;
      }
      case Kind::kDepth:
      case Kind::kHeading: {  // one scalar each, alike but for the model
        Eigen::Matrix<double, 1, 1> y, R;
        Eigen::Matrix<double, 1, kErrorStates> H;
        const auto scalar_model = m.kind == Kind::kDepth ? &depth_model : &heading_model;
        scalar_model(e.x, m.value.x(), m.std, y, H, R);
        eskf_update<1>(e.x, e.P, y, H, R, kNoGate);
        break;
      }
      case Kind::kGnss: {
        Eigen::Vector2d y;
        Eigen::Matrix<double, 2, kErrorStates> H;
        Eigen::Matrix2d R;
        horizontal_position_model(e.x, m.value.x(), m.value.y(), Eigen::Matrix2d::Identity() * m.std * m.std, 0.0, y,
                                  H, R);
        eskf_update<2>(e.x, e.P, y, H, R, kNoGate);
        break;
      }
    }
  }
}

UpdateResult AidedIns::apply_fix(Epoch& e, const PositionFixSample& fix, double gate_probability, int* dof) const {
  FixMeasurement m;
  if (fix_measurement(fix, m) != FixOutcome::kAccepted) return {};
  if (dof) *dof = m.dof;
  Eigen::Vector2d y;
  Eigen::Matrix<double, 2, kErrorStates> H;
  Eigen::Matrix2d R_unused;
  horizontal_position_model(e.x, m.lat_rad, m.lon_rad, Eigen::Matrix2d::Identity(), to_seconds(fix.t - e.t), y, H,
                            R_unused);
  if (m.replaces) {
    // Feedback: not gated. The estimator holds everything the INS holds plus its pings; its own health
    // check and multimodality flag are what guard this (docs/CLOSED_LOOP.md).
    const MarginalReplacement<kErrorStates> r = replace_marginal<kErrorStates>(e.P, y, H, m.cov_NE_m2);
    if (!r.ok) return {};
    eskf_inject(e.x, r.dx);
    if (dof) *dof = r.dof;
    return {true, r.nis};
  }
  // Only the informative directions: y_r = U y, H_r = U H, R_r = diag(variance).
  const Eigen::Vector2d y_r = m.U_NE * y;
  const Eigen::Matrix<double, 2, kErrorStates> H_r = m.U_NE * H;
  const double gate = gate_probability < 1 ? chi2_quantile(m.dof, gate_probability) : std::numeric_limits<double>::infinity();
  if (m.dof == 1) {
    return eskf_update<1>(e.x, e.P, Eigen::Matrix<double, 1, 1>(y_r(0)), H_r.topRows<1>(),
                          Eigen::Matrix<double, 1, 1>(m.variance_m2(0)), gate);
  }
  return eskf_update<2>(e.x, e.P, y_r, H_r, m.variance_m2.asDiagonal().toDenseMatrix(), gate);
}

FixOutcome AidedIns::add_fix(const PositionFixSample& fix) {
  if (const auto outcome = screen(fix)) return *outcome;
  return fuse(fix);
}

FixOutcome AidedIns::fuse(const PositionFixSample& fix) {
  if (!options_.filter_enabled) return reject_no_filter();  // free inertial
  return fuse_at_epoch(
      fix, [this](const Epoch& prev, Epoch& next) { propagate(prev, next); },
      [this](Epoch& e, KeptFix& k) { gate(e, k); });
}

std::optional<NavOutput> AidedIns::predict(SimTime t) const {
  if (history_.empty() || t < history_.latest().t) return std::nullopt;
  const Epoch& e = history_.latest();
  if (t == e.t) return output(e);
  Epoch p;
  p.t = t;
  p.x = e.x;
  p.P = e.P;
  const double dt = to_seconds(t - e.t);
  if (history_.size() >= 2 && e.imu.dt_s > 0) {
    const double scale = dt / e.imu.dt_s;
    const Eigen::Vector3d dtheta = e.x.corrected_dtheta(e.imu.dtheta_B_rad, e.imu.dt_s) * scale;
    const Eigen::Vector3d dv = e.x.corrected_dv(e.imu.dv_B_mps, e.imu.dt_s) * scale;
    eskf_predict(e.x, dv / dt, dtheta / dt, dt, noise_, p.P);
    strapdown_step(p.x, dtheta, dv, dt);
  } else {
    update_position(p.x.lat_rad, p.x.lon_rad, p.x.height_m, p.x.v_N_mps, p.x.v_N_mps, dt);
  }
  return output(p);
}

NavOutput AidedIns::output(const Epoch& e) const {
  NavOutput o = nav_output(e.t, e.x, e.P);
  o.fixes_accepted = counts_.accepted;
  o.fixes_rejected = counts_.rejected();
  return o;
}

const NavState& AidedIns::state() const {
  if (history_.empty()) throw std::logic_error("AidedIns: no truth yet");
  return history_.latest().x;
}

const ErrorCov& AidedIns::covariance() const {
  if (history_.empty()) throw std::logic_error("AidedIns: no truth yet");
  return history_.latest().P;
}

SimTime AidedIns::latest_time() const {
  if (history_.empty()) throw std::logic_error("AidedIns: no truth yet");
  return history_.latest().t;
}

NavOutput AidedIns::latest() const {
  if (history_.empty()) throw std::logic_error("AidedIns: no truth yet");
  return output(history_.latest());
}

}  // namespace terrlab::ins
