#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace terrlab::terrain {

/// Portable draws from std::mt19937_64 (whose output sequence the standard fixes; the std
/// distributions are implementation-defined, so they are not used where runs must repeat).

/// Uniform in [0, 1) with 53 random bits.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Standard normal by Box-Muller (one value per call, two uniforms).
inline double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace terrlab::terrain
