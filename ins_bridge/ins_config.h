#pragma once

/// The scenario section `ins:` (DESIGN.md §7) as plain structs with their defaults, read and validated
/// in one place (common/config: every error names the key and its file:line).
///
///   ins:
///     model: strapdown            # bias | strapdown | external | translation
///     aiding: [pmf]               # estimators whose PositionFix is fused; [] = open loop
///     rate_hz: 10                 # NavSolution rate, 10..100
///     gate_probability: 0.999     # NIS gate of the fixes (χ², 2 dof)
///     history_s: 30               # how late a fix may arrive
///     imu:     {grade: tactical, rate_hz: 100, gyro_bias_deg_per_h: .., gyro_bias_instability_deg_per_h: ..,
///               gyro_bias_tau_s: .., arw_deg_per_sqrt_h: .., gyro_scale_factor_ppm: .., accel_bias_mg: ..,
///               accel_bias_instability_mg: .., accel_bias_tau_s: .., vrw_mps_per_sqrt_h: ..,
///               accel_scale_factor_ppm: ..}      # explicit values override the grade's
///     initial: {horizontal_std_m: 1, depth_std_m: 0.1, velocity_std_mps: 0.02, roll_pitch_std_deg: 0.05,
///               heading_std_deg: 0.5}
///     dvl:     {enabled: true, rate_hz: 5, noise_std_mps: 0.01, scale_factor_std: 0.001, min_range_m: 0.5,
///               max_range_m: 200}
///     depth:   {enabled: true, rate_hz: 1, formula: unesco1983, noise_std_dbar: 0.05}
///     heading: {enabled: false, rate_hz: 1, noise_std_deg: 0.5}
///     gnss:    {enabled: true, rate_hz: 1, noise_std_m: 3, max_depth_m: 0.5}
///     bias:    {heading_bias_deg: 0.5, surge_scale: 0.002, depth_bias_m: 0.2, random_walk_m_per_sqrt_s: 0.01,
///               heading_std_deg: 1, surge_scale_std: 0.005, depth_std_m: 0.3, initial_std_m: 1}
///     external: {csv: nav.csv}    # model: external (format in external_nav.h); relative to the scenario
///     translation: {north_m: 0, east_m: 0, down_m: 0, horizontal_std_m: 10, depth_std_m: 0.5,
///                   attitude_std_deg: 0.1}   # model: translation: the truth moved by a constant offset
///                                            # (TerrLab's simulator 2; aiding must be [])
///     external: {participant: nav_driver}   # or: a real INS; that lockstep participant (not started by
///                                 # terrlab) publishes NavSolution, and ins_bridge is not started

#include <filesystem>
#include <string>
#include <vector>

#include "common/config/config.h"
#include "ins_bridge/aided_ins.h"
#include "ins_bridge/bias_model.h"
#include "ins_bridge/translation_model.h"

namespace terrlab::ins {

enum class InsModelKind { kBias, kStrapdown, kExternal, kTranslation };

struct InsConfig {
  InsModelKind model = InsModelKind::kStrapdown;
  std::vector<std::string> aiding;
  double rate_hz = 10;
  std::string imu_grade = "tactical";
  AidedInsOptions strapdown;           ///< imu filled from the grade and the explicit keys
  BiasModelOptions bias;
  TranslationOptions translation;
  std::filesystem::path external_csv;  ///< model: external replayed from a log (this, or external_participant)
  std::string external_participant;    ///< model: external published by this participant (docs/DDS_CONTRACT.md, "Connecting real equipment")
};

/// Reads `ins` (absent keys keep their defaults, recorded for the resolved scenario), checks ranges,
/// and calls finish() on it and its subsections. Throws config::Error.
InsConfig read_ins_config(config::Section ins);

}  // namespace terrlab::ins
