#pragma once

/// The typed inputs and outputs of the ins_bridge core (no DDS): the true vehicle state it simulates
/// sensors from (TruthSample, common/core/truth_sample.h), the terrain-navigation fixes it fuses, and the
/// navigation solution it produces (TerrLab's Nav). The node maps them to VehicleTruth, PositionFix and
/// NavSolution.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "common/core/sim_time.h"
#include "common/core/truth_sample.h"

namespace terrlab::ins {

/// What of a fix the INS may fuse (PositionFix.kind, issue 14).
enum class FixKind {
  kRecursive,     ///< a recursive filter's posterior, which holds the INS's own information too: only
                  ///< its information increment (inc_*) is fused, never the posterior
  kIndependent,   ///< a flat-prior batch posterior (TERCOM): the posterior is the measurement
  kPosterior,     ///< the posterior fused as if independent (double counts; kept to measure that)
  kFeedback,      ///< the posterior replaces the INS's horizontal position marginal (fix_measurement.h);
                  ///< the estimator follows the INS's jump, so what it holds is what the INS holds
};

/// A terrain-navigation position estimate (PositionFix), valid at its own stamp t.
struct PositionFixSample {
  SimTime t{0};
  std::string estimator;
  double lat_rad = 0;  ///< the estimator's posterior
  double lon_rad = 0;
  double depth_m = 0;
  Eigen::Matrix3d cov_NED_m2 = Eigen::Matrix3d::Identity();
  FixKind kind = FixKind::kIndependent;
  /// kRecursive: the terrain information new since the estimator's last increment, as a measurement of
  /// the horizontal position inc_lat/lon with information matrix inc_info (zero: nothing new yet).
  double inc_lat_rad = 0, inc_lon_rad = 0;
  Eigen::Matrix2d inc_info_NE_per_m2 = Eigen::Matrix2d::Zero();
  bool multimodal = false;  ///< the posterior has several modes: nothing of it is fused
};

/// What became of a fix.
enum class FixOutcome {
  kAccepted,
  kRejectedGate,     ///< NIS above the gate
  kRejectedTooOld,   ///< older than the kept history
  kRejectedInvalid,  ///< NaN, or a covariance that is not positive definite
  kSkippedMultimodal,  ///< the estimator flagged its posterior multimodal
  kNoInformation,    ///< a recursive fix without new information (nothing to fuse, not a rejection)
  kPending,          ///< newer than the latest navigation epoch; fused when the INS gets there
};

/// Every fix a model was offered, by what became of it, and the NIS of the accepted ones: the INS's
/// side of the referee's bookkeeping (metrics.json `ins`). A pending fix is counted when it is decided.
struct FixCounts {
  std::uint32_t accepted = 0;
  std::uint32_t rejected_gate = 0;      ///< NIS above the gate
  std::uint32_t rejected_late = 0;      ///< older than the kept history
  std::uint32_t rejected_invalid = 0;   ///< NaN, or a covariance that is not positive definite
  std::uint32_t rejected_no_filter = 0; ///< the model has no filter to fuse it into
  std::uint32_t skipped_multimodal = 0; ///< flagged multimodal by the estimator
  std::uint32_t no_information = 0;     ///< recursive fixes with no new information to fuse yet
  double nis_sum_accepted = 0;          ///< sum of the accepted fixes' NIS
  std::uint32_t nis_dof_sum_accepted = 0;  ///< sum of their degrees of freedom (1 or 2 each)

  void count(FixOutcome o, double nis, int dof = 2) {
    switch (o) {
      case FixOutcome::kAccepted:
        ++accepted;
        nis_sum_accepted += nis;
        nis_dof_sum_accepted += static_cast<std::uint32_t>(dof);
        break;
      case FixOutcome::kRejectedGate: ++rejected_gate; break;
      case FixOutcome::kRejectedTooOld: ++rejected_late; break;
      case FixOutcome::kRejectedInvalid: ++rejected_invalid; break;
      case FixOutcome::kSkippedMultimodal: ++skipped_multimodal; break;
      case FixOutcome::kNoInformation: ++no_information; break;
      case FixOutcome::kPending: break;
    }
  }
  /// Takes back a gate decision counted before (kAccepted or kRejectedGate) when a re-propagation changes it.
  void uncount(FixOutcome o, double nis, int dof) {
    if (o == FixOutcome::kAccepted) {
      --accepted;
      nis_sum_accepted -= nis;
      nis_dof_sum_accepted -= static_cast<std::uint32_t>(dof);
    } else if (o == FixOutcome::kRejectedGate) {
      --rejected_gate;
    }
  }
  std::uint32_t rejected() const { return rejected_gate + rejected_late + rejected_invalid + rejected_no_filter; }
};

/// The navigation solution at one epoch (NavSolution).
struct NavOutput {
  SimTime t{0};
  double lat_rad = 0, lon_rad = 0, depth_m = 0;
  double roll_rad = 0, pitch_rad = 0, heading_rad = 0;
  double north_std_m = 0, east_std_m = 0, depth_std_m = 0;
  double roll_std_rad = 0, pitch_std_rad = 0, heading_std_rad = 0;
  Eigen::Matrix2d cov_NE_m2 = Eigen::Matrix2d::Zero();
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();
  std::uint32_t fixes_accepted = 0;
  std::uint32_t fixes_rejected = 0;
};

}  // namespace terrlab::ins
