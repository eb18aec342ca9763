#pragma once

#include <CLI/CLI.hpp>

namespace terrlab::runner {

/// Adds `map info FILE...` and `map query FILE... --lat DEG --lon DEG [--interp nearest|bilinear|bicubic]`
/// to `app`. Both print one JSON object on stdout. When a subcommand runs it sets exit_code: 0 on
/// success, 1 on a data error (unreadable file, no CRS, all nodata, tiles that disagree, a query
/// outside the coverage or in a hole), with one error line on stderr. exit_code must outlive app.
void add_map_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::runner
