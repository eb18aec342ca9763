#include "vehicle_sim/vehicle_config.h"

#include <cmath>
#include <cstdlib>

#include "common/config/readers.h"
#include "common/core/rotations.h"
#include "vehicle_sim/vehicle_keys.h"

namespace terrlab::vehicle {
namespace {

using config::Section;

/// The folder of the YAML file a "file:line" location names ("" for --set or unnamed documents).
std::filesystem::path folder_of(const std::string& where) {
  const auto colon = where.rfind(':');
  if (where.rfind("--set", 0) == 0 || colon == std::string::npos) return std::filesystem::current_path();
  const std::filesystem::path file = where.substr(0, colon);
  return std::filesystem::exists(file) ? std::filesystem::absolute(file).parent_path() : std::filesystem::current_path();
}

/// The file `value` of `key` names (relative to the YAML file the key is in), which must exist; absolute.
std::filesystem::path existing_file(const Section& s, std::string_view key, const std::string& value,
                                    const std::string& what) {
  std::filesystem::path p(value);
  if (p.is_relative()) p = folder_of(s.where(key)) / p;
  if (!std::filesystem::exists(p)) s.fail(key, "no such " + what + " file: " + p.string());
  return std::filesystem::absolute(p);
}

}  // namespace

std::int64_t VehicleConfig::period_ns() const { return std::llround(1e9 / rate_hz); }

VehicleConfig read_vehicle_config(Section section) {
  Section v = section.with_keys(vehicle_keys());
  VehicleConfig c;
  v.get("model", c.model);
  c.model_where = v.where("model") + ": key '" + (v.path().empty() ? "" : v.path() + ".") + "model'";
  if (!config::is_name(c.model)) v.fail("model", "must be a vehicle name (letters, digits, '_', '-', '.'), got '" + c.model + "'");
  if (v.has("file")) {
    std::string f;
    v.get("file", f);
    c.file = existing_file(v, "file", f, "vehicle");
  }
  {
    auto s = v.section("start");
    StartConfig& st = c.start;
    st.where = s.where();
    const bool geo = s.has("lat_deg") || s.has("lon_deg");
    const bool local = s.has("north_m") || s.has("east_m");
    if (geo && local) s.fail(s.has("lat_deg") ? "lat_deg" : "lon_deg", "give lat_deg/lon_deg or north_m/east_m, not both");
    if (geo) {
      s.require("lat_deg", st.lat_deg);
      s.require("lon_deg", st.lon_deg);
    } else {
      double n = 0, e = 0;
      s.get("north_m", n);
      s.get("east_m", e);
      st.north_m = n;
      st.east_m = e;
    }
    s.get("depth_m", st.depth_m);
    s.get("heading_deg", st.heading_deg);
    s.get("speed_mps", st.speed_mps);
    s.finish();
  }
  {
    auto s = v.section("guidance");
    GuidanceConfig& g = c.guidance;
    std::string steer = "nav";
    s.get("steer_on", steer);
    g.steer_on = steer == "truth" ? SteerOn::kTruth : SteerOn::kNav;
    if (s.has("depth_m") && s.has("altitude_m")) s.fail("altitude_m", "give depth_m or altitude_m, not both");
    s.get("depth_m", g.depth_m);
    s.get("altitude_m", g.altitude_m);
    s.get("speed_mps", g.speed_mps);
    config::read_entries(s.list("waypoints"), g.waypoints, [](Section& w, Waypoint& p) {
      w.require("north_m", p.north_m);
      w.require("east_m", p.east_m);
    });
    if (s.has("lawnmower")) {
      if (!g.waypoints.empty()) s.fail("lawnmower", "give waypoints or lawnmower, not both");
      auto l = s.section("lawnmower");
      LawnmowerPattern lm;
      l.get("north_m", lm.first_corner.north_m);
      l.get("east_m", lm.first_corner.east_m);
      config::get_deg(l, "heading_deg", lm.heading_rad);
      l.get("leg_length_m", lm.leg_length_m);
      l.get("spacing_m", lm.spacing_m);
      l.get("legs", lm.legs);
      std::string turn = "starboard";
      l.get("turn", turn);
      lm.to_starboard = turn == "starboard";
      l.finish();
      g.lawnmower = lm;
    }
    s.get("lookahead_m", g.lookahead_m);
    s.get("acceptance_radius_m", g.acceptance_radius_m);
    s.get("integral_gain", g.integral_gain);
    s.get("altimeter_noise_std_m", g.altimeter_noise_std_m);
    s.get("altitude_filter_s", g.altitude_filter_s);
    s.finish();
  }
  {
    auto s = v.section("current");
    s.get("north_mps", c.current.north_mps);
    s.get("east_mps", c.current.east_mps);
    double last = -1;
    config::read_entries(s.list("profile"), c.current.profile, [&last](Section& n, CurrentNode& node) {
      n.require("depth_m", node.depth_m);
      n.require("north_mps", node.north_mps);
      n.require("east_mps", node.east_mps);
      if (node.depth_m <= last) n.fail("depth_m", "profile depths must increase");
      last = node.depth_m;
    });
    if (!c.current.profile.empty() && (s.has("north_mps") || s.has("east_mps"))) {
      s.fail("profile", "give a constant current (north_mps/east_mps) or a profile, not both");
    }
    s.finish();
  }
  {
    auto s = v.section("dynamics");
    s.get("rate_hz", c.rate_hz);
    const double period = 1e9 / c.rate_hz;
    if (std::abs(period - std::round(period)) > 1e-6) {
      s.fail("rate_hz", "must give a whole number of nanoseconds a step (1e9 / rate_hz), got " + std::to_string(c.rate_hz));
    }
    s.finish();
  }
  if (v.has("trajectory")) {
    auto s = v.section("trajectory");
    TrajectoryFiles f;
    f.where = s.where();
    for (auto [key, path] : {std::pair{"position_csv", &f.position_csv}, std::pair{"attitude_csv", &f.attitude_csv}}) {
      std::string value;
      s.require(key, value);
      *path = existing_file(s, key, value, "trajectory").lexically_normal();
    }
    s.get("start_time_s", f.start_time_s);
    s.get("max_gap_s", f.max_gap_s);
    s.finish();
    if (!c.guidance.waypoints.empty() || c.guidance.lawnmower) {
      v.fail("trajectory", "the trajectory file gives the true motion: waypoints and lawnmower do not apply");
    }
    c.trajectory = f;
  }
  v.finish();
  return c;
}

std::filesystem::path vehicle_file(const VehicleConfig& config, const std::filesystem::path& beside_dir) {
  if (config.file) return *config.file;
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("TERRLAB_VEHICLE_DIR")) dirs.emplace_back(env);
  if (!beside_dir.empty()) dirs.push_back(beside_dir / "vehicles");
  dirs.emplace_back(TERRLAB_VEHICLE_SOURCE_DIR);
  for (const auto& d : dirs) {
    const auto f = d / (config.model + ".yaml");
    if (std::filesystem::exists(f)) return f;
  }
  throw config::Error(config.model_where + ": no vehicle file " + config.model + ".yaml in " + dirs.back().string());
}

}  // namespace terrlab::vehicle
