#pragma once
/// What a run leaves behind besides the recording (DESIGN.md section 8): tidy CSV time series and
/// metrics.json, both computed from record.mcap alone, so `terrlab evaluate RUN_DIR` gives the same files.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <map>
#include <string>

#include "scenarios/runner/evaluation.h"

namespace terrlab::runner {

struct RunInfo {
  std::string scenario;
  uint64_t seed = 0;
  bool ok = false;
  std::string failure;
  double sim_duration_s = 0;
  double wall_s = 0;
  uint64_t steps = 0;
  uint64_t rejected_samples = 0;
  /// --realtime runs: steps that finished after the next one was due, and the worst lateness.
  std::optional<uint64_t> realtime_late_steps;
  double realtime_worst_late_ms = 0;
  eval::EvaluationConfig evaluation;  ///< the scenario's `evaluation:` section (kept in metrics.json's run section)
};

/// Reads run_dir/record.mcap; writes truth.csv, nav.csv, fix_<estimator>.csv and metrics.json (run, ins,
/// estimators). Throws std::runtime_error naming the file on an unreadable recording.
void write_run_outputs(const std::filesystem::path& run_dir, const RunInfo& info);

}  // namespace terrlab::runner
