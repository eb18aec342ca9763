#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "common/core/random_stream.h"
#include "common/core/sim_time.h"
#include "common/core/beam_cone.h"
#include "sensor_sim/beam_pattern.h"
#include "sensor_sim/error_model.h"
#include "sensor_sim/sensor_config.h"
#include "sensor_sim/sound_velocity_profile.h"
#include "sensor_sim/terrain_tracer.h"

namespace terrlab::sensor {

/// The true vehicle pose in the terrain's N/E/D frame.
struct VehiclePose {
  Eigen::Vector3d p_N_B_m = Eigen::Vector3d::Zero();  ///< north, east, depth of the vehicle reference point
  Eigen::Matrix3d R_N_B = Eigen::Matrix3d::Identity();
};

/// One simulated beam, as published, plus what the simulator knew (for tests and residual tools).
struct SimBeam {
  std::array<double, 3> triple{};  ///< range_b: [r, azimuth, zenith] in B; vector_bm: [along, across, depth] in BM
  bool valid = false;              ///< false: no detection (no hit within max range, or a drawn drop-out)
  Eigen::Matrix3d cov_m2 = Eigen::Matrix3d::Zero();  ///< eq. (9), Cartesian in B (range_b) or BM (vector_bm)
  double detected_range_m = std::numeric_limits<double>::quiet_NaN();  ///< before noise
  double incidence_rad = std::numeric_limits<double>::quiet_NaN();
  BeamStd std;      ///< what the error model said
  bool outlier = false;
};

struct SimPing {
  SimTime stamp{0};
  OutputGeometry geometry = OutputGeometry::kRangeB;
  std::vector<SimBeam> beams;
};

/// One bathymetric sensor against the true terrain (TerrLab paper §III.A, eq. (1)):
///
///   inputs:  the stamp and the true VehiclePose at it;
///   output:  a SimPing with one SimBeam per nominal beam, in the sensor's output geometry.
///
/// For each beam, the cone (beam_cone.h) is traced from the sensor origin p_N_B + R_N_B p_B_S with
/// directions R_N_B R_B_S R_S_beam c_k: straight rays with a constant sound speed, chords of the bent ray
/// through the layered SVP otherwise (the apparent range is then c at the transducer times the one-way
/// time, and vector_bm comes from the bent ray at the measured time and angles). The detection takes
/// the closest hit or the energy-weighted centre of gravity of the hits; no hit -> invalid beam.
/// Then the error model gives (sigma_r, sigma_alpha, sigma_beta) (eq. (9)), and drop-outs, outliers and
/// Gaussian noise are drawn from RandomStream(seed, "sensor/<name>/detection|outliers|noise"), the same
/// number of draws for every beam whatever its outcome, so the same seed and poses give identical pings.
///
/// Call ping() in increasing stamp order for reproducible noise. Not thread-safe (it reuses buffers);
/// one simulator per sensor, sharing one tracer.
class SensorSimulator {
 public:
  /// Throws std::invalid_argument for a sensor that is not simulated.
  SensorSimulator(SensorConfig config, std::shared_ptr<const TerrainTracer> tracer, std::uint64_t scenario_seed);

  SimPing ping(SimTime stamp, const VehiclePose& pose);

  /// Stamp of ping j: round(j / rate_hz) in ns.
  SimTime ping_time(std::int64_t j) const;
  /// Stamps of the pings in (after, up_to], in order.
  std::vector<SimTime> ping_times(SimTime after, SimTime up_to) const;

  const SensorConfig& config() const { return config_; }
  const ErrorModel& error_model() const { return *error_model_; }
  /// Nominal beam axes in B (R_B_S b_S): the angles a range_b ping reports without noise.
  const std::vector<BeamAngles>& beams_B() const { return angles_B_; }
  const std::vector<ConeRay>& cone() const { return cone_; }
  /// Rays (or chords) traced so far.
  std::uint64_t rays_traced() const { return rays_traced_; }

 private:
  struct RayResult {
    bool hit = false;
    double range_m = 0.0;  ///< apparent range
    double incidence_rad = 0.0;
  };
  void trace_straight(const Eigen::Vector3d& o_N, const Eigen::Matrix3d& R_N_B);
  void trace_bent(const Eigen::Vector3d& o_N, const Eigen::Matrix3d& R_N_B);
  SimBeam make_beam(std::size_t beam, const VehiclePose& pose, double z_sensor);

  SensorConfig config_;
  std::shared_ptr<const TerrainTracer> tracer_;
  std::unique_ptr<ErrorModel> error_model_;
  SoundVelocityProfile svp_;
  Eigen::Matrix3d R_B_S_;
  std::vector<BeamAngles> angles_S_;
  std::vector<BeamAngles> angles_B_;
  std::vector<Eigen::Matrix3d> R_B_beam_;
  std::vector<ConeRay> cone_;
  double terrain_max_depth_m_ = 0.0;
  RandomStream detection_stream_;
  RandomStream outlier_stream_;
  RandomStream noise_stream_;
  std::vector<TraceRay> rays_;
  std::vector<TraceHit> hits_;
  std::vector<RayResult> results_;
  std::uint64_t rays_traced_ = 0;
};

}  // namespace terrlab::sensor
