#include "common/core/random_stream.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace terrlab {

RandomStream::RandomStream(std::uint64_t seed, std::string name)
    : seed_(seed),
      name_(std::move(name)),
      stream_seed_(terrlab::stream_seed(seed, name_)),
      engine_(stream_seed_) {}

RandomStream RandomStream::derive(std::string_view child) const {
  return RandomStream(seed_, name_ + "/" + std::string(child));
}

double RandomStream::uniform(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b) || !(a <= b)) {
    throw std::invalid_argument("RandomStream::uniform: need finite a <= b");
  }
  return a + (b - a) * uniform01();
}

std::int64_t RandomStream::uniform_int(std::int64_t lo, std::int64_t hi) {
  if (lo > hi) throw std::invalid_argument("RandomStream::uniform_int: need lo <= hi");
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  if (span == std::numeric_limits<std::uint64_t>::max()) {
    return static_cast<std::int64_t>(engine_());
  }
  const std::uint64_t n = span + 1;
  // Reject the lowest (2⁶⁴ mod n) raw values so that x mod n is exactly uniform.
  const std::uint64_t threshold = (0 - n) % n;
  std::uint64_t x = engine_();
  while (x < threshold) x = engine_();
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + x % n);
}

bool RandomStream::bernoulli(double p) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument("RandomStream::bernoulli: need 0 <= p <= 1");
  }
  return uniform01() < p;
}

double RandomStream::normal(double mean, double stddev) {
  if (!(stddev >= 0.0) || !std::isfinite(stddev)) {
    throw std::invalid_argument("RandomStream::normal: need finite stddev >= 0");
  }
  if (has_spare_) {
    has_spare_ = false;
    return mean + stddev * spare_;
  }
  double u = 0, v = 0, s = 0;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return mean + stddev * (u * f);
}

}  // namespace terrlab
