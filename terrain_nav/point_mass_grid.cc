#include "terrain_nav/point_mass_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "terrain_nav/drift_convolution.h"

namespace terrlab::nav {

void PointMassGrid::layout(const Eigen::Vector2d& c, double half_width_m, int n) { layout(c, half_width_m, half_width_m, n); }

void PointMassGrid::layout(const Eigen::Vector2d& c, double hn, double he, int n) {
  const double dn = 2.0 * hn / (n - 1), de = 2.0 * he / (n - 1);
  cells = terrain::OffsetGrid{c.x() - hn, c.y() - he, dn, de, n, n};
  mass.assign(cells.size(), 0.0);
}

Eigen::Vector2d PointMassGrid::position(std::size_t k) const {
  const auto i = static_cast<int>(k / static_cast<std::size_t>(cells.n_east));
  const auto j = static_cast<int>(k % static_cast<std::size_t>(cells.n_east));
  return {cells.north0_m + i * cells.dnorth_m, cells.east0_m + j * cells.deast_m};
}

void PointMassGrid::set_gaussian(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov) {
  const Eigen::Matrix2d inv = cov.inverse();
  for (std::size_t k = 0; k < mass.size(); ++k) {
    const Eigen::Vector2d d = position(k) - mean;
    mass[k] = std::exp(-0.5 * d.dot(inv * d));
  }
  normalise();
}

void PointMassGrid::set_uniform() {
  std::fill(mass.begin(), mass.end(), 1.0);
  normalise();
}

void PointMassGrid::normalise() {
  double s = 0;
  for (double v : mass) s += v;
  if (s > 0) {
    for (double& v : mass) v /= s;
  }
}

bool PointMassGrid::multiply(const std::vector<double>& ll) {
  double mx = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < mass.size(); ++k) {
    if (mass[k] > 0) mx = std::max(mx, ll[k] + std::log(mass[k]));
  }
  if (!std::isfinite(mx)) return false;
  double s = 0;
  std::vector<double> out(mass.size());
  for (std::size_t k = 0; k < mass.size(); ++k) {
    out[k] = mass[k] > 0 ? std::exp(ll[k] + std::log(mass[k]) - mx) : 0.0;
    s += out[k];
  }
  if (!(s > 0)) return false;
  for (std::size_t k = 0; k < mass.size(); ++k) mass[k] = out[k] / s;
  return true;
}

void PointMassGrid::convolve(const Eigen::Matrix2d& Q, DriftConvolution how) {
  const Eigen::Matrix2d Qc{{Q(0, 0) / (cells.dnorth_m * cells.dnorth_m), Q(0, 1) / (cells.dnorth_m * cells.deast_m)},
                           {Q(1, 0) / (cells.dnorth_m * cells.deast_m), Q(1, 1) / (cells.deast_m * cells.deast_m)}};
  convolve_drift(mass, cells.n_north, cells.n_east, Qc, how);
  normalise();
}

Eigen::Vector2d PointMassGrid::mean() const {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < mass.size(); ++k) m += mass[k] * position(k);
  return m;
}

Eigen::Matrix2d PointMassGrid::covariance(const Eigen::Vector2d& about) const {
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < mass.size(); ++k) {
    if (mass[k] == 0) continue;
    const Eigen::Vector2d d = position(k) - about;
    P += mass[k] * d * d.transpose();
  }
  return P;
}

std::size_t PointMassGrid::argmax() const {
  return static_cast<std::size_t>(std::max_element(mass.begin(), mass.end()) - mass.begin());
}

void PointMassGrid::shift_cells(int di, int dj) {
  if (di == 0 && dj == 0) return;
  const int n = cells.n_north, m = cells.n_east;
  std::vector<double> out(mass.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    const int si = i + di;
    if (si < 0 || si >= n) continue;
    for (int j = 0; j < m; ++j) {
      const int sj = j + dj;
      if (sj < 0 || sj >= m) continue;
      out[static_cast<std::size_t>(i * m + j)] = mass[static_cast<std::size_t>(si * m + sj)];
    }
  }
  mass.swap(out);
  cells.north0_m += di * cells.dnorth_m;
  cells.east0_m += dj * cells.deast_m;
  normalise();
}

void PointMassGrid::follow_mean(double fraction) {
  const Eigen::Vector2d c(cells.north0_m + 0.5 * (cells.n_north - 1) * cells.dnorth_m,
                          cells.east0_m + 0.5 * (cells.n_east - 1) * cells.deast_m);
  const Eigen::Vector2d off = mean() - c;
  const double hn = 0.5 * (cells.n_north - 1) * cells.dnorth_m, he = 0.5 * (cells.n_east - 1) * cells.deast_m;
  if (std::abs(off.x()) > fraction * hn || std::abs(off.y()) > fraction * he) {
    shift_cells(static_cast<int>(std::lround(off.x() / cells.dnorth_m)), static_cast<int>(std::lround(off.y() / cells.deast_m)));
  }
}

void PointMassGrid::resample_to(const terrain::OffsetGrid& t) {
  std::vector<double> out(t.size(), 0.0);
  const int n = cells.n_north, m = cells.n_east;
  for (int i = 0; i < t.n_north; ++i) {
    const double u = (t.north0_m + i * t.dnorth_m - cells.north0_m) / cells.dnorth_m;
    const int i0 = static_cast<int>(std::floor(u));
    if (u < 0 || i0 >= n - 1) continue;
    const double fu = u - i0;
    for (int j = 0; j < t.n_east; ++j) {
      const double v = (t.east0_m + j * t.deast_m - cells.east0_m) / cells.deast_m;
      const int j0 = static_cast<int>(std::floor(v));
      if (v < 0 || j0 >= m - 1) continue;
      const double fv = v - j0;
      const auto at = [&](int a, int b) { return mass[static_cast<std::size_t>(a * m + b)]; };
      out[static_cast<std::size_t>(i * t.n_east + j)] =
          (1 - fu) * ((1 - fv) * at(i0, j0) + fv * at(i0, j0 + 1)) + fu * ((1 - fv) * at(i0 + 1, j0) + fv * at(i0 + 1, j0 + 1));
    }
  }
  double s = 0;
  for (double v : out) s += v;
  if (!(s > 0)) {
    // The mass lies between target nodes (a very narrow peak): put it on the nearest target cell.
    const Eigen::Vector2d x = mean();
    const int i = std::clamp(static_cast<int>(std::lround((x.x() - t.north0_m) / t.dnorth_m)), 0, t.n_north - 1);
    const int j = std::clamp(static_cast<int>(std::lround((x.y() - t.east0_m) / t.deast_m)), 0, t.n_east - 1);
    out[static_cast<std::size_t>(i * t.n_east + j)] = 1.0;
  }
  cells = t;
  mass.swap(out);
  normalise();
}

Snapshot PointMassGrid::snapshot() const {
  Snapshot s;
  s.is_grid = true;
  s.cells = cells;
  s.density.resize(mass.size());
  const double area = cells.dnorth_m * cells.deast_m;
  for (std::size_t k = 0; k < mass.size(); ++k) s.density[k] = static_cast<float>(mass[k] / area);
  return s;
}

double PointMassGrid::edge_mass() const {
  double s = 0;
  const int n = cells.n_north, m = cells.n_east;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (i == 0 || j == 0 || i == n - 1 || j == m - 1) s += mass[static_cast<std::size_t>(i * m + j)];
    }
  }
  return s;
}

void grid_estimate(const PointMassGrid& g, PointEstimate how, Eigen::Vector2d& x, Eigen::Matrix2d& P) {
  x = how == PointEstimate::kMl ? g.position(g.argmax()) : g.mean();
  P = g.covariance(x);
  // A single-cell PDF still has the cell's own extent (uniform within it).
  P(0, 0) += g.cells.dnorth_m * g.cells.dnorth_m / 12.0;
  P(1, 1) += g.cells.deast_m * g.cells.deast_m / 12.0;
}

}  // namespace terrlab::nav
