#include "common/core/beam_cone.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace terrlab {

std::vector<ConeRay> sample_cone(double beam_width_rad, int rays) {
  auto make = [](double psi, double roll, double weight) {
    ConeRay r;
    r.off_axis_rad = psi;
    r.roll_rad = roll;
    r.weight = weight;
    r.direction = Eigen::Vector3d(std::sin(psi) * std::cos(roll), std::sin(psi) * std::sin(roll), std::cos(psi));
    return r;
  };
  if (rays <= 1 || beam_width_rad <= 0.0) return {make(0.0, 0.0, 1.0)};
  const int others = rays - 1;
  const int rings = std::max(1, static_cast<int>(std::lround(std::sqrt(others / 3.0))));
  // Ring i gets a share proportional to i; the rounding remainder goes to the outer rings.
  std::vector<int> count(static_cast<std::size_t>(rings) + 1, 0);
  const double total = rings * (rings + 1) / 2.0;
  int assigned = 0;
  for (int i = 1; i <= rings; ++i) {
    count[static_cast<std::size_t>(i)] = std::max(1, static_cast<int>(std::floor(others * i / total)));
    assigned += count[static_cast<std::size_t>(i)];
  }
  for (int i = rings; assigned < others; i = i == 1 ? rings : i - 1) {
    ++count[static_cast<std::size_t>(i)];
    ++assigned;
  }
  for (int i = 1; assigned > others; i = i == rings ? 1 : i + 1) {
    if (count[static_cast<std::size_t>(i)] > 1) {
      --count[static_cast<std::size_t>(i)];
      --assigned;
    }
  }
  const double half = beam_width_rad / 2.0;
  const double step = half / rings;
  auto pattern = [half](double psi) { return std::exp(-std::numbers::ln2 * (psi / half) * (psi / half)); };
  // Annulus each ring stands for, in units of step^2: centre [0, 1/2], ring i [i - 1/2, i + 1/2], outer [R - 1/2, R].
  std::vector<ConeRay> out;
  out.reserve(static_cast<std::size_t>(rays));
  out.push_back(make(0.0, 0.0, 0.25 * pattern(0.0)));
  for (int i = 1; i <= rings; ++i) {
    const double outer = i == rings ? i : i + 0.5;
    const double area = outer * outer - (i - 0.5) * (i - 0.5);
    const int n = count[static_cast<std::size_t>(i)];
    for (int j = 0; j < n; ++j) {
      const double psi = step * i;
      out.push_back(make(psi, 2.0 * std::numbers::pi * j / n, area / n * pattern(psi)));
    }
  }
  double sum = 0.0;
  for (const ConeRay& r : out) sum += r.weight;
  for (ConeRay& r : out) r.weight /= sum;
  return out;
}

Eigen::Matrix3d beam_frame(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d e = std::abs(z.x()) < std::cos(25.0 * std::numbers::pi / 180.0) ? Eigen::Vector3d::UnitX()
                                                                                        : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = (e - e.dot(z) * z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace terrlab
