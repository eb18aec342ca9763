/// INS throughput: one 100 Hz step of strapdown mechanisation + ESKF covariance prediction (issue 6
/// target >= 100,000 steps/s), and a full AidedIns epoch (IMU simulation from truth, mechanisation,
/// prediction, DVL 5 Hz / depth 1 Hz updates, the kept history).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "common/core/rotations.h"
#include "ins_bridge/aided_ins.h"
#include "ins_bridge/eskf.h"
#include "ins_bridge/imu_simulator.h"
#include "ins_bridge/strapdown.h"

namespace terrlab::ins {
namespace {

std::vector<TruthSample> circle(int n, double rate_hz) {
  std::vector<TruthSample> out;
  TruthSample t;
  t.lat_rad = deg_to_rad(59.0);
  t.lon_rad = deg_to_rad(10.0);
  t.depth_m = 50;
  t.altitude_m = 30;
  t.altitude_valid = true;
  for (int k = 0; k < n; ++k) {
    const double s = k / rate_hz;
    t.stamp = from_seconds(s);
    t.attitude.heading = wrap_pi(0.05 * s);
    t.v_N_mps = Eigen::Vector3d(1.5 * std::cos(t.attitude.heading), 1.5 * std::sin(t.attitude.heading), 0);
    out.push_back(t);
    t.lat_rad += t.v_N_mps.x() / 6.4e6 / rate_hz;
    t.lon_rad += t.v_N_mps.y() / 3.2e6 / rate_hz;
  }
  return out;
}

void BM_MechanisationAndEskfPrediction(benchmark::State& state) {
  const auto truth = circle(1001, 100.0);
  std::vector<ImuIncrement> incs;
  for (std::size_t k = 1; k < truth.size(); ++k) incs.push_back(ideal_increment(truth[k - 1], truth[k]));
  const EskfNoise noise = EskfNoise::from(imu_grade("tactical"));
  NavState x = nav_state_from_truth(truth[0]);
  ErrorCov P = ErrorCov::Identity() * 1e-4;
  std::size_t i = 0;
  for (auto _ : state) {
    const ImuIncrement& inc = incs[i];
    const Eigen::Vector3d dth = x.corrected_dtheta(inc.dtheta_B_rad, inc.dt_s);
    const Eigen::Vector3d dv = x.corrected_dv(inc.dv_B_mps, inc.dt_s);
    eskf_predict(x, dv / inc.dt_s, dth / inc.dt_s, inc.dt_s, noise, P);
    strapdown_step(x, dth, dv, inc.dt_s);
    benchmark::DoNotOptimize(P.data());
    if (++i == incs.size()) {
      i = 0;
      x = nav_state_from_truth(truth[0]);
      P = ErrorCov::Identity() * 1e-4;
    }
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MechanisationAndEskfPrediction);

void BM_AidedInsEpoch(benchmark::State& state) {
  const auto truth = circle(100001, 100.0);
  AidedInsOptions o;
  o.imu = imu_grade("tactical");
  auto ins = std::make_unique<AidedIns>(o, 1);
  std::size_t i = 0;
  for (auto _ : state) {
    ins->add_truth(truth[i]);
    if (++i == truth.size()) {
      state.PauseTiming();
      i = 0;
      ins = std::make_unique<AidedIns>(o, 1);
      state.ResumeTiming();
    }
  }
  state.counters["epochs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AidedInsEpoch);

}  // namespace
}  // namespace terrlab::ins
