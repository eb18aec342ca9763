#include "terrain_nav/node/nav_adapter.h"

#include <spdlog/spdlog.h>

#include "terrain_nav/node/nav_messages.h"

namespace terrlab::nav {

NavAdapter::Config NavAdapter::read_config(node::NodeFile& file) {
  const NodeConfig node_config = read_node_config(file);
  const NodeDtm dtm = build_node_dtm(node_config);
  Config c{node_config.estimator, dtm.map, ""};
  c.dtm_summary = dtm.grid->source() + " (" + std::to_string(dtm.grid->rows()) + " x " +
                  std::to_string(dtm.grid->cols()) + " nodes, " + fmt::format("{}", dtm.grid->geometry().dnorth_m) + " m)";
  if (!dtm.map_how.empty()) c.dtm_summary += "; the filters' map is the " + dtm.map_how;
  return c;
}

NavAdapter::NavAdapter(Config config, const std::string& name)
    : config_(std::move(config)), name_(name), fusion_(config_.estimator, config_.map) {
  const EstimatorConfig& e = config_.estimator;
  spdlog::info("{}: estimator '{}' ({}), profile {}, batch {} pings, DTM {}", name_, e.name, to_string(e.algorithm),
               to_string(e.profile), e.batch_pings, config_.dtm_summary);
}

void NavAdapter::step(const dds::StepContext& step, const Inputs& in, Outputs& out) {
  if (step.step == 0) return;
  for (const auto& s : in.get<msg::SensorInfo>()) fusion_.add_sensor(s.sensor(), sensor_model(s));
  for (const auto& s : in.get<msg::NavSolution>()) fusion_.add_nav(from_message(s));
  for (const auto& p : in.get<msg::BathyPing>()) fusion_.add_ping(from_message(p));
  for (const FusedPing& f : fusion_.fuse(step.t_prev.count())) {
    out.write(to_message(f.fix, config_.estimator.name, name_));
    if (f.snapshot) out.write(to_message(*f.snapshot, f.fix, config_.estimator.name, *config_.map, kSnapshotParticles));
  }
}

nlohmann::ordered_json NavAdapter::finish() {
  const TerrainNavigator& nav = fusion_.navigator();
  const Counters c = nav.counters();
  const PingFusionCounters& n = fusion_.counters();
  spdlog::info("{}: finished: {} pings, {} fixes ({} updates), skipped: {} no valid beam, {} off map, {} bad nav, "
               "{} out of order, {} without nav, {} unknown sensor; {} wild points, {} pings and {} beams decimated; "
               "{} beams in DTM holes, {} off its edge",
               name_, n.pings, n.fixes, c.updates, c.skipped_no_valid_beams, c.skipped_off_map, c.skipped_bad_nav,
               c.skipped_out_of_order, n.pings_without_nav, n.pings_unknown_sensor, nav.wild_points(),
               nav.decimators().dropped_pings(), nav.decimators().dropped_beams(), c.beams_in_dtm_holes, c.beams_off_dtm);
  nlohmann::ordered_json j;
  j["estimator"] = config_.estimator.name;
  j["pings"] = n.pings;
  j["fixes"] = n.fixes;
  j["snapshots"] = n.snapshots;
  j["updates"] = c.updates;
  j["skipped_no_valid_beams"] = c.skipped_no_valid_beams;
  j["skipped_off_map"] = c.skipped_off_map;
  j["skipped_bad_nav"] = c.skipped_bad_nav;
  j["skipped_out_of_order"] = c.skipped_out_of_order;
  j["pings_without_nav"] = n.pings_without_nav;
  j["pings_unknown_sensor"] = n.pings_unknown_sensor;
  j["navigation_jumps"] = n.navigation_jumps;
  j["wild_points"] = nav.wild_points();
  j["decimated_pings"] = nav.decimators().dropped_pings();
  j["decimated_beams"] = nav.decimators().dropped_beams();
  j["resamples"] = c.resamples;
  j["beams_in_dtm_holes"] = c.beams_in_dtm_holes;
  j["beams_off_dtm"] = c.beams_off_dtm;
  j["reinitialisations"] = nav.reinitialisations();
  j["multimodal_fixes"] = nav.multimodal_fixes();
  // Beams that entered an applied update, per sensor (every sensor of the estimator, in its order).
  nlohmann::ordered_json beams = nlohmann::ordered_json::object();
  for (const auto& [sensor, count] : nav.beams_used_by_sensor()) beams[sensor] = count;
  j["beams_used"] = beams;
  nlohmann::ordered_json out;
  out["terrain_nav"] = j;
  return out;
}

}  // namespace terrlab::nav
