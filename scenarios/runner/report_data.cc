#include "scenarios/runner/report_data.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "common/config/config.h"
#include "common/core/wgs84.h"
#include "common/dds/endpoints.h"
#include "common/terrain/map.h"
#include "common/terrain/terrain_config.h"
#include "terrain_nav/meas.h"
#include "terrain_nav/nav_interpolation.h"
#include "terrain_nav/node/nav_messages.h"
#include "scenarios/runner/recorded_samples.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr std::size_t kSnapshotsPerEstimator = 4;
constexpr double kDensityFloor = 1e-3;  ///< PDF cells below this fraction of the peak are left out
constexpr std::size_t kMaxResidualBeams = 20000;

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string("nan"); }

std::ofstream open_csv(const fs::path& file, const char* header) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << header << '\n';
  return out;
}

void check(std::ofstream& out, const fs::path& file) {
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

struct Recorded {
  std::map<std::string, std::vector<msg::FilterSnapshot>> snapshots;
  std::vector<msg::BathyPing> pings;
  std::map<std::string, msg::SensorInfo> sensors;
  std::vector<msg::VehicleTruth> truth;
  std::vector<msg::NavSolution> nav;
};

Recorded read_record(const fs::path& record) {
  Recorded r;
  dds::for_each_recorded_sample(record, [&](const dds::TopicInfo& t, const mcap::Message& m) {
    auto sample = [&] { return dds::deserialize(t, m.data.data(), m.data.size()); };
    if (t.name == "FilterSnapshot") {
      auto s = std::static_pointer_cast<msg::FilterSnapshot>(sample());
      r.snapshots[s->estimator()].push_back(*s);
    } else if (t.name == "BathyPing") {
      r.pings.push_back(*std::static_pointer_cast<msg::BathyPing>(sample()));
    } else if (t.name == "SensorInfo") {
      auto s = std::static_pointer_cast<msg::SensorInfo>(sample());
      r.sensors[s->sensor()] = *s;
    } else if (t.name == "VehicleTruth") {
      r.truth.push_back(*std::static_pointer_cast<msg::VehicleTruth>(sample()));
    } else if (t.name == "NavSolution") {
      r.nav.push_back(*std::static_pointer_cast<msg::NavSolution>(sample()));
    }
  });
  return r;
}

void write_snapshots(const fs::path& run_dir, const Recorded& rec) {
  for (const auto& [name, list] : rec.snapshots) {
    const fs::path file = run_dir / ("snapshot_" + name + ".csv");
    auto out = open_csv(file, "t_s,kind,lat_deg,lon_deg,value");
    std::vector<std::size_t> chosen;
    const std::size_t n = list.size();
    for (std::size_t k = 0; k < std::min(n, kSnapshotsPerEstimator); ++k) {
      const std::size_t i = n <= kSnapshotsPerEstimator ? k : k * (n - 1) / (kSnapshotsPerEstimator - 1);
      if (chosen.empty() || chosen.back() != i) chosen.push_back(i);
    }
    for (std::size_t i : chosen) {
      const auto& s = list[i];
      const geo::GeoPoint centre{s.center_lat_rad(), s.center_lon_rad()};
      const std::string t = fmt::format("{:.9f}", static_cast<double>(s.header().stamp_ns()) * 1e-9);
      auto row = [&](const char* kind, double north_m, double east_m, double value) {
        const auto p = geo::offset(centre, north_m, east_m);
        out << t << ',' << kind << ',' << num(p.lat_rad * kDeg) << ',' << num(p.lon_rad * kDeg) << ',' << num(value) << '\n';
      };
      if (s.kind() == msg::SnapshotKind::PDF_GRID) {
        const auto& d = s.density();
        const float peak = d.empty() ? 0.0f : *std::max_element(d.begin(), d.end());
        for (std::size_t r = 0; r < s.rows(); ++r) {
          for (std::size_t c = 0; c < s.cols(); ++c) {
            const std::size_t k = r * s.cols() + c;
            if (k >= d.size() || !(d[k] >= kDensityFloor * peak) || peak <= 0) continue;
            row("pdf", s.first_north_m() + static_cast<double>(r) * s.cell_north_m(),
                s.first_east_m() + static_cast<double>(c) * s.cell_east_m(), d[k]);
          }
        }
      } else {
        const std::size_t m = std::min({s.north_m().size(), s.east_m().size(), s.weight().size()});
        for (std::size_t k = 0; k < m; ++k) row("particle", s.north_m()[k], s.east_m()[k], s.weight()[k]);
      }
    }
    check(out, file);
  }
}

/// Index of the sample stamped exactly t, else the latest before t (samples sorted), or -1.
template <class T>
std::ptrdiff_t at_or_before(const std::vector<T>& v, int64_t t) {
  auto it = std::upper_bound(v.begin(), v.end(), t, [](int64_t x, const T& s) { return x < s.header().stamp_ns(); });
  return (it - v.begin()) - 1;
}

nav::Nav nav_of_truth(const msg::VehicleTruth& t) {
  nav::Nav n;
  n.stamp_ns = t.header().stamp_ns();
  n.lat_rad = t.lat_rad();
  n.lon_rad = t.lon_rad();
  n.depth_m = t.depth_m();
  n.attitude = Euler{t.roll_rad(), t.pitch_rad(), t.heading_rad()};
  return n;
}

void write_residuals(const fs::path& run_dir, const Recorded& rec, const terrain::Map& map) {
  std::map<std::string, std::vector<const msg::BathyPing*>> by_sensor;
  for (const auto& p : rec.pings) by_sensor[p.sensor()].push_back(&p);
  std::vector<nav::Nav> navs;
  navs.reserve(rec.nav.size());
  for (const auto& n : rec.nav) navs.push_back(nav::from_message(n));
  for (const auto& [name, pings] : by_sensor) {
    auto info = rec.sensors.find(name);
    if (info == rec.sensors.end()) continue;  // no SensorInfo: the mounting is unknown
    const auto model = nav::sensor_model(info->second);
    std::size_t beams = 0;
    for (const auto* p : pings) beams += p->beams().size();
    const std::size_t stride = std::max<std::size_t>(1, (beams + kMaxResidualBeams - 1) / kMaxResidualBeams);
    const fs::path file = run_dir / ("residuals_" + name + ".csv");
    auto out = open_csv(file, "t_s,beam,residual_truth_m,residual_nav_m,dtm_std_m");
    for (std::size_t k = 0; k < pings.size(); k += stride) {
      const auto& ping = *pings[k];
      const int64_t t = ping.header().stamp_ns();
      const auto it = at_or_before(rec.truth, t);
      if (it < 0) continue;
      const nav::Bat bat = nav::from_message(ping);
      const nav::Meas by_truth = nav::fuse_meas(nav_of_truth(rec.truth[static_cast<std::size_t>(it)]), bat, model);
      std::optional<nav::Meas> by_nav;
      if (const auto n = nav::nav_at(navs, t)) by_nav = nav::fuse_meas(*n, bat, model);  // as terrain_nav does
      // Beams of both Meas are the valid beams of the ping in the same order.
      for (std::size_t i = 0; i < by_truth.beams.size(); ++i) {
        auto residual = [&](const nav::Meas& m, double* std_m) {
          double lat = 0, lon = 0;
          nav::beam_lat_lon(m, i, lat, lon);
          const auto s = map.query(map.frame().to_local({lat, lon}));
          if (std_m) *std_m = s.std_m;
          return s.ok() ? m.bottom_depth_m(i) - s.depth_m : std::nan("");
        };
        double std_m = std::nan("");
        const double r_truth = residual(by_truth, &std_m);
        const double r_nav = by_nav && i < by_nav->beams.size() ? residual(*by_nav, nullptr) : std::nan("");
        out << fmt::format("{:.9f}", static_cast<double>(t) * 1e-9) << ',' << i << ',' << num(r_truth) << ','
            << num(r_nav) << ',' << num(std_m) << '\n';
      }
    }
    check(out, file);
  }
}

void write_dtm_grid(const fs::path& run_dir, const terrain::Grid& dtm) {
  const int step = std::max(1, std::max(dtm.rows(), dtm.cols()) / 300);
  const fs::path file = run_dir / "dtm_grid.csv";
  auto out = open_csv(file, "lat_deg,lon_deg,depth_m,row,col");
  for (int r = 0; r < dtm.rows(); r += step) {
    for (int c = 0; c < dtm.cols(); c += step) {
      const auto p = dtm.frame().to_geodetic(dtm.node_position(r, c));
      out << num(p.lat_rad * kDeg) << ',' << num(p.lon_rad * kDeg) << ',' << num(dtm.depth_m(r, c)) << ',' << r / step
          << ',' << c / step << '\n';
    }
  }
  check(out, file);
}

}  // namespace

void write_report_data(const fs::path& run_dir, const fs::path& scenario_file, const fs::path& base_dir) {
  const Recorded rec = read_record(run_dir / "record.mcap");
  write_snapshots(run_dir, rec);
  auto doc = config::Document::from_file(scenario_file);
  auto root = doc.root();
  if (!root.has("terrain")) return;
  uint64_t seed = 1;
  root.get("seed", seed);
  const auto cfg = terrain::read_terrain_config(root.section("terrain"), base_dir);
  const auto truth = terrain::build_truth(cfg, seed);
  const auto dtm = terrain::build_dtm(cfg, *truth, seed);
  write_dtm_grid(run_dir, *dtm);
  const auto map = terrain::build_dtm_map(cfg, dtm);
  write_residuals(run_dir, rec, *map);
}

}  // namespace terrlab::runner
