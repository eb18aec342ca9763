#pragma once

/// The aiding sensors ins_bridge simulates from the truth (one small model each, kept together because
/// they share the sampling clock and the measurement record): DVL bottom-track velocity, pressure depth,
/// a heading reference and GNSS at the surface. Every draw from RandomStream(seed, "ins/<sensor>/...").

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "common/core/random_stream.h"
#include "common/core/sim_time.h"
#include "ins_bridge/depth_formula.h"
#include "ins_bridge/nav_types.h"

namespace terrlab::ins {

/// True at the first sample at or after each multiple of 1/rate_hz (deterministic decimation).
class RateClock {
 public:
  explicit RateClock(double rate_hz);
  bool due(SimTime t);

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
};

struct DvlConfig {
  bool enabled = true;
  double rate_hz = 5;
  double noise_std_mps = 0.01;   ///< white noise per beam-frame axis
  double scale_factor = 0.001;   ///< σ of the run's scale factor error (fraction; drawn once)
  double min_range_m = 0.5;      ///< bottom lock needs min_range <= altitude <= max_range
  double max_range_m = 200;
};

struct PressureDepthConfig {
  bool enabled = true;
  double rate_hz = 1;
  DepthFormula formula = DepthFormula::kUnesco1983;
  double noise_std_dbar = 0.05;
};

struct HeadingReferenceConfig {
  bool enabled = false;
  double rate_hz = 1;
  double noise_std_rad = 0.0087;  ///< 0.5°
};

struct GnssConfig {
  bool enabled = true;
  double rate_hz = 1;
  double noise_std_m = 3.0;       ///< per horizontal axis
  double max_depth_m = 0.5;       ///< fixes only when shallower
};

/// One simulated aiding measurement, as fused by the ESKF.
struct AidingMeasurement {
  enum class Kind { kDvlVelocity, kDepth, kHeading, kGnss };
  Kind kind = Kind::kDepth;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();  ///< v_B [m/s]; [depth m]; [heading rad]; [lat, lon rad]
  double std = 0;                                    ///< per component, in the value's units (m for GNSS)
};

/// Draws the measurements due at a truth sample.
class AidingSensors {
 public:
  AidingSensors(const DvlConfig& dvl, const PressureDepthConfig& depth, const HeadingReferenceConfig& heading,
                const GnssConfig& gnss, std::uint64_t seed);
  /// Appends the measurements due at `truth.stamp` to `out`.
  void sample(const TruthSample& truth, std::vector<AidingMeasurement>& out);
  double dvl_scale_factor() const { return dvl_scale_; }
  std::uint64_t dvl_lock_lost() const { return dvl_lock_lost_; }

 private:
  DvlConfig dvl_;
  PressureDepthConfig depth_;
  HeadingReferenceConfig heading_;
  GnssConfig gnss_;
  RateClock dvl_clock_, depth_clock_, heading_clock_, gnss_clock_;
  RandomStream dvl_noise_, depth_noise_, heading_noise_, gnss_noise_;
  double dvl_scale_ = 0;
  std::uint64_t dvl_lock_lost_ = 0;
};

}  // namespace terrlab::ins
