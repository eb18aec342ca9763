#include "tests/terrain_nav/nav_sim.h"

#include <cmath>
#include <cstdlib>

#include <Eigen/LU>

#include "common/core/random_stream.h"
#include "common/core/rotations.h"
#include "common/terrain/dtm_simulator.h"
#include "common/terrain/make_map.h"
#include "common/terrain/synthetic_seabed.h"

namespace terrlab::nav::test {

World make_world(Seabed seabed, std::uint64_t dtm_seed, double dtm_spacing_m, double node_std_m, double node_correlation) {
  terrain::SyntheticSeabedSpec spec;
  spec.size_north_m = 3000;
  spec.size_east_m = 3000;
  spec.spacing_m = 5;
  spec.base_depth_m = 100;
  if (seabed == Seabed::kRough) {
    spec.fractal = {20.0, 0.6, 800.0};
  } else {
    spec.fractal = {0.0, 0.5, 800.0};
    spec.plains.push_back({{-1500, 1500, -1500, 1500}, 100.0, 100.0});
  }
  const terrain::GeoPoint origin{terrain::deg_to_rad(36.8), terrain::deg_to_rad(-121.9)};
  static std::shared_ptr<const terrain::Grid> rough, flat;  // the truths are the same every time
  auto& cache = seabed == Seabed::kRough ? rough : flat;
  // TERRLAB_NAV_SIM_TERRAIN_SEED: another relief realisation, for checking that results do not hinge on one.
  const char* env = std::getenv("TERRLAB_NAV_SIM_TERRAIN_SEED");
  const std::uint64_t terrain_seed = env ? std::strtoull(env, nullptr, 10) : 7;
  if (!cache) cache = std::make_shared<const terrain::Grid>(terrain::make_synthetic_seabed(spec, origin, terrain_seed));
  World w;
  w.truth = cache;
  w.truth_map = terrain::make_map(w.truth, terrain::Interpolation::kBilinear);
  w.dtm = std::make_shared<const terrain::Grid>(
      terrain::simulate_dtm(*w.truth, {dtm_spacing_m, node_std_m, node_correlation}, dtm_seed));
  w.dtm_map = terrain::make_map(w.dtm, terrain::Interpolation::kBilinear, terrain::MapErrorModel{node_correlation, 0.0});
  return w;
}

SensorSim dvl() {
  SensorSim s;
  s.model.beam_width_rad = terrlab::deg_to_rad(2.0);
  s.model.range_std_pct = 0.5;
  s.model.angle_std_pct = 10.0;
  s.model.p_B_S_m = Eigen::Vector3d(0.5, 0.0, 0.3);
  for (double az : {45.0, 135.0, 225.0, 315.0}) s.az_ze_rad.emplace_back(terrlab::deg_to_rad(az), terrlab::deg_to_rad(30.0));
  return s;
}

SensorSim multibeam(int beams) {
  SensorSim s;
  s.model.beam_width_rad = terrlab::deg_to_rad(1.0);
  s.model.range_std_pct = 0.3;
  s.model.angle_std_pct = 10.0;
  for (int i = 0; i < beams; ++i) {
    const double a = -60.0 + 120.0 * i / (beams - 1);  // across-track angle, starboard positive
    s.az_ze_rad.emplace_back(terrlab::deg_to_rad(a >= 0 ? 90.0 : -90.0), terrlab::deg_to_rad(std::abs(a)));
  }
  return s;
}

namespace {

/// Range along unit vector u from p (N/E/D) to the truth surface, NaN if none within max_range.
double trace(const terrain::Map& truth, const Eigen::Vector3d& p, const Eigen::Vector3d& u, double max_range) {
  auto below = [&](double t, bool& ok) {
    const Eigen::Vector3d q = p + t * u;
    const terrain::MapSample s = truth.query(terrain::NorthEast{q.x(), q.y()}, terrain::MapFields::kDepth);
    ok = s.ok();
    return ok && q.z() >= s.depth_m;
  };
  double lo = 0.0;
  bool ok = true;
  for (double t = 1.0; t <= max_range; t += 1.0) {
    if (below(t, ok)) {
      double hi = t;
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (below(mid, ok) ? hi : lo) = mid;
      }
      return 0.5 * (lo + hi);
    }
    if (!ok) return std::nan("");
    lo = t;
  }
  return std::nan("");
}

}  // namespace

std::vector<Sample> simulate_run(const World& world, const SensorSim& sensor, const RunSpec& run, std::uint64_t seed) {
  RandomStream noise(seed, "test/nav_sim/noise");
  std::vector<Sample> out;
  const terrain::LocalFrame& frame = world.dtm_map->frame();
  const Eigen::Vector2d dir(std::cos(run.heading_rad), std::sin(run.heading_rad));
  const Euler att{0.0, 0.0, run.heading_rad};
  const Eigen::Matrix3d R = R_N_B_from_euler(att);
  for (int k = 0; k < run.pings; ++k) {
    const double t = k / run.rate_hz;
    const Eigen::Vector2d p_true = run.start_NE_m + dir * run.speed_mps * t;
    Sample s;
    s.true_delta_NE_m = run.nav_error_NE_m;
    const Eigen::Vector2d p_nav = p_true - run.nav_error_NE_m;
    const terrain::GeoPoint g = frame.to_geodetic({p_nav.x(), p_nav.y()});
    s.nav.stamp_ns = static_cast<std::int64_t>(std::llround(t * 1e9)) + 1;
    s.nav.lat_rad = g.lat_rad;
    s.nav.lon_rad = g.lon_rad;
    s.nav.depth_m = run.depth_m + run.nav_depth_error_m;
    s.nav.attitude = att;
    s.nav.roll_std_rad = s.nav.pitch_std_rad = s.nav.heading_std_rad = 1e-3;
    s.nav.depth_std_m = run.depth_std_m;
    s.nav.cov_NE_m2 = Eigen::Matrix2d::Identity() * 1e4;
    s.bat.stamp_ns = s.nav.stamp_ns;
    s.bat.sensor = "sim";
    s.bat.geometry = sensor.geometry;
    const Eigen::Vector3d p_veh(p_true.x(), p_true.y(), run.depth_m);
    const Eigen::Vector3d p_S = p_veh + R * sensor.model.p_B_S_m;
    const double sang = sensor.model.angle_std_pct / 100.0 * sensor.model.beam_width_rad;
    for (const Eigen::Vector2d& ab : sensor.az_ze_rad) {
      const double a = ab.x() + noise.normal(0.0, sang), z = ab.y() + noise.normal(0.0, sang);
      const Eigen::Vector3d u_S(std::cos(a) * std::sin(z), std::sin(a) * std::sin(z), std::cos(z));
      const double r = trace(*world.truth_map, p_S, R * sensor.model.R_B_S * u_S, sensor.max_range_m);
      BatBeam b;
      if (!std::isfinite(r)) {
        b.valid = false;
      } else {
        const double sr = std::max(sensor.model.range_std_floor_m, sensor.model.range_std_pct / 100.0 * r);
        b.triple = Eigen::Vector3d(r + noise.normal(0.0, sr), ab.x(), ab.y());
      }
      s.bat.beams.push_back(b);
    }
    out.push_back(s);
  }
  return out;
}

double nees(const Eigen::Vector2d& est, const Eigen::Matrix2d& P, const Eigen::Vector2d& truth) {
  const Eigen::Vector2d d = est - truth;
  return d.dot(P.inverse() * d);
}

RunSpec monte_carlo_run(int seed, double prior_std_m) {
  RunSpec spec;
  spec.pings = 60;
  spec.speed_mps = 2.0;
  RandomStream rng(static_cast<std::uint64_t>(seed), "test/nees/nav_error");
  spec.nav_error_NE_m = Eigen::Vector2d(rng.normal(0, prior_std_m), rng.normal(0, prior_std_m));
  spec.start_NE_m = Eigen::Vector2d(rng.uniform(-800, 500), rng.uniform(-800, 500));
  return spec;
}

}  // namespace terrlab::nav::test
