#pragma once

/// Seeded random streams (DESIGN.md §4): every random draw in TerrLab comes from a stream keyed by
/// (scenario seed, stream name), never from time or arrival order, so runs repeat exactly.
///
/// Stable by construction, across compilers, standard libraries and machines:
/// - name hash: FNV-1a 64 of the name's bytes (offset 0xcbf29ce484222325, prime 0x100000001b3);
/// - stream seed: splitmix64(splitmix64(seed) ^ fnv1a64(name)), splitmix64 as defined below;
/// - engine: std::mt19937_64 seeded with the stream seed (fully specified by the C++ standard);
/// - distributions are our own, on the engine's raw 64-bit outputs (std:: distributions are
///   implementation-defined): u01 = (x >> 11) · 2⁻⁵³ in [0, 1); normal draws by the Marsaglia polar
///   method (pairs, the second one kept for the next call). The only platform dependence left is
///   std::log in the polar method (glibc is within an ulp, identical across our machines).

#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace terrlab {

/// FNV-1a 64-bit hash of the bytes of `s`.
constexpr std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// SplitMix64 (Steele, Lea, Flood 2014): the generator's output for state x, i.e. the mix of
/// x + 0x9e3779b97f4a7c15. splitmix64(0) == 0xe220a8397b1dcdaf.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The mt19937_64 seed of stream `name` under scenario seed `seed`.
constexpr std::uint64_t stream_seed(std::uint64_t seed, std::string_view name) {
  return splitmix64(splitmix64(seed) ^ fnv1a64(name));
}

/// A reproducible stream of random numbers. Copyable (a copy continues the same sequence
/// independently); not thread-safe; one stream per consumer, named after what it drives
/// ("sensor_sim/dvl/range_noise").
class RandomStream {
 public:
  using Engine = std::mt19937_64;

  RandomStream(std::uint64_t seed, std::string name);

  /// The child stream "<name>/<child>" under the same scenario seed; independent of how much of
  /// this stream has been drawn.
  RandomStream derive(std::string_view child) const;

  /// The engine's next raw 64-bit output.
  std::uint64_t next_u64() { return engine_(); }
  /// Uniform in [0, 1): the top 53 bits of one raw output, times 2⁻⁵³.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b): a + (b − a) · uniform01(). Throws std::invalid_argument unless a <= b,
  /// both finite.
  double uniform(double a, double b);
  /// Uniform integer in [lo, hi], unbiased (rejection on raw outputs). Throws std::invalid_argument
  /// if lo > hi.
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi);
  /// True with probability p (uniform01() < p). Throws std::invalid_argument unless 0 <= p <= 1.
  bool bernoulli(double p);
  /// Gaussian N(mean, stddev²) (Marsaglia polar). Throws std::invalid_argument unless stddev >= 0
  /// and finite; stddev == 0 returns mean but still consumes the same draws.
  double normal(double mean = 0.0, double stddev = 1.0);

  /// The engine, for algorithms that need a URBG (e.g. std::shuffle). Distributions of std:: are
  /// not portable across standard libraries: prefer the methods above.
  Engine& engine() { return engine_; }

  std::uint64_t seed() const { return seed_; }
  const std::string& name() const { return name_; }
  /// The engine's seed, stream_seed(seed(), name()).
  std::uint64_t stream_seed() const { return stream_seed_; }

 private:
  std::uint64_t seed_;
  std::string name_;
  std::uint64_t stream_seed_;
  Engine engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace terrlab
