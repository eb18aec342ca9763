#include "ins_bridge/depth_formula.h"

#include <cmath>
#include <stdexcept>

namespace terrlab::ins {

std::optional<DepthFormula> parse_depth_formula(std::string_view name) {
  if (name == "unesco1983") return DepthFormula::kUnesco1983;
  if (name == "saunders1981") return DepthFormula::kSaunders1981;
  return std::nullopt;
}

std::string to_string(DepthFormula formula) {
  return formula == DepthFormula::kUnesco1983 ? "unesco1983" : "saunders1981";
}

double unesco1983_depth(double p, double lat_rad) {
  /// Fofonoff & Millard 1983, p. 28: gravity variation with latitude and pressure, then the
  /// specific-volume polynomial of the standard ocean integrated over pressure.
  const double x = std::sin(lat_rad) * std::sin(lat_rad);
  const double gr = 9.780318 * (1.0 + (5.2788e-3 + 2.36e-5 * x) * x) + 1.092e-6 * p;
  return (((-1.82e-15 * p + 2.279e-10) * p - 2.2512e-5) * p + 9.72659) * p / gr;
}

double saunders1981_depth(double p, double lat_rad) {
  const double s = std::sin(lat_rad);
  const double c1 = (5.92 + 5.25 * s * s) * 1e-3;  /// Saunders 1981, eq. (3)
  return (1.0 - c1) * p - 2.21e-6 * p * p;
}

double pressure_to_depth(double pressure_dbar, double lat_rad, DepthFormula formula) {
  return formula == DepthFormula::kUnesco1983 ? unesco1983_depth(pressure_dbar, lat_rad)
                                              : saunders1981_depth(pressure_dbar, lat_rad);
}

double depth_per_dbar(double pressure_dbar, double lat_rad, DepthFormula formula) {
  const double h = 1e-3;
  return (pressure_to_depth(pressure_dbar + h, lat_rad, formula) -
          pressure_to_depth(pressure_dbar - h, lat_rad, formula)) /
         (2 * h);
}

double depth_to_pressure(double depth_m, double lat_rad, DepthFormula formula) {
  if (formula == DepthFormula::kSaunders1981) {
    /// Millard's p80 (the exact inverse of Saunders' quadratic).
    const double s = std::sin(lat_rad);
    const double c1 = (5.92 + 5.25 * s * s) * 1e-3;
    const double disc = (1.0 - c1) * (1.0 - c1) - 8.84e-6 * depth_m;
    if (disc < 0) throw std::invalid_argument("depth_to_pressure: depth beyond the Saunders 1981 range");
    return ((1.0 - c1) - std::sqrt(disc)) / 4.42e-6;
  }
  double p = depth_m;  // within 3 % of the answer for any ocean depth
  for (int i = 0; i < 50; ++i) {
    const double step = (unesco1983_depth(p, lat_rad) - depth_m) / depth_per_dbar(p, lat_rad, formula);
    p -= step;
    if (std::abs(step) < 1e-9) break;
  }
  return p;
}

}  // namespace terrlab::ins
