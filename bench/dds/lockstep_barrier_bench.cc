/// Lockstep barrier throughput: one coordinator (this process) and N test_participant processes; one
/// benchmark iteration is one macro step (ClockStep out, every ClockAck back, each participant waiting
/// for acknowledgement of its outputs). Reported as steps/s.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "common/dds/coordinator.h"
#include "common/dds/domain_lock.h"
#include "scenarios/runner/process_group.h"

namespace terrlab {
namespace {

void run_barrier(benchmark::State& state, int participants, bool with_data, dds::Transport transport) {
  auto domain = dds::DomainLock::claim();
  runner::ProcessGroup children;
  std::vector<std::string> names;
  for (int i = 0; i < participants; ++i) {
    const std::string name = "b" + std::to_string(i);
    std::vector<std::string> args = {"--name", name, "--domain", std::to_string(domain.id()), "--transport",
                                     dds::to_string(transport), "--log-level", "warn"};
    if (with_data) {
      // A chain like the closed loop: b0 publishes truth, the others consume the previous one's output.
      args.push_back("--publish");
      args.push_back(i == 0 ? "VehicleTruth" : (i % 2 ? "NavSolution" : "BathyPing"));
      if (i > 0) {
        args.push_back("--subscribe");
        args.push_back(i == 1 ? "VehicleTruth" : (i % 2 ? "BathyPing" : "NavSolution"));
      }
    }
    children.spawn({name, std::string(TERRLAB_BINARY_DIR) + "/bin/test_participant", args, "/dev/null", {}});
    names.push_back(name);
  }
  dds::Participant participant({domain.id(), "terrlab", transport, dds::default_qos_file()});
  dds::CoordinatorOptions options;
  options.expected = names;
  options.steps = ~0ULL >> 1;
  options.step_timeout = std::chrono::milliseconds(5000);
  dds::Coordinator coordinator(participant, options, {});
  coordinator.wait_ready();
  uint64_t k = 0;
  for (auto _ : state) coordinator.run_step(k++);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
  coordinator.stop();
  children.shutdown(std::chrono::milliseconds(3000));
}

void BM_Barrier4(benchmark::State& state) { run_barrier(state, 4, false, dds::Transport::Shm); }
void BM_Barrier4Udp(benchmark::State& state) { run_barrier(state, 4, false, dds::Transport::Udp); }
void BM_Barrier1(benchmark::State& state) { run_barrier(state, 1, false, dds::Transport::Shm); }
void BM_Barrier4WithData(benchmark::State& state) { run_barrier(state, 4, true, dds::Transport::Shm); }

}  // namespace
}  // namespace terrlab

using terrlab::BM_Barrier4;
using terrlab::BM_Barrier4Udp;
using terrlab::BM_Barrier1;
using terrlab::BM_Barrier4WithData;

BENCHMARK(BM_Barrier4)->Iterations(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Barrier4Udp)->Iterations(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Barrier1)->Iterations(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Barrier4WithData)->Iterations(5000)->Unit(benchmark::kMicrosecond)->UseRealTime();
