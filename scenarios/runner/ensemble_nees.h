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
  double bin_s = 0;                   ///< epochs are bins of this length (0: exact stamps)
  double band_low = 0, band_high = 0; ///< chi-square(2M) 2.5 % and 97.5 % quantiles over M
  std::vector<EnsembleEpoch> epochs;  ///< stamps present, with a finite NEES, in every run
  EnsembleShares all;                 ///< over every common epoch
  EnsembleShares after;               ///< over the common epochs at or after `from_s`
};

/// Two-sided 95 % band of a sum of chi-square variables with `dof` degrees of freedom in all, divided by
/// `count` (a mean per run, per fix or per degree of freedom): chi-square(dof) quantiles over count.
void chi2_band(double dof, double count, double& low, double& high);

/// Two-sided 95 % band of the average of M chi-square(2) variables: chi-square(2M) quantiles over M.
void ensemble_band(std::size_t runs, double& low, double& high);

/// The ensemble test over runs (each sorted by time). bin_s = 0: an epoch is a stamp present in every run.
/// bin_s > 0: an epoch is a bin [k bin_s, (k+1) bin_s) and each run's last sample in it stands for the run
/// there (estimators whose fixes fall at other stamps in other seeds, e.g. after a skipped ping); one
/// sample per run and bin keeps the runs independent, so the band is still chi-square(2M)/M. Epochs
/// missing from a run, or with a NaN NEES in one, are left out. Fewer than 2 runs: no epochs.
EnsembleNees ensemble_nees(const std::vector<std::vector<RunEpoch>>& runs, double from_s, double bin_s = 0);

/// The median spacing of consecutive samples over the runs (0 without two samples in any run): the bin
/// of an estimator's ensemble.
double median_spacing_s(const std::vector<std::vector<RunEpoch>>& runs);

/// A run's epochs from one of its CSV files (nav.csv or fix_<name>.csv: columns t_s, horizontal_error_m,
/// nees; empty or "nan" cells are NaN). every_s > 0 keeps only stamps that are whole multiples of it (the
/// INS's 1 s epochs). Throws std::runtime_error naming the file.
std::vector<RunEpoch> read_run_epochs(const std::filesystem::path& csv, double every_s = 0);

}  // namespace terrlab::eval
