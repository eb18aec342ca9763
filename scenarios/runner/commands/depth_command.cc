#include "scenarios/runner/commands/depth_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "common/core/rotations.h"
#include "ins_bridge/depth_formula.h"

namespace terrlab::ins {

int run_depth_command(double pressure_dbar, double lat_deg, const std::string& formula) {
  const auto f = parse_depth_formula(formula);
  if (!f) {
    std::cerr << "terrlab depth: --formula must be unesco1983 or saunders1981, got '" << formula << "'\n";
    return 2;
  }
  if (!std::isfinite(lat_deg) || std::abs(lat_deg) > 90) {
    std::cerr << "terrlab depth: --lat must be in [-90, 90] degrees, got " << lat_deg << "\n";
    return 2;
  }
  if (!std::isfinite(pressure_dbar) || pressure_dbar < 0 || pressure_dbar > 12000) {
    std::cerr << "terrlab depth: --pressure-dbar must be in [0, 12000], got " << pressure_dbar << "\n";
    return 2;
  }
  std::printf("%.3f\n", pressure_to_depth(pressure_dbar, deg_to_rad(lat_deg), *f));
  return 0;
}

void add_depth_command(CLI::App& app, int& exit_code) {
  struct Args {
    double pressure_dbar = 0;
    double lat_deg = 0;
    std::string formula = "unesco1983";
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("depth", "sea pressure to depth (UNESCO 1983 or Saunders 1981)");
  cmd->add_option("--pressure-dbar", args->pressure_dbar, "sea pressure [dbar]")->required();
  cmd->add_option("--lat", args->lat_deg, "latitude [deg]")->required();
  cmd->add_option("--formula", args->formula, "unesco1983 (default) or saunders1981");
  cmd->callback([args, &exit_code] {
    exit_code = run_depth_command(args->pressure_dbar, args->lat_deg, args->formula);
  });
}

}  // namespace terrlab::ins
