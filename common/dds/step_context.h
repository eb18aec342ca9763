#pragma once
/// One lockstep step as a participant sees it (DESIGN.md section 4). A plain struct without DDS, so the
/// step logic of a node (its adapter, common/node/node_main.h) can be driven by a unit test.
#include <chrono>
#include <cstdint>

namespace terrlab::dds {

struct StepContext {
  uint64_t step = 0;                   ///< k
  std::chrono::nanoseconds t{0};       ///< t_k: outputs are stamped in (t_prev, t]
  std::chrono::nanoseconds t_prev{0};  ///< t_{k-1} (equal to t at step 0)
  std::chrono::nanoseconds step_length{0};
};

/// Step k of a run whose macro step is constant (t_k = k * length; step 0 has t_prev = t = 0), the steps
/// a coordinator hands out: what an adapter's unit test drives it with.
inline StepContext uniform_step(uint64_t k, std::chrono::nanoseconds length) {
  StepContext c;
  c.step = k;
  c.t = length * static_cast<std::int64_t>(k);
  c.t_prev = k == 0 ? c.t : c.t - length;
  c.step_length = length;
  return c;
}

}  // namespace terrlab::dds
