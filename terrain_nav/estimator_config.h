#pragma once
/// One entry of the scenario's `navigation:` list (DESIGN.md §7) as a plain struct, defaults in the
/// members, read and validated in one place (read_estimator_config), for example
///
///   navigation:
///     - {name: pmf, algorithm: pmf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true},
///        grid: {half_width_m: 200, cells: 201}, decimation: {min_interval_s: 2, sensors: {mbes: {min_spacing_m: 10}}}}
///
/// Every key with its type, default, unit, range and meaning: `terrlab scenario keys navigation` (declared
/// once in estimator_keys.cc, enum names in estimator_names.h; read_estimator_config reads only those).
///
/// Decimation is per sensor (issue 15): each sensor of the estimator has its own time decimation (its
/// last used ping), its own spatial memory of kept footprints and its own wild-point level, so a DVL ping
/// never blocks a multibeam ping nor a multibeam footprint a DVL one. The flat keys apply to every sensor;
/// `decimation.sensors.<name>` overrides any of them for one sensor (keys it leaves out keep the flat
/// values). A name there that is not one of the estimator's `sensors:` (or, with `sensors:` empty, of the
/// scenario's) is a configuration error naming the key.
///
/// Batches: with `batch_distance_m` > 0 a batch is complete at the first ping at which it holds at least
/// `batch_pings` pings AND the navigation solution has run at least `batch_distance_m` (path length
/// between its pings) since its first ping. For TERCOM (memoryless) the spatial decimation's memory never
/// reaches back past the first ping of the batch being thinned, so the previous batch's footprints cannot
/// starve a batch.
///
/// TERCOM's search window is centred on the navigation solution (never on its own last fix) and its half
/// width is a validation gate from the navigation's covariance at the batch's last ping:
/// min(grid.half_width_m, max(tercom.min_half_width_m, gate_k * sigma_max)), sigma_max the square root of
/// the largest eigenvalue of NavSolution cov_NE. For a Gaussian navigation error the truth is outside a
/// disc of radius k sigma_max with probability at most exp(-k^2/2): 3.4e-4 for the default k = 4. The
/// window keeps its `grid.cells` (finer cells when it is narrow).
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/config/config.h"

namespace terrlab::nav {

enum class Algorithm { kPmf2d, kPmf2dAdaptive, kPmf3d, kTercom, kPf2d, kPf3d };
/// Absolute depths or relative profiles (paper §V.D): the representative level removed.
enum class ProfileMode { kAbsolute, kRelativeMean, kRelativeMedian };
enum class MeasurementPdf { kGaussian, kStudentT };
/// What the beams' measurement model knows (beam_model.h): the sensor's cone and detection, the
/// footprint covariance through the slope, the DTM's representation error and the ping-common errors;
/// or the beam's axis only (the older model, kept to measure the difference).
enum class MeasurementModel { kSensor, kAxis };
enum class PointEstimate { kMmse, kMl };
enum class DriftConvolution { kAuto, kSeparable, kFft };
/// How grid filters ask the Map: one query_offsets lattice per beam (exact), or one shared lattice
/// interpolated per beam (streams; see pmf_likelihood.h), or chosen by cost.
enum class MapLookup { kAuto, kExact, kLattice };
enum class TercomMetric { kMad, kMsd };
enum class TercomCovariance { kPdf, kMlTheory };
/// What a recursive estimator offers an aided INS (issue 14): the information new since its last fix
/// (information_increment.h), its posterior for the INS to take as its horizontal position (feedback:
/// the estimator follows the INS's jump, docs/CLOSED_LOOP.md), or its posterior as if it were
/// independent (double counts; kept to measure that). Batch estimators (TERCOM) are independent
/// either way.
enum class AidingFix { kInformation, kFeedback, kPosterior };

const char* to_string(Algorithm a);
const char* to_string(ProfileMode m);
const char* to_string(AidingFix f);

struct DecimationConfig {
  double min_interval_s = 0.0;  ///< time: a ping closer than this to the last used one is dropped
  double min_spacing_m = 0.0;   ///< space: a footprint closer than this to a kept one is dropped
  double memory_s = 30.0;       ///< how long kept footprints block new ones
  bool enabled() const { return min_interval_s > 0 || min_spacing_m > 0; }
};

struct WildPointConfig {
  bool enabled = false;
  double k_sigma = 4.0;  ///< reject |residual - robust level| > k sigma
};

struct EstimatorConfig {
  std::string name = "pmf";
  Algorithm algorithm = Algorithm::kPmf2d;
  std::vector<std::string> sensors;
  std::uint64_t seed = 0;  ///< scenario seed (random streams "nav/<name>/...")

  double prior_std_m = 100.0;      ///< horizontal 1-sigma of the a priori position error
  double prior_depth_std_m = 2.0;  ///< depth error prior (3D filters)
  bool prior_from_nav = false;     ///< use the NavSolution's cov_NE instead of prior_std_m

  double half_width_m = 400.0;     ///< grid / search window half width (must be >= 3 prior sigma)
  int cells = 201;                 ///< cells per axis (pmf2d, pmf3d, tercom)
  double depth_half_width_m = 8.0; ///< pmf3d depth window (must be >= 3 prior depth sigma)
  int depth_cells = 17;

  ProfileMode profile = ProfileMode::kAbsolute;
  MeasurementPdf pdf = MeasurementPdf::kGaussian;
  double student_nu = 4.0;
  MeasurementModel measurement_model = MeasurementModel::kSensor;
  /// Sensor model: how long footprints an update used keep sharing DTM errors with new ones (beam_model.h 5).
  double shared_nodes_memory_s = 60.0;
  double extra_std_m = 0.0;  ///< added in quadrature to every beam (unmodelled errors)
  PointEstimate estimate = PointEstimate::kMmse;

  double drift_std_m_per_sqrt_s = 0.05;  ///< navigation error random walk, per axis
  double drift_pct_of_distance = 0.0;    ///< plus this percent of the distance run, per axis
  /// The drift from the navigation's own covariance growth between its samples (NavSolution cov_NE)
  /// instead of std_m_per_sqrt_s: the estimator then predicts the error the way the INS does, which the
  /// information increments handed back to it assume (information_increment.h).
  bool drift_from_nav = false;
  DriftConvolution convolution = DriftConvolution::kAuto;
  MapLookup map_lookup = MapLookup::kAuto;
  double lattice_max_spacing_m = 5.0;

  int batch_pings = 1;
  double batch_distance_m = 0.0;  ///< > 0: a batch also spans this much navigated track (see the header)
  DecimationConfig decimation;    ///< every sensor's decimation unless overridden
  /// decimation.sensors: per-sensor overrides, complete (keys left out there hold the flat values).
  std::map<std::string, DecimationConfig, std::less<>> sensor_decimation;
  /// The decimation of `sensor`'s pings: its override, or the flat one.
  const DecimationConfig& decimation_for(std::string_view sensor) const;
  /// Whether any sensor has spatial decimation.
  bool spatial_decimation() const;
  WildPointConfig wild_point;

  int adaptive_cells = 81;
  double adaptive_sigma_span = 5.0;
  double adaptive_min_cell_m = 0.25;

  int particles = 10000;
  double resample_ess = 0.5;      ///< resample when ESS < this fraction of the particles
  double noise_floor_m = 0.3;     ///< process-noise floor per update, per axis
  double roughening_k = 0.2;      ///< jitter after resampling, K of Gordon et al. 1993 (0 = none)

  TercomMetric tercom_metric = TercomMetric::kMad;
  TercomCovariance tercom_covariance = TercomCovariance::kPdf;
  double tercom_gate_k = 4.0;             ///< window half width = gate_k sigma_max of the navigation
  double tercom_min_half_width_m = 30.0;  ///< never narrower than this (an overconfident navigation)

  double converged_std_m = 15.0;  ///< CONVERGED when the largest 1-sigma is below this
  double diverged_chi2 = 9.0;     ///< DIVERGED when the mean chi2 per beam stays above this
  double snapshot_interval_s = 10.0;

  AidingFix aiding_fix = AidingFix::kFeedback;  ///< docs/CLOSED_LOOP.md: measured against the others
  double aiding_min_gain = 0.01;          ///< information: publish a direction once it gained this share of the posterior information
  double max_mass_outside_mode = 0.05;    ///< above: the fix is flagged multimodal (multimodality.h)

  /// Filter health (onboard TRN practice): when the fit of the last `health_window_updates` updates at
  /// the best hypothesis (sum of their beams' chi2) exceeds its chi-square quantile `health_probability`,
  /// the filter is lost and restarts from a prior as wide as the navigation's covariance.
  bool health_reinitialise = true;
  int health_window_updates = 20;
  double health_probability = 0.999;

  /// Whether pings of `sensor` are used (`sensors:` lists it, or is empty).
  bool uses_sensor(std::string_view sensor) const;
  /// Throws std::invalid_argument naming the field (e.g. a window under 3 prior sigma).
  void validate() const;
};

/// Reads one `navigation:` entry. Throws config::Error "FILE:LINE: key 'navigation.0.grid...': ..."
/// for unknown keys, wrong types, bad values, and a window smaller than 3 sigma of the prior.
/// `scenario_sensors`: the names of the scenario's `sensors:`, against which `decimation.sensors` keys
/// are checked when the entry's own `sensors:` is empty (none given: not checked then).
EstimatorConfig read_estimator_config(terrlab::config::Section entry, const std::vector<std::string>& scenario_sensors = {});

}  // namespace terrlab::nav
