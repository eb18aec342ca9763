#include "common/core/sim_time.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace terrlab {

SimTime from_seconds(double seconds) {
  if (!std::isfinite(seconds)) {
    throw std::invalid_argument("from_seconds: non-finite time " + std::to_string(seconds));
  }
  // p + e is the exact product (1e9 is exact in binary); e only matters when p sits on a half.
  const double p = seconds * 1e9;
  const double e = std::fma(seconds, 1e9, -p);
  double r = std::round(p);
  if (std::fabs(p - std::trunc(p)) == 0.5) {
    if (p > 0 && e < 0) r -= 1.0;
    if (p < 0 && e > 0) r += 1.0;
  }
  constexpr double kTwo63 = 9223372036854775808.0;
  if (!(r < kTwo63) || r < -kTwo63) {
    throw std::invalid_argument("from_seconds: " + std::to_string(seconds) +
                                " s does not fit in int64 nanoseconds");
  }
  return SimTime(static_cast<std::int64_t>(r));
}

std::string format_seconds(SimTime t, int decimals) {
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  const std::int64_t ns = t.count();
  const bool negative = ns < 0;
  // Work in unsigned magnitude so INT64_MIN is fine.
  std::uint64_t mag = negative ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
  std::uint64_t unit = 1;
  for (int i = decimals; i < 9; ++i) unit *= 10;
  mag = (mag / unit) + ((mag % unit) * 2 >= unit ? 1 : 0);  // round half away from zero
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const std::uint64_t whole = mag / scale;
  const std::uint64_t frac = mag % scale;
  char buf[48];
  if (decimals == 0) {
    std::snprintf(buf, sizeof buf, "%s%llu", negative ? "-" : "",
                  static_cast<unsigned long long>(whole));
  } else {
    std::snprintf(buf, sizeof buf, "%s%llu.%0*llu", negative ? "-" : "",
                  static_cast<unsigned long long>(whole), decimals,
                  static_cast<unsigned long long>(frac));
  }
  return buf;
}

std::string format_clock(SimTime t) {
  const std::int64_t ns = t.count();
  const bool negative = ns < 0;
  std::uint64_t ms = (negative ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns));
  ms = ms / 1'000'000 + (ms % 1'000'000 >= 500'000 ? 1 : 0);
  const std::uint64_t h = ms / 3'600'000;
  const std::uint64_t m = ms / 60'000 % 60;
  const std::uint64_t s = ms / 1000 % 60;
  const std::uint64_t milli = ms % 1000;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s%llu:%02llu:%02llu.%03llu", negative ? "-" : "",
                static_cast<unsigned long long>(h), static_cast<unsigned long long>(m),
                static_cast<unsigned long long>(s), static_cast<unsigned long long>(milli));
  return buf;
}

}  // namespace terrlab
