#include "terrain_nav/multimodality.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace terrlab::nav {

double mass_outside_main_mode(const std::vector<float>& density, int rows, int cols, double hdr_mass) {
  const std::size_t n = density.size();
  if (rows <= 0 || cols <= 0 || n != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)) return 0.0;
  double total = 0;
  for (float v : density) total += v > 0 ? v : 0.0;
  if (!(total > 0)) return 0.0;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return density[a] > density[b]; });
  // The highest-density region: the densest cells up to hdr_mass of the total.
  std::vector<char> in(n, 0);
  double acc = 0;
  for (std::size_t k : order) {
    if (acc >= hdr_mass * total || !(density[k] > 0)) break;
    in[k] = 1;
    acc += density[k];
  }
  // Its connected parts, and the mass of each.
  std::vector<int> label(n, -1);
  std::vector<double> part_mass;
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (!in[s] || label[s] >= 0) continue;
    const int id = static_cast<int>(part_mass.size());
    part_mass.push_back(0.0);
    stack.assign(1, s);
    label[s] = id;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      part_mass[static_cast<std::size_t>(id)] += density[k];
      const int i = static_cast<int>(k / static_cast<std::size_t>(cols)), j = static_cast<int>(k % static_cast<std::size_t>(cols));
      for (int di = -1; di <= 1; ++di) {
        for (int dj = -1; dj <= 1; ++dj) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= rows || b >= cols) continue;
          const std::size_t m = static_cast<std::size_t>(a) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(b);
          if (in[m] && label[m] < 0) {
            label[m] = id;
            stack.push_back(m);
          }
        }
      }
    }
  }
  const double main = part_mass.empty() ? 0.0 : *std::max_element(part_mass.begin(), part_mass.end());
  return std::clamp((acc - main) / total, 0.0, 1.0);
}

double mass_outside_main_mode(const Snapshot& s, double hdr_mass) {
  if (s.is_grid) return mass_outside_main_mode(s.density, s.cells.n_north, s.cells.n_east, hdr_mass);
  const std::size_t n = std::min({s.north_m.size(), s.east_m.size(), s.weight.size()});
  if (n == 0) return 0.0;
  float n0 = s.north_m[0], n1 = n0, e0 = s.east_m[0], e1 = e0;
  for (std::size_t k = 0; k < n; ++k) {
    n0 = std::min(n0, s.north_m[k]);
    n1 = std::max(n1, s.north_m[k]);
    e0 = std::min(e0, s.east_m[k]);
    e1 = std::max(e1, s.east_m[k]);
  }
  constexpr int kBins = 64;
  const double dn = std::max(static_cast<double>(n1 - n0), 1e-9) / kBins, de = std::max(static_cast<double>(e1 - e0), 1e-9) / kBins;
  std::vector<float> h(static_cast<std::size_t>(kBins * kBins), 0.0f);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = std::min(kBins - 1, static_cast<int>((s.north_m[k] - n0) / dn));
    const int j = std::min(kBins - 1, static_cast<int>((s.east_m[k] - e0) / de));
    h[static_cast<std::size_t>(i * kBins + j)] += std::max(s.weight[k], 0.0f);
  }
  return mass_outside_main_mode(h, kBins, kBins, hdr_mass);
}

}  // namespace terrlab::nav
