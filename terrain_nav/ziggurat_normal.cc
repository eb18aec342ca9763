#include "terrain_nav/ziggurat_normal.h"

#include <cmath>
#include <limits>

namespace terrlab::nav {

namespace {
constexpr double kR = 3.442619855899;          // start of the tail (128 layers)
constexpr double kV = 9.91256303526217e-3;     // area of every layer
/// Uniform in (0, 1): never 0, so its log is finite.
double open01(RandomStream& rng) { return (static_cast<double>(rng.next_u64() >> 11) + 0.5) * 0x1.0p-53; }
}  // namespace

ZigguratNormal::Tables ZigguratNormal::make_tables() {
  Tables k{};
  double f = std::exp(-0.5 * kR * kR);
  k.x[0] = kV / f;
  k.x[1] = kR;
  k.x[kLayers] = 0.0;
  for (int i = 2; i < kLayers; ++i) {
    k.x[i] = std::sqrt(-2.0 * std::log(kV / k.x[i - 1] + f));
    f = std::exp(-0.5 * k.x[i] * k.x[i]);
  }
  for (int i = 0; i <= kLayers; ++i) k.f[i] = std::exp(-0.5 * k.x[i] * k.x[i]);
  for (int i = 0; i < kLayers; ++i) k.ratio2[i] = (k.x[i + 1] / k.x[i]) * (k.x[i + 1] / k.x[i]);
  return k;
}

double ZigguratNormal::slow(RandomStream& rng, const Tables& t, unsigned i, double u) {
  if (i == 0) {
    // Base layer outside its rectangle: the tail beyond kR (Marsaglia 1964).
    double x = 0, y = 0;
    do {
      x = std::log(open01(rng)) / kR;
      y = std::log(open01(rng));
    } while (-2.0 * y < x * x);
    return u < 0 ? x - kR : kR - x;
  }
  // Wedge between the rectangle and the curve: a height uniform in the layer, accepted under
  // the density.
  const double x = u * t.x[i];
  const double y = t.f[i] + rng.uniform01() * (t.f[i + 1] - t.f[i]);
  if (y < std::exp(-0.5 * x * x)) return x;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace terrlab::nav
