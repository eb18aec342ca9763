#include "terrain_nav/node/nav_messages.h"

#include <algorithm>
#include <cmath>

#include "common/core/rotations.h"
#include "common/node/vector_message.h"

namespace terrlab::nav {

Nav from_message(const msg::NavSolution& s) {
  Nav n;
  n.stamp_ns = s.header().stamp_ns();
  n.lat_rad = s.lat_rad();
  n.lon_rad = s.lon_rad();
  n.depth_m = s.depth_m();
  n.attitude = Euler{s.roll_rad(), s.pitch_rad(), s.heading_rad()};
  n.roll_std_rad = s.roll_std_rad();
  n.pitch_std_rad = s.pitch_std_rad();
  n.heading_std_rad = s.heading_std_rad();
  n.depth_std_m = s.depth_std_m();
  const auto& c = s.cov_NE_m2();
  n.cov_NE_m2 << c[0], c[1], c[2], c[3];
  n.v_N_mps = node::from_vector3(s.v_N_mps());
  n.fixes_accepted = s.fixes_accepted();
  return n;
}

Bat from_message(const msg::BathyPing& p) {
  Bat b;
  b.stamp_ns = p.header().stamp_ns();
  b.sensor = p.sensor();
  b.geometry = p.geometry() == msg::BeamGeometry::VECTOR_BM ? BeamGeometry::kVectorBM : BeamGeometry::kRangeB;
  b.beams.reserve(p.beams().size());
  for (const msg::Beam& m : p.beams()) {
    BatBeam beam;
    beam.triple = Eigen::Vector3d(m.triple()[0], m.triple()[1], m.triple()[2]);
    beam.valid = m.valid();
    if (m.has_cov()) {
      Eigen::Matrix3d c;
      for (int i = 0; i < 9; ++i) c(i / 3, i % 3) = m.cov_m2()[static_cast<std::size_t>(i)];
      beam.cov_m2 = c;
    }
    b.beams.push_back(beam);
  }
  return b;
}

SensorModel sensor_model(const msg::SensorInfo& info, bool beams_in_sensor_frame) {
  SensorModel s;
  s.p_B_S_m = node::from_vector3(info.p_B_S_m());
  if (beams_in_sensor_frame) {
    s.R_B_S = R_N_B_from_euler(info.rpy_B_S_rad().x(), info.rpy_B_S_rad().y(), info.rpy_B_S_rad().z());
  }
  s.beam_width_rad = info.beam_width_rad();
  s.rays_per_beam = static_cast<int>(std::max<std::uint32_t>(1, info.rays_per_beam()));
  switch (info.detection()) {
    case msg::BeamDetection::AXIS: s.detection = ConeDetection::kAxis; break;
    case msg::BeamDetection::CLOSEST: s.detection = ConeDetection::kClosest; break;
    case msg::BeamDetection::CENTRE_OF_GRAVITY: s.detection = ConeDetection::kCentreOfGravity; break;
  }
  s.range_std_pct = info.range_std_pct();
  s.angle_std_pct = info.angle_std_pct();
  return s;
}

msg::PositionFix to_message(const Fix& fix, const std::string& estimator, const std::string& source) {
  msg::PositionFix m;
  m.header().stamp_ns(fix.stamp_ns);
  m.header().source(source);
  m.estimator(estimator);
  m.lat_rad(fix.lat_rad);
  m.lon_rad(fix.lon_rad);
  m.depth_m(fix.depth_m);
  std::array<double, 9> c{};
  for (int i = 0; i < 9; ++i) c[static_cast<std::size_t>(i)] = fix.cov_NED_m2(i / 3, i % 3);
  m.cov_NED_m2(c);
  m.depth_bias_m(fix.estimate.depth_bias_m);
  m.depth_bias_std_m(fix.estimate.depth_bias_std_m);
  switch (fix.estimate.status) {
    case FixStatus::kInitialising: m.status(msg::FixStatus::INITIALISING); break;
    case FixStatus::kConverged: m.status(msg::FixStatus::CONVERGED); break;
    case FixStatus::kDiverged: m.status(msg::FixStatus::DIVERGED); break;
    case FixStatus::kNoCoverage: m.status(msg::FixStatus::NO_COVERAGE); break;
  }
  m.beams_used(static_cast<uint32_t>(fix.estimate.beams_used));
  switch (fix.kind) {
    case FixKind::kRecursive: m.kind(msg::FixKind::RECURSIVE); break;
    case FixKind::kIndependent: m.kind(msg::FixKind::INDEPENDENT); break;
    case FixKind::kPosterior: m.kind(msg::FixKind::POSTERIOR); break;
    case FixKind::kFeedback: m.kind(msg::FixKind::FEEDBACK); break;
  }
  if (fix.increment) {
    m.inc_lat_rad(fix.inc_lat_rad);
    m.inc_lon_rad(fix.inc_lon_rad);
    const Eigen::Matrix2d& Y = fix.increment->info_NE_per_m2;
    m.inc_info_NE_per_m2({Y(0, 0), Y(0, 1), Y(1, 0), Y(1, 1)});
  }
  m.mass_outside_main_mode(fix.mass_outside_main_mode);
  m.multimodal(fix.multimodal);
  m.reinitialisations(static_cast<uint32_t>(fix.reinitialisations));
  return m;
}

msg::FilterSnapshot to_message(const Snapshot& s, const Fix& fix, const std::string& estimator,
                               const terrain::Map& map, std::size_t max_particles) {
  msg::FilterSnapshot m;
  m.header().stamp_ns(fix.stamp_ns);
  m.estimator(estimator);
  // Offsets are navigation errors: the centre is the navigation solution (fix minus the estimate).
  const terrain::NorthEast p = map.frame().to_local({fix.lat_rad, fix.lon_rad});
  const terrain::GeoPoint c = map.frame().to_geodetic(
      {p.north_m - fix.estimate.delta_NE_m.x(), p.east_m - fix.estimate.delta_NE_m.y()});
  m.center_lat_rad(c.lat_rad);
  m.center_lon_rad(c.lon_rad);
  if (s.is_grid) {
    m.kind(msg::SnapshotKind::PDF_GRID);
    m.rows(static_cast<uint32_t>(s.cells.n_north));
    m.cols(static_cast<uint32_t>(s.cells.n_east));
    m.first_north_m(s.cells.north0_m);
    m.first_east_m(s.cells.east0_m);
    m.cell_north_m(s.cells.dnorth_m);
    m.cell_east_m(s.cells.deast_m);
    m.density(s.density);
  } else {
    m.kind(msg::SnapshotKind::PARTICLES);
    const std::size_t n = s.weight.size(), stride = std::max<std::size_t>(1, (n + max_particles - 1) / max_particles);
    std::vector<float> north, east, weight;
    double sum = 0;
    for (std::size_t i = 0; i < n; i += stride) {
      north.push_back(s.north_m[i]);
      east.push_back(s.east_m[i]);
      weight.push_back(s.weight[i]);
      sum += s.weight[i];
    }
    for (float& w : weight) w = static_cast<float>(w / (sum > 0 ? sum : 1.0));
    m.north_m(north);
    m.east_m(east);
    m.weight(weight);
  }
  return m;
}

}  // namespace terrlab::nav
