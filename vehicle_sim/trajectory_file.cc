#include "vehicle_sim/trajectory_file.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/core/rotations.h"
#include "common/config/config.h"
#include "common/core/wgs84.h"

namespace terrlab::vehicle {
namespace {

constexpr double kDeg = 0.017453292519943295;

std::string seconds(double t) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << t << " s";
  return s.str();
}

/// Times strictly increasing with no gap above max_gap_s; returns them.
std::vector<double> checked_times(const CsvTable& t, double max_gap_s) {
  if (t.rows.size() < 2) throw CsvError(t.name + ": needs at least two rows, has " + std::to_string(t.rows.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double ti = t.at(i, "time_s");
    if (!out.empty()) {
      if (ti <= out.back()) {
        throw CsvError(t.where(i) + "time_s " + seconds(ti) + " is not after " + seconds(out.back()) + " (line " +
                       std::to_string(t.line[i - 1]) + "): time must increase");
      }
      if (ti - out.back() > max_gap_s) {
        throw CsvError(t.where(i) + "a gap of " + seconds(ti - out.back()) + " after line " + std::to_string(t.line[i - 1]) +
                       " is longer than max_gap_s (" + seconds(max_gap_s) + ")");
      }
    }
    out.push_back(ti);
  }
  return out;
}

/// Index i with t[i] <= x < t[i+1] (the last interval for x == t.back()).
std::size_t interval(const std::vector<double>& t, double x) {
  auto it = std::upper_bound(t.begin(), t.end(), x);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - t.begin()) - 1));
  return std::min(i, t.size() - 2);
}

CsvTable read_position(const TrajectoryFiles& files) {
  return read_csv_table(files.position_csv, {"time_s", "lat_deg", "lon_deg", "depth_m"});
}
CsvTable read_attitude(const TrajectoryFiles& files) {
  return read_csv_table(files.attitude_csv, {"time_s", "roll_deg", "pitch_deg", "heading_deg"});
}

/// [start_time_s, end of the overlap] in trajectory time; throws CsvError.
std::pair<double, double> checked_span(const TrajectoryFiles& files, const std::vector<double>& t_pos,
                                       const std::vector<double>& t_att) {
  const double begin = std::max(t_pos.front(), t_att.front());
  const double end = std::min(t_pos.back(), t_att.back());
  if (!(end > begin)) {
    throw CsvError(files.position_csv.string() + " (" + seconds(t_pos.front()) + " to " + seconds(t_pos.back()) + ") and " +
                   files.attitude_csv.string() + " (" + seconds(t_att.front()) + " to " + seconds(t_att.back()) +
                   ") do not overlap in time");
  }
  const double start = files.start_time_s.value_or(begin);
  if (start < begin || start >= end) {
    throw CsvError("trajectory start_time_s " + seconds(start) + " is outside the time both files cover (" +
                   seconds(begin) + " to " + seconds(end) + ")");
  }
  return {start, end};
}

}  // namespace

void check_trajectory_files(const TrajectoryFiles& files, double duration_s) {
  try {
    const auto pos = read_position(files);
    const auto att = read_attitude(files);
    const auto [start, end] = checked_span(files, checked_times(pos, files.max_gap_s), checked_times(att, files.max_gap_s));
    if (duration_s > end - start + 1e-9) {
      throw CsvError("the files cover " + seconds(end - start) + " from trajectory time " + seconds(start) +
                     ", the run lasts " + seconds(duration_s));
    }
  } catch (const CsvError& e) {
    throw config::Error(files.where + ": key 'vehicle.trajectory': " + e.what());
  }
}

TrueTrajectory::TrueTrajectory(const TrajectoryFiles& files, std::shared_ptr<const terrain::Grid> grid)
    : grid_(std::move(grid)), seabed_(grid_) {
  const auto pos = read_position(files);
  const auto att = read_attitude(files);
  t_pos_ = checked_times(pos, files.max_gap_s);
  t_att_ = checked_times(att, files.max_gap_s);
  for (std::size_t i = 0; i < pos.rows.size(); ++i) {
    const double lat = pos.at(i, "lat_deg");
    if (std::abs(lat) > 90) throw CsvError(pos.where(i) + "lat_deg must be in [-90, 90]");
    const auto ne = grid_->frame().to_local({lat * kDeg, wrap_pi(pos.at(i, "lon_deg") * kDeg)});
    p_N_m_.emplace_back(ne.north_m, ne.east_m, pos.at(i, "depth_m"));
  }
  // Tangents: the derivative of the quadratic through each record and its neighbours (the two nearest
  // at the ends), second-order accurate also for uneven record times; with two records the secant.
  const std::size_t n = p_N_m_.size();
  tangent_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (n == 2) {
      tangent_[i] = (p_N_m_[1] - p_N_m_[0]) / (t_pos_[1] - t_pos_[0]);
      continue;
    }
    const std::size_t a = i == 0 ? 0 : (i + 1 == n ? n - 3 : i - 1);
    const double x = t_pos_[i], x0 = t_pos_[a], x1 = t_pos_[a + 1], x2 = t_pos_[a + 2];
    // Derivatives of the Lagrange basis polynomials at x.
    const double l0 = ((x - x1) + (x - x2)) / ((x0 - x1) * (x0 - x2));
    const double l1 = ((x - x0) + (x - x2)) / ((x1 - x0) * (x1 - x2));
    const double l2 = ((x - x0) + (x - x1)) / ((x2 - x0) * (x2 - x1));
    tangent_[i] = l0 * p_N_m_[a] + l1 * p_N_m_[a + 1] + l2 * p_N_m_[a + 2];
  }
  for (std::size_t i = 0; i < att.rows.size(); ++i) {
    const auto R = R_N_B_from_euler(att.at(i, "roll_deg") * kDeg, att.at(i, "pitch_deg") * kDeg, att.at(i, "heading_deg") * kDeg);
    Eigen::Quaterniond q(R);
    // Keep consecutive quaternions in one hemisphere, so slerp takes the short way.
    if (!q_N_B_.empty() && q.dot(q_N_B_.back()) < 0) q.coeffs() *= -1.0;
    q_N_B_.push_back(q);
  }
  const auto [start, end] = checked_span(files, t_pos_, t_att_);
  start_time_s_ = start;
  end_s_ = end - start;
  const auto origin = grid_->frame().origin();
  gravity_mps2_ = geo::normal_gravity(origin.lat_rad, 0.0);
}

TruthSample TrueTrajectory::at(SimTime t) const {
  const double ts = to_seconds(t);
  if (ts < 0 || ts > end_s_ + 1e-9) {
    throw std::out_of_range("trajectory: t = " + seconds(ts) + " is outside [0, " + seconds(end_s_) + "]");
  }
  const double x = start_time_s_ + ts;
  TruthSample s;
  s.stamp = t;
  Eigen::Vector3d p_N_m;  // north, east (grid frame), depth
  {
    const std::size_t i = interval(t_pos_, x);
    const double h = t_pos_[i + 1] - t_pos_[i];
    const double u = std::clamp((x - t_pos_[i]) / h, 0.0, 1.0);
    const Eigen::Vector3d &p0 = p_N_m_[i], &p1 = p_N_m_[i + 1];
    const Eigen::Vector3d m0 = tangent_[i] * h, m1 = tangent_[i + 1] * h;
    // Cubic Hermite basis and its first two derivatives in u.
    const double u2 = u * u, u3 = u2 * u;
    p_N_m = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
    s.v_N_mps = ((6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1) / h;
    const Eigen::Vector3d a_N = ((12 * u - 6) * p0 + (6 * u - 4) * m0 + (-12 * u + 6) * p1 + (6 * u - 2) * m1) / (h * h);
    const auto geo = grid_->frame().to_geodetic({p_N_m.x(), p_N_m.y()});
    s.lat_rad = geo.lat_rad;
    s.lon_rad = geo.lon_rad;
    s.depth_m = p_N_m.z();
    const std::size_t j = interval(t_att_, x);
    const double ha = t_att_[j + 1] - t_att_[j];
    const double ua = std::clamp((x - t_att_[j]) / ha, 0.0, 1.0);
    const Eigen::Quaterniond q = q_N_B_[j].slerp(ua, q_N_B_[j + 1]);
    const Eigen::Matrix3d R = q.toRotationMatrix();
    s.attitude = euler_from_R_N_B(R);
    // Body rate of the interval: the rotation from record j to j+1, expressed in B.
    const Eigen::AngleAxisd d(q_N_B_[j].conjugate() * q_N_B_[j + 1]);
    s.w_B_rps = d.axis() * d.angle() / ha;
    s.v_B_mps = R.transpose() * s.v_N_mps;
    s.f_B_mps2 = R.transpose() * (a_N - Eigen::Vector3d(0, 0, gravity_mps2_));
  }
  if (const auto d = seabed_.depth_m(p_N_m.x(), p_N_m.y())) {
    s.altitude_m = *d - p_N_m.z();
    s.altitude_valid = true;
    s.seabed_contact = s.altitude_m <= 0;
  }
  return s;
}

}  // namespace terrlab::vehicle
