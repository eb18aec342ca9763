#include "terrain_nav/estimator_config.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "terrain_nav/estimator_keys.h"
#include "terrain_nav/estimator_names.h"

namespace terrlab::nav {
namespace {

using namespace names;  // the enum name lists (estimator_names.h)

template <class E, std::size_t N>
void get_enum(config::Section& s, std::string_view key, E& value, const Names<E> (&names)[N]) {
  std::string text;
  for (const auto& n : names) {
    if (n.value == value) text = n.name;
  }
  s.get(key, text);  // the table's choices are these names (estimator_keys.cc)
  for (const auto& n : names) {
    if (text == n.name) value = n.value;
  }
}

/// The decimation keys: the same three in decimation: and in each of its per-sensor overrides.
void read_decimation(config::Section& s, DecimationConfig& d) {
  s.get("min_interval_s", d.min_interval_s);
  s.get("min_spacing_m", d.min_spacing_m);
  s.get("memory_s", d.memory_s);
}

}  // namespace

const char* to_string(Algorithm a) { return name_of(a, kAlgorithms); }
const char* to_string(ProfileMode m) { return name_of(m, kProfiles); }
const char* to_string(AidingFix f) { return name_of(f, kAidingFixes); }

bool EstimatorConfig::uses_sensor(std::string_view sensor) const {
  return sensors.empty() || std::find(sensors.begin(), sensors.end(), sensor) != sensors.end();
}

const DecimationConfig& EstimatorConfig::decimation_for(std::string_view sensor) const {
  const auto it = sensor_decimation.find(sensor);
  return it == sensor_decimation.end() ? decimation : it->second;
}

bool EstimatorConfig::spatial_decimation() const {
  if (decimation.min_spacing_m > 0) return true;
  return std::any_of(sensor_decimation.begin(), sensor_decimation.end(),
                     [](const auto& kv) { return kv.second.min_spacing_m > 0; });
}

void EstimatorConfig::validate() const {
  auto fail = [&](const std::string& what) { throw std::invalid_argument("estimator '" + name + "': " + what); };
  if (name.empty()) fail("empty name");
  const bool windowed = algorithm != Algorithm::kPf2d && algorithm != Algorithm::kPf3d;
  if (windowed && half_width_m < 3.0 * prior_std_m && !prior_from_nav) {
    fail("grid.half_width_m " + std::to_string(half_width_m) + " is smaller than 3 sigma of the prior (" +
         std::to_string(3.0 * prior_std_m) + " m)");
  }
  if (algorithm == Algorithm::kPmf3d && depth_half_width_m < 3.0 * prior_depth_std_m) {
    fail("grid.depth_half_width_m " + std::to_string(depth_half_width_m) + " is smaller than 3 sigma of the depth prior (" +
         std::to_string(3.0 * prior_depth_std_m) + " m)");
  }
  if (cells < 3 || depth_cells < 3 || adaptive_cells < 3) fail("cells must be >= 3");
  if (prior_std_m <= 0 || half_width_m <= 0) fail("prior std and window must be positive");
  if (particles < 1) fail("particles.count must be >= 1");
  if (batch_pings < 1) fail("batch_pings must be >= 1");
  if (!(batch_distance_m >= 0)) fail("batch_distance_m must be >= 0");
  if (!(tercom_gate_k > 0) || !(tercom_min_half_width_m > 0)) fail("tercom.gate_k and tercom.min_half_width_m must be positive");
}

EstimatorConfig read_estimator_config(config::Section section, const std::vector<std::string>& scenario_sensors) {
  config::Section entry = section.with_keys(estimator_keys());
  EstimatorConfig c;
  entry.require("name", c.name);
  get_enum(entry, "algorithm", c.algorithm, kAlgorithms);
  entry.get("sensors", c.sensors);
  config::Section prior = entry.section("prior");
  prior.get("std_m", c.prior_std_m);
  prior.get("depth_std_m", c.prior_depth_std_m);
  prior.get("from_nav", c.prior_from_nav);
  config::Section grid = entry.section("grid");
  grid.get("half_width_m", c.half_width_m);
  grid.get("cells", c.cells);
  grid.get("depth_half_width_m", c.depth_half_width_m);
  grid.get("depth_cells", c.depth_cells);
  get_enum(entry, "profile", c.profile, kProfiles);
  config::Section meas = entry.section("measurement");
  get_enum(meas, "model", c.measurement_model, kMeasurementModels);
  meas.get("shared_nodes_memory_s", c.shared_nodes_memory_s);
  get_enum(meas, "pdf", c.pdf, kPdfs);
  meas.get("student_nu", c.student_nu);
  meas.get("extra_std_m", c.extra_std_m);
  get_enum(entry, "estimate", c.estimate, kEstimates);
  config::Section drift = entry.section("drift");
  drift.get("std_m_per_sqrt_s", c.drift_std_m_per_sqrt_s);
  drift.get("pct_of_distance", c.drift_pct_of_distance);
  drift.get("from_nav", c.drift_from_nav);
  get_enum(drift, "convolution", c.convolution, kConvolutions);
  get_enum(entry, "map_lookup", c.map_lookup, kLookups);
  entry.get("lattice_max_spacing_m", c.lattice_max_spacing_m);
  entry.get("batch_pings", c.batch_pings);
  entry.get("batch_distance_m", c.batch_distance_m);
  config::Section dec = entry.section("decimation");
  read_decimation(dec, c.decimation);
  config::Section per_sensor = dec.section("sensors");
  for (const std::string& sensor : per_sensor.keys()) {
    const std::vector<std::string>& known = c.sensors.empty() ? scenario_sensors : c.sensors;
    if (!known.empty() && std::find(known.begin(), known.end(), sensor) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      per_sensor.fail(sensor, std::string(c.sensors.empty() ? "no sensor of that name in the scenario's sensors ("
                                                            : "not one of the estimator's sensors (") +
                                  list + ")");
    }
    DecimationConfig d = c.decimation;
    config::Section s = per_sensor.section(sensor);
    read_decimation(s, d);
    s.finish();
    c.sensor_decimation.emplace(sensor, d);
  }
  config::Section wp = entry.section("wild_point");
  wp.get("enabled", c.wild_point.enabled);
  wp.get("k_sigma", c.wild_point.k_sigma);
  config::Section ad = entry.section("adaptive");
  ad.get("cells", c.adaptive_cells);
  ad.get("sigma_span", c.adaptive_sigma_span);
  ad.get("min_cell_m", c.adaptive_min_cell_m);
  config::Section pf = entry.section("particles");
  pf.get("count", c.particles);
  pf.get("resample_ess", c.resample_ess);
  pf.get("noise_floor_m", c.noise_floor_m);
  pf.get("roughening_k", c.roughening_k);
  config::Section tc = entry.section("tercom");
  get_enum(tc, "metric", c.tercom_metric, kMetrics);
  get_enum(tc, "covariance", c.tercom_covariance, kTercomCovs);
  tc.get("gate_k", c.tercom_gate_k);
  tc.get("min_half_width_m", c.tercom_min_half_width_m);
  config::Section st = entry.section("status");
  st.get("converged_std_m", c.converged_std_m);
  st.get("diverged_chi2", c.diverged_chi2);
  entry.get("snapshot_interval_s", c.snapshot_interval_s);
  config::Section aid = entry.section("aiding");
  get_enum(aid, "fix", c.aiding_fix, kAidingFixes);
  aid.get("min_gain", c.aiding_min_gain);
  aid.get("max_mass_outside_mode", c.max_mass_outside_mode);
  config::Section health = entry.section("health");
  health.get("reinitialise", c.health_reinitialise);
  health.get("window_updates", c.health_window_updates);
  health.get("probability", c.health_probability);
  for (auto* s : {&prior, &grid, &meas, &drift, &per_sensor, &dec, &wp, &ad, &pf, &tc, &st, &aid, &health}) s->finish();
  entry.finish();
  const bool windowed = c.algorithm != Algorithm::kPf2d && c.algorithm != Algorithm::kPf3d;
  if (windowed && !c.prior_from_nav && c.half_width_m < 3.0 * c.prior_std_m) {
    grid.fail("half_width_m", "window half width " + std::to_string(c.half_width_m) +
                                  " m is smaller than 3 sigma of the prior (prior.std_m " + std::to_string(c.prior_std_m) +
                                  " -> " + std::to_string(3.0 * c.prior_std_m) + " m)");
  }
  if (c.algorithm == Algorithm::kPmf3d && c.depth_half_width_m < 3.0 * c.prior_depth_std_m) {
    grid.fail("depth_half_width_m", "depth window " + std::to_string(c.depth_half_width_m) +
                                        " m is smaller than 3 sigma of the depth prior (" +
                                        std::to_string(3.0 * c.prior_depth_std_m) + " m)");
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    entry.fail("name", e.what());
  }
  return c;
}

}  // namespace terrlab::nav
