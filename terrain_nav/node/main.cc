/// terrain_nav: the lockstep participant that runs ONE configured estimator (the runner starts one
/// process per `navigation:` entry). It consumes NavSolution, BathyPing and SensorInfo, fuses each
/// ping with the navigation solution interpolated to the ping's stamp, runs the TerrainNavigator
/// (Meas fusion, decimation, batching, the estimator), and publishes a PositionFix per update (stamped
/// at the ping, with status) and a FilterSnapshot every `snapshot_interval_s`. Estimators that are not
/// in `ins.aiding` are observers: the node does not know or care, the INS decides whom it fuses.
///   terrain_nav --name N --domain D --config FILE.yaml [--transport shm|udp] [--qos FILE.xml]
/// FILE.yaml holds `estimator:` (one navigation entry, terrain_nav/estimator_config.h), `terrain:`
/// (common/terrain/terrain_config.h: the DTM is built from it; the filter never sees the truth),
/// `scenario: {name, seed, duration_s, step_s}`, and `sensors:` / `ins:` (passed through). At the end
/// it logs its counters and writes them to FILE.metrics.json beside FILE.yaml.
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/config/config.h"
#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"
#include "terrain_nav/estimator_config.h"
#include "terrain_nav/node/nav_messages.h"
#include "terrain_nav/node/node_config.h"
#include "terrain_nav/terrain_navigator.h"

namespace {

namespace fs = std::filesystem;
using namespace terrlab;

struct NodeCounters {
  std::size_t pings = 0, fixes = 0, snapshots = 0, pings_without_nav = 0, pings_unknown_sensor = 0, navigation_jumps = 0;
};

void write_metrics(const fs::path& file, const std::string& name, const nav::Counters& c, const NodeCounters& n,
                   std::size_t wild, std::size_t dec_pings, std::size_t dec_beams, std::size_t reinits,
                   std::size_t multimodal, const std::vector<std::pair<std::string, std::size_t>>& beams_used) {
  std::ofstream out(file);
  out << "{\n  \"terrain_nav\": {\n    \"estimator\": \"" << name << "\",\n    \"pings\": " << n.pings
      << ",\n    \"fixes\": " << n.fixes << ",\n    \"snapshots\": " << n.snapshots << ",\n    \"updates\": " << c.updates
      << ",\n    \"skipped_no_valid_beams\": " << c.skipped_no_valid_beams << ",\n    \"skipped_off_map\": "
      << c.skipped_off_map << ",\n    \"skipped_bad_nav\": " << c.skipped_bad_nav << ",\n    \"skipped_out_of_order\": "
      << c.skipped_out_of_order << ",\n    \"pings_without_nav\": " << n.pings_without_nav
      << ",\n    \"pings_unknown_sensor\": " << n.pings_unknown_sensor << ",\n    \"navigation_jumps\": " << n.navigation_jumps
      << ",\n    \"wild_points\": " << wild
      << ",\n    \"decimated_pings\": " << dec_pings << ",\n    \"decimated_beams\": " << dec_beams
      << ",\n    \"resamples\": " << c.resamples << ",\n    \"beams_in_dtm_holes\": " << c.beams_in_dtm_holes
      << ",\n    \"beams_off_dtm\": " << c.beams_off_dtm
      << ",\n    \"reinitialisations\": " << reinits << ",\n    \"multimodal_fixes\": " << multimodal
      << ",\n    \"beams_used\": {";
  // Sensor names are the scenario's (config-checked identifiers); beams that entered an applied update.
  for (std::size_t i = 0; i < beams_used.size(); ++i) {
    out << (i ? ", " : "") << '"' << beams_used[i].first << "\": " << beams_used[i].second;
  }
  out << "}\n  }\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"TerrLab terrain_nav: one terrain navigation estimator"};
  terrlab::dds::NodeOptions node;
  terrlab::dds::add_node_options(app, node);
  CLI11_PARSE(app, argc, argv);
  terrlab::dds::start_node(node);

  nav::EstimatorConfig config;
  std::shared_ptr<const terrain::Map> map;
  try {
    if (node.config_file.empty()) throw config::Error("terrain_nav: --config FILE is required");
    const nav::NodeConfig node_config = nav::read_node_config(node.config_file);
    config = node_config.estimator;
    const nav::NodeDtm dtm_of_node = nav::build_node_dtm(node_config);
    const auto& dtm = dtm_of_node.grid;
    map = dtm_of_node.map;
    spdlog::info("{}: estimator '{}' ({}), profile {}, batch {} pings, DTM {} ({} x {} nodes, {} m)", node.participant.name,
                 config.name, nav::to_string(config.algorithm), nav::to_string(config.profile), config.batch_pings,
                 dtm->source(), dtm->rows(), dtm->cols(), dtm->geometry().dnorth_m);
    if (!dtm_of_node.map_how.empty()) spdlog::info("{}: the filters' map is the {}", node.participant.name, dtm_of_node.map_how);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }

  try {
    nav::TerrainNavigator navigator(config, map);
    terrlab::dds::Participant participant(node.participant);
    terrlab::dds::LockstepParticipant lockstep(participant, {"terrain_nav", std::chrono::milliseconds(10000),
                                                    std::chrono::milliseconds(600000), &terrlab::dds::stop_requested()});
    auto& nav_in = lockstep.subscribe<msg::NavSolution>();
    auto& ping_in = lockstep.subscribe<msg::BathyPing>();
    auto& info_in = lockstep.subscribe<msg::SensorInfo>();
    auto& fix_out = lockstep.publish<msg::PositionFix>();
    auto& snapshot_out = lockstep.publish<msg::FilterSnapshot>();

    std::map<std::string, nav::SensorModel> sensors;
    std::deque<nav::Nav> navs;
    std::deque<msg::BathyPing> pending;
    NodeCounters counters;
    std::int64_t last_snapshot_ns = -1;
    const auto snapshot_every_ns = static_cast<std::int64_t>(config.snapshot_interval_s * 1e9);
    constexpr std::int64_t kMaxNavGapNs = 1'000'000'000;  // a ping this far past the last Nav uses it as is
    const auto nav_at = [&](std::int64_t t) -> std::optional<nav::Nav> {
      if (navs.empty() || t < navs.front().stamp_ns) return std::nullopt;
      for (std::size_t i = 1; i < navs.size(); ++i) {
        if (navs[i].stamp_ns >= t) return nav::interpolate(navs[i - 1], navs[i], t);
      }
      nav::Nav n = navs.back();
      n.stamp_ns = t;
      return n;
    };

    lockstep.run([&](const terrlab::dds::StepContext& step) {
      if (step.step == 0) return;
      for (const auto& s : info_in.samples()) sensors[s.sensor()] = nav::sensor_model(s);
      for (const auto& s : nav_in.samples()) {
        nav::Nav n = nav::from_message(s);
        // An aided INS that fused a fix moves its solution: the jump is the position change beyond
        // what the velocity explains, and the estimators' navigation errors move by minus that.
        if (!navs.empty()) {
          navigator.navigation_sample(navs.back(), n);
          if (const auto jump = nav::navigation_jump_between(navs.back(), n, map->frame())) {
            navigator.navigation_jump(*jump);
            ++counters.navigation_jumps;
          }
        }
        navs.push_back(n);
      }
      for (const auto& p : ping_in.samples()) {
        if (config.uses_sensor(p.sensor())) pending.push_back(p);
      }
      while (!pending.empty()) {
        const msg::BathyPing& p = pending.front();
        const std::int64_t t = p.header().stamp_ns();
        // Wait for the Nav after the ping, unless the navigation has gone quiet.
        if (!navs.empty() && navs.back().stamp_ns < t && step.t_prev.count() - navs.back().stamp_ns < kMaxNavGapNs) break;
        ++counters.pings;
        const std::optional<nav::Nav> n = nav_at(t);
        const auto sensor = sensors.find(p.sensor());
        if (!n) {
          ++counters.pings_without_nav;
        } else if (sensor == sensors.end()) {
          ++counters.pings_unknown_sensor;
        } else if (auto fix = navigator.process(*n, nav::from_message(p), sensor->second)) {
          auto m = nav::to_message(*fix, config.name, node.participant.name);
          fix_out.write(m);
          ++counters.fixes;
          if (fix->updated && (last_snapshot_ns < 0 || fix->stamp_ns - last_snapshot_ns >= snapshot_every_ns)) {
            auto s = nav::to_message(navigator.estimator().snapshot(), *fix, config.name, *map, 2000);
            snapshot_out.write(s);
            last_snapshot_ns = fix->stamp_ns;
            ++counters.snapshots;
          }
        }
        pending.pop_front();
      }
      // Keep the Nav needed to interpolate the oldest pending ping (and one before it).
      const std::int64_t keep_from = pending.empty() ? step.t_prev.count() : pending.front().header().stamp_ns();
      while (navs.size() > 2 && navs[1].stamp_ns < keep_from) navs.pop_front();
    });
    const nav::Counters c = navigator.counters();
    spdlog::info("{}: finished: {} pings, {} fixes ({} updates), skipped: {} no valid beam, {} off map, {} bad nav, "
                 "{} out of order, {} without nav, {} unknown sensor; {} wild points, {} pings and {} beams decimated; "
                 "{} beams in DTM holes, {} off its edge",
                 node.participant.name, counters.pings, counters.fixes, c.updates, c.skipped_no_valid_beams,
                 c.skipped_off_map, c.skipped_bad_nav, c.skipped_out_of_order, counters.pings_without_nav,
                 counters.pings_unknown_sensor, navigator.wild_points(), navigator.decimators().dropped_pings(),
                 navigator.decimators().dropped_beams(), c.beams_in_dtm_holes, c.beams_off_dtm);
    fs::path metrics = node.config_file;
    metrics.replace_extension(".metrics.json");
    write_metrics(metrics, config.name, c, counters, navigator.wild_points(), navigator.decimators().dropped_pings(),
                  navigator.decimators().dropped_beams(), navigator.reinitialisations(), navigator.multimodal_fixes(),
                  navigator.beams_used_by_sensor());
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 1;
  }
}
