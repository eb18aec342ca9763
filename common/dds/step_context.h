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

}  // namespace terrlab::dds
