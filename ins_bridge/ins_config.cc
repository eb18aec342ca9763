#include "ins_bridge/ins_config.h"

#include <stdexcept>

#include "common/config/readers.h"
#include "common/core/rotations.h"
#include "ins_bridge/imu_errors.h"
#include "ins_bridge/ins_keys.h"

namespace terrlab::ins {
namespace {

void read_imu(config::Section imu, InsConfig& cfg) {
  imu.get("grade", cfg.imu_grade);
  ImuErrorParams p = imu_grade(cfg.imu_grade);
  imu.get("rate_hz", cfg.strapdown.imu_rate_hz);
  /// Explicit parameters in data-sheet units override the grade (ranges of imu_errors.h validate()).
  double v = deg_per_h_from_rps(p.gyro_bias_rps);
  imu.get("gyro_bias_deg_per_h", v);
  p.gyro_bias_rps = rps_from_deg_per_h(v);
  v = deg_per_h_from_rps(p.gyro_bias_instability_rps);
  imu.get("gyro_bias_instability_deg_per_h", v);
  p.gyro_bias_instability_rps = rps_from_deg_per_h(v);
  imu.get("gyro_bias_tau_s", p.gyro_bias_tau_s);
  v = p.arw_rad_per_sqrt_s / rad_per_sqrt_s_from_deg_per_sqrt_h(1.0);
  imu.get("arw_deg_per_sqrt_h", v);
  p.arw_rad_per_sqrt_s = rad_per_sqrt_s_from_deg_per_sqrt_h(v);
  v = p.gyro_scale_factor * 1e6;
  imu.get("gyro_scale_factor_ppm", v);
  p.gyro_scale_factor = fraction_from_ppm(v);
  v = p.accel_bias_mps2 / mps2_from_mg(1.0);
  imu.get("accel_bias_mg", v);
  p.accel_bias_mps2 = mps2_from_mg(v);
  v = p.accel_bias_instability_mps2 / mps2_from_mg(1.0);
  imu.get("accel_bias_instability_mg", v);
  p.accel_bias_instability_mps2 = mps2_from_mg(v);
  imu.get("accel_bias_tau_s", p.accel_bias_tau_s);
  v = p.vrw_mps_per_sqrt_s * 60.0;
  imu.get("vrw_mps_per_sqrt_h", v);
  p.vrw_mps_per_sqrt_s = mps_per_sqrt_s_from_mps_per_sqrt_h(v);
  v = p.accel_scale_factor * 1e6;
  imu.get("accel_scale_factor_ppm", v);
  p.accel_scale_factor = fraction_from_ppm(v);
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    imu.fail("", e.what());
  }
  cfg.strapdown.imu = p;
  imu.finish();
}

}  // namespace

InsConfig read_ins_config(config::Section section) {
  config::Section ins = section.with_keys(ins_keys());
  InsConfig cfg;
  std::string model = "strapdown";
  ins.get("model", model);
  cfg.model = model == "bias"          ? InsModelKind::kBias
              : model == "external"    ? InsModelKind::kExternal
              : model == "translation" ? InsModelKind::kTranslation
                                       : InsModelKind::kStrapdown;
  ins.get("aiding", cfg.aiding);
  if (cfg.model == InsModelKind::kTranslation && !cfg.aiding.empty()) {
    ins.fail("aiding", "model: translation fuses no fixes (it is the truth moved by a constant offset); use aiding: []");
  }
  ins.get("rate_hz", cfg.rate_hz);
  double gate = cfg.strapdown.gate_probability;
  ins.get("gate_probability", gate);
  cfg.strapdown.gate_probability = cfg.bias.gate_probability = gate;
  double history = cfg.strapdown.history_s;
  ins.get("history_s", history);
  cfg.strapdown.history_s = cfg.bias.history_s = history;

  read_imu(ins.section("imu"), cfg);

  auto initial = ins.section("initial");
  InitialUncertainty& u = cfg.strapdown.initial;
  initial.get("horizontal_std_m", u.horizontal_std_m);
  initial.get("depth_std_m", u.depth_std_m);
  initial.get("velocity_std_mps", u.velocity_std_mps);
  config::get_deg(initial, "roll_pitch_std_deg", u.roll_pitch_std_rad);
  config::get_deg(initial, "heading_std_deg", u.heading_std_rad);
  initial.finish();

  auto dvl = ins.section("dvl");
  DvlConfig& d = cfg.strapdown.dvl;
  dvl.get("enabled", d.enabled);
  dvl.get("rate_hz", d.rate_hz);
  dvl.get("noise_std_mps", d.noise_std_mps);
  dvl.get("scale_factor_std", d.scale_factor);
  dvl.get("min_range_m", d.min_range_m);
  dvl.get("max_range_m", d.max_range_m);
  if (d.max_range_m < d.min_range_m) dvl.fail("max_range_m", "must be >= min_range_m");
  dvl.finish();

  auto depth = ins.section("depth");
  PressureDepthConfig& p = cfg.strapdown.depth;
  depth.get("enabled", p.enabled);
  depth.get("rate_hz", p.rate_hz);
  std::string formula = to_string(p.formula);
  depth.get("formula", formula);
  p.formula = *parse_depth_formula(formula);
  depth.get("noise_std_dbar", p.noise_std_dbar);
  depth.finish();

  auto heading = ins.section("heading");
  HeadingReferenceConfig& h = cfg.strapdown.heading;
  heading.get("enabled", h.enabled);
  heading.get("rate_hz", h.rate_hz);
  config::get_deg(heading, "noise_std_deg", h.noise_std_rad);
  heading.finish();

  auto gnss = ins.section("gnss");
  GnssConfig& g = cfg.strapdown.gnss;
  gnss.get("enabled", g.enabled);
  gnss.get("rate_hz", g.rate_hz);
  gnss.get("noise_std_m", g.noise_std_m);
  gnss.get("max_depth_m", g.max_depth_m);
  gnss.finish();

  auto bias = ins.section("bias");
  BiasModelOptions& b = cfg.bias;
  config::get_deg(bias, "heading_bias_deg", b.heading_bias_rad);
  bias.get("surge_scale", b.surge_scale);
  bias.get("depth_bias_m", b.depth_bias_m);
  bias.get("random_walk_m_per_sqrt_s", b.random_walk_m_per_sqrt_s);
  config::get_deg(bias, "heading_std_deg", b.heading_std_rad);
  bias.get("surge_scale_std", b.surge_scale_std);
  bias.get("depth_std_m", b.depth_std_m);
  bias.get("initial_std_m", b.initial_std_m);
  bias.finish();

  auto translation = ins.section("translation");
  TranslationOptions& tr = cfg.translation;
  translation.get("north_m", tr.north_m);
  translation.get("east_m", tr.east_m);
  translation.get("down_m", tr.down_m);
  translation.get("horizontal_std_m", tr.horizontal_std_m);
  translation.get("depth_std_m", tr.depth_std_m);
  config::get_deg(translation, "attitude_std_deg", tr.attitude_std_rad);
  tr.history_s = history;
  translation.finish();

  auto external = ins.section("external");
  std::string csv;
  external.get("csv", csv);
  if (external.has("participant")) {
    external.require("participant", cfg.external_participant);
    config::check_name(external, "participant", cfg.external_participant);
  }
  if (cfg.model == InsModelKind::kExternal && csv.empty() == cfg.external_participant.empty()) {
    external.fail(csv.empty() ? "csv" : "participant",
                  "model: external needs exactly one of csv (a navigation log that ins_bridge replays) or participant "
                  "(a process you start that publishes NavSolution in the lockstep)");
  }
  cfg.external_csv = csv;
  external.finish();

  ins.finish();
  return cfg;
}

}  // namespace terrlab::ins
