#pragma once

/// `terrlab depth --pressure-dbar P --lat DEG [--formula unesco1983|saunders1981]`: prints the depth in
/// metres (one number, millimetre resolution) on stdout.

#include <string>

namespace CLI {
class App;
}

namespace terrlab::ins {

/// Prints the depth of `pressure_dbar` at `lat_deg` by `formula` ("unesco1983" or "saunders1981").
/// Returns 0, or 2 with one error line on stderr for an unknown formula, a latitude outside [-90, 90],
/// a negative or non-finite pressure.
int run_depth_command(double pressure_dbar, double lat_deg, const std::string& formula);

/// Adds the `depth` subcommand to `app`; when it runs it sets exit_code (run_depth_command's result).
/// exit_code must outlive app.
void add_depth_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::ins

namespace terrlab::runner {
/// The terrlab command (scenarios/runner/commands/main.cc, `using namespace terrlab::runner`) wires the
/// subcommand by this name.
using terrlab::ins::add_depth_command;
}  // namespace terrlab::runner
