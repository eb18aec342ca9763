#include "sensor_sim/sensor_config.h"

#include <cmath>
#include <set>
#include <string>

#include "common/config/readers.h"
#include "common/core/rotations.h"
#include "sensor_sim/sensor_keys.h"

namespace terrlab::sensor {
namespace {

using config::Check;
using config::Section;

Eigen::Vector3d read_vector3(Section& s, const char* key, const Eigen::Vector3d& fallback) {
  std::vector<double> v{fallback.x(), fallback.y(), fallback.z()};
  s.get(key, v);
  if (v.size() != 3) s.fail(key, "expected 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

void read_error(Section e, SensorConfig& c) {
  ErrorConfig& x = c.error;
  std::string model = "generic";
  e.get("model", model);
  x.model = model == "hare1995" ? ErrorModelKind::kHare1995 : ErrorModelKind::kGeneric;
  if (x.model == ErrorModelKind::kHare1995 && c.type != SensorType::kMultibeam) {
    e.fail("model", "hare1995 is a multibeam model; sensor '" + c.name + "' is a " + to_string(c.type));
  }
  e.get("range_std_pct", x.range_std_pct);
  e.get("angle_std_pct", x.angle_std_pct);
  e.get("incidence_gain", x.incidence_gain);
  e.get("outlier_rate", x.outlier_rate);
  e.get("no_detection_prob", x.no_detection_prob);
  e.get("range_resolution_m", x.range_resolution_m);
  config::get_deg(e, "phase_switch_deg", x.phase_switch_rad);
  e.get("pulse_length_s", x.pulse_length_s);
  e.finish();
}

void read_svp(Section s, SvpConfig& svp) {
  s.require("depth_m", svp.depth_m);
  s.require("speed_mps", svp.speed_mps);
  if (svp.depth_m.size() != svp.speed_mps.size()) {
    s.fail("speed_mps", "needs one speed per depth: " + std::to_string(svp.depth_m.size()) + " depths, " +
                            std::to_string(svp.speed_mps.size()) + " speeds");
  }
  if (svp.depth_m.empty()) s.fail("depth_m", "empty profile");
  for (std::size_t i = 1; i < svp.depth_m.size(); ++i) {
    if (!(svp.depth_m[i] > svp.depth_m[i - 1])) s.fail("depth_m", "depths must increase (index " + std::to_string(i) + ")");
  }
  s.finish();
}

}  // namespace

const char* to_string(SensorType type) {
  switch (type) {
    case SensorType::kAltimeter: return "altimeter";
    case SensorType::kSingleBeam: return "sbe";
    case SensorType::kDvl: return "dvl";
    case SensorType::kMultibeam: return "multibeam";
  }
  return "?";
}

const char* to_string(OutputGeometry geometry) {
  return geometry == OutputGeometry::kRangeB ? "range_b" : "vector_bm";
}

const char* to_string(ErrorModelKind kind) { return kind == ErrorModelKind::kGeneric ? "generic" : "hare1995"; }

double default_beam_width_rad(SensorType type) {
  switch (type) {
    case SensorType::kAltimeter: return deg_to_rad(10.0);
    case SensorType::kSingleBeam: return deg_to_rad(8.0);
    case SensorType::kDvl: return deg_to_rad(3.0);
    case SensorType::kMultibeam: return deg_to_rad(1.5);
  }
  return 0.0;
}

std::vector<SensorConfig> read_sensors_config(Section root, double vehicle_length_m) {
  std::vector<SensorConfig> out;
  std::set<std::string> names;
  for (Section entry : root.list("sensors")) {
    Section s = entry.with_keys(sensor_keys());
    SensorConfig c;
    s.require("name", c.name);
    if (c.name.empty()) s.fail("name", "must not be empty");
    if (!names.insert(c.name).second) s.fail("name", "sensor '" + c.name + "' is defined twice");
    std::string type;
    s.require("type", type);
    c.type = type == "altimeter" ? SensorType::kAltimeter
             : type == "sbe"     ? SensorType::kSingleBeam
             : type == "dvl"     ? SensorType::kDvl
                                 : SensorType::kMultibeam;
    std::string source = "simulated";
    s.get("source", source);
    c.source = source == "replay" ? SensorSource::kReplay : source == "external" ? SensorSource::kExternal : SensorSource::kSimulated;
    if (c.source == SensorSource::kExternal) {
      // Real equipment: a process terrlab does not start publishes this sensor's SensorInfo and BathyPing.
      auto external = s.section("external");
      external.require("participant", c.external_participant);
      config::check_name(external, "participant", c.external_participant);
      external.finish();
    } else if (s.has("external")) {
      s.fail("external", "is only for source: external");
    }
    s.get("rate_hz", c.rate_hz);
    std::string geometry = "range_b";
    s.get("geometry", geometry);
    c.geometry = geometry == "vector_bm" ? OutputGeometry::kVectorBm : OutputGeometry::kRangeB;

    c.p_B_S_m = read_vector3(s, "lever_arm_m", c.p_B_S_m);
    if (!c.p_B_S_m.allFinite() || c.p_B_S_m.norm() > vehicle_length_m) {
      s.fail("lever_arm_m", "puts the sensor " + std::to_string(c.p_B_S_m.norm()) +
                                " m from the vehicle reference point, outside a vehicle of length " +
                                std::to_string(vehicle_length_m) + " m");
    }
    const Eigen::Vector3d rpy_deg = read_vector3(s, "misalignment_deg", Eigen::Vector3d::Zero());
    c.rpy_B_S_rad = rpy_deg * kDegToRad;

    s.get("max_range_m", c.max_range_m);
    c.beam_width_rad = default_beam_width_rad(c.type);
    config::get_deg(s, "beam_width_deg", c.beam_width_rad);
    s.get("rays_per_beam", c.rays_per_beam);
    if (c.beam_width_rad == 0.0 && c.rays_per_beam > 1) {
      s.fail("rays_per_beam", "is " + std::to_string(c.rays_per_beam) + " but beam_width_deg is 0: a zero-width beam has one ray");
    }
    std::string detection = "closest";
    s.get("detection", detection);
    c.detection = detection == "centre_of_gravity" ? Detection::kCentreOfGravity : Detection::kClosest;

    if (c.type == SensorType::kDvl) {
      config::get_deg(s, "beam_angle_deg", c.dvl_beam_angle_rad);
      config::get_deg(s, "rotation_deg", c.dvl_rotation_rad);
      c.beam_count = 4;
    } else if (c.type == SensorType::kMultibeam) {
      c.beam_count = 256;
      s.get("beam_count", c.beam_count);
      config::get_deg(s, "swath_deg", c.swath_rad);
      if (c.beam_count > 1 && c.swath_rad == 0.0) s.fail("swath_deg", "must be > 0 with more than one beam");
      std::string spacing = "equiangular";
      s.get("spacing", spacing);
      c.spacing = spacing == "equidistant" ? BeamSpacing::kEquidistant : BeamSpacing::kEquiangular;
    } else {
      c.beam_count = 1;
    }
    if (c.beam_width_rad / 2.0 + (c.type == SensorType::kDvl ? c.dvl_beam_angle_rad : c.type == SensorType::kMultibeam ? c.swath_rad / 2.0 : 0.0) >=
        kDegToRad * 89.0) {
      s.fail("beam_width_deg", "beam cones reach the horizontal (half width plus beam angle >= 89 deg)");
    }
    s.get("sound_speed_mps", c.sound_speed_mps);
    if (s.has("svp")) read_svp(s.section("svp"), c.svp);
    read_error(s.section("error"), c);
    s.finish();
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace terrlab::sensor
