#include "scenarios/runner/scenario_keys.h"

#include "common/terrain/terrain_keys.h"
#include "ins_bridge/ins_keys.h"
#include "sensor_sim/sensor_keys.h"
#include "terrain_nav/estimator_keys.h"
#include "vehicle_sim/vehicle_keys.h"

namespace terrlab::runner {

using config::Check;
using config::Key;

const config::KeyTable& scenario_keys() {
  static const config::KeyTable table("scenario", {
      Key::of<std::string>("name").required().doc("letters, digits, _ - .; names the output folder"),
      Key::of<std::uint64_t>("seed").def("1").doc("every random draw comes from a stream keyed by (seed, stream name)"),
      Key::of<double>("duration_s", "s").def("60").check(Check::positive()).doc("simulated time, a whole number of steps"),
      Key::of<double>("step_s", "s").def("0.1").check(Check::range(1e-6, 3600)).doc("the lockstep macro step"),
      Key::map("output").doc("where the run's files go"),
      Key::of<std::string>("output.dir").def_note("runs/<name>-<seed>").doc("the output folder (--out overrides it)"),
      Key::of<bool>("output.report").def("true").doc("make report.html after the run"),
      Key::map("run").doc("the lockstep run's timeouts"),
      Key::of<double>("run.ready_timeout_s", "s").def("30").check(Check::range(0.1, 3600))
          .doc("every participant READY and matched within this"),
      Key::of<double>("run.step_timeout_s", "s").def("5").check(Check::range(0.05, 3600))
          .doc("a step not acknowledged within this aborts the run, naming who (step 0: ready_timeout_s); a "
               "participant of this host still using CPU gets up to 12 times this, at least 60 s"),
      Key::of<double>("run.finish_timeout_s", "s").def("10").check(Check::range(0.05, 600))
          .doc("participants report FINISHED within this after STOP, and exit within it after the run"),
      Key::map("evaluation").doc("the referee's rules (scenarios/runner/evaluation.h, docs/REFEREE.md)"),
      Key::of<double>("evaluation.burn_in_s", "s").def("300").check(Check::range(0, 1e9))
          .doc("accuracy and consistency figures from this time on"),
      Key::of<double>("evaluation.converged_sigma_m", "m").def("10").check(Check::positive())
          .doc("convergence: a claimed 1-sigma major axis under this and NEES under 13.8 ..."),
      Key::of<double>("evaluation.converged_hold_s", "s").def("60").check(Check::range(0, 1e9)).doc("... for this long"),
      Key::of<double>("evaluation.divergence_sigma").def("5").check(Check::positive())
          .doc("a divergence event: claiming convergence while this many sigma off ..."),
      Key::of<double>("evaluation.divergence_hold_s", "s").def("10").check(Check::range(0, 1e9)).doc("... for this long"),
      Key::map("security").keys(security_keys()).doc("DDS Security for every participant and the coordinator (docs/SECURITY.md)"),
      Key::list("participants").doc("extra processes started as lockstep participants (your own nodes)"),
      Key::of<std::string>("participants[].name").required()
          .doc("unique, not 'terrlab'; also header.source of everything it writes"),
      Key::of<std::string>("participants[].role").def("custom").doc("its role (`terrlab node ROLE` on another host)"),
      Key::of<std::string>("participants[].executable").required()
          .doc("absolute, relative to the scenario file, beside terrlab, or on PATH"),
      Key::of<std::vector<std::string>>("participants[].args").def("[]").doc("extra command-line arguments"),
      Key::of<std::vector<std::string>>("participants[].launch_prefix").def("[]")
          .doc("a command put in front, like ROS 2 launch-prefix: [gdb, -batch, -ex, run, --args], [taskset, -c, 1]"),
      Key::yaml("participants[].config", "map")
          .doc("written to its --config file, plus scenario: {name, seed, duration_s, step_s} (absent: {})"),
      Key::map("replay").doc("data topics of a recording fed into the run in place of their publishers (recording_source.h)"),
      Key::of<std::string>("replay.recording").required().doc("a record.mcap (relative to the scenario file)"),
      Key::of<std::vector<std::string>>("replay.topics").def("[VehicleTruth, NavSolution, BathyPing, SensorInfo]")
          .doc("the topics it replays; their simulated publishers must be left out"),
      Key::map("terrain").keys(terrain::terrain_keys()).doc("the true terrain and the filters' DTM (terrain_config.h)"),
      Key::map("vehicle").keys(vehicle::vehicle_keys()).doc("starts vehicle_sim: the vehicle, its autopilot and path"),
      Key::list("sensors").keys(sensor::sensor_keys())
          .doc("the bathymetric sensors; sensor_sim simulates those with source: simulated"),
      Key::map("ins").keys(ins::ins_keys()).doc("starts ins_bridge (unless external): the navigation system"),
      Key::list("navigation").keys(nav::estimator_keys()).doc("the estimators; one terrain_nav (nav_<name>) each"),
      Key::map("network").keys(network_keys()).doc("how the participants discover each other (hosts.h)"),
      Key::list("hosts").keys(host_keys()).doc("which participant runs where (docs/MULTI_HOST.md)"),
  });
  return table;
}

const config::KeyTable& security_keys() {
  static const config::KeyTable table("security", {
      Key::of<bool>("enabled").def("false")
          .doc("PKI-DH authentication, access control, AES-GCM encryption (common/dds/security.h)"),
      Key::of<std::string>("dir").def("\"\"")
          .doc("the folder `terrlab certs` made (relative to the scenario file); required when enabled"),
  });
  return table;
}

const config::KeyTable& network_keys() {
  static const config::KeyTable table("network", {
      Key::of<std::string>("discovery").def("multicast").check(Check::choices({"multicast", "initial_peers", "server"}))
          .doc("multicast, a list of initial peers, or a Discovery Server"),
      Key::of<std::vector<std::string>>("peers").required().when("discovery", "initial_peers")
          .doc("the IPv4 address of every host of the run, this one included"),
      Key::of<int>("peer_participants").def("16").check(Check::range(1, 120))
          .doc("initial_peers: participant ids tried on each peer (participants a host holds)"),
      Key::map("server").when("discovery", "server").doc("the Discovery Server"),
      Key::of<std::string>("server.address").required().doc("its IPv4 address"),
      Key::of<int>("server.port").def("11811").check(Check::range(1, 65535)).doc("its port"),
      Key::of<bool>("server.start").def("true")
          .doc("serve it inside `terrlab run` (the address must be this host's); false: run `fastdds discovery`"),
  });
  return table;
}

const config::KeyTable& host_keys() {
  static const config::KeyTable table("hosts[]", {
      Key::of<std::string>("name").required().doc("letters, digits, _ - ."),
      Key::of<std::string>("netns").def("\"\"").doc("a network namespace of this machine: started with `ip netns exec`"),
      Key::of<bool>("local").def_note("netns given")
          .doc("this machine; a remote host's participants are started there with `terrlab node`"),
      Key::of<std::vector<std::string>>("participants").required().doc("the participants placed on it"),
  });
  return table;
}

}  // namespace terrlab::runner
