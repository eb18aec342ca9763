#include "common/dds/lockstep_profile.h"

#include <time.h>

#include <cstdlib>
#include <fstream>

#include <spdlog/fmt/fmt.h>

namespace terrlab::dds {

std::filesystem::path profile_dir() {
  const char* dir = std::getenv("TERRLAB_PROFILE_DIR");
  return dir && *dir ? std::filesystem::path(dir) : std::filesystem::path();
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void write_phase_profile(const std::filesystem::path& file, const std::map<std::string, const PhaseTimer*>& phases,
                         double main_thread_cpu_s) {
  std::string text = fmt::format("{{\"main_thread_cpu_s\": {:.6f}, \"phases\": {{", main_thread_cpu_s);
  bool first = true;
  for (const auto& [name, timer] : phases) {
    text += fmt::format("{}\"{}\": {{\"s\": {:.6f}, \"count\": {}}}", first ? "" : ", ", name, timer->seconds(),
                        timer->count());
    first = false;
  }
  text += "}}\n";
  std::ofstream out(file);
  out << text;
}

}  // namespace terrlab::dds
