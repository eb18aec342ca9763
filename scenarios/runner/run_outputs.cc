#include "scenarios/runner/run_outputs.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/config/config.h"
#include "common/dds/endpoints.h"
#include "common/terrain/terrain_config.h"
#include "common/mcap/reader.h"
#include "scenarios/runner/ensemble_nees.h"
#include "scenarios/runner/evaluation.h"
#include "scenarios/runner/pcrb_outputs.h"
#include "scenarios/runner/recorded_samples.h"

namespace terrlab::runner {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string("nan"); }
std::string t_s(int64_t t_ns) { return fmt::format("{:.9f}", static_cast<double>(t_ns) * 1e-9); }

ordered_json json_number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

ordered_json to_json(const eval::EstimateMetrics& m) {
  ordered_json j;
  j["fixes"] = m.fixes;
  j["rms_horizontal_error_m"] = json_number(m.rms_horizontal_error_m);
  j["cep50_m"] = json_number(m.cep50_m);
  j["cep95_m"] = json_number(m.cep95_m);
  j["final_horizontal_error_m"] = json_number(m.final_horizontal_error_m);
  j["convergence_time_s"] = m.convergence_time_s ? ordered_json(*m.convergence_time_s) : ordered_json(nullptr);
  j["divergence_events"] = m.divergence_events;
  j["singular_covariance_epochs"] = m.singular_covariance_epochs;
  j["epochs_after_burn_in"] = m.epochs_after_burn_in;
  j["rms_after_burn_in_m"] = json_number(m.rms_after_burn_in_m);
  j["mean_north_error_m"] = json_number(m.mean_north_error_m);
  j["mean_east_error_m"] = json_number(m.mean_east_error_m);
  j["nees_mean"] = json_number(m.nees_mean);
  j["nees_within_95_pct"] = json_number(m.nees_within_95_pct);
  j["nees_below_band_pct"] = json_number(m.nees_below_band_pct);
  j["nees_above_band_pct"] = json_number(m.nees_above_band_pct);
  j["nees_over_999_pct"] = json_number(m.nees_over_999_pct);
  return j;
}

ordered_json to_json(const eval::EvaluationConfig& c) {
  ordered_json j;
  j["burn_in_s"] = c.burn_in_s;
  j["converged_sigma_m"] = c.converged_sigma_m;
  j["converged_hold_s"] = c.converged_hold_s;
  j["divergence_sigma"] = c.divergence_sigma;
  j["divergence_hold_s"] = c.divergence_hold_s;
  return j;
}

/// The INS's fix bookkeeping (ins_bridge's own metrics file) in the `ins` object: fixes by outcome and
/// the mean NIS of the accepted ones against the two-sided 95 % band of chi-square(D)/N, D the sum of their
/// degrees of freedom (an information increment along the slope alone has one).
void add_fix_bookkeeping(const ordered_json& components, ordered_json& ins) {
  for (const auto& [name, c] : components.items()) {
    if (!c.contains("ins_bridge")) continue;
    const auto& b = c["ins_bridge"];
    for (const char* key : {"fixes_accepted", "fixes_rejected_gate", "fixes_rejected_invalid", "fixes_rejected_late",
                            "fixes_rejected_no_filter", "fixes_ignored_status", "fixes_skipped_multimodal",
                            "fixes_no_information"}) {
      ins[key] = b.value(key, uint64_t{0});
    }
    const auto n = b.value("fixes_accepted", uint64_t{0});
    if (n > 0) {
      const auto dof = b.value("nis_dof_sum_accepted", 2 * n);
      double low = 0, high = 0;
      eval::chi2_band(static_cast<double>(dof), static_cast<double>(n), low, high);
      ins["nis_mean_accepted"] = b.value("nis_sum_accepted", 0.0) / static_cast<double>(n);
      ins["nis_band_95"] = {low, high};
    } else {
      ins["nis_mean_accepted"] = nullptr;
      ins["nis_band_95"] = nullptr;
    }
    return;
  }
}

/// RMS of the navigation's heading error from `burn_in_s` on, degrees (the truth at each navigation stamp,
/// or the last truth sample before it): a fix must not rotate the INS (issue 14). NaN without samples.
double heading_rms_deg(const std::vector<msg::NavSolution>& nav, const std::vector<msg::VehicleTruth>& truth,
                       double burn_in_s) {
  double sum = 0;
  std::size_t n = 0;
  auto it = truth.begin();
  for (const auto& s : nav) {
    const int64_t t = s.header().stamp_ns();
    if (static_cast<double>(t) * 1e-9 < burn_in_s) continue;
    while (it + 1 != truth.end() && (it + 1)->header().stamp_ns() <= t) ++it;
    if (it == truth.end() || it->header().stamp_ns() > t) continue;
    const double e = std::remainder(s.heading_rad() - it->heading_rad(), 2.0 * M_PI);
    sum += e * e;
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) * 180.0 / M_PI : std::nan("");
}

const char* status_name(msg::FixStatus s) {
  switch (s) {
    case msg::FixStatus::INITIALISING: return "initialising";
    case msg::FixStatus::CONVERGED: return "converged";
    case msg::FixStatus::DIVERGED: return "diverged";
    case msg::FixStatus::NO_COVERAGE: return "no_coverage";
  }
  return "unknown";
}

class Csv {
 public:
  Csv(const fs::path& file, const std::string& header) : out_(file), file_(file) {
    out_ << header << '\n';
  }
  ~Csv() = default;
  std::ofstream& row() { return out_; }
  void check() {
    out_.flush();
    if (!out_) throw std::runtime_error("cannot write " + file_.string());
  }

 private:
  std::ofstream out_;
  fs::path file_;
};

/// The t_s, lat_deg, lon_deg and depth_m columns that begin the rows of every recorded position (truth,
/// navigation, fixes).
template <class Message>
void put_position_columns(std::ostream& row, const Message& m) {
  row << t_s(m.header().stamp_ns()) << ',' << num(m.lat_rad() * kDeg) << ',' << num(m.lon_rad() * kDeg) << ','
      << num(m.depth_m());
}

/// The four error columns (north, east, horizontal, NEES) of the sample stamped `stamp_ns`: the next of
/// `errors` (k, advanced past it) when it has that stamp, else empty (outside the truth's time span).
void put_error_columns(std::ostream& row, const std::vector<eval::ErrorSample>& errors, std::size_t& k,
                       int64_t stamp_ns) {
  if (k < errors.size() && errors[k].t_ns == stamp_ns) {
    row << ',' << num(errors[k].north_m) << ',' << num(errors[k].east_m) << ',' << num(errors[k].horizontal_m) << ','
        << num(errors[k].nees);
    ++k;
  } else {
    row << ",,,,";
  }
}

void write_truth_csv(const fs::path& file, const std::vector<msg::VehicleTruth>& truth) {
  Csv csv(file,
          "t_s,lat_deg,lon_deg,depth_m,roll_rad,pitch_rad,heading_rad,v_north_mps,v_east_mps,v_down_mps,altitude_m,"
          "altitude_valid,seabed_contact");
  for (const auto& s : truth) {
    auto& r = csv.row();
    put_position_columns(r, s);
    r << ',' << num(s.roll_rad()) << ',' << num(s.pitch_rad()) << ',' << num(s.heading_rad()) << ','
      << num(s.v_N_mps().x()) << ',' << num(s.v_N_mps().y()) << ',' << num(s.v_N_mps().z()) << ','
      << num(s.altitude_m()) << ',' << (s.altitude_valid() ? 1 : 0) << ',' << (s.seabed_contact() ? 1 : 0) << '\n';
  }
  csv.check();
}

/// metrics.json's `run` object: how the run went, the samples recorded per topic, the referee's rules.
ordered_json run_json(const RunInfo& info, const std::map<std::string, uint64_t>& messages) {
  ordered_json run;
  run["scenario"] = info.scenario;
  run["seed"] = info.seed;
  run["ok"] = info.ok;
  run["failure"] = info.failure;
  run["sim_duration_s"] = info.sim_duration_s;
  run["wall_s"] = info.wall_s;
  run["rtf"] = info.wall_s > 0 ? info.sim_duration_s / info.wall_s : 0.0;
  run["steps"] = info.steps;
  run["rejected_samples"] = info.rejected_samples;
  if (info.realtime_late_steps) {
    run["realtime_late_steps"] = *info.realtime_late_steps;
    run["realtime_worst_late_ms"] = info.realtime_worst_late_ms;
  }
  run["messages"] = messages;
  run["evaluation"] = to_json(info.evaluation);
  return run;
}

/// What the participants report of themselves (config/<name>.metrics.json: cross-track error, seabed
/// contacts, skipped pings, ...), under their names.
ordered_json component_metrics(const fs::path& config_dir) {
  ordered_json components = ordered_json::object();
  if (!fs::is_directory(config_dir)) return components;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(config_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 13 && name.compare(name.size() - 13, 13, ".metrics.json") == 0) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    const std::string name = f.filename().string();
    try {
      components[name.substr(0, name.size() - 13)] = ordered_json::parse(in);
    } catch (const std::exception& e) {
      throw std::runtime_error(f.string() + ": not valid JSON: " + e.what());
    }
  }
  return components;
}

/// The navigation's errors against the truth, one per NavSolution inside the truth's time span.
std::vector<eval::ErrorSample> nav_errors(const std::vector<TruthSample>& truth_track,
                                          const std::vector<msg::NavSolution>& nav) {
  return eval::errors_against_truth(truth_track, estimate_samples(nav));
}

void write_nav_csv(const fs::path& file, const std::vector<msg::NavSolution>& nav,
                   const std::vector<eval::ErrorSample>& errors) {
  Csv csv(file,
          "t_s,lat_deg,lon_deg,depth_m,roll_rad,pitch_rad,heading_rad,north_std_m,east_std_m,depth_std_m,cov_nn_m2,"
          "cov_ne_m2,cov_ee_m2,fixes_accepted,fixes_rejected,north_error_m,east_error_m,horizontal_error_m,nees");
  std::size_t k = 0;
  for (const auto& s : nav) {
    auto& r = csv.row();
    put_position_columns(r, s);
    r << ',' << num(s.roll_rad()) << ',' << num(s.pitch_rad()) << ',' << num(s.heading_rad()) << ','
      << num(s.north_std_m()) << ',' << num(s.east_std_m()) << ',' << num(s.depth_std_m()) << ','
      << num(s.cov_NE_m2()[0]) << ',' << num(s.cov_NE_m2()[1]) << ',' << num(s.cov_NE_m2()[3]) << ','
      << s.fixes_accepted() << ',' << s.fixes_rejected();
    put_error_columns(r, errors, k, s.header().stamp_ns());
    r << '\n';
  }
  csv.check();
}

/// metrics.json's `ins` object (nav not empty): the referee's figures, the heading error, the fix bookkeeping.
ordered_json ins_json(const std::vector<msg::NavSolution>& nav, const std::vector<msg::VehicleTruth>& truth,
                      const std::vector<eval::ErrorSample>& errors, const ordered_json& components,
                      const eval::EvaluationConfig& evaluation) {
  auto j = to_json(eval::summarize(errors, evaluation));
  const double heading = heading_rms_deg(nav, truth, evaluation.burn_in_s);
  j["heading_rms_after_burn_in_deg"] = std::isfinite(heading) ? ordered_json(heading) : ordered_json(nullptr);
  j["final_fixes_accepted"] = nav.back().fixes_accepted();
  j["final_fixes_rejected"] = nav.back().fixes_rejected();
  add_fix_bookkeeping(components, j);
  return j;
}

void write_fix_csv(const fs::path& file, const std::vector<msg::PositionFix>& fixes,
                   const std::vector<eval::ErrorSample>& errors) {
  Csv csv(file,
          "t_s,lat_deg,lon_deg,depth_m,cov_nn_m2,cov_ne_m2,cov_ee_m2,cov_dd_m2,depth_bias_m,depth_bias_std_m,status,"
          "beams_used,north_error_m,east_error_m,horizontal_error_m,nees,mass_outside_main_mode,multimodal");
  std::size_t k = 0;
  for (const auto& f : fixes) {
    auto& r = csv.row();
    put_position_columns(r, f);
    r << ',' << num(f.cov_NED_m2()[0]) << ',' << num(f.cov_NED_m2()[1]) << ','
      << num(f.cov_NED_m2()[4]) << ',' << num(f.cov_NED_m2()[8]) << ',' << num(f.depth_bias_m()) << ','
      << num(f.depth_bias_std_m()) << ',' << status_name(f.status()) << ',' << f.beams_used();
    put_error_columns(r, errors, k, f.header().stamp_ns());
    r << ',' << num(f.mass_outside_main_mode()) << ',' << (f.multimodal() ? 1 : 0) << '\n';
  }
  csv.check();
}

const char* kind_name(const std::vector<msg::PositionFix>& fixes) {
  if (fixes.empty()) return "none";
  switch (fixes.back().kind()) {
    case msg::FixKind::RECURSIVE: return "recursive";
    case msg::FixKind::INDEPENDENT: return "independent";
    case msg::FixKind::FEEDBACK: return "feedback";
    default: return "posterior";
  }
}

/// One estimator's object in metrics.json's `estimators`: the referee's figures and what an aided INS could
/// take of it.
ordered_json estimator_json(const std::string& name, const std::vector<msg::PositionFix>& fixes,
                            const std::vector<eval::ErrorSample>& errors, const ordered_json& components,
                            const eval::EvaluationConfig& evaluation) {
  auto j = to_json(eval::summarize(errors, evaluation));
  uint64_t diverged = 0;
  for (const auto& f : fixes) diverged += f.status() == msg::FixStatus::DIVERGED ? 1 : 0;
  j["diverged_fixes"] = diverged;
  // What an aided INS could take of this estimator (issue 14): fixes flagged multimodal, fixes carrying
  // new information (recursive estimators), and the filter's restarts after losing track.
  uint64_t multimodal = 0, with_information = 0;
  for (const auto& f : fixes) {
    multimodal += f.multimodal() ? 1 : 0;
    const auto& Y = f.inc_info_NE_per_m2();
    with_information += (Y[0] != 0 || Y[3] != 0) ? 1 : 0;
  }
  j["kind"] = kind_name(fixes);
  j["multimodal_fixes"] = multimodal;
  j["fixes_with_information"] = with_information;
  j["reinitialisations"] = fixes.empty() ? 0u : fixes.back().reinitialisations();
  // Beams that entered an applied update, per sensor, as the estimator's node counted them (issue 15);
  // null when no node reported them (a recording without its config/ folder).
  j["beams_used"] = nullptr;
  for (const auto& [component, c] : components.items()) {
    if (c.contains("terrain_nav") && c["terrain_nav"].value("estimator", std::string()) == name &&
        c["terrain_nav"].contains("beams_used")) {
      j["beams_used"] = c["terrain_nav"]["beams_used"];
    }
  }
  return j;
}

void write_metrics(const fs::path& file, const ordered_json& metrics) {
  std::ofstream out(file);
  out << metrics.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

void write_run_outputs(const fs::path& run_dir, const RunInfo& info) {
  const RecordedRun rec = read_recorded_run(run_dir / "record.mcap");
  const std::vector<TruthSample> truth_track = truth_series(rec.truth);
  write_truth_csv(run_dir / "truth.csv", rec.truth);
  ordered_json metrics;
  metrics["run"] = run_json(info, rec.messages);
  const ordered_json components = component_metrics(run_dir / "config");
  const auto errors = nav_errors(truth_track, rec.nav);
  write_nav_csv(run_dir / "nav.csv", rec.nav, errors);
  if (!rec.nav.empty()) metrics["ins"] = ins_json(rec.nav, rec.truth, errors, components, info.evaluation);
  std::map<std::string, std::vector<eval::ErrorSample>> errors_of;  // by estimator, for the PCRB
  ordered_json estimators = ordered_json::object();
  for (const auto& [name, fixes] : rec.fixes) {
    errors_of[name] = eval::errors_against_truth(truth_track, estimate_samples(fixes));
    write_fix_csv(run_dir / ("fix_" + name + ".csv"), fixes, errors_of[name]);
    estimators[name] = estimator_json(name, fixes, errors_of[name], components, info.evaluation);
  }
  add_pcrb(run_dir, rec, truth_track, errors_of, info.evaluation.burn_in_s, estimators);
  metrics["estimators"] = estimators;
  if (!components.empty()) metrics["components"] = components;
  write_metrics(run_dir / "metrics.json", metrics);
}

}  // namespace terrlab::runner
