/// example_dvl_publisher: how a vendor feeds a real DVL (or, with more beams, a multibeam) into a TerrLab run.
///
/// It is a lockstep participant that terrlab does not start (docs/DDS_CONTRACT.md, "Connecting real equipment"): the
/// scenario names it (`sensors: - {name: dvl, type: dvl, source: external, external: {participant: dvl_driver}}`),
/// you start it with the run's --domain, and the coordinator waits for it like for its own processes. It
/// follows the DDS contract of docs/DDS_CONTRACT.md: SensorInfo once (TRANSIENT_LOCAL, at step 0), then every ping as a
/// BathyPing stamped with its own time in simulation ns, published in the step whose interval (t_prev, t]
/// holds the stamp; the Writer fills header.source (= --name) and header.seq.
///
/// Where the pings come from is the part a vendor replaces:
///   --csv FILE        a ping log: header `time_s,range_1_m,range_2_m,range_3_m,range_4_m`, one row per ping,
///                     time_s in simulation seconds (strictly increasing), ranges along the 4 Janus beams in
///                     metres (0 or empty: no detection). A live driver would read the device instead, convert
///                     its clock to simulation time (device time - run start), and buffer pings until the step
///                     that covers them (with `terrlab run --realtime` steps follow the wall clock).
///   --altitude-m A    no file: pings of a flat seabed A metres below the sensor at --rate-hz (a bench check of
///                     the chain without a device).
///
///   example_dvl_publisher --name dvl_driver --domain 3 --csv pings.csv [--sensor dvl] [--beam-angle-deg 25]
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"


namespace {

constexpr double kDegToRad = 0.017453292519943295;

struct Ping {
  int64_t stamp_ns = 0;
  std::vector<double> ranges_m;  ///< one per beam; 0 = no detection
};

/// The ping log; every problem is an error naming FILE:LINE.
std::vector<Ping> read_pings(const std::string& file, std::size_t beams) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open the ping CSV");
  std::vector<Ping> out;
  std::string line;
  int line_no = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // time_s,range_1_m,...
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() != beams + 1) {
      throw std::runtime_error(file + ":" + std::to_string(line_no) + ": expected time_s and " + std::to_string(beams) +
                               " ranges, got " + std::to_string(cells.size()) + " fields");
    }
    Ping p;
    try {
      const double t_s = std::stod(cells[0]);
      if (!(t_s >= 0 && t_s < 1e9)) throw std::invalid_argument("time");
      p.stamp_ns = std::llround(t_s * 1e9);
      for (std::size_t b = 1; b < cells.size(); ++b) p.ranges_m.push_back(cells[b].empty() ? 0.0 : std::stod(cells[b]));
    } catch (const std::exception&) {
      throw std::runtime_error(file + ":" + std::to_string(line_no) + ": not a number (time_s in [0, 1e9) s, ranges in m)");
    }
    for (double r : p.ranges_m) {
      if (!(r >= 0 && r < 12000)) throw std::runtime_error(file + ":" + std::to_string(line_no) + ": range outside [0, 12000) m");
    }
    if (!out.empty() && p.stamp_ns <= out.back().stamp_ns) {
      throw std::runtime_error(file + ":" + std::to_string(line_no) + ": time_s must increase");
    }
    out.push_back(std::move(p));
  }
  return out;
}

/// The command line: where the pings come from and what the SensorInfo says of the sensor.
struct DvlOptions {
  terrlab::dds::NodeOptions node;
  std::string csv, sensor = "dvl";
  double altitude_m = 0, rate_hz = 2, duration_s = 1e9;
  double beam_angle_deg = 25, rotation_deg = 45, beam_width_deg = 4, range_std_pct = 0.5, angle_std_pct = 5;
  std::vector<double> lever_arm_m = {0, 0, 0};
};

constexpr std::size_t kBeams = 4;

void add_options(CLI::App& app, DvlOptions& o) {
  terrlab::dds::add_node_options(app, o.node);
  auto* csv_opt = app.add_option("--csv", o.csv, "ping log: time_s,range_1_m,...,range_4_m")->check(CLI::ExistingFile);
  app.add_option("--altitude-m", o.altitude_m, "no --csv: flat-seabed pings this far below")->excludes(csv_opt)->check(CLI::Range(0.1, 6000.0));
  app.add_option("--rate-hz", o.rate_hz, "no --csv: ping rate")->check(CLI::Range(0.01, 100.0));
  app.add_option("--duration-s", o.duration_s, "no --csv: stop generating after this")->check(CLI::PositiveNumber);
  app.add_option("--sensor", o.sensor, "the scenario's sensor name (BathyPing.sensor)");
  app.add_option("--beam-angle-deg", o.beam_angle_deg, "Janus beam angle from the sensor z axis")->check(CLI::Range(0.0, 60.0));
  app.add_option("--rotation-deg", o.rotation_deg, "azimuth of the first beam about z")->check(CLI::Range(-180.0, 180.0));
  app.add_option("--beam-width-deg", o.beam_width_deg, "full beam width")->check(CLI::Range(0.0, 60.0));
  app.add_option("--range-std-pct", o.range_std_pct, "range noise, percent of range")->check(CLI::Range(0.0, 100.0));
  app.add_option("--angle-std-pct", o.angle_std_pct, "beam angle noise, percent of the beam width")->check(CLI::Range(0.0, 100.0));
  app.add_option("--lever-arm-m", o.lever_arm_m, "sensor position in the body frame (x fwd, y stbd, z down)")->expected(3);
}

/// SensorInfo, published once at step 0 (TRANSIENT_LOCAL).
terrlab::msg::SensorInfo sensor_info(const DvlOptions& o) {
  terrlab::msg::SensorInfo info;
  info.header().stamp_ns(0);
  info.sensor(o.sensor);
  info.type(terrlab::msg::SensorType::DVL);
  info.beam_count(kBeams);
  info.p_B_S_m(terrlab::msg::Vector3());
  info.p_B_S_m().x(o.lever_arm_m[0]);
  info.p_B_S_m().y(o.lever_arm_m[1]);
  info.p_B_S_m().z(o.lever_arm_m[2]);
  info.beam_width_rad(o.beam_width_deg * kDegToRad);
  info.rays_per_beam(1);
  info.rate_hz(o.rate_hz);
  info.max_range_m(200);
  info.range_std_pct(o.range_std_pct);
  info.angle_std_pct(o.angle_std_pct);
  info.error_model("generic");
  return info;
}

/// One ping as a BathyPing with its exact stamp: the 4 Janus beams.
terrlab::msg::BathyPing bathy_ping(const DvlOptions& o, const Ping& p) {
  terrlab::msg::BathyPing out;
  out.header().stamp_ns(p.stamp_ns);
  out.sensor(o.sensor);
  out.geometry(terrlab::msg::BeamGeometry::RANGE_B);  // [range_m, azimuth_rad, zenith_rad] in the body frame
  for (std::size_t b = 0; b < kBeams; ++b) {
    terrlab::msg::Beam beam;
    const double azimuth = (o.rotation_deg + 90.0 * static_cast<double>(b)) * kDegToRad;
    beam.triple({p.ranges_m[b], std::remainder(azimuth, 2 * M_PI), o.beam_angle_deg * kDegToRad});
    beam.valid(p.ranges_m[b] > 0);
    out.beams().push_back(beam);
  }
  return out;
}

/// Generated (no --csv): ping j at j / rate_hz, each beam's slant range to a flat seabed; made step by step.
class FlatSeabedPings {
 public:
  explicit FlatSeabedPings(const DvlOptions& o)
      : o_(o), slant_m_(o.altitude_m / std::cos(o.beam_angle_deg * kDegToRad)) {}
  /// Appends the pings stamped up to t_ns not made yet.
  void generate_until(int64_t t_ns, std::vector<Ping>& pings) {
    for (;;) {
      const double t_s = static_cast<double>(generated_) / o_.rate_hz;
      const int64_t stamp = std::llround(1e9 * t_s);
      if (t_s > o_.duration_s || stamp > t_ns) return;
      pings.push_back({stamp, std::vector<double>(kBeams, slant_m_)});
      ++generated_;
    }
  }

 private:
  const DvlOptions& o_;
  double slant_m_;
  int64_t generated_ = 0;
};

/// Joins the lockstep and publishes every ping in the step that covers its stamp; returns how many.
std::size_t publish_pings(const DvlOptions& o, std::vector<Ping>& pings) {
  FlatSeabedPings generated(o);
  terrlab::dds::Participant participant(o.node.participant);
  terrlab::dds::LockstepParticipant lockstep(
      participant, {"external_dvl", std::chrono::milliseconds(10000), std::chrono::milliseconds(600000), &terrlab::dds::stop_requested()});
  auto& info_out = lockstep.publish<terrlab::msg::SensorInfo>();
  auto& ping_out = lockstep.publish<terrlab::msg::BathyPing>();
  std::size_t next = 0, published = 0;
  lockstep.run([&](const terrlab::dds::StepContext& step) {
    if (step.step == 0) {
      auto info = sensor_info(o);
      info_out.write(info);  // the Writer fills header.source and header.seq
    }
    if (o.csv.empty()) generated.generate_until(step.t.count(), pings);
    // Every ping stamped in (t_prev, t] (step 0: at t = 0), with its exact stamp.
    while (next < pings.size() && pings[next].stamp_ns <= step.t.count()) {
      auto ping = bathy_ping(o, pings[next++]);
      ping_out.write(ping);
      ++published;
    }
    if (o.csv.empty()) {  // a generated ping is not needed once published
      pings.clear();
      next = 0;
    }
  });
  return published;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"TerrLab example: a real DVL's pings into the lockstep (BathyPing + SensorInfo)"};
  DvlOptions o;
  add_options(app, o);
  CLI11_PARSE(app, argc, argv);
  terrlab::dds::start_node(o.node);
  if (o.csv.empty() && o.altitude_m <= 0) {
    spdlog::error("{}: give --csv FILE (a ping log) or --altitude-m A (generated flat-seabed pings)", o.node.participant.name);
    return 2;
  }
  std::vector<Ping> pings;
  try {
    if (!o.csv.empty()) pings = read_pings(o.csv, kBeams);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  try {
    const std::size_t published = publish_pings(o, pings);
    spdlog::info("{}: published {} pings of sensor '{}'", o.node.participant.name, published, o.sensor);
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", o.node.participant.name, e.what());
    return 1;
  }
  return 0;
}
