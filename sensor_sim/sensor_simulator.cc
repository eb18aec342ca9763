#include "sensor_sim/sensor_simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/core/rotations.h"

namespace terrlab::sensor {
namespace {

/// Largest distance between a bent ray's arc and the chords traced in its place.
constexpr double kMaxSagittaM = 1e-3;
/// Rays closer than this to the horizontal (cos of the zenith) are traced straight even with an SVP.
constexpr double kMinDownCos = 0.02;

SoundVelocityProfile make_svp(const SensorConfig& c) {
  if (c.svp.empty()) return SoundVelocityProfile(c.sound_speed_mps);
  return SoundVelocityProfile(c.svp.depth_m, c.svp.speed_mps);
}

void normalise_angles(double& azimuth, double& zenith) {
  if (zenith < 0.0) {
    zenith = -zenith;
    azimuth += std::numbers::pi;
  }
  if (zenith > std::numbers::pi) {
    zenith = 2.0 * std::numbers::pi - zenith;
    azimuth += std::numbers::pi;
  }
  azimuth = wrap_pi(azimuth);
}

}  // namespace

SensorSimulator::SensorSimulator(SensorConfig config, std::shared_ptr<const TerrainTracer> tracer,
                                 std::uint64_t scenario_seed)
    : config_(std::move(config)),
      tracer_(std::move(tracer)),
      error_model_(make_error_model(config_.error)),
      svp_(make_svp(config_)),
      R_B_S_(R_N_B_from_euler(config_.rpy_B_S_rad.x(), config_.rpy_B_S_rad.y(), config_.rpy_B_S_rad.z())),
      angles_S_(nominal_beams_S(config_)),
      cone_(sample_cone(config_.beam_width_rad, config_.rays_per_beam)),
      detection_stream_(scenario_seed, "sensor/" + config_.name + "/detection"),
      outlier_stream_(scenario_seed, "sensor/" + config_.name + "/outliers"),
      noise_stream_(scenario_seed, "sensor/" + config_.name + "/noise") {
  if (config_.source != SensorSource::kSimulated) {
    throw std::invalid_argument("sensor '" + config_.name + "' is not simulated (source is replay or external)");
  }
  if (!tracer_) throw std::invalid_argument("sensor '" + config_.name + "': no terrain tracer");
  for (const BeamAngles& a : angles_S_) {
    const Eigen::Vector3d b_B = R_B_S_ * unit_vector(a);
    angles_B_.push_back(beam_angles(b_B));
    R_B_beam_.push_back(beam_frame(b_B));
  }
  terrain_max_depth_m_ = tracer_->grid().depth_range_m().second;
}

SimTime SensorSimulator::ping_time(std::int64_t j) const {
  const long double ns = static_cast<long double>(j) * 1e9L / static_cast<long double>(config_.rate_hz);
  return SimTime(static_cast<std::int64_t>(std::llroundl(ns)));
}

std::vector<SimTime> SensorSimulator::ping_times(SimTime after, SimTime up_to) const {
  std::vector<SimTime> out;
  std::int64_t j = std::max<std::int64_t>(
      0, static_cast<std::int64_t>(std::floor(to_seconds(after) * config_.rate_hz)) - 1);
  while (ping_time(j) <= after) ++j;
  for (; ping_time(j) <= up_to; ++j) out.push_back(ping_time(j));
  return out;
}

void SensorSimulator::trace_straight(const Eigen::Vector3d& o_N, const Eigen::Matrix3d& R_N_B) {
  const std::size_t K = cone_.size();
  rays_.resize(angles_B_.size() * K);
  hits_.resize(rays_.size());
  for (std::size_t b = 0; b < angles_B_.size(); ++b) {
    const Eigen::Matrix3d R_N_beam = R_N_B * R_B_beam_[b];
    for (std::size_t k = 0; k < K; ++k) {
      TraceRay& r = rays_[b * K + k];
      r.origin_N = o_N;
      r.direction_N = R_N_beam * cone_[k].direction;
      r.t_max = config_.max_range_m;
    }
  }
  tracer_->trace(rays_, hits_);
  rays_traced_ += rays_.size();
  results_.assign(rays_.size(), RayResult{});
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    if (!hits_[i].hit()) continue;
    results_[i].hit = true;
    results_[i].range_m = hits_[i].t;
    results_[i].incidence_rad = std::acos(std::min(1.0, std::abs(hits_[i].normal_N.dot(rays_[i].direction_N))));
  }
}

void SensorSimulator::trace_bent(const Eigen::Vector3d& o_N, const Eigen::Matrix3d& R_N_B) {
  const std::size_t K = cone_.size();
  const std::size_t n = angles_B_.size() * K;
  const double z_s = o_N.z();
  const double c_s = svp_.speed(z_s);
  const double z_end = terrain_max_depth_m_ + 1.0;
  struct Bent {
    Eigen::Vector3d dir_N;
    double beta0 = 0.0;
    Eigen::Vector3d horizontal = Eigen::Vector3d::Zero();
    std::vector<RayPoint> path;  ///< empty: straight
  };
  std::vector<Bent> bent(n);
  results_.assign(n, RayResult{});
  std::size_t levels = 1;
  for (std::size_t b = 0; b < angles_B_.size(); ++b) {
    const Eigen::Matrix3d R_N_beam = R_N_B * R_B_beam_[b];
    for (std::size_t k = 0; k < K; ++k) {
      Bent& r = bent[b * K + k];
      r.dir_N = R_N_beam * cone_[k].direction;
      if (r.dir_N.z() < kMinDownCos || z_end <= z_s) continue;
      r.beta0 = std::acos(std::min(1.0, r.dir_N.z()));
      const double h = std::hypot(r.dir_N.x(), r.dir_N.y());
      r.horizontal = h > 0.0 ? Eigen::Vector3d(r.dir_N.x() / h, r.dir_N.y() / h, 0.0) : Eigen::Vector3d::Zero();
      r.path = svp_.path(z_s, r.beta0, z_end, kMaxSagittaM);
      levels = std::max(levels, r.path.size() - 1);
    }
  }
  std::vector<std::size_t> who;
  for (std::size_t level = 0; level < levels; ++level) {
    rays_.clear();
    who.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (results_[i].hit) continue;
      const Bent& r = bent[i];
      if (r.path.empty()) {
        if (level == 0) rays_.push_back(TraceRay{o_N, r.dir_N, config_.max_range_m});
        else continue;
      } else {
        if (level + 1 >= r.path.size() || c_s * r.path[level].t_s > config_.max_range_m) continue;
        const RayPoint& a = r.path[level];
        const RayPoint& e = r.path[level + 1];
        const Eigen::Vector3d pa = o_N + a.x_m * r.horizontal + Eigen::Vector3d(0, 0, a.z_m - z_s);
        const Eigen::Vector3d pe = o_N + e.x_m * r.horizontal + Eigen::Vector3d(0, 0, e.z_m - z_s);
        const double len = (pe - pa).norm();
        rays_.push_back(TraceRay{pa, (pe - pa) / len, len});
      }
      who.push_back(i);
    }
    if (rays_.empty()) break;
    hits_.resize(rays_.size());
    tracer_->trace(rays_, hits_);
    rays_traced_ += rays_.size();
    for (std::size_t j = 0; j < rays_.size(); ++j) {
      if (!hits_[j].hit()) continue;
      const std::size_t i = who[j];
      RayResult& res = results_[i];
      double range = hits_[j].t;  // straight: geometric = apparent
      if (!bent[i].path.empty()) {
        const double z_hit = rays_[j].origin_N.z() + hits_[j].t * rays_[j].direction_N.z();
        const auto p = svp_.at_depth(z_s, bent[i].beta0, z_hit);
        if (!p) continue;
        range = c_s * p->t_s;
      }
      if (range > config_.max_range_m) continue;
      res.hit = true;
      res.range_m = range;
      res.incidence_rad = std::acos(std::min(1.0, std::abs(hits_[j].normal_N.dot(rays_[j].direction_N))));
    }
  }
}

SimPing SensorSimulator::ping(SimTime stamp, const VehiclePose& pose) {
  const Eigen::Vector3d o_N = pose.p_N_B_m + pose.R_N_B * config_.p_B_S_m;
  if (svp_.homogeneous()) {
    trace_straight(o_N, pose.R_N_B);
  } else {
    trace_bent(o_N, pose.R_N_B);
  }
  SimPing out;
  out.stamp = stamp;
  out.geometry = config_.geometry;
  out.beams.reserve(angles_B_.size());
  for (std::size_t b = 0; b < angles_B_.size(); ++b) out.beams.push_back(make_beam(b, pose, o_N.z()));
  return out;
}

SimBeam SensorSimulator::make_beam(std::size_t b, const VehiclePose& pose, double z_sensor) {
  const std::size_t K = cone_.size();
  // Detection over the cone.
  bool any = false;
  double range = 0.0;
  double incidence = 0.0;
  if (config_.detection == Detection::kClosest) {
    for (std::size_t k = 0; k < K; ++k) {
      const RayResult& r = results_[b * K + k];
      if (r.hit && (!any || r.range_m < range)) {
        any = true;
        range = r.range_m;
        incidence = r.incidence_rad;
      }
    }
  } else {
    double w_sum = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
      const RayResult& r = results_[b * K + k];
      if (!r.hit) continue;
      any = true;
      w_sum += cone_[k].weight;
      range += cone_[k].weight * r.range_m;
      incidence += cone_[k].weight * r.incidence_rad;
    }
    if (any) {
      range /= w_sum;
      incidence /= w_sum;
    }
  }
  // The same draws for every beam, whatever happens to it.
  const bool dropped = detection_stream_.uniform01() < config_.error.no_detection_prob;
  const bool outlier = outlier_stream_.uniform01() < config_.error.outlier_rate;
  const double outlier_u = outlier_stream_.uniform01();
  const double n_r = noise_stream_.normal();
  const double n_a = noise_stream_.normal();
  const double n_b = noise_stream_.normal();

  SimBeam beam;
  const BeamAngles& nominal = angles_B_[b];
  if (config_.geometry == OutputGeometry::kRangeB) beam.triple = {0.0, nominal.azimuth_rad, nominal.zenith_rad};
  if (!any || dropped) return beam;
  beam.detected_range_m = range;
  beam.incidence_rad = incidence;
  beam.std = error_model_->beam_std(BeamContext{range, angles_S_[b].zenith_rad, config_.beam_width_rad, incidence});
  double r_m = range + beam.std.range_m * n_r;
  if (outlier) {
    beam.outlier = true;
    r_m = outlier_u * std::min(config_.max_range_m, 2.0 * range);
  }
  r_m = std::max(r_m, 0.0);
  double az_m = nominal.azimuth_rad + beam.std.azimuth_rad * n_a;
  double ze_m = nominal.zenith_rad + beam.std.zenith_rad * n_b;
  normalise_angles(az_m, ze_m);
  const Eigen::Matrix3d C_B = beam_covariance(range, nominal, beam.std);
  if (config_.geometry == OutputGeometry::kRangeB) {
    beam.triple = {r_m, az_m, ze_m};
    beam.cov_m2 = C_B;
    beam.valid = true;
    return beam;
  }
  // vector_bm: the footprint relative to the sensor, in BM, from the (bent) ray at the measured values.
  const Eigen::Matrix3d R_BM_N = R_N_BM(euler_from_R_N_B(pose.R_N_B).heading).transpose();
  const Eigen::Vector3d d_N = pose.R_N_B * unit_vector(BeamAngles{az_m, ze_m});
  Eigen::Vector3d v_N = r_m * d_N;
  if (!svp_.homogeneous() && d_N.z() >= kMinDownCos) {
    const double c_s = svp_.speed(z_sensor);
    const auto p = svp_.at_time(z_sensor, std::acos(std::min(1.0, d_N.z())), r_m / c_s);
    if (!p) return beam;
    const double h = std::hypot(d_N.x(), d_N.y());
    const Eigen::Vector3d horizontal = h > 0.0 ? Eigen::Vector3d(d_N.x() / h, d_N.y() / h, 0.0) : Eigen::Vector3d::Zero();
    v_N = p->x_m * horizontal + Eigen::Vector3d(0.0, 0.0, p->z_m - z_sensor);
  }
  const Eigen::Vector3d v_BM = R_BM_N * v_N;
  beam.triple = {v_BM.x(), v_BM.y(), v_BM.z()};
  const Eigen::Matrix3d R_BM_B = R_BM_N * pose.R_N_B;
  beam.cov_m2 = R_BM_B * C_B * R_BM_B.transpose();
  beam.valid = true;
  return beam;
}

}  // namespace terrlab::sensor
