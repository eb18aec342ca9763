#include "scenarios/runner/scenario.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/config/config.h"
#include "common/config/readers.h"
#include "scenarios/runner/components.h"
#include "scenarios/runner/scenario_keys.h"

namespace terrlab::runner {

uint64_t Scenario::steps() const {
  return static_cast<uint64_t>(std::llround(duration_s / step_s));
}

namespace {

namespace fs = std::filesystem;

/// seed, duration_s and step_s: a whole number of steps, at most 1e9.
void read_timing(config::Section& root, Scenario& sc) {
  root.get("seed", sc.seed);
  root.get("duration_s", sc.duration_s);
  root.get("step_s", sc.step_s);
  const double n = sc.duration_s / sc.step_s;
  if (std::abs(n - std::round(n)) > 1e-6 * std::max(1.0, n)) {
    root.fail("duration_s", "must be a whole number of steps of step_s = " + std::to_string(sc.step_s) + " s");
  }
  if (n > 1e9) root.fail("duration_s", "more than 1e9 steps");
}

/// output:, run: and evaluation:.
void read_run_sections(config::Section& root, Scenario& sc) {
  sc.output_dir = "runs/" + sc.name + "-" + std::to_string(sc.seed);
  auto output = root.section("output");
  output.get("dir", sc.output_dir);
  output.get("report", sc.report);
  output.finish();
  auto run = root.section("run");
  run.get("ready_timeout_s", sc.run.ready_timeout_s);
  run.get("step_timeout_s", sc.run.step_timeout_s);
  run.get("finish_timeout_s", sc.run.finish_timeout_s);
  run.finish();
  auto ev = root.section("evaluation");
  auto& e = sc.evaluation;
  ev.get("burn_in_s", e.burn_in_s);
  ev.get("converged_sigma_m", e.converged_sigma_m);
  ev.get("converged_hold_s", e.converged_hold_s);
  ev.get("divergence_sigma", e.divergence_sigma);
  ev.get("divergence_hold_s", e.divergence_hold_s);
  ev.finish();
}

/// participants: (your own nodes); their names join `names`.
std::vector<ParticipantSpec> read_participants(config::Section& root, std::set<std::string>& names) {
  std::vector<ParticipantSpec> out;
  for (auto p : root.list("participants")) {
    ParticipantSpec spec;
    p.require("name", spec.name);
    config::check_name(p, "name", spec.name);
    if (!names.insert(spec.name).second) p.fail("name", "participant '" + spec.name + "' is defined twice");
    if (spec.name == "terrlab") p.fail("name", "'terrlab' is the coordinator's name");
    p.get("role", spec.role);
    p.require("executable", spec.executable);
    p.get("args", spec.args);
    p.get("launch_prefix", spec.launch_prefix);
    spec.config = p.has("config") ? p.node("config") : YAML::Node(YAML::NodeType::Map);
    if (!spec.config.IsMap()) p.fail("config", "must be a mapping");
    p.finish();
    out.push_back(std::move(spec));
  }
  return out;
}

/// replay: the recording (relative to the scenario's folder) and its topics, none of which may also come
/// from a simulated component.
ReplaySettings read_replay(config::Section& root, const fs::path& scenario_dir) {
  auto r = root.section("replay");
  ReplaySettings rs;
  std::string recording;
  r.require("recording", recording);
  rs.where = r.where("recording") + ": key 'replay.recording'";
  rs.recording = fs::path(recording).is_absolute() ? fs::path(recording) : (scenario_dir / recording).lexically_normal();
  if (!fs::is_regular_file(rs.recording)) r.fail("recording", "no such recording: " + rs.recording.string());
  rs.topics = {"VehicleTruth", "NavSolution", "BathyPing", "SensorInfo"};
  r.get("topics", rs.topics);
  // A replayed topic must not also come from a simulated component.
  auto has = [&](const std::string& t) { return std::find(rs.topics.begin(), rs.topics.end(), t) != rs.topics.end(); };
  if (has("VehicleTruth") && root.has("vehicle")) r.fail("topics", "VehicleTruth is replayed: remove the vehicle: section (or the topic)");
  if (has("NavSolution") && root.has("ins")) r.fail("topics", "NavSolution is replayed: remove the ins: section (or the topic)");
  if (has("BathyPing") && root.has("sensors")) {
    for (auto sensor : root.list("sensors")) {
      std::string source = "simulated";
      if (sensor.has("source")) sensor.get("source", source);
      if (source == "simulated") sensor.fail("source", "BathyPing is replayed: set source: replay for every sensor");
    }
  }
  r.finish();
  return rs;
}

/// The components' participants (from the resolved sections) and the external ones (real equipment),
/// whose names must not be taken.
void add_component_participants(Scenario& sc, std::set<std::string>& names, const fs::path& scenario_dir) {
  for (auto& p : component_participants(sc.resolved, scenario_dir)) {
    if (!names.insert(p.name).second) {
      throw config::Error(sc.file.string() + ": participant name '" + p.name + "' is taken by a component of the scenario");
    }
    sc.participants.push_back(std::move(p));
  }
  sc.external = external_participants(sc.resolved);
  for (const auto& e : sc.external) {
    if (!names.insert(e.name).second || e.name == "terrlab") {
      throw config::Error(sc.file.string() + ": external participant name '" + e.name + "' (" + e.stands_for +
                          ") is taken by a participant the launcher starts");
    }
  }
}

/// With security enabled: the folder holds the files of the coordinator and every participant.
void check_security_of_all(const config::Section& security, const Scenario& sc) {
  std::vector<std::string> secured = {"terrlab"};
  for (const auto& p : sc.participants) secured.push_back(p.name);
  for (const auto& e : sc.external) secured.push_back(e.name);  // real equipment joins the secured run too
  check_security_files(security, sc.security, secured);
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& sets,
                       bool check_security) {
  auto doc = config::Document::from_file(file);
  for (const auto& s : sets) doc.set(s);
  Scenario sc;
  sc.file = file;
  auto root = doc.root().with_keys(scenario_keys());
  root.require("name", sc.name);
  config::check_name(root, "name", sc.name);
  read_timing(root, sc);
  read_run_sections(root, sc);
  auto security = root.section("security");
  sc.security = read_security_config(security, std::filesystem::absolute(file).parent_path());
  std::set<std::string> names;
  sc.participants = read_participants(root, names);
  const auto scenario_dir = std::filesystem::absolute(file).parent_path();
  if (root.has("replay")) sc.replay = read_replay(root, scenario_dir);
  read_component_sections(root, scenario_dir, sc.duration_s);
  sc.network = read_network_config(root);
  const HostPlacement placement(root);
  root.finish();
  sc.resolved = doc.resolved();
  add_component_participants(sc, names, scenario_dir);
  if (check_security) check_security_of_all(security, sc);
  placement.place(sc.participants);
  sc.hosts = placement.hosts();
  return sc;
}

std::string config_text(const Scenario& scenario) {
  YAML::Node copy = YAML::Clone(scenario.resolved);
  copy.remove("output");
  copy.remove("security");  // where this host keeps its certificates: not part of what is simulated
  copy.remove("hosts");
  copy.remove("network");
  YAML::Emitter out;
  out << copy;
  return out.c_str();
}

}  // namespace terrlab::runner
