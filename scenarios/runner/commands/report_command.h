#pragma once
/// `terrlab report RUN_DIR`: report.html and PNG plots from a run's files (report.py with Debian's
/// /usr/bin/python3 and matplotlib). Also called after each run unless the scenario says output.report: false.
#include <filesystem>

namespace CLI {
class App;
}

namespace terrlab::runner {

/// Returns 0 on success; prints one error line and returns 1 when the report cannot be made.
int make_report(const std::filesystem::path& run_dir);

/// Adds `report RUN_DIR` to app; when it runs it sets exit_code (make_report's result). exit_code must outlive app.
void add_report_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::runner
