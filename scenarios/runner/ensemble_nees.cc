#include "scenarios/runner/ensemble_nees.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include <boost/math/distributions/chi_squared.hpp>

#include "common/core/csv_table.h"
#include "scenarios/runner/evaluation.h"

namespace terrlab::eval {

void chi2_band(double dof, double count, double& low, double& high) {
  const boost::math::chi_squared chi2(dof);
  low = boost::math::quantile(chi2, 0.025) / count;
  high = boost::math::quantile(chi2, 0.975) / count;
}

void ensemble_band(std::size_t runs, double& low, double& high) {
  const auto m = static_cast<double>(runs);
  chi2_band(2.0 * m, m, low, high);
}

namespace {

EnsembleShares shares(const std::vector<EnsembleEpoch>& epochs, int64_t from_ns, double low, double high) {
  EnsembleShares s;
  BandCounts band{low, high};
  for (const auto& e : epochs) {
    if (e.t_ns >= from_ns) band.add(e.nees_mean);
  }
  s.epochs = band.total();
  if (s.epochs == 0) {
    s.within_pct = s.below_pct = s.above_pct = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.within_pct = band.pct(band.within);
  s.below_pct = band.pct(band.below);
  s.above_pct = band.pct(band.above);
  return s;
}

}  // namespace

EnsembleNees ensemble_nees(const std::vector<std::vector<RunEpoch>>& runs, double from_s, double bin_s) {
  EnsembleNees out;
  out.runs = runs.size();
  out.bin_s = bin_s;
  if (runs.size() < 2) {
    out.band_low = out.band_high = std::numeric_limits<double>::quiet_NaN();
    out.all = out.after = shares({}, 0, 0, 0);
    return out;
  }
  ensemble_band(runs.size(), out.band_low, out.band_high);
  // Per epoch key (stamp, or bin start): each run's sample there (the last one in a bin).
  const auto bin_ns = static_cast<int64_t>(std::llround(bin_s * 1e9));
  auto key_of = [&](int64_t t_ns) {
    if (bin_ns <= 0) return t_ns;
    const int64_t k = t_ns >= 0 ? t_ns / bin_ns : -((-t_ns + bin_ns - 1) / bin_ns);
    return k * bin_ns;
  };
  std::map<int64_t, std::vector<const RunEpoch*>> at;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (const auto& e : runs[r]) {
      auto& slot = at[key_of(e.t_ns)];
      slot.resize(runs.size(), nullptr);
      slot[r] = &e;  // sorted by time: the last sample of the bin wins
    }
  }
  const auto m = static_cast<double>(runs.size());
  for (const auto& [t, slot] : at) {
    double nees = 0, sq = 0;
    bool complete = true;
    for (const RunEpoch* e : slot) {
      if (e == nullptr || !std::isfinite(e->nees)) {
        complete = false;
        break;
      }
      nees += e->nees;
      sq += e->horizontal_m * e->horizontal_m;
    }
    if (complete) out.epochs.push_back({t, nees / m, std::sqrt(sq / m)});
  }
  out.all = shares(out.epochs, std::numeric_limits<int64_t>::min(), out.band_low, out.band_high);
  out.after = shares(out.epochs, static_cast<int64_t>(std::llround(from_s * 1e9)), out.band_low, out.band_high);
  return out;
}

double median_spacing_s(const std::vector<std::vector<RunEpoch>>& runs) {
  std::vector<int64_t> d;
  for (const auto& run : runs) {
    for (std::size_t i = 1; i < run.size(); ++i) d.push_back(run[i].t_ns - run[i - 1].t_ns);
  }
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return static_cast<double>(d[d.size() / 2]) * 1e-9;
}

std::vector<RunEpoch> read_run_epochs(const std::filesystem::path& csv, double every_s) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(csv.string() + ": empty file");
  const auto header = split_csv_line(line);
  auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(csv.string() + ": no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_t = column("t_s"), c_h = column("horizontal_error_m"), c_nees = column("nees");
  const std::size_t needed = std::max({c_t, c_h, c_nees}) + 1;
  const auto every_ns = static_cast<int64_t>(std::llround(every_s * 1e9));
  auto cell = [](const std::string& s) {
    if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() ? v : std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<RunEpoch> out;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto cells = split_csv_line(line);
    if (cells.size() < needed) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                               " cells, expected at least " + std::to_string(needed));
    }
    const double t_s = cell(cells[c_t]);
    if (!std::isfinite(t_s)) throw std::runtime_error(csv.string() + ":" + std::to_string(line_no) + ": no time");
    RunEpoch e;
    e.t_ns = static_cast<int64_t>(std::llround(t_s * 1e9));
    if (every_ns > 0 && e.t_ns % every_ns != 0) continue;
    e.horizontal_m = cell(cells[c_h]);
    e.nees = cell(cells[c_nees]);
    if (!std::isfinite(e.horizontal_m)) continue;  // outside the truth's time span
    out.push_back(e);
  }
  return out;
}

}  // namespace terrlab::eval
