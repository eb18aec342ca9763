#include "common/dds/lockstep_profile.h"

#include <time.h>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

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
  nlohmann::ordered_json j;
  j["main_thread_cpu_s"] = main_thread_cpu_s;
  j["phases"] = nlohmann::ordered_json::object();
  for (const auto& [name, timer] : phases) j["phases"][name] = {{"s", timer->seconds()}, {"count", timer->count()}};
  std::ofstream out(file);
  out << j.dump() << "\n";
}

}  // namespace terrlab::dds
