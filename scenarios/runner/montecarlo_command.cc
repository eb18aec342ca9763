#include "scenarios/runner/montecarlo_command.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "scenarios/runner/process_group.h"
#include "scenarios/runner/report_command.h"
#include "scenarios/runner/run_command.h"

namespace terrlab::runner {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

/// Mean, standard deviation (n-1), min, max of the finite values.
ordered_json spread(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  ordered_json j;
  j["n"] = v.size();
  if (v.empty()) {
    j["mean"] = nullptr;
    j["std"] = nullptr;
    j["min"] = nullptr;
    j["max"] = nullptr;
    return j;
  }
  double sum = 0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  j["mean"] = mean;
  j["std"] = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  j["min"] = *std::min_element(v.begin(), v.end());
  j["max"] = *std::max_element(v.begin(), v.end());
  return j;
}

double number(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

std::string self_exe() {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("terrlab") : exe.string();
}

}  // namespace

std::string summarize_campaign(const std::vector<fs::path>& metrics_files, double divergence_threshold_m) {
  // Per navigator ("ins" or estimator name): the per-run values of each metric.
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  std::map<std::string, int> diverged, runs_with;
  int ok_runs = 0;
  std::vector<double> rtf;
  ordered_json per_run = ordered_json::array();
  for (const auto& file : metrics_files) {
    std::ifstream in(file);
    if (!in) continue;
    const auto m = nlohmann::json::parse(in);
    const auto& run = m.at("run");
    ordered_json row;
    row["seed"] = run.value("seed", uint64_t{0});
    row["ok"] = run.value("ok", false);
    ok_runs += run.value("ok", false) ? 1 : 0;
    rtf.push_back(number(run, "rtf"));
    auto add = [&](const std::string& name, const nlohmann::json& e) {
      for (const char* key : {"rms_horizontal_error_m", "cep50_m", "cep95_m", "final_horizontal_error_m", "nees_mean",
                              "nees_within_95_pct", "convergence_time_s"}) {
        values[name][key].push_back(number(e, key));
      }
      ++runs_with[name];
      const double final_error = number(e, "final_horizontal_error_m");
      const bool div = (std::isfinite(final_error) && final_error > divergence_threshold_m) ||
                       e.value("diverged_fixes", uint64_t{0}) > 0;
      diverged[name] += div ? 1 : 0;
      row[name] = {{"rms_horizontal_error_m", e.value("rms_horizontal_error_m", nlohmann::json())},
                   {"final_horizontal_error_m", e.value("final_horizontal_error_m", nlohmann::json())},
                   {"diverged", div}};
    };
    if (m.contains("ins")) add("ins", m["ins"]);
    if (m.contains("estimators")) {
      for (const auto& [name, e] : m["estimators"].items()) add(name, e);
    }
    per_run.push_back(row);
  }
  ordered_json out;
  out["runs"] = metrics_files.size();
  out["ok_runs"] = ok_runs;
  out["divergence_threshold_m"] = divergence_threshold_m;
  out["rtf"] = spread(rtf);
  ordered_json nav = ordered_json::object();
  for (const auto& [name, metrics] : values) {
    ordered_json j;
    j["runs"] = runs_with[name];
    j["diverged_runs"] = diverged[name];
    for (const auto& [key, v] : metrics) j[key] = spread(v);
    // Without convergence the time is null; count how many runs converged at all.
    int converged = 0;
    for (double x : metrics.at("convergence_time_s")) converged += std::isfinite(x) ? 1 : 0;
    j["converged_runs"] = converged;
    nav[name] = j;
  }
  out["navigators"] = nav;
  out["per_run"] = per_run;
  return out.dump(2) + "\n";
}

int run_montecarlo(const MonteCarloOptions& options) {
  fs::create_directories(options.out_dir);
  install_interrupt_handlers();
  ProcessGroup children;
  std::vector<fs::path> metrics;
  int next = 0, done = 0, failed = 0;
  std::map<std::string, uint64_t> seed_of;
  while (done < options.runs) {
    if (interrupted()) {
      children.shutdown(std::chrono::milliseconds(3000));
      std::cerr << "terrlab montecarlo: interrupted after " << done << " of " << options.runs << " runs\n";
      return kInterrupted;
    }
    while (next < options.runs && static_cast<int>(children.running()) < options.jobs) {
      const uint64_t seed = options.first_seed + static_cast<uint64_t>(next);
      const fs::path dir = options.out_dir / ("run-" + std::to_string(seed));
      fs::create_directories(dir);
      std::vector<std::string> args = {"run", options.scenario.string(), "--seed", std::to_string(seed), "--out",
                                       dir.string(), "--transport", options.transport, "--set", "output.report=false"};
      for (const auto& s : options.sets) {
        args.push_back("--set");
        args.push_back(s);
      }
      const std::string name = "run-" + std::to_string(seed);
      children.spawn({name, self_exe(), args, dir / "terrlab.log"});
      seed_of[name] = seed;
      ++next;
    }
    for (const auto& e : children.reap()) {
      ++done;
      const fs::path dir = options.out_dir / e.name;
      if (e.signaled || e.code != 0) {
        ++failed;
        spdlog::warn("montecarlo: {} {}; see {}", e.name, e.describe(), (dir / "terrlab.log").string());
      }
      if (fs::exists(dir / "metrics.json")) metrics.push_back(dir / "metrics.json");
      spdlog::info("montecarlo: {} of {} runs done", done, options.runs);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::sort(metrics.begin(), metrics.end(), [&](const fs::path& a, const fs::path& b) {
    return seed_of[a.parent_path().filename().string()] < seed_of[b.parent_path().filename().string()];
  });
  {
    std::ofstream out(options.out_dir / "campaign.json");
    out << summarize_campaign(metrics, options.divergence_threshold_m);
  }
  if (make_report(options.out_dir) != 0) return kRunFailed;
  if (failed > 0) {
    std::cerr << "terrlab montecarlo: " << failed << " of " << options.runs << " runs failed; the summary covers the rest\n";
    return kRunFailed;
  }
  return kOk;
}

}  // namespace terrlab::runner
