#pragma once

/// Pressure to depth in sea water (DESIGN.md §9), both directions.
///
/// - UNESCO 1983 (Fofonoff & Millard 1983, UNESCO Tech. Pap. Mar. Sci. 44, "depth" algorithm, EOS-80
///   standard ocean of 35 PSU and 0 °C): check value 10000 dbar at 30° → 9712.653 m.
/// - Saunders 1981 (J. Phys. Oceanogr. 11, 573-574): z = (1 − c1) p − c2 p², c1 = (5.92 + 5.25 sin²φ)·1e-3,
///   c2 = 2.21e-6; check value (Millard's p80) 7500.004 dbar at 30° ↔ 7321.45 m.
/// Pressure is sea pressure in decibar (absolute minus one atmosphere), latitude in radians, depth in
/// metres positive down.

#include <optional>
#include <string>
#include <string_view>

namespace terrlab::ins {

enum class DepthFormula { kUnesco1983, kSaunders1981 };

/// "unesco1983" or "saunders1981"; nothing for anything else.
std::optional<DepthFormula> parse_depth_formula(std::string_view name);
std::string to_string(DepthFormula formula);

/// Depth [m] of sea pressure `pressure_dbar` at latitude `lat_rad` (Fofonoff & Millard 1983).
double unesco1983_depth(double pressure_dbar, double lat_rad);
/// Depth [m] of sea pressure `pressure_dbar` at latitude `lat_rad` (Saunders 1981).
double saunders1981_depth(double pressure_dbar, double lat_rad);
/// Depth by `formula`.
double pressure_to_depth(double pressure_dbar, double lat_rad, DepthFormula formula);
/// Inverse of pressure_to_depth (Newton iteration to 1e-9 dbar; Saunders in closed form):
/// the pressure a sensor at `depth_m` reads, used to simulate the pressure sensor from true depth.
double depth_to_pressure(double depth_m, double lat_rad, DepthFormula formula);
/// d(depth)/d(pressure) [m/dbar] at a pressure (for converting a pressure noise to a depth noise).
double depth_per_dbar(double pressure_dbar, double lat_rad, DepthFormula formula);

}  // namespace terrlab::ins
