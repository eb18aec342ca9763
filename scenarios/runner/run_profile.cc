#include "scenarios/runner/run_profile.h"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/core/text_file.h"

namespace terrlab::runner {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

/// A /proc file's text, empty when the process is gone.
std::string slurp(const fs::path& file) { return read_text_file(file).value_or(""); }

uint64_t status_field(const std::string& status, const std::string& key) {
  const auto at = status.find(key + ":");
  if (at == std::string::npos) return 0;
  return std::strtoull(status.c_str() + at + key.size() + 1, nullptr, 10);
}

struct Totals {
  double user_s = 0, sys_s = 0, cpu_s = 0, runqueue_s = 0;
  uint64_t voluntary = 0, involuntary = 0;
  int threads = 0;
  void add(const ThreadCounters& e, const ThreadCounters* s) {
    user_s += e.user_s - (s ? s->user_s : 0);
    sys_s += e.sys_s - (s ? s->sys_s : 0);
    cpu_s += e.cpu_s - (s ? s->cpu_s : 0);
    runqueue_s += e.runqueue_s - (s ? s->runqueue_s : 0);
    voluntary += e.voluntary - (s ? s->voluntary : 0);
    involuntary += e.involuntary - (s ? s->involuntary : 0);
    ++threads;
  }
};

double per_step_us(double seconds, uint64_t steps) { return steps ? seconds * 1e6 / static_cast<double>(steps) : 0.0; }

}  // namespace

std::vector<ThreadCounters> read_threads(pid_t pid) {
  std::vector<ThreadCounters> out;
  const fs::path task = fs::path("/proc") / std::to_string(pid) / "task";
  std::error_code ec;
  const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  for (const auto& entry : fs::directory_iterator(task, ec)) {
    ThreadCounters t;
    t.tid = static_cast<pid_t>(std::strtol(entry.path().filename().c_str(), nullptr, 10));
    const std::string stat = slurp(entry.path() / "stat");
    const auto open = stat.find('('), close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    t.comm = stat.substr(open + 1, close - open - 1);
    std::istringstream fields(stat.substr(close + 2));
    std::string field;
    for (int i = 3; i <= 15 && fields >> field; ++i) {
      if (i == 14) t.user_s = std::strtod(field.c_str(), nullptr) / tick;
      if (i == 15) t.sys_s = std::strtod(field.c_str(), nullptr) / tick;
    }
    std::istringstream sched(slurp(entry.path() / "schedstat"));
    double run_ns = 0, wait_ns = 0;
    sched >> run_ns >> wait_ns;
    t.cpu_s = run_ns * 1e-9;
    t.runqueue_s = wait_ns * 1e-9;
    const std::string status = slurp(entry.path() / "status");
    t.voluntary = status_field(status, "voluntary_ctxt_switches");
    t.involuntary = status_field(status, "nonvoluntary_ctxt_switches");
    out.push_back(t);
  }
  return out;
}

RunProfiler::RunProfiler(std::map<std::string, pid_t> processes) : processes_(std::move(processes)) {}

void RunProfiler::start() {
  for (const auto& [name, pid] : processes_) start_[name] = read_threads(pid);
}

void RunProfiler::stop(uint64_t steps, double wall_s) {
  for (const auto& [name, pid] : processes_) end_[name] = read_threads(pid);
  steps_ = steps;
  wall_s_ = wall_s;
}

ordered_json RunProfiler::processes_json() const {
  ordered_json out = ordered_json::object();
  for (const auto& [name, pid] : processes_) {
    Totals all, main, others;
    const auto& before = start_.count(name) ? start_.at(name) : std::vector<ThreadCounters>{};
    if (!end_.count(name)) continue;
    for (const auto& e : end_.at(name)) {
      const ThreadCounters* s = nullptr;
      for (const auto& b : before) {
        if (b.tid == e.tid) s = &b;
      }
      all.add(e, s);
      (e.tid == pid ? main : others).add(e, s);
    }
    auto block = [&](const Totals& t) {
      ordered_json j;
      j["threads"] = t.threads;
      j["cpu_s"] = t.cpu_s;
      j["user_s"] = t.user_s;
      j["sys_s"] = t.sys_s;
      j["kernel_pct"] = t.user_s + t.sys_s > 0 ? 100.0 * t.sys_s / (t.user_s + t.sys_s) : 0.0;
      j["runqueue_wait_s"] = t.runqueue_s;
      j["voluntary_switches"] = t.voluntary;
      j["involuntary_switches"] = t.involuntary;
      j["per_step"] = {{"cpu_us", per_step_us(t.cpu_s, steps_)},
                       {"runqueue_wait_us", per_step_us(t.runqueue_s, steps_)},
                       {"switches", steps_ ? static_cast<double>(t.voluntary + t.involuntary) / static_cast<double>(steps_) : 0.0}};
      return j;
    };
    ordered_json p = block(all);
    p["pid"] = pid;
    p["main_thread"] = block(main);
    p["other_threads"] = block(others);
    out[name] = p;
  }
  return out;
}

std::string profile_markdown(const ordered_json& profile) {
  const auto& run = profile.at("run");
  const uint64_t steps = run.at("steps").get<uint64_t>();
  std::string md = fmt::format(
      "Run '{}': {} steps in {:.2f} s of stepping ({:.0f} steps/s, {:.0f}x real time); load average at the start {}\n\n",
      run.at("scenario").get<std::string>(), steps, run.at("stepping_wall_s").get<double>(),
      run.at("steps_per_s").get<double>(), run.at("rtf_stepping").get<double>(), run.at("load_average").dump());
  md += "| process | CPU [us/step] | kernel | main thread [us/step] | other threads [us/step] (n) | run-queue wait "
        "[us/step] | context switches/step |\n|---|---|---|---|---|---|---|\n";
  double total_cpu = 0, total_sys = 0, total_user = 0, total_switches = 0, total_wait = 0;
  for (const auto& [name, p] : profile.at("processes").items()) {
    const auto& ps = p.at("per_step");
    md += fmt::format("| {} | {:.0f} | {:.0f} % | {:.0f} | {:.0f} ({}) | {:.0f} | {:.1f} |\n", name,
                      ps.at("cpu_us").get<double>(), p.at("kernel_pct").get<double>(),
                      p.at("main_thread").at("per_step").at("cpu_us").get<double>(),
                      p.at("other_threads").at("per_step").at("cpu_us").get<double>(),
                      p.at("other_threads").at("threads").get<int>(), ps.at("runqueue_wait_us").get<double>(),
                      ps.at("switches").get<double>());
    total_cpu += ps.at("cpu_us").get<double>();
    total_wait += ps.at("runqueue_wait_us").get<double>();
    total_switches += ps.at("switches").get<double>();
    total_user += p.at("user_s").get<double>();
    total_sys += p.at("sys_s").get<double>();
  }
  md += fmt::format("| all | {:.0f} | {:.0f} % | | | {:.0f} | {:.1f} |\n\n", total_cpu,
                    total_user + total_sys > 0 ? 100.0 * total_sys / (total_user + total_sys) : 0.0, total_wait,
                    total_switches);
  md += "| topic | samples/step | bytes/sample | bytes/step | readers | deliveries/step |\n|---|---|---|---|---|---|\n";
  for (const auto& [name, t] : profile.at("topics").items()) {
    const double samples = t.at("samples").get<double>();
    if (samples == 0) continue;
    md += fmt::format("| {} | {:.2f} | {:.0f} | {:.0f} | {} | {:.1f} |\n", name, samples / static_cast<double>(steps),
                      t.at("bytes").get<double>() / samples, t.at("bytes").get<double>() / static_cast<double>(steps),
                      t.at("readers").get<int>(), t.at("deliveries_per_step").get<double>());
  }
  md += "\n| process | phase | wall [us/step] | calls/step |\n|---|---|---|---|\n";
  for (const auto& [name, phases] : profile.at("phases").items()) {
    for (const auto& [phase, v] : phases.items()) {
      if (!v.is_object()) continue;
      md += fmt::format("| {} | {} | {:.1f} | {:.2f} |\n", name, phase,
                        per_step_us(v.at("s").get<double>(), steps),
                        static_cast<double>(v.at("count").get<uint64_t>()) / static_cast<double>(steps));
    }
  }
  return md;
}

}  // namespace terrlab::runner
