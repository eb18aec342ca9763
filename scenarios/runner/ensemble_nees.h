#pragma once
/// The ensemble consistency test over a Monte Carlo campaign (Bar-Shalom, Li and Kirubarajan, §5.4):
/// at each epoch common to all M runs, the average NEES over the runs; M times it is chi-square with
/// 2M degrees of freedom when the estimator's 2x2 covariance is honest, so the average must lie in the
/// two-sided 95 % interval of chi-square(2M)/M at about 95 % of the epochs. Unlike one run's time
/// average, the runs are independent, so the test holds however correlated consecutive errors are.
/// Above the band: overconfident; below: conservative.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace terrlab::eval {

/// One epoch of one run: the NEES (NaN when undefined) and the horizontal error.
struct RunEpoch {
  int64_t t_ns = 0;
  double nees = 0;
  double horizontal_m = 0;
};

struct EnsembleEpoch {
  int64_t t_ns = 0;
  double nees_mean = 0;  ///< average over the runs
  double rms_m = 0;      ///< root mean square horizontal error over the runs
};

struct EnsembleShares {
  std::size_t epochs = 0;
  double within_pct = 0, below_pct = 0, above_pct = 0;  ///< NaN without epochs
};

struct EnsembleNees {
  std::size_t runs = 0;               ///< M
  double band_low = 0, band_high = 0; ///< chi-square(2M) 2.5 % and 97.5 % quantiles over M
  std::vector<EnsembleEpoch> epochs;  ///< stamps present, with a finite NEES, in every run
  EnsembleShares all;                 ///< over every common epoch
  EnsembleShares after;               ///< over the common epochs at or after `from_s`
};

/// Two-sided 95 % band of the average of M chi-square(2) variables: chi-square(2M) quantiles over M.
void ensemble_band(std::size_t runs, double& low, double& high);

/// The ensemble test over runs (each sorted by time). Epochs missing from a run, or with a NaN NEES in
/// one, are left out (their count is the difference to the epochs of any run). Fewer than 2 runs: no
/// epochs.
EnsembleNees ensemble_nees(const std::vector<std::vector<RunEpoch>>& runs, double from_s);

/// A run's epochs from one of its CSV files (nav.csv or fix_<name>.csv: columns t_s, horizontal_error_m,
/// nees; empty or "nan" cells are NaN). every_s > 0 keeps only stamps that are whole multiples of it (the
/// INS's 1 s epochs). Throws std::runtime_error naming the file.
std::vector<RunEpoch> read_run_epochs(const std::filesystem::path& csv, double every_s = 0);

}  // namespace terrlab::eval
