#include "common/terrain/synthetic_seabed.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/terrain/random_draws.h"

namespace terrlab::terrain {

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kMaxSize_m = 10000.0;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// 2-D gradient noise (Perlin) with gradients hashed from the lattice point and an octave key.
double gradient_noise(double x, double y, std::uint64_t key) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const double tx = x - fx;
  const double ty = y - fy;
  auto dot_grad = [key](std::int64_t gx, std::int64_t gy, double dx, double dy) {
    const std::uint64_t h = splitmix64(key ^ splitmix64(static_cast<std::uint64_t>(gx) * 0x8cb92ba72f3d8dd7ULL +
                                                         static_cast<std::uint64_t>(gy)));
    const double angle = static_cast<double>(h >> 11) * 0x1.0p-53 * 2.0 * kPi;
    return std::cos(angle) * dx + std::sin(angle) * dy;
  };
  auto fade = [](double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); };
  const double n00 = dot_grad(ix, iy, tx, ty);
  const double n10 = dot_grad(ix + 1, iy, tx - 1.0, ty);
  const double n01 = dot_grad(ix, iy + 1, tx, ty - 1.0);
  const double n11 = dot_grad(ix + 1, iy + 1, tx - 1.0, ty - 1.0);
  const double u = fade(tx);
  const double v = fade(ty);
  const double a = n00 + u * (n10 - n00);
  const double b = n01 + u * (n11 - n01);
  return a + v * (b - a);  // in about [-0.7, 0.7]
}

/// 1 inside the region, 0 farther than taper_m outside it, linear in between.
double region_weight(const NorthEastBounds& r, double taper_m, double n, double e) {
  const double dn = std::max({r.north_min_m - n, n - r.north_max_m, 0.0});
  const double de = std::max({r.east_min_m - e, e - r.east_max_m, 0.0});
  const double d = std::hypot(dn, de);
  if (taper_m <= 0.0) {
    return d > 0.0 ? 0.0 : 1.0;
  }
  return std::clamp(1.0 - d / taper_m, 0.0, 1.0);
}

double distance_to_segment(const NorthEast& a, const NorthEast& b, double n, double e) {
  const double vn = b.north_m - a.north_m;
  const double ve = b.east_m - a.east_m;
  const double len2 = vn * vn + ve * ve;
  const double u = len2 > 0.0 ? std::clamp(((n - a.north_m) * vn + (e - a.east_m) * ve) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(n - (a.north_m + u * vn), e - (a.east_m + u * ve));
}

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw std::invalid_argument("synthetic seabed: " + what);
  }
}

struct Ridge {
  NorthEast a;
  NorthEast b;
  double height_m;
  double sigma_m;
};

}  // namespace

Grid make_synthetic_seabed(const SyntheticSeabedSpec& spec, const GeoPoint& origin, std::uint64_t seed) {
  require(spec.size_north_m > 0.0 && spec.size_north_m <= kMaxSize_m,
          "size_north_m must be in (0, 10000] m, got " + std::to_string(spec.size_north_m));
  require(spec.size_east_m > 0.0 && spec.size_east_m <= kMaxSize_m,
          "size_east_m must be in (0, 10000] m, got " + std::to_string(spec.size_east_m));
  require(spec.spacing_m > 0.0 && std::isfinite(spec.spacing_m),
          "spacing_m must be positive, got " + std::to_string(spec.spacing_m));
  require(spec.fractal.roughness >= 0.0 && spec.fractal.roughness < 1.0,
          "fractal.roughness must be in [0, 1), got " + std::to_string(spec.fractal.roughness));
  require(spec.fractal.amplitude_m >= 0.0, "fractal.amplitude_m must be >= 0");
  require(spec.fractal.wavelength_m > 0.0, "fractal.wavelength_m must be positive");
  for (const auto& c : spec.canyons) require(c.width_m > 0.0, "canyon width_m must be positive");
  for (const auto& s : spec.seamounts) require(s.radius_m > 0.0, "seamount radius_m must be positive");
  for (const auto& r : spec.parallel_ridges) require(r.wavelength_m > 0.0, "parallel_ridges wavelength_m must be positive");
  for (const auto& f : spec.ridge_fields) {
    require(f.count >= 0 && f.width_m > 0.0, "ridge_field needs count >= 0 and width_m > 0");
  }

  GridGeometry g;
  g.rows = static_cast<int>(std::floor(spec.size_north_m / spec.spacing_m + 1e-9)) + 1;
  g.cols = static_cast<int>(std::floor(spec.size_east_m / spec.spacing_m + 1e-9)) + 1;
  g.dnorth_m = g.deast_m = spec.spacing_m;
  g.north0_m = -0.5 * (g.rows - 1) * spec.spacing_m;
  g.east0_m = -0.5 * (g.cols - 1) * spec.spacing_m;
  Grid grid(LocalFrame(origin), g);

  std::mt19937_64 rng(seed);
  // Octaves down to twice the node spacing; each with its own key and lattice offset.
  struct Octave {
    std::uint64_t key;
    double offset_x;
    double offset_y;
    double inv_wavelength;
    double weight;
  };
  std::vector<Octave> octaves;
  double weight_sum = 0.0;
  if (spec.fractal.amplitude_m > 0.0) {
    double wavelength = spec.fractal.wavelength_m;
    double weight = 1.0;
    for (int k = 0; k < 24 && wavelength >= 2.0 * spec.spacing_m; ++k) {
      Octave o{rng(), 1000.0 * uniform01(rng), 1000.0 * uniform01(rng), 1.0 / wavelength, weight};
      octaves.push_back(o);
      weight_sum += weight;
      wavelength *= 0.5;
      weight *= spec.fractal.roughness;
    }
  }
  // 0.7 is about the largest |value| of one octave of gradient noise.
  const double fractal_scale = weight_sum > 0.0 ? spec.fractal.amplitude_m / (0.7 * weight_sum) : 0.0;

  std::vector<Ridge> ridges;
  for (const RidgeField& f : spec.ridge_fields) {
    const NorthEastBounds& r = f.region;
    const double size = std::max(r.north_max_m - r.north_min_m, r.east_max_m - r.east_min_m);
    for (int k = 0; k < f.count; ++k) {
      const double cn = r.north_min_m + uniform01(rng) * (r.north_max_m - r.north_min_m);
      const double ce = r.east_min_m + uniform01(rng) * (r.east_max_m - r.east_min_m);
      const double az = uniform01(rng) * kPi;
      const double half = (0.15 + 0.25 * uniform01(rng)) * size;
      const double h = f.height_m * (0.6 + 0.8 * uniform01(rng));
      ridges.push_back({{cn - half * std::cos(az), ce - half * std::sin(az)},
                        {cn + half * std::cos(az), ce + half * std::sin(az)},
                        h,
                        f.width_m / 4.0});
    }
  }

  for (int row = 0; row < g.rows; ++row) {
    for (int col = 0; col < g.cols; ++col) {
      const NorthEast p = grid.node_position(row, col);
      const double n = p.north_m;
      const double e = p.east_m;
      double depth = spec.base_depth_m + spec.slope_north * n + spec.slope_east * e;
      double relief = 0.0;
      for (const Octave& o : octaves) {
        relief += o.weight * gradient_noise(n * o.inv_wavelength + o.offset_x, e * o.inv_wavelength + o.offset_y, o.key);
      }
      depth += fractal_scale * relief;
      for (const Seamount& s : spec.seamounts) {
        const double r2 = (n - s.north_m) * (n - s.north_m) + (e - s.east_m) * (e - s.east_m);
        depth -= s.height_m * std::exp(-0.5 * r2 / (s.radius_m * s.radius_m));
      }
      for (const Canyon& c : spec.canyons) {
        const double d = distance_to_segment(c.start, c.end, n, e);
        const double half = 0.5 * c.width_m;
        if (d < half) {
          depth += c.depth_m * 0.5 * (1.0 + std::cos(kPi * d / half));
        }
      }
      for (const Ridge& r : ridges) {
        const double d = distance_to_segment(r.a, r.b, n, e);
        depth -= r.height_m * std::exp(-0.5 * d * d / (r.sigma_m * r.sigma_m));
      }
      for (const FlatPlain& f : spec.plains) {
        const double w = region_weight(f.region, f.taper_m, n, e);
        depth = (1.0 - w) * depth + w * f.depth_m;
      }
      for (const ParallelRidges& pr : spec.parallel_ridges) {
        const double w = region_weight(pr.region, pr.taper_m, n, e);
        const double x = n * std::cos(pr.azimuth_rad) + e * std::sin(pr.azimuth_rad);
        const double ridged = pr.depth_m + pr.amplitude_m * std::sin(2.0 * kPi * x / pr.wavelength_m);
        depth = (1.0 - w) * depth + w * ridged;
      }
      if (depth < 0.0) {
        std::ostringstream msg;
        msg << "synthetic seabed: depth " << depth << " m (above the surface) at north " << n << " m, east " << e
            << " m; raise base_depth_m or lower the relief";
        throw std::invalid_argument(msg.str());
      }
      grid.set_depth_m(row, col, static_cast<float>(depth));
    }
  }
  grid.set_uniform_node_std_m(static_cast<float>(spec.node_std_m));
  grid.set_source("synthetic seabed (seed " + std::to_string(seed) + ")");
  return grid;
}

}  // namespace terrlab::terrain
