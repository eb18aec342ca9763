/// The terrlab command: run, node, replay, map, certs, scenario keys, ... (`./terrlab` at the repository root installs, builds, then calls this.)
#include <iostream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/core/crash_report.h"
#include "ins_bridge/depth_command.h"
#include "sensor_sim/tools/residuals_command.h"
#include "scenarios/runner/certs_command.h"
#include "scenarios/runner/keys_command.h"
#include "scenarios/runner/map_command.h"
#include "scenarios/runner/montecarlo_command.h"
#include "scenarios/runner/node_command.h"
#include "scenarios/runner/replay_command.h"
#include "scenarios/runner/report_command.h"
#include "scenarios/runner/run_command.h"
#include "scenarios/runner/run_outputs.h"

using namespace terrlab::runner;

int main(int argc, char** argv) {
  terrlab::core::install_crash_report("terrlab");
  CLI::App app{"TerrLab: a distributed co-simulator and evaluation lab for terrain-referenced navigation"};
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  int exit_code = 0;

  RunOptions run;
  std::string run_transport = "shm";
  auto* run_cmd = app.add_subcommand("run", "run a scenario (closed loop, recorded)");
  run_cmd->add_option("scenario", run.scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--seed", run.seed, "override the scenario seed");
  run_cmd->add_option("--out", run.out_dir, "output folder (default: the scenario's output.dir)");
  run_cmd->add_option("--set", run.sets, "override a key: --set a.b.0.c=VALUE (VALUE is YAML)")->take_all();
  run_cmd->add_option("--domain", run.domain, "DDS domain (default: a free one per run)")->check(CLI::Range(0, 232));
  run_cmd->add_option("--transport", run_transport, "shm (shared memory + UDP) or udp")->check(CLI::IsMember({"shm", "udp"}));
  run_cmd->add_option("--cpu", run.cpus, "step on these CPUs (terrlab and every participant, moved there once all are ready)")
      ->delimiter(',');
  run_cmd->add_flag("--profile", run.profile, "write profile.json and profile.md: CPU, context switches, samples and bytes per topic, time per phase, per step");
  run_cmd->add_flag("--realtime", run.realtime, "pace the steps against the wall clock (hardware in the loop); late steps are counted");
  run_cmd->callback([&] {
    run.transport = terrlab::dds::parse_transport(run_transport);
    exit_code = run_scenario(run);
  });

  ReplayOptions replay;
  std::string replay_transport = "shm";
  auto* replay_cmd = app.add_subcommand("replay", "republish a recording in lockstep");
  replay_cmd->add_option("file", replay.file, "record.mcap")->required()->check(CLI::ExistingFile);
  replay_cmd->add_option("--topics", replay.topics, "data topics to republish (default: all)")->delimiter(',');
  replay_cmd->add_option("--expect", replay.expect, "participants that must join the lockstep")->delimiter(',');
  replay_cmd->add_option("--out", replay.out_dir, "record the replayed run into this folder");
  replay_cmd->add_option("--domain", replay.domain, "DDS domain")->check(CLI::Range(0, 232));
  replay_cmd->add_option("--transport", replay_transport, "shm or udp")->check(CLI::IsMember({"shm", "udp"}));
  replay_cmd->add_option("--ready-timeout-s", replay.ready_timeout_s, "wait this long for --expect participants");
  replay_cmd->add_option("--step-timeout-s", replay.step_timeout_s, "per-step acknowledgement timeout");
  replay_cmd->callback([&] {
    replay.transport = terrlab::dds::parse_transport(replay_transport);
    exit_code = replay_recording(replay);
  });

  std::filesystem::path evaluate_dir;
  auto* evaluate_cmd = app.add_subcommand("evaluate", "recompute the CSV files and metrics.json of a run from its record.mcap");
  evaluate_cmd->add_option("run_dir", evaluate_dir, "the run's output folder")->required()->check(CLI::ExistingDirectory);
  evaluate_cmd->callback([&] { exit_code = evaluate_run(evaluate_dir); });

  std::filesystem::path report_dir;
  auto* report_cmd = app.add_subcommand("report", "regenerate report.html and its plots from a run folder");
  report_cmd->add_option("run_dir", report_dir, "the run's output folder")->required()->check(CLI::ExistingDirectory);
  report_cmd->callback([&] { exit_code = make_report(report_dir); });

  MonteCarloOptions mc;
  auto* mc_cmd = app.add_subcommand("montecarlo", "run a scenario over many seeds and summarise the campaign");
  mc_cmd->add_option("scenario", mc.scenario, "scenario YAML file")->check(CLI::ExistingFile);
  mc_cmd->add_option("--runs", mc.runs, "number of runs (seeds first_seed ...)")->check(CLI::Range(1, 100000));
  mc_cmd->add_option("--jobs", mc.jobs, "runs at a time")->check(CLI::Range(1, 64));
  mc_cmd->add_option("--first-seed", mc.first_seed, "seed of the first run");
  mc_cmd->add_option("--out", mc.out_dir, "campaign folder (with --shard: this shard's folder)");
  std::string mc_pin = "auto";
  mc_cmd->add_option("--pin", mc_pin, "auto: with --jobs >= 2 each run on a CPU of its own; off: let the kernel spread them")
      ->check(CLI::IsMember({"auto", "off"}));
  mc_cmd->add_option("--shard", mc.shard, "K/N: run only slice K of N of the seeds (then: montecarlo merge)");
  mc_cmd->add_option("--set", mc.sets, "override a key in every run")->take_all();
  mc_cmd->add_option("--transport", mc.transport, "shm or udp")->check(CLI::IsMember({"shm", "udp"}));
  mc_cmd->add_option("--divergence-m", mc.divergence_threshold_m, "final error above which a run counts as diverged");
  std::vector<std::filesystem::path> merge_dirs;
  std::filesystem::path merge_out;
  double merge_divergence_m = 50.0;
  auto* merge_cmd = mc_cmd->add_subcommand("merge", "build the campaign from the folders of its shards (montecarlo --shard K/N)");
  merge_cmd->add_option("dirs", merge_dirs, "every shard's folder")->required()->check(CLI::ExistingDirectory);
  merge_cmd->add_option("--out", merge_out, "the campaign folder to make")->required();
  merge_cmd->add_option("--divergence-m", merge_divergence_m, "final error above which a run counts as diverged");
  merge_cmd->callback([&] { exit_code = merge_shards(merge_dirs, merge_out, merge_divergence_m); });
  mc_cmd->callback([&] {
    if (merge_cmd->parsed()) return;
    if (mc.scenario.empty() || mc.out_dir.empty()) {
      std::cerr << "terrlab montecarlo: a scenario and --out are required (or: terrlab montecarlo merge DIR... --out DIR)\n";
      exit_code = kBadInput;
      return;
    }
    mc.pin = mc_pin == "auto";
    exit_code = run_montecarlo(mc);
  });

  std::filesystem::path campaign_dir;
  bool campaign_evaluate = false;
  double campaign_divergence_m = 50.0;
  auto* campaign_cmd = app.add_subcommand("campaign", "summarise a Monte Carlo folder anew (campaign.json, campaign.html)");
  campaign_cmd->add_option("dir", campaign_dir, "the campaign folder (its run-<seed>/ folders)")->required()->check(CLI::ExistingDirectory);
  campaign_cmd->add_flag("--evaluate", campaign_evaluate, "recompute every run's metrics from its record.mcap first");
  campaign_cmd->add_option("--divergence-m", campaign_divergence_m, "final error above which a run counts as diverged");
  campaign_cmd->callback([&] { exit_code = summarize_campaign_dir(campaign_dir, campaign_evaluate, campaign_divergence_m); });

  add_map_command(app, exit_code);
  add_certs_command(app, exit_code);
  add_scenario_command(app, exit_code);
  add_node_command(app, exit_code);
  add_depth_command(app, exit_code);
  terrlab::sensor::add_sensor_command(app, exit_code);

  app.parse_complete_callback([&] {
    spdlog::set_level(spdlog::level::from_str(log_level));
    spdlog::set_pattern("[%H:%M:%S.%e] [terrlab] [%l] %v");
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  return exit_code;
}
