#pragma once
/// The referee's bound (issue 13): the posterior Cramér-Rao bound of each estimator along the run's true
/// track (terrain_nav/pcrb.h), computed from record.mcap and the estimator's own configuration
/// (run_dir/config/nav_<name>.yaml: the DTM and the filter settings its terrain_nav node was started with).
/// The recorded pings, navigation solutions and SensorInfo are replayed in the node's order (pings with the
/// navigation interpolated at their stamps, navigation jumps where the INS fused a fix), and the true
/// position comes from the recorded VehicleTruth.
///
/// Writes pcrb_<name>.csv (t_s, bound covariance nn/ne/ee in m^2, sqrt of its trace, beams used, the update's
/// NIS at the truth and its degrees of freedom) and adds
/// to each estimator's object of metrics.json:
///   pcrb_rms_m  sqrt(mean trace of the bound) over the estimator's fixes at t >= burn_in_s
///   efficiency  the RMS horizontal error over those same fixes divided by pcrb_rms_m (1 = efficient;
///               a value under 1 means the run's filter beat the bound: luck on one track, or a model
///               the bound does not hold, e.g. a DTM from the truth with less error than configured)
///   measurement_at_truth  the estimator's measurement model judged at the truth over all its updates
///               (terrain_nav/pcrb.h BeamInformation): nis_per_dof (sum of each update's e^T R^-1 e over
///               its degrees of freedom; 1 = the beams' claimed variance is what they show, above 1 = the
///               filter is told its beams are better than they are), its band (95 %, chi-square of the
///               summed dof), mean_residual_m (measured - DTM, the sign of a bias), and z2_by_slope (mean
///               e^2 / var per beam for footprint slopes under 0.1, 0.1-0.3, above 0.3, with their beams)
/// Both are null where the bound cannot be computed (no config, a DTM without gradient, no beams, no fix
/// after burn_in_s); the reason is logged.
#include <filesystem>
#include <optional>
#include <vector>

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/runner/evaluation.h"
#include "scenarios/runner/recorded_samples.h"
#include "terrain_nav/pcrb.h"

namespace terrlab::runner {

struct PcrbSummary {
  std::optional<double> pcrb_rms_m;
  std::optional<double> rms_m;       ///< RMS horizontal error over the same fixes
  std::optional<double> efficiency;  ///< rms_m / pcrb_rms_m
  std::size_t fixes = 0;             ///< fixes at t >= burn_in_s that have a bound
};

/// metrics.json's measurement_at_truth of one estimator (every update, burn-in or not: the model's
/// calibration does not depend on the filter having converged).
nlohmann::ordered_json measurement_at_truth(const std::vector<nav::PcrbEpoch>& epochs);

/// Pairs each fix error at t >= burn_in_s with the bound at its stamp (or the last one before it) and
/// summarises both over those fixes. `epochs` and `errors` sorted by time.
PcrbSummary summarize_pcrb(const std::vector<nav::PcrbEpoch>& epochs, const std::vector<eval::ErrorSample>& errors,
                           double burn_in_s);

/// Computes the bound of every estimator named in `estimators` (metrics.json's object, keyed by name) along
/// the recorded run `rec` (the truth as `truth`, each estimator's fix errors in `errors`, all decoded once by
/// write_run_outputs) and adds pcrb_rms_m and efficiency to its entry. Throws std::runtime_error naming the
/// file on an unwritable CSV; a missing or unusable estimator configuration gives nulls instead.
void add_pcrb(const std::filesystem::path& run_dir, const RecordedRun& rec, const std::vector<TruthSample>& truth,
              const std::map<std::string, std::vector<eval::ErrorSample>>& errors, double burn_in_s,
              nlohmann::ordered_json& estimators);

}  // namespace terrlab::runner
