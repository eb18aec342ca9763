#include "scenarios/runner/commands/montecarlo_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include <sched.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "scenarios/runner/ensemble_nees.h"
#include "scenarios/runner/evaluation.h"
#include "scenarios/runner/process_group.h"
#include "scenarios/runner/commands/report_command.h"
#include "scenarios/runner/commands/run_command.h"
#include "scenarios/runner/commands/evaluate_command.h"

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

namespace {

/// The ensemble NEES of one navigator over the runs' CSV files: its shares in `nav` and the per-epoch
/// series in ensemble_<name>.csv beside campaign.json (when out_dir is given).
void add_ensemble(const std::string& name, const std::vector<fs::path>& run_dirs, double burn_in_s,
                  const fs::path& out_dir, ordered_json& nav) {
  std::vector<std::vector<eval::RunEpoch>> runs;
  for (const auto& dir : run_dirs) {
    // The INS: its 1 s epochs; an estimator: every fix.
    const fs::path csv = name == "ins" ? dir / "nav.csv" : dir / ("fix_" + name + ".csv");
    if (!fs::exists(csv)) continue;
    runs.push_back(eval::read_run_epochs(csv, name == "ins" ? 1.0 : 0.0));
  }
  // The INS: exact whole seconds. An estimator: bins of 1.5 times its median fix spacing (its fixes fall at
  // other stamps in other seeds when a ping is skipped or decimated differently; on the default loop's 10
  // seeds, bins of 1x the spacing had a fix of every run in 27 of 90, of 1.5x in 55 of 60, of 2x in 44 of 45).
  const double bin_s = name == "ins" ? 0.0 : 1.5 * eval::median_spacing_s(runs);
  const auto e = eval::ensemble_nees(runs, burn_in_s, bin_s);
  auto pct = [](double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); };
  nav["ensemble_runs"] = e.runs;
  nav["ensemble_epochs"] = e.all.epochs;
  nav["ensemble_bin_s"] = e.bin_s;
  nav["ensemble_band_95"] = e.runs >= 2 ? ordered_json({e.band_low, e.band_high}) : ordered_json(nullptr);
  nav["ensemble_nees_within_95_pct"] = pct(e.all.within_pct);
  nav["ensemble_nees_below_pct"] = pct(e.all.below_pct);
  nav["ensemble_nees_above_pct"] = pct(e.all.above_pct);
  nav["ensemble_after_burn_in"] = {{"epochs", e.after.epochs},
                                   {"ensemble_nees_within_95_pct", pct(e.after.within_pct)},
                                   {"ensemble_nees_below_pct", pct(e.after.below_pct)},
                                   {"ensemble_nees_above_pct", pct(e.after.above_pct)}};
  if (out_dir.empty()) return;
  std::ofstream out(out_dir / ("ensemble_" + name + ".csv"));
  out << "t_s,nees_mean,band_low,band_high,rms_error_m\n";
  for (const auto& x : e.epochs) {
    out << fmt::format("{:.9f},{:.9g},{:.9g},{:.9g},{:.9g}\n", static_cast<double>(x.t_ns) * 1e-9, x.nees_mean,
                       e.band_low, e.band_high, x.rms_m);
  }
  if (!out) throw std::runtime_error("cannot write " + (out_dir / ("ensemble_" + name + ".csv")).string());
}

}  // namespace

namespace {
ordered_json summarize_json(const std::vector<fs::path>& metrics_files, double divergence_threshold_m,
                            const fs::path& out_dir, const ordered_json& throughput) {
  // Per navigator ("ins" or estimator name): the per-run values of every numeric metric.
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  std::map<std::string, int> diverged, runs_with;
  int ok_runs = 0;
  double burn_in_s = eval::EvaluationConfig{}.burn_in_s;
  std::vector<double> rtf;
  std::vector<fs::path> run_dirs;
  ordered_json per_run = ordered_json::array();
  for (const auto& file : metrics_files) {
    std::ifstream in(file);
    if (!in) continue;
    const auto m = nlohmann::json::parse(in);
    run_dirs.push_back(file.parent_path());
    const auto& run = m.at("run");
    if (run.contains("evaluation")) burn_in_s = run["evaluation"].value("burn_in_s", burn_in_s);
    ordered_json row;
    row["seed"] = run.value("seed", uint64_t{0});
    row["ok"] = run.value("ok", false);
    ok_runs += run.value("ok", false) ? 1 : 0;
    rtf.push_back(number(run, "rtf"));
    auto add = [&](const std::string& name, const nlohmann::json& e) {
      for (const auto& [key, v] : e.items()) {
        if (v.is_number() || v.is_null()) values[name][key].push_back(number(e, key.c_str()));
      }
      values[name]["convergence_time_s"];  // present even when no run reported it
      ++runs_with[name];
      const double final_error = number(e, "final_horizontal_error_m");
      const bool div = (std::isfinite(final_error) && final_error > divergence_threshold_m) ||
                       e.value("diverged_fixes", uint64_t{0}) > 0;
      diverged[name] += div ? 1 : 0;
      row[name] = {{"rms_after_burn_in_m", e.value("rms_after_burn_in_m", nlohmann::json())},
                   {"nees_over_999_pct", e.value("nees_over_999_pct", nlohmann::json())},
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
  out["burn_in_s"] = burn_in_s;
  out["rtf"] = spread(rtf);
  if (!throughput.is_null()) out["throughput"] = throughput;
  ordered_json nav = ordered_json::object();
  for (const auto& [name, metrics] : values) {
    ordered_json j;
    j["runs"] = runs_with[name];
    j["diverged_runs"] = diverged[name];
    // Without convergence the time is null; count how many runs converged at all.
    int converged = 0;
    for (double x : metrics.at("convergence_time_s")) converged += std::isfinite(x) ? 1 : 0;
    j["converged_runs"] = converged;
    add_ensemble(name, run_dirs, burn_in_s, out_dir, j);
    for (const auto& [key, v] : metrics) j[key] = spread(v);
    nav[name] = j;
  }
  out["navigators"] = nav;
  out["per_run"] = per_run;
  return out;
}

/// The wall-clock figures of a campaign folder's campaign.json (kept when it is summarised anew), or null.
ordered_json throughput_of(const fs::path& dir) {
  std::ifstream in(dir / "campaign.json");
  if (!in) return nullptr;
  const auto j = ordered_json::parse(in, nullptr, false);
  return !j.is_discarded() && j.contains("throughput") ? j["throughput"] : ordered_json(nullptr);
}

void write_campaign(const fs::path& dir, const std::vector<fs::path>& metrics, double divergence_threshold_m,
                    const ordered_json& throughput) {
  const auto text = summarize_json(metrics, divergence_threshold_m, dir, throughput).dump(2) + "\n";
  std::ofstream out(dir / "campaign.json");
  out << text;
  if (!out) throw std::runtime_error("cannot write " + (dir / "campaign.json").string());
}

struct Shard {
  int index = 1, count = 1;
};

/// "K/N" with 1 <= K <= N; throws std::invalid_argument saying what is wrong.
Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  std::size_t used_k = 0, used_n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    s.index = std::stoi(text.substr(0, slash), &used_k);
    s.count = std::stoi(text.substr(slash + 1), &used_n);
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard " + text + ": expected K/N, e.g. 2/8");
  }
  if (used_k != slash || used_n != text.size() - slash - 1 || s.count < 1 || s.index < 1 || s.index > s.count) {
    throw std::invalid_argument("--shard " + text + ": expected K/N with 1 <= K <= N");
  }
  return s;
}

/// What identifies a campaign on every host (paths may differ): FNV-1a 64 of the scenario file's bytes and the
/// --set overrides, with the number of runs and the first seed.
std::string campaign_key(const MonteCarloOptions& o) {
  std::ifstream in(o.scenario, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& set : o.sets) text += "\n--set " + set;
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}-runs{}-first{}", h, o.runs, o.first_seed);
}

/// This shard's seeds: run indices i with i % N == K - 1 (every seed when unsharded).
std::vector<uint64_t> shard_seeds(const MonteCarloOptions& options, const Shard& shard) {
  std::vector<uint64_t> seeds;
  for (int i = 0; i < options.runs; ++i) {
    if (i % shard.count == shard.index - 1) seeds.push_back(options.first_seed + static_cast<uint64_t>(i));
  }
  return seeds;
}

/// The CPUs this process may run on.
std::vector<int> allowed_cpus() {
  std::vector<int> allowed;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    for (int c = 0; c < CPU_SETSIZE; ++c) {
      if (CPU_ISSET(c, &set)) allowed.push_back(c);
    }
  }
  return allowed;
}

/// The runs of a campaign, --jobs at a time, each a `terrlab run` child of this process.
struct CampaignRuns {
  std::vector<uint64_t> seeds;              ///< this shard's
  std::string exe;                          ///< the terrlab executable
  std::vector<int> allowed;                 ///< CPUs; with pinning, job slot s runs on allowed[s % size]
  bool pin = false;
  ProcessGroup children;
  std::vector<fs::path> metrics;            ///< metrics.json of every run that wrote one
  std::map<std::string, uint64_t> seed_of;  ///< by run name (run-<seed>)
  std::vector<bool> slot_busy;
  std::map<std::string, std::size_t> slot_of;
  int next = 0, done = 0, failed = 0;
  int total() const { return static_cast<int>(seeds.size()); }
};

std::vector<std::string> run_arguments(const MonteCarloOptions& options, uint64_t seed, const fs::path& dir) {
  std::vector<std::string> args = {"run", options.scenario.string(), "--seed", std::to_string(seed), "--out",
                                   dir.string(), "--transport", options.transport, "--set", "output.report=false"};
  for (const auto& s : options.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

/// Starts runs until --jobs are running or none is left. False (every run stopped, said why) when one cannot
/// be started.
bool start_runs(const MonteCarloOptions& options, CampaignRuns& c) {
  while (c.next < c.total() && static_cast<int>(c.children.running()) < options.jobs) {
    const uint64_t seed = c.seeds[static_cast<std::size_t>(c.next)];
    const fs::path dir = options.out_dir / ("run-" + std::to_string(seed));
    fs::create_directories(dir);
    std::vector<std::string> args = run_arguments(options, seed, dir);
    const std::string name = "run-" + std::to_string(seed);
    const auto slot = static_cast<std::size_t>(std::find(c.slot_busy.begin(), c.slot_busy.end(), false) - c.slot_busy.begin());
    if (c.pin) {
      args.push_back("--cpu");
      args.push_back(std::to_string(c.allowed[slot % c.allowed.size()]));
    }
    try {
      c.children.spawn({name, c.exe, args, dir / "terrlab.log", {}});
    } catch (const std::exception& e) {
      // e.g. the terrlab binary was rebuilt under a running campaign: stop, keep what is done.
      c.children.shutdown(std::chrono::milliseconds(3000));
      std::cerr << "terrlab montecarlo: cannot start " << name << ": " << e.what() << "; " << c.done << " of "
                << c.total() << " runs were done, their folders stay in " << options.out_dir.string() << "\n";
      return false;
    }
    c.seed_of[name] = seed;
    c.slot_busy[slot] = true;
    c.slot_of[name] = slot;
    ++c.next;
  }
  return true;
}

/// Takes in the runs that ended: a failed one is named with the end of its log.
void reap_runs(const MonteCarloOptions& options, CampaignRuns& c) {
  for (const auto& e : c.children.reap()) {
    ++c.done;
    c.slot_busy[c.slot_of[e.name]] = false;
    const fs::path dir = options.out_dir / e.name;
    if (e.signaled || e.code != 0) {
      ++c.failed;
      spdlog::warn("montecarlo: {} {}; see {}{}", e.name, e.describe(), (dir / "terrlab.log").string(),
                   log_ending(dir / "terrlab.log"));
    }
    if (fs::exists(dir / "metrics.json")) c.metrics.push_back(dir / "metrics.json");
    spdlog::info("montecarlo: {} of {} runs done", c.done, c.total());
  }
}

/// Every run of the shard, --jobs at a time. kOk when all ended (failed or not), else the exit code.
int run_all(const MonteCarloOptions& options, CampaignRuns& c) {
  while (c.done < c.total()) {
    if (interrupted()) {
      c.children.shutdown(std::chrono::milliseconds(3000));
      std::cerr << "terrlab montecarlo: interrupted after " << c.done << " of " << c.total() << " runs\n";
      return kInterrupted;
    }
    if (!start_runs(options, c)) return kRunFailed;
    reap_runs(options, c);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return kOk;
}

/// shard.json: what `montecarlo merge` checks and needs of this shard.
void write_shard(const MonteCarloOptions& options, const Shard& shard, const CampaignRuns& c,
                 const ordered_json& throughput) {
  ordered_json j;
  j["campaign"] = campaign_key(options);
  j["scenario"] = fs::absolute(options.scenario).string();
  j["sets"] = options.sets;
  j["runs"] = options.runs;
  j["first_seed"] = options.first_seed;
  j["shard"] = {shard.index, shard.count};
  j["seeds"] = c.seeds;
  j["failed_runs"] = c.failed;
  j["divergence_threshold_m"] = options.divergence_threshold_m;
  j["throughput"] = throughput;
  std::ofstream out(options.out_dir / "shard.json");
  out << j.dump(2) << "\n";
  spdlog::info("montecarlo: shard {}/{} done ({} runs, {:.0f} runs/h); when every shard is done: terrlab montecarlo merge "
               "SHARD_DIR... --out CAMPAIGN_DIR",
               shard.index, shard.count, c.total(), throughput["runs_per_hour"].get<double>());
}

}  // namespace

std::string summarize_campaign(const std::vector<fs::path>& metrics_files, double divergence_threshold_m,
                               const fs::path& out_dir) {
  return summarize_json(metrics_files, divergence_threshold_m, out_dir, nullptr).dump(2) + "\n";
}

int run_montecarlo(const MonteCarloOptions& options) {
  Shard shard;
  try {
    if (!options.shard.empty()) shard = parse_shard(options.shard);
  } catch (const std::invalid_argument& e) {
    std::cerr << "terrlab montecarlo: " << e.what() << "\n";
    return kBadInput;
  }
  CampaignRuns c;
  c.seeds = shard_seeds(options, shard);
  const int total = c.total();
  fs::create_directories(options.out_dir);
  install_interrupt_handlers();
  const auto wall_start = std::chrono::steady_clock::now();
  c.exe = self_exe();  // resolved once: a rebuild during the campaign leaves /proc/self/exe "(deleted)"
  c.allowed = allowed_cpus();
  c.pin = options.pin && options.jobs >= 2 && c.allowed.size() >= 2;
  c.slot_busy.assign(static_cast<std::size_t>(options.jobs), false);
  if (const int code = run_all(options, c); code != kOk) return code;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::sort(c.metrics.begin(), c.metrics.end(), [&](const fs::path& a, const fs::path& b) {
    return c.seed_of[a.parent_path().filename().string()] < c.seed_of[b.parent_path().filename().string()];
  });
  ordered_json throughput;
  throughput["jobs"] = options.jobs;
  throughput["pinned"] = c.pin;
  throughput["wall_s"] = wall_s;
  throughput["runs_per_hour"] = wall_s > 0 ? 3600.0 * total / wall_s : 0.0;
  if (!options.shard.empty()) {
    write_shard(options, shard, c, throughput);
  } else {
    try {
      write_campaign(options.out_dir, c.metrics, options.divergence_threshold_m, throughput);
    } catch (const std::exception& e) {
      std::cerr << "terrlab montecarlo: " << e.what() << "\n";
      return kRunFailed;
    }
    spdlog::info("montecarlo: {} runs in {:.1f} s ({:.0f} runs/h, {} at a time)", total, wall_s,
                 throughput["runs_per_hour"].get<double>(), options.jobs);
    if (make_report(options.out_dir) != 0) return kRunFailed;
  }
  if (c.failed > 0) {
    std::cerr << "terrlab montecarlo: " << c.failed << " of " << total << " runs failed; the summary covers the rest\n";
    return kRunFailed;
  }
  return kOk;
}

int merge_shards(const std::vector<fs::path>& shard_dirs, const fs::path& out_dir, double divergence_threshold_m) {
  auto bad = [](const std::string& what) {
    std::cerr << "terrlab montecarlo merge: " << what << "\n";
    return kBadInput;
  };
  std::map<int, fs::path> dir_of_shard;
  std::map<uint64_t, fs::path> run_of_seed;
  ordered_json first;
  ordered_json shards = ordered_json::array();
  int failed = 0;
  for (const auto& dir : shard_dirs) {
    std::ifstream in(dir / "shard.json");
    if (!in) return bad(dir.string() + ": no shard.json (not made by terrlab montecarlo --shard, or not finished)");
    const auto j = ordered_json::parse(in, nullptr, false);
    if (j.is_discarded()) return bad((dir / "shard.json").string() + ": not JSON");
    if (first.is_null()) first = j;
    if (j.at("campaign") != first.at("campaign")) {
      return bad(dir.string() + " is a shard of another campaign (" + j.at("campaign").get<std::string>() + ", not " +
                 first.at("campaign").get<std::string>() + ": scenario file, --set, --runs or --first-seed differ)");
    }
    const int k = j.at("shard")[0].get<int>(), n = j.at("shard")[1].get<int>();
    if (n != first.at("shard")[1].get<int>()) return bad(dir.string() + ": shard " + std::to_string(k) + "/" + std::to_string(n) + " of a split into another number of shards");
    if (dir_of_shard.count(k)) return bad("shard " + std::to_string(k) + " given twice: " + dir_of_shard[k].string() + " and " + dir.string());
    dir_of_shard[k] = dir;
    failed += j.value("failed_runs", 0);
    for (const auto& seed : j.at("seeds")) {
      const fs::path run = dir / ("run-" + std::to_string(seed.get<uint64_t>()));
      if (fs::exists(run / "metrics.json")) run_of_seed[seed.get<uint64_t>()] = fs::absolute(run);
    }
    ordered_json t = j.at("throughput");
    t["shard"] = j.at("shard");
    shards.push_back(t);
  }
  if (first.is_null()) return bad("no shard folders given");
  const int n = first.at("shard")[1].get<int>();
  std::string missing;
  for (int k = 1; k <= n; ++k) {
    if (!dir_of_shard.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
  }
  if (!missing.empty()) return bad("shards missing: " + missing);
  for (const auto& dir : shard_dirs) {
    if (fs::exists(out_dir) && fs::equivalent(dir, out_dir)) return bad("--out must not be one of the shard folders");
  }
  // The merged folder looks like an unsharded campaign: run-<seed> links to the shards' run folders.
  fs::create_directories(out_dir);
  std::vector<fs::path> metrics;
  for (const auto& [seed, run] : run_of_seed) {
    const fs::path link = out_dir / ("run-" + std::to_string(seed));
    std::error_code ec;
    if (fs::is_symlink(link, ec)) fs::remove(link);
    if (!fs::exists(link)) fs::create_directory_symlink(run, link);
    metrics.push_back(link / "metrics.json");
  }
  ordered_json throughput;
  double runs_per_hour = 0;
  for (const auto& t : shards) runs_per_hour += t.value("runs_per_hour", 0.0);
  throughput["shards"] = shards;
  throughput["runs_per_hour"] = runs_per_hour;  // the shards side by side
  try {
    write_campaign(out_dir, metrics, divergence_threshold_m, throughput);
  } catch (const std::exception& e) {
    std::cerr << "terrlab montecarlo merge: " << e.what() << "\n";
    return kRunFailed;
  }
  spdlog::info("montecarlo merge: {} shards, {} runs -> {}", n, metrics.size(), (out_dir / "campaign.json").string());
  if (make_report(out_dir) != 0) return kRunFailed;
  if (failed > 0) {
    std::cerr << "terrlab montecarlo merge: " << failed << " runs of the shards failed; the summary covers the rest\n";
    return kRunFailed;
  }
  return kOk;
}

int summarize_campaign_dir(const fs::path& dir, bool reevaluate, double divergence_threshold_m) {
  std::vector<std::pair<uint64_t, fs::path>> runs;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("run-", 0) != 0 || !fs::exists(entry.path() / "metrics.json")) continue;
    try {
      runs.emplace_back(std::stoull(name.substr(4)), entry.path() / "metrics.json");
    } catch (const std::exception&) {
      continue;  // not one of ours
    }
  }
  if (runs.empty()) {
    std::cerr << "terrlab campaign: " << dir.string() << ": no run-<seed>/metrics.json\n";
    return kBadInput;
  }
  std::sort(runs.begin(), runs.end());
  std::vector<fs::path> metrics;
  for (const auto& [seed, file] : runs) {
    if (reevaluate && evaluate_run(file.parent_path()) != 0) return kRunFailed;
    metrics.push_back(file);
  }
  try {
    write_campaign(dir, metrics, divergence_threshold_m, throughput_of(dir));  // the campaign's wall-clock figures kept
  } catch (const std::exception& e) {
    std::cerr << "terrlab campaign: " << e.what() << "\n";
    return kRunFailed;
  }
  return make_report(dir) == 0 ? kOk : kRunFailed;
}

namespace {

/// `montecarlo merge DIR... --out DIR`.
CLI::App* add_merge_command(CLI::App& montecarlo, int& exit_code) {
  struct Args {
    std::vector<fs::path> dirs;
    fs::path out;
    double divergence_m = 50.0;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = montecarlo.add_subcommand("merge", "build the campaign from the folders of its shards (montecarlo --shard K/N)");
  cmd->add_option("dirs", args->dirs, "every shard's folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out, "the campaign folder to make")->required();
  cmd->add_option("--divergence-m", args->divergence_m, "final error above which a run counts as diverged");
  cmd->callback([args, &exit_code] { exit_code = merge_shards(args->dirs, args->out, args->divergence_m); });
  return cmd;
}

}  // namespace

void add_montecarlo_command(CLI::App& app, int& exit_code) {
  struct Args {
    MonteCarloOptions mc;
    std::string pin = "auto";
  };
  auto args = std::make_shared<Args>();
  MonteCarloOptions& mc = args->mc;
  auto* cmd = app.add_subcommand("montecarlo", "run a scenario over many seeds and summarise the campaign");
  cmd->add_option("scenario", mc.scenario, "scenario YAML file")->check(CLI::ExistingFile);
  cmd->add_option("--runs", mc.runs, "number of runs (seeds first_seed ...)")->check(CLI::Range(1, 100000));
  cmd->add_option("--jobs", mc.jobs, "runs at a time")->check(CLI::Range(1, 64));
  cmd->add_option("--first-seed", mc.first_seed, "seed of the first run");
  cmd->add_option("--out", mc.out_dir, "campaign folder (with --shard: this shard's folder)");
  cmd->add_option("--pin", args->pin, "auto: with --jobs >= 2 each run on a CPU of its own; off: let the kernel spread them")
      ->check(CLI::IsMember({"auto", "off"}));
  cmd->add_option("--shard", mc.shard, "K/N: run only slice K of N of the seeds (then: montecarlo merge)");
  cmd->add_option("--set", mc.sets, "override a key in every run")->take_all();
  cmd->add_option("--transport", mc.transport, "shm or udp")->check(CLI::IsMember({"shm", "udp"}));
  cmd->add_option("--divergence-m", mc.divergence_threshold_m, "final error above which a run counts as diverged");
  CLI::App* merge = add_merge_command(*cmd, exit_code);
  cmd->callback([args, merge, &exit_code] {
    if (merge->parsed()) return;
    if (args->mc.scenario.empty() || args->mc.out_dir.empty()) {
      std::cerr << "terrlab montecarlo: a scenario and --out are required (or: terrlab montecarlo merge DIR... --out DIR)\n";
      exit_code = kBadInput;
      return;
    }
    args->mc.pin = args->pin == "auto";
    exit_code = run_montecarlo(args->mc);
  });
}

void add_campaign_command(CLI::App& app, int& exit_code) {
  struct Args {
    fs::path dir;
    bool evaluate = false;
    double divergence_m = 50.0;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("campaign", "summarise a Monte Carlo folder anew (campaign.json, campaign.html)");
  cmd->add_option("dir", args->dir, "the campaign folder (its run-<seed>/ folders)")->required()->check(CLI::ExistingDirectory);
  cmd->add_flag("--evaluate", args->evaluate, "recompute every run's metrics from its record.mcap first");
  cmd->add_option("--divergence-m", args->divergence_m, "final error above which a run counts as diverged");
  cmd->callback([args, &exit_code] { exit_code = summarize_campaign_dir(args->dir, args->evaluate, args->divergence_m); });
}

}  // namespace terrlab::runner
