#include "common/dds/validate.h"

#include <cmath>
#include <sstream>

namespace terrlab::dds {
namespace {

/// Collects the first problem found; fields are named as in the IDL.
class Check {
 public:
  Check& finite(const char* field, double v) {
    if (!problem_ && !std::isfinite(v)) {
      std::ostringstream os;
      os << field << " is " << v;
      problem_ = os.str();
    }
    return *this;
  }
  Check& finite(const char* field, const msg::Vector3& v) {
    return finite(field, v.x()).finite(field, v.y()).finite(field, v.z());
  }
  template <std::size_t N>
  Check& finite(const char* field, const std::array<double, N>& a) {
    for (double v : a) finite(field, v);
    return *this;
  }
  Check& that(bool ok, const std::string& what) {
    if (!problem_ && !ok) problem_ = what;
    return *this;
  }
  Check& header(const msg::Header& h) {
    return that(h.stamp_ns() >= 0, "header.stamp_ns is negative");
  }
  template <class E>
  Check& enumeration(const char* field, E value, E last) {
    const auto v = static_cast<long long>(value);
    return that(v >= 0 && v <= static_cast<long long>(last),
                std::string(field) + " has out-of-range value " + std::to_string(v));
  }
  std::optional<std::string> result() const { return problem_; }

 private:
  std::optional<std::string> problem_;
};

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::optional<std::string> validate(const msg::VehicleTruth& s) {
  Check c;
  c.header(s.header())
      .finite("lat_rad", s.lat_rad()).finite("lon_rad", s.lon_rad()).finite("depth_m", s.depth_m())
      .finite("roll_rad", s.roll_rad()).finite("pitch_rad", s.pitch_rad()).finite("heading_rad", s.heading_rad())
      .finite("v_B_mps", s.v_B_mps()).finite("v_N_mps", s.v_N_mps()).finite("w_B_rps", s.w_B_rps())
      .finite("f_B_mps2", s.f_B_mps2()).finite("altitude_m", s.altitude_m())
      .that(std::abs(s.lat_rad()) <= kPi / 2, "lat_rad outside [-pi/2, pi/2]")
      .that(std::abs(s.lon_rad()) <= 2 * kPi, "lon_rad outside [-2 pi, 2 pi]");
  return c.result();
}

std::optional<std::string> validate(const msg::NavSolution& s) {
  Check c;
  c.header(s.header())
      .finite("lat_rad", s.lat_rad()).finite("lon_rad", s.lon_rad()).finite("depth_m", s.depth_m())
      .finite("roll_rad", s.roll_rad()).finite("pitch_rad", s.pitch_rad()).finite("heading_rad", s.heading_rad())
      .finite("north_std_m", s.north_std_m()).finite("east_std_m", s.east_std_m())
      .finite("depth_std_m", s.depth_std_m()).finite("roll_std_rad", s.roll_std_rad())
      .finite("pitch_std_rad", s.pitch_std_rad()).finite("heading_std_rad", s.heading_std_rad())
      .finite("cov_NE_m2", s.cov_NE_m2()).finite("v_N_mps", s.v_N_mps())
      .that(std::abs(s.lat_rad()) <= kPi / 2, "lat_rad outside [-pi/2, pi/2]")
      .that(s.north_std_m() >= 0 && s.east_std_m() >= 0 && s.depth_std_m() >= 0 && s.roll_std_rad() >= 0 &&
                s.pitch_std_rad() >= 0 && s.heading_std_rad() >= 0,
            "a standard deviation is negative")
      .that(s.cov_NE_m2()[0] >= 0 && s.cov_NE_m2()[3] >= 0, "cov_NE_m2 has a negative variance");
  return c.result();
}

std::optional<std::string> validate(const msg::BathyPing& s) {
  Check c;
  c.header(s.header())
      .enumeration("geometry", s.geometry(), msg::BeamGeometry::VECTOR_BM)
      .that(s.beams().size() <= kMaxBeams,
            "beam count " + std::to_string(s.beams().size()) + " over the bound " + std::to_string(kMaxBeams))
      .that(!s.sensor().empty(), "sensor name is empty");
  for (std::size_t i = 0; i < s.beams().size() && !c.result(); ++i) {
    const auto& b = s.beams()[i];
    const std::string field = "beams[" + std::to_string(i) + "]";
    if (!b.valid()) continue;  // an invalid beam's numbers are not used
    c.finite((field + ".triple").c_str(), b.triple());
    if (b.has_cov()) c.finite((field + ".cov_m2").c_str(), b.cov_m2());
    if (s.geometry() == msg::BeamGeometry::RANGE_B) {
      c.that(b.triple()[0] >= 0, field + " has a negative range")
          .that(b.triple()[2] >= 0 && b.triple()[2] <= kPi, field + " zenith outside [0, pi]");
    }
  }
  return c.result();
}

std::optional<std::string> validate(const msg::SensorInfo& s) {
  Check c;
  c.header(s.header())
      .enumeration("type", s.type(), msg::SensorType::MULTIBEAM)
      .finite("p_B_S_m", s.p_B_S_m()).finite("rpy_B_S_rad", s.rpy_B_S_rad())
      .finite("beam_width_rad", s.beam_width_rad()).finite("rate_hz", s.rate_hz())
      .finite("max_range_m", s.max_range_m()).finite("range_std_pct", s.range_std_pct())
      .finite("angle_std_pct", s.angle_std_pct())
      .that(s.beam_count() <= kMaxBeams, "beam_count over the bound")
      .that(s.rate_hz() > 0, "rate_hz is not positive")
      .that(s.beam_width_rad() >= 0, "beam_width_rad is negative")
      .that(!s.sensor().empty(), "sensor name is empty");
  return c.result();
}

std::optional<std::string> validate(const msg::PositionFix& s) {
  Check c;
  c.header(s.header())
      .finite("lat_rad", s.lat_rad()).finite("lon_rad", s.lon_rad()).finite("depth_m", s.depth_m())
      .finite("cov_NED_m2", s.cov_NED_m2()).finite("depth_bias_m", s.depth_bias_m())
      .finite("depth_bias_std_m", s.depth_bias_std_m())
      .enumeration("status", s.status(), msg::FixStatus::NO_COVERAGE)
      .that(std::abs(s.lat_rad()) <= kPi / 2, "lat_rad outside [-pi/2, pi/2]")
      .that(s.cov_NED_m2()[0] >= 0 && s.cov_NED_m2()[4] >= 0 && s.cov_NED_m2()[8] >= 0,
            "cov_NED_m2 has a negative variance")
      .that(!s.estimator().empty(), "estimator name is empty");
  return c.result();
}

std::optional<std::string> validate(const msg::FilterSnapshot& s) {
  Check c;
  c.header(s.header())
      .enumeration("kind", s.kind(), msg::SnapshotKind::PARTICLES)
      .finite("center_lat_rad", s.center_lat_rad()).finite("center_lon_rad", s.center_lon_rad())
      .finite("first_north_m", s.first_north_m()).finite("first_east_m", s.first_east_m())
      .finite("cell_north_m", s.cell_north_m()).finite("cell_east_m", s.cell_east_m());
  if (s.kind() == msg::SnapshotKind::PDF_GRID) {
    c.that(static_cast<std::size_t>(s.rows()) * s.cols() == s.density().size(),
           "density size does not equal rows x cols");
  } else {
    c.that(s.north_m().size() == s.east_m().size() && s.east_m().size() == s.weight().size(),
           "particle arrays differ in length");
  }
  for (float v : s.density()) c.finite("density", v);
  for (float v : s.weight()) c.finite("weight", v);
  return c.result();
}

std::optional<std::string> validate(const msg::ClockStep& s) {
  Check c;
  c.header(s.header())
      .enumeration("command", s.command(), msg::ClockCommand::STOP)
      .that(s.t_ns() >= 0, "t_ns is negative")
      .that(s.step_ns() > 0, "step_ns is not positive");
  return c.result();
}

std::optional<std::string> validate(const msg::ClockAck& s) {
  Check c;
  c.header(s.header()).that(!s.participant().empty(), "participant name is empty");
  return c.result();
}

std::optional<std::string> validate(const msg::ParticipantStatus& s) {
  Check c;
  c.header(s.header())
      .enumeration("state", s.state(), msg::ParticipantState::FAILED)
      .that(!s.participant().empty(), "participant name is empty");
  return c.result();
}

std::optional<std::string> validate(const msg::ScenarioConfig& s) {
  Check c;
  c.header(s.header());
  for (const auto& p : s.participants()) c.that(!p.name().empty(), "participant config without a name");
  return c.result();
}

}  // namespace terrlab::dds
