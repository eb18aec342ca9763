/// Soak test (issue 9 part 5): the closed loop of scenarios/default.yaml, DVL only (faster: no multibeam ray
/// tracing, no TERCOM), over 2 simulated hours through the real `terrlab run`, with the resident memory
/// (VmRSS) of every participant process sampled once a second. Memory must stay flat: between the sample at
/// 25 % of the run and the last one, no participant may grow by more than kMaxGrowthMiB.
///
/// Why 4 MiB: the first quarter is warm-up (Fast DDS history pools, glibc arenas, the estimators' first
/// allocations); after it a steady-state process has nothing to grow. 4 MiB over the 54,000 steps measured
/// is a leak of 78 bytes a step -- one leaked sample or map node per step fails it (ins_bridge handles 10 IMU
/// samples a step, so 8 bytes per IMU sample). The coordinator process (terrlab itself) is reported but not
/// held to it: its recorder keeps an MCAP message index for the summary, 16 bytes a message, by design.
///
/// Labelled `soak`; part of the default ctest run (about 2.5 minutes, docs/FUZZING.md), alone: ctest -L soak.
#include <gtest/gtest.h>

#include <dirent.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxGrowthMiB = 4.0;

/// Children of `parent`: pid -> command name (from /proc/PID/stat).
std::map<pid_t, std::string> children_of(pid_t parent) {
  std::map<pid_t, std::string> out;
  DIR* proc = opendir("/proc");
  if (!proc) return out;
  while (const dirent* e = readdir(proc)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const auto open = line.find('(');
    const auto close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) out[pid] = line.substr(open + 1, close - open - 1);
  }
  closedir(proc);
  return out;
}

/// VmRSS in KiB, or -1 when the process is gone.
long rss_kib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long value = -1;
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) {
      std::istringstream(line.substr(6)) >> value;
      return value;
    }
  }
  return -1;
}

/// Participant name of a child: its --name argument (the command name is truncated to 15 characters).
std::string participant_name(pid_t pid, const std::string& fallback) {
  std::ifstream cmdline("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::vector<std::string> args;
  for (std::string a; std::getline(cmdline, a, '\0');) args.push_back(a);
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == "--name") return args[i + 1];
  }
  return fallback;
}

struct Series {
  std::vector<std::pair<double, long>> samples;  ///< (wall s since start, RSS KiB)
  long at_fraction(double f, double end_s) const {
    long best = -1;
    for (const auto& [t, kib] : samples) {
      if (t <= f * end_s) best = kib;
    }
    return best;
  }
};

TEST(Soak, TwoSimulatedHoursOfTheClosedLoopKeepMemoryFlat) {
  const auto out = fresh_dir();
  const std::string dvl =
      "sensors=[{name: dvl, type: dvl, rate_hz: 2, geometry: range_b, beam_angle_deg: 25, beam_width_deg: 4, "
      "rays_per_beam: 4, max_range_m: 200, error: {model: generic, range_std_pct: 0.5, angle_std_pct: 5}}]";
  const std::string nav =
      "navigation=[{name: pmf, algorithm: pmf2d, sensors: [dvl], prior: {std_m: 50, from_nav: true}, "
      "grid: {half_width_m: 200, cells: 201}, measurement: {extra_std_m: 1}, "
      "decimation: {min_interval_s: 2, min_spacing_m: 20}}]";
  // 11 legs of 1 km, 50 m apart: about 2 h 10 min at 1.5 m/s, all inside the 3 km x 3 km terrain.
  Command terrlab({bin("terrlab"), "run", std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml", "--out",
                   out.string(), "--set", "duration_s=7200", "--set", "output.report=false", "--set", dvl, "--set", nav,
                   "--set", "vehicle.guidance.lawnmower.legs=11", "--set",
                   "vehicle.guidance.lawnmower.leg_length_m=1000", "--set",
                   "vehicle.guidance.lawnmower.spacing_m=50"});
  const auto start = std::chrono::steady_clock::now();
  std::map<std::string, Series> series;
  Series coordinator;
  for (;;) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto kids = children_of(terrlab.pid());
    if (t > 5 && kids.empty()) break;  // the participants are gone: the run is over (or failed)
    for (const auto& [pid, comm] : kids) {
      const long kib = rss_kib(pid);
      if (kib > 0) series[participant_name(pid, comm)].samples.push_back({t, kib});
    }
    if (const long kib = rss_kib(terrlab.pid()); kib > 0) coordinator.samples.push_back({t, kib});
    if (t > 1800) break;
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  const auto r = terrlab.wait(std::chrono::seconds(600));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(out / "metrics.json"));
  EXPECT_EQ(m["run"]["steps"].get<int>(), 72001);
  ASSERT_GE(series.size(), 4u) << "participants sampled: " << series.size();
  std::cout << "soak: 7200 s simulated in " << m["run"]["wall_s"] << " s wall\n";
  for (const auto& [name, s] : series) {
    ASSERT_GE(s.samples.size(), 20u) << name << ": too few samples";
    const double end_s = s.samples.back().first;
    const long q = s.at_fraction(0.25, end_s), h = s.at_fraction(0.5, end_s), last = s.samples.back().second;
    long peak = 0;
    for (const auto& p : s.samples) peak = std::max(peak, p.second);
    const double growth_mib = static_cast<double>(last - q) / 1024.0;
    std::cout << "soak: " << name << " RSS at 25 % " << q / 1024.0 << " MiB, 50 % " << h / 1024.0 << " MiB, end "
              << last / 1024.0 << " MiB, peak " << peak / 1024.0 << " MiB, growth 25-100 % " << growth_mib
              << " MiB (" << s.samples.size() << " samples)\n";
    EXPECT_LE(growth_mib, kMaxGrowthMiB) << name << " grew by " << growth_mib << " MiB between 25 % and 100 % of the run";
  }
  if (!coordinator.samples.empty()) {
    const double end_s = coordinator.samples.back().first;
    std::cout << "soak: terrlab (coordinator, recorder) RSS at 25 % " << coordinator.at_fraction(0.25, end_s) / 1024.0
              << " MiB, end " << coordinator.samples.back().second / 1024.0 << " MiB (not held to the limit)\n";
  }
}

}  // namespace
}  // namespace terrlab::testing
