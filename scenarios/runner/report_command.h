#pragma once
/// `terrlab report RUN_DIR`: report.html and PNG plots from a run's files (report.py with Debian's
/// /usr/bin/python3 and matplotlib). Also called after each run unless the scenario says output.report: false.
#include <filesystem>

namespace terrlab::runner {

/// Returns 0 on success; prints one error line and returns 1 when the report cannot be made.
int make_report(const std::filesystem::path& run_dir);

}  // namespace terrlab::runner
