#pragma once
/// Standard normal draws by the ziggurat method (Marsaglia & Tsang 2000, 128 layers, in Doornik's
/// 2005 form), on the raw 64-bit outputs of a RandomStream: one raw output a draw in ~99% of cases,
/// no log or sqrt, against the polar method's ~2.5 outputs, a log and a sqrt. Exact (not an
/// approximation of the Gaussian), deterministic for a given stream; the tables come from std::exp
/// and std::log once (glibc: identical across our machines, as RandomStream's own normal()).
/// For the particle filter's hot loops (diffusion and roughening of 10^4 particles an update).
#include <cstdint>

#include "common/core/random_stream.h"

namespace terrlab::nav {

class ZigguratNormal {
 public:
  /// N(0, 1) from the stream's raw outputs.
  static double draw(RandomStream& rng) {
    const Tables& t = kTables;
    for (;;) {
      const std::uint64_t x = rng.next_u64();
      const unsigned i = static_cast<unsigned>(x & 0x7FU);                     // layer: bits 0-6
      const double u = 2.0 * (static_cast<double>(x >> 11) * 0x1.0p-53) - 1.0;  // bits 11-63
      if (u * u < t.ratio2[i]) return u * t.x[i];  // inside the layer's rectangle under the curve
      const double y = slow(rng, t, i, u);
      if (y == y) return y;
    }
  }

 private:
  static constexpr int kLayers = 128;
  struct Tables {
    double x[kLayers + 1];  ///< layer edges; x[0] the base layer's equivalent width
    double f[kLayers + 1];   ///< exp(-x[i]^2 / 2), the layers' heights (unnormalised density)
    double ratio2[kLayers];  ///< (x[i+1] / x[i])^2
  };
  static Tables make_tables();
  static inline const Tables kTables = make_tables();  // built once at start-up
  /// The wedge or the tail; NaN when the draw is rejected.
  static double slow(RandomStream& rng, const Tables& t, unsigned i, double u);
};

}  // namespace terrlab::nav
