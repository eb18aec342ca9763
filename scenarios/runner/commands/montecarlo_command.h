#pragma once
/// `terrlab montecarlo FILE --runs N [--jobs J] --out DIR`: N runs of one scenario with seeds
/// first_seed .. first_seed + N - 1 (each its own DDS domain, J at a time), then a campaign summary:
/// campaign.json (per INS and estimator: mean and spread of every per-run metric, the ensemble NEES test
/// of ensemble_nees.h, divergence count, throughput in runs per hour) and campaign.html with plots.
///
/// Beyond one machine: `--shard K/N` runs only the seeds of slice K (run indices i with i % N == K - 1) and writes
/// shard.json instead of the summary; `terrlab montecarlo merge DIR... --out OUT` checks that the slices belong
/// to one campaign and cover it, links their run folders into OUT and summarises them: the same campaign.json,
/// ensemble CSV files and campaign.html as the unsharded campaign (wall-clock figures aside). A Slurm job array
/// or GNU parallel over ssh spreads the shards (scenarios/cluster/).
#include <filesystem>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace terrlab::runner {

struct MonteCarloOptions {
  std::filesystem::path scenario;
  int runs = 10;
  int jobs = 2;
  uint64_t first_seed = 1;
  std::filesystem::path out_dir;
  std::vector<std::string> sets;
  std::string transport = "shm";
  double divergence_threshold_m = 50.0;   ///< a run whose final error exceeds this counts as diverged
  std::string shard;                      ///< "K/N" (1 <= K <= N): run only slice K of N; empty: all
  /// With jobs >= 2, each run (its terrlab and every participant) steps on one CPU of its own, round robin over
  /// the CPUs this process may use (`terrlab run --cpu`: moved there once discovery is done, which needs every
  /// core on a loaded machine): a lockstep run is a chain of wake-ups, and two runs spread over both cores
  /// preempt each other at every step (docs/MONTE_CARLO.md, throughput on one machine).
  bool pin = true;
};

int run_montecarlo(const MonteCarloOptions& options);

/// `terrlab montecarlo merge DIR... --out OUT`: the campaign from the shards' folders (see above). Exit codes as
/// run_montecarlo; bad input (a shard missing or twice, shards of different campaigns) names what is wrong.
int merge_shards(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out_dir,
                 double divergence_threshold_m);

/// `terrlab campaign DIR [--evaluate]`: campaign.json and campaign.html anew from DIR's run-<seed>/ folders
/// (after changing the evaluation: with reevaluate, each run's metrics and CSV files are recomputed from its
/// record.mcap first, as `terrlab evaluate` does).
int summarize_campaign_dir(const std::filesystem::path& dir, bool reevaluate, double divergence_threshold_m);

/// The campaign summary from the runs' metrics.json files and, beside each, its nav.csv and fix_*.csv (the
/// ensemble NEES); with out_dir, the per-epoch ensemble series go to out_dir/ensemble_<navigator>.csv.
std::string summarize_campaign(const std::vector<std::filesystem::path>& metrics_files, double divergence_threshold_m,
                               const std::filesystem::path& out_dir = {});

/// Adds `montecarlo` (with `montecarlo merge`) to app; when it runs it sets exit_code. exit_code must outlive app.
void add_montecarlo_command(CLI::App& app, int& exit_code);
/// Adds `campaign DIR` to app; when it runs it sets exit_code. exit_code must outlive app.
void add_campaign_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::runner
