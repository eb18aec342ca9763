#include "scenarios/runner/pcrb_outputs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <future>
#include <map>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "common/dds/endpoints.h"
#include "scenarios/runner/ensemble_nees.h"
#include "scenarios/runner/recorded_samples.h"
#include "terrain_nav/nav_interpolation.h"
#include "terrain_nav/node/nav_messages.h"
#include "terrain_nav/node/node_config.h"
#include "terrain_nav/terrain_navigator.h"

namespace terrlab::runner {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string("nan"); }

/// The recording as the bound replays it: the navigation and the sensor models as the node reads them.
struct Recording {
  const std::vector<TruthSample>& truth;
  std::vector<nav::Nav> nav;
  const std::vector<msg::BathyPing>& pings;
  std::map<std::string, nav::SensorModel> sensors;
};

Recording replay_view(const RecordedRun& run, const std::vector<TruthSample>& truth) {
  Recording r{truth, {}, run.pings, {}};
  r.nav.reserve(run.nav.size());
  for (const auto& n : run.nav) r.nav.push_back(nav::from_message(n));
  for (const auto& s : run.sensor_info) r.sensors[s.sensor()] = nav::sensor_model(s);
  return r;
}

/// The bound of one estimator along the recorded track; nullopt (with the reason logged) where it
/// cannot be computed.
std::optional<std::vector<nav::PcrbEpoch>> estimator_bound(const std::string& name, const nav::EstimatorConfig& config,
                                                           std::shared_ptr<const terrain::Map> map,
                                                           std::shared_ptr<const terrain::Map> gradient_map,
                                                           const Recording& rec) {
  nav::PcrbTracker tracker(config, map, std::move(gradient_map));
  std::vector<nav::PcrbEpoch> epochs;
  std::size_t next_nav = 1;  // navigation samples up to here have been seen (their jumps applied)
  for (const msg::BathyPing& p : rec.pings) {
    if (!config.uses_sensor(p.sensor())) continue;
    const std::int64_t t = p.header().stamp_ns();
    // The node takes a ping once it holds the navigation after it, so every jump up to that sample is in.
    while (next_nav < rec.nav.size() && rec.nav[next_nav - 1].stamp_ns < t) {
      tracker.navigation_sample(rec.nav[next_nav - 1], rec.nav[next_nav]);
      if (const auto jump = nav::navigation_jump_between(rec.nav[next_nav - 1], rec.nav[next_nav], map->frame())) {
        tracker.navigation_jump(*jump);
      }
      ++next_nav;
    }
    const auto n = nav::nav_at(rec.nav, t);  // as the terrain_nav node interpolates it
    const auto sensor = rec.sensors.find(p.sensor());
    const auto truth = eval::truth_at(rec.truth, t);
    if (!n || sensor == rec.sensors.end() || !truth) continue;
    const terrain::NorthEast p_true = map->frame().to_local({truth->lat_rad, truth->lon_rad});
    if (auto e = tracker.process(*n, nav::from_message(p), sensor->second, p_true)) epochs.push_back(*e);
  }
  if (!tracker.computable()) {
    spdlog::warn("pcrb: estimator '{}': no bound: {}", name, tracker.problem());
    return std::nullopt;
  }
  if (epochs.empty()) {
    spdlog::warn("pcrb: estimator '{}': no bound: no update with beams", name);
    return std::nullopt;
  }
  return epochs;
}

void write_csv(const fs::path& file, const std::vector<nav::PcrbEpoch>& epochs) {
  std::ofstream out(file);
  out << "t_s,pcrb_nn_m2,pcrb_ne_m2,pcrb_ee_m2,pcrb_sigma_m,beams,nis_at_truth,nis_dof\n";
  for (const auto& e : epochs) {
    const Eigen::Matrix2d& B = e.bound_NE_m2;
    out << fmt::format("{:.9f}", static_cast<double>(e.stamp_ns) * 1e-9) << ',' << num(B(0, 0)) << ',' << num(B(0, 1))
        << ',' << num(B(1, 1)) << ',' << num(std::sqrt(std::max(0.0, B.trace()))) << ',' << e.beams << ','
        << num(e.nis_at_truth) << ',' << num(e.nis_dof) << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

ordered_json json_of(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? ordered_json(*v) : ordered_json(nullptr);
}

}  // namespace

ordered_json measurement_at_truth(const std::vector<nav::PcrbEpoch>& epochs) {
  double nis = 0.0, dof = 0.0, residual = 0.0;
  std::size_t beams = 0;
  std::array<double, nav::kSlopeBins> z2{};
  std::array<std::size_t, nav::kSlopeBins> z2_beams{};
  for (const auto& e : epochs) {
    nis += e.nis_at_truth;
    dof += e.nis_dof;
    residual += e.residual_sum_m;
    beams += e.beams;
    for (int k = 0; k < nav::kSlopeBins; ++k) {
      z2[k] += e.z2_sum[k];
      z2_beams[k] += e.z2_beams[k];
    }
  }
  ordered_json out;
  out["updates"] = epochs.size();
  out["beams"] = beams;
  out["nis_per_dof"] = json_of(dof > 0 ? std::optional<double>(nis / dof) : std::nullopt);
  if (dof > 0) {
    // The 95 % band of a chi-square with `dof` degrees of freedom, divided by dof (the referee's band).
    double low = 0, high = 0;
    eval::chi2_band(dof, dof, low, high);
    out["nis_per_dof_band_95"] = {low, high};
  } else {
    out["nis_per_dof_band_95"] = nullptr;
  }
  out["mean_residual_m"] = json_of(beams > 0 ? std::optional<double>(residual / beams) : std::nullopt);
  const char* names[nav::kSlopeBins] = {"under_0.1", "0.1_to_0.3", "over_0.3"};
  ordered_json bins;
  for (int k = 0; k < nav::kSlopeBins; ++k) {
    bins[names[k]] = {{"z2_mean", json_of(z2_beams[k] > 0 ? std::optional<double>(z2[k] / z2_beams[k]) : std::nullopt)},
                      {"beams", z2_beams[k]}};
  }
  out["z2_by_slope"] = bins;
  return out;
}

PcrbSummary summarize_pcrb(const std::vector<nav::PcrbEpoch>& epochs, const std::vector<eval::ErrorSample>& errors,
                           double burn_in_s) {
  PcrbSummary s;
  const auto burn_in_ns = static_cast<std::int64_t>(std::llround(burn_in_s * 1e9));
  double trace_sum = 0.0, err2_sum = 0.0;
  for (const auto& e : errors) {
    if (e.t_ns < burn_in_ns) continue;
    const auto it = std::upper_bound(epochs.begin(), epochs.end(), e.t_ns,
                                     [](std::int64_t t, const nav::PcrbEpoch& p) { return t < p.stamp_ns; });
    if (it == epochs.begin()) continue;  // no bound yet at this fix
    trace_sum += (it - 1)->bound_NE_m2.trace();
    err2_sum += e.horizontal_m * e.horizontal_m;
    ++s.fixes;
  }
  if (s.fixes == 0) return s;
  const double n = static_cast<double>(s.fixes);
  s.pcrb_rms_m = std::sqrt(trace_sum / n);
  s.rms_m = std::sqrt(err2_sum / n);
  if (*s.pcrb_rms_m > 0.0) s.efficiency = *s.rms_m / *s.pcrb_rms_m;
  return s;
}

void add_pcrb(const fs::path& run_dir, const RecordedRun& run, const std::vector<TruthSample>& truth,
              const std::map<std::string, std::vector<eval::ErrorSample>>& errors, double burn_in_s,
              ordered_json& estimators) {
  if (estimators.empty()) return;
  // Each estimator's configuration; estimators of one run share their terrain, so each distinct DTM is
  // built once, each on a thread of its own (pure: the result is the same).
  struct Job {
    std::optional<nav::NodeConfig> config;
    std::string problem;
    std::shared_future<nav::NodeDtm> dtm;
    std::optional<std::shared_future<nav::NodeDtm>> noise_free;  ///< the slopes (pcrb.h beam_information)
  };
  std::map<std::string, Job> jobs;
  std::map<std::string, std::shared_future<nav::NodeDtm>> dtms;
  for (auto& [name, entry] : estimators.items()) {
    entry["pcrb_rms_m"] = nullptr;
    entry["efficiency"] = nullptr;
    entry["measurement_at_truth"] = nullptr;
    fs::remove(run_dir / ("pcrb_" + name + ".csv"));  // a bound of an earlier evaluation must not outlive its figures
    Job& job = jobs[name];
    const fs::path config_file = run_dir / "config" / ("nav_" + name + ".yaml");
    if (!fs::exists(config_file)) {
      job.problem = config_file.string() + " is missing";
      continue;
    }
    try {
      job.config = nav::read_node_config(config_file);
      const std::string key =
          std::to_string(job.config->seed) + "\n" + YAML::Dump(YAML::LoadFile(config_file.string())["terrain"]);
      auto it = dtms.find(key);
      if (it == dtms.end()) {
        it = dtms.emplace(key, std::async(std::launch::async, nav::build_node_dtm, *job.config).share()).first;
      }
      job.dtm = it->second;
      // A DTM made from the truth with node noise: the bound takes its slopes from the same DTM without
      // the noise. A survey file's errors are unknown: its own slopes.
      if (job.config->terrain.dtm.from == terrain::DtmSource::kTruth && job.config->terrain.dtm.node_std_m > 0) {
        nav::NodeConfig clean = *job.config;
        clean.terrain.dtm.node_std_m = 0;
        auto c = dtms.find(key + "\nnoise-free");
        if (c == dtms.end()) {
          c = dtms.emplace(key + "\nnoise-free", std::async(std::launch::async, nav::build_node_dtm, clean).share()).first;
        }
        job.noise_free = c->second;
      }
    } catch (const std::exception& e) {
      job.config.reset();
      job.problem = e.what();
    }
  }
  const Recording rec = replay_view(run, truth);
  for (auto& [name, entry] : estimators.items()) {
    Job& job = jobs[name];
    std::optional<std::vector<nav::PcrbEpoch>> epochs;
    if (job.config) {
      try {
        epochs = estimator_bound(name, job.config->estimator, job.dtm.get().map,
                                 job.noise_free ? job.noise_free->get().map : nullptr, rec);
      } catch (const std::exception& e) {
        job.problem = e.what();
      }
    }
    if (!job.problem.empty()) spdlog::warn("pcrb: estimator '{}': no bound: {}", name, job.problem);
    if (!epochs) continue;
    write_csv(run_dir / ("pcrb_" + name + ".csv"), *epochs);
    entry["measurement_at_truth"] = measurement_at_truth(*epochs);
    const auto fix_errors = errors.find(name);
    if (fix_errors == errors.end()) continue;
    const PcrbSummary s = summarize_pcrb(*epochs, fix_errors->second, burn_in_s);
    if (s.fixes == 0) spdlog::warn("pcrb: estimator '{}': no fix after burn-in ({} s)", name, burn_in_s);
    entry["pcrb_rms_m"] = json_of(s.pcrb_rms_m);
    entry["efficiency"] = json_of(s.efficiency);
  }
}

}  // namespace terrlab::runner
