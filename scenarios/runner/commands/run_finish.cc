/// Stage 4 of `terrlab run`: the participants stopped, the run evaluated and reported.
#include <cstdlib>
#include <fstream>
#include <iostream>

#include <spdlog/spdlog.h>

#include "common/core/exit_deadline.h"
#include "scenarios/runner/commands/report_command.h"
#include "scenarios/runner/report_data.h"
#include "scenarios/runner/run_outputs.h"
#include "scenarios/runner/commands/run_stages.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {

/// Waits for every participant to exit; one that fails while finishing fails a run that had not failed.
void stop_participants(const PreparedRun& run, LaunchedRun& launched, RunOutcome& outcome) {
  // A participant that reported FINISHED still tears down its DDS participant; under load that took more
  // than the 3 s once given (nav_pf killed 3 s after its last line, at load 6; cause not found). It gets
  // run.finish_timeout_s, as for FINISHED itself. One still running after that is a hang nobody expected when
  // the run went well: its stacks go to its log before it is killed.
  const auto grace = std::chrono::milliseconds(static_cast<int64_t>(run.scenario.run.finish_timeout_s * 1000));
  for (const auto& e : launched.children.shutdown(grace, outcome.exit_code == kOk)) {
    const fs::path log = run.out_dir / "logs" / (e.name + ".log");
    if (!e.signaled && e.code == core::kExitTeardownAbandoned) {
      spdlog::warn("participant '{}' finished its run, but its DDS teardown hung; it left without it (its threads' "
                   "stacks are in {})", e.name, log.string());
      continue;
    }
    if (outcome.exit_code == kOk && (e.signaled || e.code != 0)) {
      outcome.failure = "participant '" + e.name + "' " + e.describe() + " while finishing; see " + log.string() +
                        log_ending(log, 150, 24000);  // a hang's stacks included
      outcome.exit_code = kRunFailed;
    }
  }
}

/// profile.json and profile.md from what the run collected (run_profile.h).
void write_profile(const fs::path& out_dir, const std::string& scenario, double step_s, const RunProfiler& profiler,
                   nlohmann::ordered_json profile, const double load[3]) {
  const uint64_t steps = profiler.steps();
  nlohmann::ordered_json run;
  run["scenario"] = scenario;
  run["steps"] = steps;
  run["stepping_wall_s"] = profiler.wall_s();
  run["steps_per_s"] = profiler.wall_s() > 0 ? static_cast<double>(steps) / profiler.wall_s() : 0.0;
  run["rtf_stepping"] = profiler.wall_s() > 0 ? static_cast<double>(steps) * step_s / profiler.wall_s() : 0.0;
  run["load_average"] = {load[0], load[1], load[2]};
  nlohmann::ordered_json out;
  out["run"] = run;
  out["processes"] = profiler.processes_json();
  for (auto& [topic, t] : profile["topics"].items()) {
    if (!t.contains("samples")) {
      t["samples"] = 0;
      t["bytes"] = 0;
    }
    t["deliveries_per_step"] = steps ? t["samples"].get<double>() * t["readers"].get<double>() / static_cast<double>(steps) : 0.0;
  }
  out["topics"] = profile["topics"];
  out["phases"] = profile["phases"];
  // The participants' own timers, written at STOP.
  for (const auto& entry : fs::directory_iterator(out_dir / "profile")) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const auto j = nlohmann::ordered_json::parse(in, nullptr, false);
    if (j.is_discarded()) continue;
    out["phases"][entry.path().stem().string()] = j.at("phases");
    out["phases"][entry.path().stem().string()]["main_thread_cpu_s"] = j.at("main_thread_cpu_s");
  }
  write_text(out_dir / "profile.json", out.dump(2) + "\n");
  write_text(out_dir / "profile.md", profile_markdown(out));
  spdlog::info("profile: {} and {}", (out_dir / "profile.json").string(), (out_dir / "profile.md").string());
}

RunInfo run_info(const Scenario& sc, const RunOutcome& outcome, double sim_s, double wall_s) {
  RunInfo info;
  info.scenario = sc.name;
  info.seed = sc.seed;
  info.ok = outcome.exit_code == kOk;
  info.failure = outcome.failure;
  info.sim_duration_s = sim_s;
  info.wall_s = wall_s;
  info.steps = outcome.steps_done;
  info.rejected_samples = outcome.rejected_samples;
  info.realtime_late_steps = outcome.realtime_late_steps;
  info.realtime_worst_late_ms = outcome.realtime_worst_late_ms;
  info.evaluation = sc.evaluation;
  return info;
}

/// The CSV files and metrics.json from the recording, then report.html; a failure here fails the run.
void evaluate_and_report(const PreparedRun& run, const RunInfo& info, RunOutcome& outcome) {
  try {
    write_run_outputs(run.out_dir, info);
    if (run.scenario.report) write_report_data(run.out_dir, run.out_dir / "scenario.yaml", run.scenario_dir);
    if (run.scenario.report && make_report(run.out_dir) != 0 && outcome.exit_code == kOk) outcome.exit_code = kRunFailed;
  } catch (const std::exception& e) {
    std::cerr << "terrlab: evaluating the run: " << e.what() << "\n";
    if (outcome.exit_code == kOk) outcome.exit_code = kRunFailed;
  }
}

void say_how_it_went(const PreparedRun& run, const RunOutcome& outcome, double sim_s, double wall_s) {
  const Scenario& sc = run.scenario;
  if (outcome.exit_code != kOk) {
    std::cerr << "terrlab: run '" << sc.name << "' failed: " << outcome.failure << "\n"
              << "terrlab: what was recorded is in " << (run.out_dir / "record.mcap").string() << "\n";
    return;
  }
  spdlog::info("run '{}' finished: {} steps, {:.1f} s simulated in {:.2f} s ({:.0f}x real time)", sc.name,
               outcome.steps_done, sim_s, wall_s, wall_s > 0 ? sim_s / wall_s : 0.0);
  if (outcome.realtime_late_steps) {
    spdlog::info("realtime: {} of {} steps finished late (worst by {:.1f} ms)", *outcome.realtime_late_steps,
                 outcome.steps_done, outcome.realtime_worst_late_ms);
  }
}

}  // namespace

int finish_run(const PreparedRun& run, LaunchedRun& launched, const ProfileCollection& profile, RunOutcome& outcome) {
  const Scenario& sc = run.scenario;
  stop_participants(run, launched, outcome);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - launched.wall_start).count();
  if (profile.profiler && outcome.exit_code == kOk) {
    try {
      write_profile(run.out_dir, sc.name, sc.step_s, *profile.profiler, profile.profile, profile.load_at_start);
    } catch (const std::exception& e) {
      spdlog::warn("profile: {}", e.what());
    }
  }
  const double sim_s = outcome.steps_done > 0 ? static_cast<double>(outcome.steps_done - 1) * sc.step_s : 0.0;
  evaluate_and_report(run, run_info(sc, outcome, sim_s, wall_s), outcome);
  say_how_it_went(run, outcome, sim_s, wall_s);
  return outcome.exit_code;
}

}  // namespace terrlab::runner
