/// Real-time factor of whole closed-loop runs through the real terrlab command and every component process
/// (issue 8): the default scenario (15 min, DVL + multibeam, PMF/PF/TERCOM) and the 1-hour DVL-only loop
/// (scenarios/dvl_1h.yaml, target 100x real time). One iteration is one run; the time is terrlab's own
/// wall time of the run (metrics.json run.wall_s: from starting the participants to the last step, the
/// evaluation afterwards excluded), and the counter rtf = simulated / wall seconds.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab {
namespace {

void run_scenario(benchmark::State& state, const std::string& file, std::vector<std::string> sets) {
  double sim_s = 0, wall_s = 0;
  for (auto _ : state) {
    const auto out = testing::fresh_dir(file);
    std::vector<std::string> argv = {testing::bin("terrlab"), "run", std::string(TERRLAB_SOURCE_DIR) + "/scenarios/" + file,
                                     "--out", out.string(), "--set", "output.report=false"};
    for (const auto& s : sets) {
      argv.push_back("--set");
      argv.push_back(s);
    }
    const auto r = testing::run(argv, std::chrono::seconds(1800));
    if (r.exit_code != 0) {
      state.SkipWithError(("terrlab run failed: " + r.output.substr(0, 400)).c_str());
      return;
    }
    const auto m = nlohmann::json::parse(testing::read_file(out / "metrics.json"));
    const double w = m["run"]["wall_s"].get<double>();
    state.SetIterationTime(w);
    sim_s += m["run"]["sim_duration_s"].get<double>();
    wall_s += w;
    std::filesystem::remove_all(out);
  }
  state.counters["rtf"] = wall_s > 0 ? sim_s / wall_s : 0.0;
}

void BM_DefaultScenario(benchmark::State& state) { run_scenario(state, "default.yaml", {}); }
void BM_OneHourDvlOnly(benchmark::State& state) { run_scenario(state, "dvl_1h.yaml", {}); }

BENCHMARK(BM_DefaultScenario)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_OneHourDvlOnly)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace terrlab
