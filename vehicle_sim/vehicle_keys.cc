#include "vehicle_sim/vehicle_keys.h"

namespace terrlab::vehicle {

const config::KeyTable& vehicle_keys() {
  using config::Check;
  using config::Key;
  const Check offset_m = Check::range(-1e5, 1e5);
  const Check angle_deg = Check::range(-360, 360);
  const Check current_mps = Check::range(-5, 5);
  static const config::KeyTable table("vehicle", {
      Key::of<std::string>("model").def("remus100")
          .doc("the vehicle file <model>.yaml in $TERRLAB_VEHICLE_DIR, beside terrlab (vehicles/) or the source tree"),
      Key::of<std::string>("file").file().doc("an explicit vehicle file instead (relative to the YAML file it is read from)"),
      Key::map("start").doc("the initial state"),
      Key::of<double>("start.lat_deg", "deg").check(Check::range(-89, 89))
          .doc("geodetic start, with lon_deg (instead of north_m/east_m)"),
      Key::of<double>("start.lon_deg", "deg").check(Check::range(-180, 180))
          .doc("geodetic start, with lat_deg"),
      Key::of<double>("start.north_m", "m").def("0").check(offset_m).doc("start north of the terrain centre"),
      Key::of<double>("start.east_m", "m").def("0").check(offset_m).doc("start east of the terrain centre"),
      Key::of<double>("start.depth_m", "m").def("10").check(Check::range(0, 11000)).doc("start depth"),
      Key::of<double>("start.heading_deg", "deg").def("0").check(angle_deg).doc("start heading from north"),
      Key::of<double>("start.speed_mps", "m/s").def("1.5").check(Check::range(0, 5)).doc("start surge speed"),
      Key::map("guidance").doc("the autopilot: what it steers on, the depth or altitude, the path"),
      Key::of<std::string>("guidance.steer_on").def("nav").check(Check::choices({"nav", "truth"}))
          .doc("steer on the NavSolution (what the vehicle believes) or on the truth"),
      Key::of<double>("guidance.depth_m", "m").check(Check::range(0, 11000))
          .doc("hold this depth (not with altitude_m; neither: the start depth)"),
      Key::of<double>("guidance.altitude_m", "m").check(Check::range(1, 1000))
          .doc("hold this altitude above the seabed, as the vehicle's altimeter measures it"),
      Key::of<double>("guidance.speed_mps", "m/s").def("1.5").check(Check::range(0.2, 5)).doc("commanded speed"),
      Key::list("guidance.waypoints").doc("path points from the terrain centre (not with lawnmower; none: hold the start heading)"),
      Key::of<double>("guidance.waypoints[].north_m", "m").required().check(offset_m).doc("north of the terrain centre"),
      Key::of<double>("guidance.waypoints[].east_m", "m").required().check(offset_m).doc("east of the terrain centre"),
      Key::map("guidance.lawnmower").doc("a survey pattern of parallel legs (not with waypoints)"),
      Key::of<double>("guidance.lawnmower.north_m", "m").def("0").check(offset_m).doc("first corner, north of the terrain centre"),
      Key::of<double>("guidance.lawnmower.east_m", "m").def("0").check(offset_m).doc("first corner, east of the terrain centre"),
      Key::of<double>("guidance.lawnmower.heading_deg", "deg").def("0").check(angle_deg).doc("heading of the first leg"),
      Key::of<double>("guidance.lawnmower.leg_length_m", "m").def("400").check(Check::range(1, 1e5)).doc("length of a leg"),
      Key::of<double>("guidance.lawnmower.spacing_m", "m").def("50").check(Check::range(1, 1e4)).doc("distance between legs"),
      Key::of<int>("guidance.lawnmower.legs").def("4").check(Check::range(1, 10000)).doc("number of legs"),
      Key::of<std::string>("guidance.lawnmower.turn").def("starboard").check(Check::choices({"starboard", "port"}))
          .doc("side of the first turn"),
      Key::of<double>("guidance.lookahead_m", "m").def("10").check(Check::range(1, 1000))
          .doc("line-of-sight lookahead distance (los_guidance.h)"),
      Key::of<double>("guidance.acceptance_radius_m", "m").def("10").check(Check::range(0.5, 1000))
          .doc("a path point is reached within this distance (or when passed along the track)"),
      Key::of<double>("guidance.integral_gain").def("0").check(Check::range(0, 10))
          .doc("integral LOS gain against sideslip (0: plain LOS)"),
      Key::of<double>("guidance.altimeter_noise_std_m", "m").def("0").check(Check::range(0, 100))
          .doc("noise of the altitude the vehicle measures"),
      Key::of<double>("guidance.altitude_filter_s", "s").def("2").check(Check::range(0, 600))
          .doc("time constant of the seabed-depth filter in altitude mode"),
      Key::map("current").doc("the water current (ocean_current.h): constant, or a profile by depth"),
      Key::of<double>("current.north_mps", "m/s").def("0").check(current_mps).doc("constant current, north"),
      Key::of<double>("current.east_mps", "m/s").def("0").check(current_mps).doc("constant current, east"),
      Key::list("current.profile").doc("the current by depth, instead of north_mps/east_mps"),
      Key::of<double>("current.profile[].depth_m", "m").required().check(Check::range(0, 11000))
          .doc("depth of this node; depths increase"),
      Key::of<double>("current.profile[].north_mps", "m/s").required().check(current_mps).doc("current north at that depth"),
      Key::of<double>("current.profile[].east_mps", "m/s").required().check(current_mps).doc("current east at that depth"),
      Key::map("dynamics").doc("the 6-DOF rigid-body integration"),
      Key::of<double>("dynamics.rate_hz", "Hz").def("100").check(Check::range(1, 10000))
          .doc("integration rate; 1e9 / rate_hz must be a whole number of ns"),
      Key::map("trajectory")
          .doc("the true motion read from files instead of the dynamics (trajectory_file.h); no waypoints or lawnmower"),
      Key::of<std::string>("trajectory.position_csv").required().file()
          .doc("columns time_s, lat_deg, lon_deg, depth_m (relative to the YAML file)"),
      Key::of<std::string>("trajectory.attitude_csv").required().file()
          .doc("columns time_s, roll_deg, pitch_deg, heading_deg (relative to the YAML file)"),
      Key::of<double>("trajectory.start_time_s", "s").check(Check::range(-1e12, 1e12))
          .doc("trajectory time of simulation time 0 (absent: where both files have begun)"),
      Key::of<double>("trajectory.max_gap_s", "s").def("5").check(Check::positive())
          .doc("a longer gap between samples of either file is an error"),
  });
  return table;
}

}  // namespace terrlab::vehicle
