#pragma once
/// `terrlab evaluate RUN_DIR`: recomputes a run's CSV files and metrics.json from its record.mcap
/// (write_run_outputs, run_outputs.h), keeping metrics.json's run section (with its evaluation settings).
#include <filesystem>

namespace CLI {
class App;
}

namespace terrlab::runner {

/// Returns 0, or 1 with one error line on stderr (no recording, unreadable metrics.json, ...).
int evaluate_run(const std::filesystem::path& run_dir);

/// Adds `evaluate RUN_DIR` to app; when it runs it sets exit_code (evaluate_run's result). exit_code must outlive
/// app.
void add_evaluate_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::runner
