#include "ins_bridge/ins_config.h"

#include <stdexcept>

#include "common/config/readers.h"
#include "common/core/rotations.h"
#include "ins_bridge/imu_errors.h"
#include "ins_bridge/ins_keys.h"

namespace terrlab::ins {
namespace {

/// A data-sheet unit of an IMU figure, which imu_errors.h keeps in SI: how a value is shown in it, and converted back.
struct SheetUnit {
  double (*shown)(double si);
  double (*si)(double sheet);
};

/// An IMU figure read in its data-sheet unit into `si`: absent, the value it has (the grade's).
void get_figure(config::Section& imu, std::string_view key, double& si, const SheetUnit& unit) {
  double v = unit.shown(si);
  imu.get(key, v);
  si = unit.si(v);
}

void read_imu(config::Section imu, InsConfig& cfg) {
  imu.get("grade", cfg.imu_grade);
  ImuErrorParams p = imu_grade(cfg.imu_grade);
  imu.get("rate_hz", cfg.strapdown.imu_rate_hz);
  /// Explicit parameters in data-sheet units override the grade (ranges of imu_errors.h validate()).
  const SheetUnit deg_per_h{deg_per_h_from_rps, rps_from_deg_per_h};
  const SheetUnit deg_per_sqrt_h{[](double x) { return x / rad_per_sqrt_s_from_deg_per_sqrt_h(1.0); },
                                 rad_per_sqrt_s_from_deg_per_sqrt_h};
  const SheetUnit ppm{[](double f) { return f * 1e6; }, fraction_from_ppm};
  const SheetUnit mg{[](double a) { return a / mps2_from_mg(1.0); }, mps2_from_mg};
  const SheetUnit mps_per_sqrt_h{[](double x) { return x * 60.0; }, mps_per_sqrt_s_from_mps_per_sqrt_h};
  get_figure(imu, "gyro_bias_deg_per_h", p.gyro_bias_rps, deg_per_h);
  get_figure(imu, "gyro_bias_instability_deg_per_h", p.gyro_bias_instability_rps, deg_per_h);
  imu.get("gyro_bias_tau_s", p.gyro_bias_tau_s);
  get_figure(imu, "arw_deg_per_sqrt_h", p.arw_rad_per_sqrt_s, deg_per_sqrt_h);
  get_figure(imu, "gyro_scale_factor_ppm", p.gyro_scale_factor, ppm);
  get_figure(imu, "accel_bias_mg", p.accel_bias_mps2, mg);
  get_figure(imu, "accel_bias_instability_mg", p.accel_bias_instability_mps2, mg);
  imu.get("accel_bias_tau_s", p.accel_bias_tau_s);
  get_figure(imu, "vrw_mps_per_sqrt_h", p.vrw_mps_per_sqrt_s, mps_per_sqrt_h);
  get_figure(imu, "accel_scale_factor_ppm", p.accel_scale_factor, ppm);
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    imu.fail("", e.what());
  }
  cfg.strapdown.imu = p;
  imu.finish();
}

/// The section of an aiding sensor (dvl, depth, heading, gnss) with the two keys every one of them has, enabled and
/// rate_hz, read into `aid`; the caller reads the sensor's own keys and finishes it.
template <class Aid>
config::Section read_aid(config::Section& ins, std::string_view name, Aid& aid) {
  config::Section s = ins.section(name);
  s.get("enabled", aid.enabled);
  s.get("rate_hz", aid.rate_hz);
  return s;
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

  DvlConfig& d = cfg.strapdown.dvl;
  auto dvl = read_aid(ins, "dvl", d);
  dvl.get("noise_std_mps", d.noise_std_mps);
  dvl.get("scale_factor_std", d.scale_factor);
  dvl.get("min_range_m", d.min_range_m);
  dvl.get("max_range_m", d.max_range_m);
  if (d.max_range_m < d.min_range_m) dvl.fail("max_range_m", "must be >= min_range_m");
  dvl.finish();

  PressureDepthConfig& p = cfg.strapdown.depth;
  auto depth = read_aid(ins, "depth", p);
  std::string formula = to_string(p.formula);
  depth.get("formula", formula);
  p.formula = *parse_depth_formula(formula);
  depth.get("noise_std_dbar", p.noise_std_dbar);
  depth.finish();

  HeadingReferenceConfig& h = cfg.strapdown.heading;
  auto heading = read_aid(ins, "heading", h);
  config::get_deg(heading, "noise_std_deg", h.noise_std_rad);
  heading.finish();

  GnssConfig& g = cfg.strapdown.gnss;
  auto gnss = read_aid(ins, "gnss", g);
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
