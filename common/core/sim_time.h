#pragma once

/// Simulation time (DESIGN.md §3): an integer count of nanoseconds since scenario start, the same
/// in every process and every message, so stamps compare exactly and never drift.

#include <chrono>
#include <string>

namespace terrlab {

/// Nanoseconds since scenario start (int64; about ±292 years).
using SimTime = std::chrono::nanoseconds;

/// Seconds as a double (exact up to 2^53 ns, about 104 days).
constexpr double to_seconds(SimTime t) { return static_cast<double>(t.count()) / 1e9; }

/// The nearest SimTime to `seconds` (the exact product seconds·1e9 rounded to nearest, halves away
/// from zero). Throws std::invalid_argument for NaN, infinity, or a value outside the int64 range.
SimTime from_seconds(double seconds);

/// Exact decimal seconds with `decimals` digits after the point (0..9), rounded to nearest:
/// format_seconds(1'500'000'000ns) == "1.500000000", format_seconds(-1ns, 3) == "-0.000".
std::string format_seconds(SimTime t, int decimals = 9);

/// Clock-style "[-]H:MM:SS.mmm" (hours unbounded), for progress lines and logs: "0:15:00.000".
std::string format_clock(SimTime t);

}  // namespace terrlab
