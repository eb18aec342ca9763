#include "sensor_sim/sensor_keys.h"

namespace terrlab::sensor {

const config::KeyTable& sensor_keys() {
  using config::Check;
  using config::Key;
  static const config::KeyTable table("sensors[]", {
      Key::of<std::string>("name").required().doc("unique; the `sensor` field of its BathyPing and SensorInfo"),
      Key::of<std::string>("type").required().check(Check::choices({"altimeter", "sbe", "dvl", "multibeam"}))
          .doc("the instrument: beam layout and default beam width"),
      Key::of<std::string>("source").def("simulated").check(Check::choices({"simulated", "replay", "external"}))
          .doc("simulated by sensor_sim, replayed from replay.recording, or published by a participant you start"),
      Key::map("external").when("source", "external")
          .doc("the lockstep participant (not started by terrlab) that publishes this sensor's SensorInfo and BathyPing"),
      Key::of<std::string>("external.participant").required().doc("its participant name (letters, digits, _ - .)"),
      Key::of<double>("rate_hz", "Hz").def("1").check({0.0, 1000.0, true, false, {}})
          .doc("pings at t_j = j / rate_hz exactly (ns)"),
      Key::of<std::string>("geometry").def("range_b").check(Check::choices({"range_b", "vector_bm"}))
          .doc("range_b: range, azimuth, zenith in B; vector_bm: along, across, relative depth in BM"),
      Key::of<std::vector<double>>("lever_arm_m", "m").def("[0, 0, 0]")
          .doc("p_B_S: the sensor origin in B, 3 numbers, within the vehicle's length"),
      Key::of<std::vector<double>>("misalignment_deg", "deg").def("[0, 0, 0]").check(Check::range(-180.0, 180.0))
          .doc("R_B_S as ZYX Euler angles: roll, pitch, yaw"),
      Key::of<double>("max_range_m", "m").def("200").check({0.0, 12000.0, true, false, {}})
          .doc("a beam without a hit within it is invalid"),
      Key::of<double>("beam_width_deg", "deg").def_note("by type").check({0.0, 60.0, false, true, {}})
          .doc("full -3 dB cone width of one beam (altimeter 10, sbe 8, dvl 3, multibeam 1.5)"),
      Key::of<int>("rays_per_beam").def("1").check(Check::range(1, 1024))
          .doc("rays traced over each beam's cone (rings and sectors); 1: a sharp beam"),
      Key::of<std::string>("detection").def("closest").check(Check::choices({"closest", "centre_of_gravity"}))
          .doc("closest hit of the cone (leading edge) or its energy-weighted centre"),
      Key::of<double>("beam_angle_deg", "deg").def("25").check({0.0, 60.0, true, false, {}}).when("type", "dvl")
          .doc("dvl: angle of each Janus beam from the sensor z axis"),
      Key::of<double>("rotation_deg", "deg").def("45").check(Check::range(-360.0, 360.0)).when("type", "dvl")
          .doc("dvl: azimuth of the first beam about the sensor z axis"),
      Key::of<int>("beam_count").def("256").check(Check::range(1, 4096)).when("type", "multibeam")
          .doc("multibeam: beams across the swath"),
      Key::of<double>("swath_deg", "deg").def("120").check(Check::range(0.0, 170.0)).when("type", "multibeam")
          .doc("multibeam: full across-track opening"),
      Key::of<std::string>("spacing").def("equiangular").check(Check::choices({"equiangular", "equidistant"}))
          .when("type", "multibeam").doc("multibeam: beams at equal angles, or equally spaced on a flat seabed"),
      Key::of<double>("sound_speed_mps", "m/s").def("1500").check(Check::range(1300.0, 1700.0))
          .doc("constant sound speed (without svp)"),
      Key::map("svp").doc("layered sound-velocity profile: speed linear in depth between its points, bent rays"),
      Key::of<std::vector<double>>("svp.depth_m", "m").required().check(Check::range(0.0, 12000.0))
          .doc("the profile's depths, increasing"),
      Key::of<std::vector<double>>("svp.speed_mps", "m/s").required().check(Check::range(1300.0, 1700.0))
          .doc("the sound speed at each depth"),
      Key::map("error").doc("the range and angle errors (sensor_sim/error_model.h)"),
      Key::of<std::string>("error.model").def("generic").check(Check::choices({"generic", "hare1995"}))
          .doc("generic (TerrLab paper eq. (9)) or hare1995 (multibeam only)"),
      Key::of<double>("error.range_std_pct", "%").def("0.2").check(Check::range(0.0, 100.0))
          .doc("sigma_r as a percentage of the range"),
      Key::of<double>("error.angle_std_pct", "%").def("5").check(Check::range(0.0, 100.0))
          .doc("sigma_alpha = sigma_beta as a percentage of the beam width"),
      Key::of<double>("error.incidence_gain").def("0").check(Check::range(0.0, 100.0))
          .doc("incidence-dependent range noise: sigma_r *= sqrt(1 + gain tan^2(incidence))"),
      Key::of<double>("error.outlier_rate").def("0").check(Check::range(0.0, 1.0))
          .doc("probability of a wild range, per beam"),
      Key::of<double>("error.no_detection_prob").def("0").check(Check::range(0.0, 1.0))
          .doc("probability that a beam that hit is reported invalid"),
      Key::of<double>("error.range_resolution_m", "m").def("0.02").check(Check::range(0.0, 10.0))
          .doc("hare1995: range sampling, c / (2 f_s)"),
      Key::of<double>("error.phase_switch_deg", "deg").def("12").check(Check::range(0.0, 80.0))
          .doc("hare1995: amplitude detection inside this beam angle, phase detection outside"),
      Key::of<double>("error.pulse_length_s", "s").def("0.00015").check(Check::range(0.0, 0.1))
          .doc("hare1995: transmit pulse length"),
  });
  return table;
}

}  // namespace terrlab::sensor
