#include "ins_bridge/ins_keys.h"

#include <string>
#include <utility>

#include "ins_bridge/imu_errors.h"

namespace terrlab::ins {

const config::KeyTable& ins_keys() {
  using config::Check;
  using config::Key;
  const Check rate_hz = Check::range(0.01, 100);
  // An IMU figure in data-sheet units: absent, the grade's value (imu_errors.h); given, it overrides the grade.
  auto grade_figure = [](const std::string& name, std::string unit, Check range) {
    return Key::of<double>("imu." + name, std::move(unit)).def_note("the grade's").check(std::move(range));
  };
  static const config::KeyTable table("ins", {
      Key::of<std::string>("model").def("strapdown").check(Check::choices({"bias", "strapdown", "external", "translation"}))
          .doc("bias model, strapdown IMU + error-state Kalman filter, a log or a real INS, or the truth translated"),
      Key::of<std::vector<std::string>>("aiding").def("[]")
          .doc("estimators whose PositionFix the INS fuses; []: open loop"),
      Key::of<double>("rate_hz", "Hz").def("10").check(Check::range(10, 100)).doc("NavSolution rate"),
      Key::of<double>("gate_probability").def("0.999").check({0.5, 1.0 - 1e-12, false, false, {}})
          .doc("NIS gate of the fixes (chi-square, 2 dof)"),
      Key::of<double>("history_s", "s").def("30").check(Check::range(0.1, 600))
          .doc("how late a fix may arrive and still be fused"),
      Key::map("imu").doc("strapdown: the IMU's errors (imu_errors.h), from a grade; explicit values override it"),
      Key::of<std::string>("imu.grade").def("tactical").check(Check::choices(imu_grade_names()))
          .doc("typical figures of an IMU class"),
      Key::of<double>("imu.rate_hz", "Hz").def("100").check(Check::range(1, 2000)).doc("IMU rate"),
      grade_figure("gyro_bias_deg_per_h", "deg/h", Check::range(0, 36000)).doc("gyro turn-on bias sigma per axis"),
      grade_figure("gyro_bias_instability_deg_per_h", "deg/h", Check::range(0, 36000))
          .doc("gyro bias instability (Gauss-Markov sigma)"),
      grade_figure("gyro_bias_tau_s", "s", Check::range(1, 1e7)).doc("gyro bias correlation time"),
      grade_figure("arw_deg_per_sqrt_h", "deg/sqrt(h)", Check::range(0, 100)).doc("angle random walk"),
      grade_figure("gyro_scale_factor_ppm", "ppm", Check::range(0, 100000)).doc("gyro scale factor sigma per axis"),
      grade_figure("accel_bias_mg", "mg", Check::range(0, 1000)).doc("accelerometer turn-on bias sigma per axis"),
      grade_figure("accel_bias_instability_mg", "mg", Check::range(0, 1000))
          .doc("accelerometer bias instability (Gauss-Markov sigma)"),
      grade_figure("accel_bias_tau_s", "s", Check::range(1, 1e7)).doc("accelerometer bias correlation time"),
      grade_figure("vrw_mps_per_sqrt_h", "m/s/sqrt(h)", Check::range(0, 10)).doc("velocity random walk"),
      grade_figure("accel_scale_factor_ppm", "ppm", Check::range(0, 100000)).doc("accelerometer scale factor sigma per axis"),
      Key::map("initial").doc("strapdown: the initial error sigmas (drawn, and the filter's P0)"),
      Key::of<double>("initial.horizontal_std_m", "m").def("1").check(Check::range(0, 1e5)).doc("horizontal position, per axis"),
      Key::of<double>("initial.depth_std_m", "m").def("0.1").check(Check::range(0, 1e4)).doc("depth"),
      Key::of<double>("initial.velocity_std_mps", "m/s").def("0.02").check(Check::range(0, 100)).doc("velocity, per axis"),
      Key::of<double>("initial.roll_pitch_std_deg", "deg").def("0.0498473").check(Check::range(0, 30)).doc("roll and pitch"),
      Key::of<double>("initial.heading_std_deg", "deg").def("0.498473").check(Check::range(0, 180)).doc("heading"),
      Key::map("dvl").doc("strapdown: the DVL velocity aiding"),
      Key::of<bool>("dvl.enabled").def("true").doc("fuse DVL velocities"),
      Key::of<double>("dvl.rate_hz", "Hz").def("5").check(rate_hz).doc("velocity rate"),
      Key::of<double>("dvl.noise_std_mps", "m/s").def("0.01").check({0.0, 10.0, true, false, {}})
          .doc("white noise per beam-frame axis"),
      Key::of<double>("dvl.scale_factor_std").def("0.001").check(Check::range(0, 0.1))
          .doc("sigma of the run's scale factor error (a fraction, drawn once)"),
      Key::of<double>("dvl.min_range_m", "m").def("0.5").check(Check::range(0, 1e4)).doc("bottom lock from this altitude"),
      Key::of<double>("dvl.max_range_m", "m").def("200").check(Check::range(0, 1e4)).doc("bottom lock up to this altitude"),
      Key::map("depth").doc("strapdown: the pressure depth aiding"),
      Key::of<bool>("depth.enabled").def("true").doc("fuse pressure depths"),
      Key::of<double>("depth.rate_hz", "Hz").def("1").check(rate_hz).doc("depth rate"),
      Key::of<std::string>("depth.formula").def("unesco1983").check(Check::choices({"unesco1983", "saunders1981"}))
          .doc("pressure to depth (depth_formula.h)"),
      Key::of<double>("depth.noise_std_dbar", "dbar").def("0.05").check({0.0, 100.0, true, false, {}}).doc("pressure noise"),
      Key::map("heading").doc("strapdown: a heading reference (compass) aiding"),
      Key::of<bool>("heading.enabled").def("false").doc("fuse headings"),
      Key::of<double>("heading.rate_hz", "Hz").def("1").check(rate_hz).doc("heading rate"),
      Key::of<double>("heading.noise_std_deg", "deg").def("0.498473").check({0.0, 90.0, true, false, {}}).doc("heading noise"),
      Key::map("gnss").doc("strapdown: GNSS fixes at the surface"),
      Key::of<bool>("gnss.enabled").def("true").doc("fuse GNSS fixes"),
      Key::of<double>("gnss.rate_hz", "Hz").def("1").check(rate_hz).doc("fix rate"),
      Key::of<double>("gnss.noise_std_m", "m").def("3").check({0.0, 1000.0, true, false, {}}).doc("noise per horizontal axis"),
      Key::of<double>("gnss.max_depth_m", "m").def("0.5").check(Check::range(0, 100)).doc("fixes only when shallower"),
      Key::map("bias").doc("model bias: dead reckoning with constant errors (bias_model.h)"),
      Key::of<double>("bias.heading_bias_deg", "deg").def("0.498473").check(Check::range(-180, 180))
          .doc("the heading bias applied"),
      Key::of<double>("bias.surge_scale").def("0.002").check(Check::range(-0.5, 0.5)).doc("the speed scale error applied"),
      Key::of<double>("bias.depth_bias_m", "m").def("0.2").check(Check::range(-1000, 1000)).doc("the depth bias applied"),
      Key::of<double>("bias.random_walk_m_per_sqrt_s", "m/sqrt(s)").def("0.01").check(Check::range(0, 100))
          .doc("position random walk"),
      Key::of<double>("bias.heading_std_deg", "deg").def("1.002676").check(Check::range(0, 180))
          .doc("the heading bias sigma the model believes"),
      Key::of<double>("bias.surge_scale_std").def("0.005").check(Check::range(0, 0.5))
          .doc("the speed scale sigma the model believes"),
      Key::of<double>("bias.depth_std_m", "m").def("0.3").check(Check::range(0, 1000)).doc("the reported depth sigma"),
      Key::of<double>("bias.initial_std_m", "m").def("1").check(Check::range(0, 1e5))
          .doc("initial horizontal sigma (no initial error is applied)"),
      Key::map("translation").doc("model translation: the truth moved by a constant offset (TerrLab's simulator 2)"),
      Key::of<double>("translation.north_m", "m").def("0").check(Check::range(-1e5, 1e5)).doc("the offset north"),
      Key::of<double>("translation.east_m", "m").def("0").check(Check::range(-1e5, 1e5)).doc("the offset east"),
      Key::of<double>("translation.down_m", "m").def("0").check(Check::range(-1e4, 1e4)).doc("the offset down"),
      Key::of<double>("translation.horizontal_std_m", "m").def("10").check(Check::range(0, 1e5))
          .doc("the declared sigma of the north and east offsets"),
      Key::of<double>("translation.depth_std_m", "m").def("0.5").check(Check::range(0, 1e4))
          .doc("the declared depth sigma"),
      Key::of<double>("translation.attitude_std_deg", "deg").def("0.0974028").check(Check::range(0, 180))
          .doc("the declared roll, pitch and heading sigma (the attitude is the truth's)"),
      Key::map("external").doc("model external: where the navigation comes from (exactly one of csv, participant)"),
      Key::of<std::string>("external.csv").def("\"\"").file()
          .doc("a navigation log that ins_bridge replays (external_nav.h; relative to the scenario)"),
      Key::of<std::string>("external.participant")
          .doc("a real INS: that lockstep participant (not started by terrlab) publishes NavSolution"),
  });
  return table;
}

}  // namespace terrlab::ins
