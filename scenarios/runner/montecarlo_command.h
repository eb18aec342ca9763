#pragma once
/// `terrlab montecarlo FILE --runs N [--jobs J] --out DIR`: N runs of one scenario with seeds
/// first_seed .. first_seed + N - 1 (each its own DDS domain, J at a time), then a campaign summary:
/// campaign.json (per INS and estimator: mean and spread of RMS error, CEP, NEES, convergence time,
/// divergence count) and campaign.html with plots.
#include <filesystem>
#include <string>
#include <vector>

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
};

int run_montecarlo(const MonteCarloOptions& options);

/// The campaign summary from the runs' metrics.json files (pure; exposed for tests).
std::string summarize_campaign(const std::vector<std::filesystem::path>& metrics_files, double divergence_threshold_m);

}  // namespace terrlab::runner
