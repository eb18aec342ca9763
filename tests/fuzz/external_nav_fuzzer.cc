/// libFuzzer target: the external navigation CSV of ins_bridge (ins_bridge/external_nav.h).
/// ExternalNavError is the documented error; anything else escaping, a crash or a sanitizer report is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "ins_bridge/external_nav.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto rows = terrlab::ins::parse_external_nav_csv(text, "fuzz.csv");
    // What the reader promises: finite values, strictly increasing time.
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!std::isfinite(rows[i].lat_rad) || !std::isfinite(rows[i].depth_m)) __builtin_trap();
      if (i > 0 && rows[i].t <= rows[i - 1].t) __builtin_trap();
    }
  } catch (const terrlab::ins::ExternalNavError&) {
  }
  return 0;
}
