/// The posterior Cramér-Rao bound of a real 1-hour run (issue 13; target < 2 s): add_pcrb (read
/// record.mcap, build the estimator's DTM from its config/nav_pmf.yaml, replay every recorded ping and
/// navigation solution through PcrbTracker, write pcrb_pmf.csv and the figures) on the recording of
/// scenarios/dvl_1h.yaml (3600 s, DVL at 2 Hz, one PMF). The run itself is made once, before the timing
/// (about a minute); TERRLAB_PCRB_RUN_DIR names an existing run folder to use instead.
#include <cstdlib>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "scenarios/runner/pcrb_outputs.h"
#include "tests/integration/command.h"

namespace terrlab {
namespace {

namespace fs = std::filesystem;

fs::path one_hour_run() {
  if (const char* dir = std::getenv("TERRLAB_PCRB_RUN_DIR")) return dir;
  const fs::path out = testing::fresh_dir("pcrb_1h");
  const auto r = testing::run({testing::bin("terrlab"), "run", std::string(TERRLAB_SOURCE_DIR) + "/scenarios/dvl_1h.yaml",
                               "--out", out.string(), "--set", "output.report=false"},
                              std::chrono::seconds(1800));
  if (r.exit_code != 0) return {};
  return out;
}

void BM_PcrbOfOneHourRun(benchmark::State& state) {
  const fs::path run_dir = one_hour_run();
  if (run_dir.empty() || !fs::exists(run_dir / "record.mcap")) {
    state.SkipWithError("terrlab run scenarios/dvl_1h.yaml failed");
    return;
  }
  nlohmann::ordered_json estimators;
  for (auto _ : state) {
    // What write_run_outputs does for the bound: the one walk over the recording, the truth track and
    // the PMF's fix errors, then the bound.
    const runner::RecordedRun run = runner::read_recorded_run(run_dir / "record.mcap");
    const auto truth = runner::truth_series(run.truth);
    std::map<std::string, std::vector<eval::ErrorSample>> errors;
    errors["pmf"] = eval::errors_against_truth(truth, runner::estimate_samples(run.fixes.at("pmf")));
    estimators = nlohmann::ordered_json::object();
    estimators["pmf"] = nlohmann::ordered_json::object();
    runner::add_pcrb(run_dir, run, truth, errors, eval::EvaluationConfig{}.burn_in_s, estimators);
  }
  const auto& pmf = estimators["pmf"];
  if (pmf["pcrb_rms_m"].is_number()) state.counters["pcrb_rms_m"] = pmf["pcrb_rms_m"].get<double>();
  if (pmf["efficiency"].is_number()) state.counters["efficiency"] = pmf["efficiency"].get<double>();
}
BENCHMARK(BM_PcrbOfOneHourRun)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace terrlab
