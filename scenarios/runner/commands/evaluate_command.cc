#include "scenarios/runner/commands/evaluate_command.h"

#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "scenarios/runner/run_outputs.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {

/// The run section of an earlier metrics.json, as RunInfo (absent keys keep their defaults).
RunInfo run_info_of(const nlohmann::json& run) {
  RunInfo info;
  info.scenario = run.value("scenario", "");
  info.seed = run.value("seed", uint64_t{0});
  info.ok = run.value("ok", false);
  info.failure = run.value("failure", "");
  info.sim_duration_s = run.value("sim_duration_s", 0.0);
  info.wall_s = run.value("wall_s", 0.0);
  info.steps = run.value("steps", uint64_t{0});
  info.rejected_samples = run.value("rejected_samples", uint64_t{0});
  if (run.contains("evaluation")) {
    const auto& ev = run.at("evaluation");
    info.evaluation.burn_in_s = ev.value("burn_in_s", info.evaluation.burn_in_s);
    info.evaluation.converged_sigma_m = ev.value("converged_sigma_m", info.evaluation.converged_sigma_m);
    info.evaluation.converged_hold_s = ev.value("converged_hold_s", info.evaluation.converged_hold_s);
    info.evaluation.divergence_sigma = ev.value("divergence_sigma", info.evaluation.divergence_sigma);
    info.evaluation.divergence_hold_s = ev.value("divergence_hold_s", info.evaluation.divergence_hold_s);
  }
  if (run.contains("realtime_late_steps")) {
    info.realtime_late_steps = run.at("realtime_late_steps").get<uint64_t>();
    info.realtime_worst_late_ms = run.value("realtime_worst_late_ms", 0.0);
  }
  return info;
}

}  // namespace

int evaluate_run(const fs::path& run_dir) {
  try {
    RunInfo info;
    std::ifstream in(run_dir / "metrics.json");
    if (in) info = run_info_of(nlohmann::json::parse(in).at("run"));
    write_run_outputs(run_dir, info);
  } catch (const std::exception& e) {
    std::cerr << "terrlab evaluate: " << run_dir.string() << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}

void add_evaluate_command(CLI::App& app, int& exit_code) {
  auto run_dir = std::make_shared<fs::path>();
  auto* cmd = app.add_subcommand("evaluate", "recompute the CSV files and metrics.json of a run from its record.mcap");
  cmd->add_option("run_dir", *run_dir, "the run's output folder")->required()->check(CLI::ExistingDirectory);
  cmd->callback([run_dir, &exit_code] { exit_code = evaluate_run(*run_dir); });
}

}  // namespace terrlab::runner
