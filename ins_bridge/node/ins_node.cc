#include "ins_bridge/node/ins_node.h"

#include <algorithm>
#include <cmath>

#include "common/node/truth_message.h"
#include "ins_bridge/external_nav.h"
#include "ins_bridge/make_nav_model.h"
#include "common/node/vector_message.h"

namespace terrlab::ins {

PositionFixSample to_fix_sample(const msg::PositionFix& s) {
  PositionFixSample f;
  f.t = SimTime(s.header().stamp_ns());
  f.estimator = s.estimator();
  f.lat_rad = s.lat_rad();
  f.lon_rad = s.lon_rad();
  f.depth_m = s.depth_m();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) f.cov_NED_m2(r, c) = s.cov_NED_m2()[static_cast<std::size_t>(3 * r + c)];
  }
  switch (s.kind()) {
    case msg::FixKind::RECURSIVE: f.kind = FixKind::kRecursive; break;
    case msg::FixKind::INDEPENDENT: f.kind = FixKind::kIndependent; break;
    case msg::FixKind::POSTERIOR: f.kind = FixKind::kPosterior; break;
    case msg::FixKind::FEEDBACK: f.kind = FixKind::kFeedback; break;
  }
  f.inc_lat_rad = s.inc_lat_rad();
  f.inc_lon_rad = s.inc_lon_rad();
  for (int i = 0; i < 4; ++i) f.inc_info_NE_per_m2(i / 2, i % 2) = s.inc_info_NE_per_m2()[static_cast<std::size_t>(i)];
  f.multimodal = s.multimodal();
  return f;
}

msg::NavSolution to_nav_solution(const NavOutput& o) {
  msg::NavSolution s;
  s.header().stamp_ns(o.t.count());
  s.lat_rad(o.lat_rad);
  s.lon_rad(o.lon_rad);
  s.depth_m(o.depth_m);
  s.roll_rad(o.roll_rad);
  s.pitch_rad(o.pitch_rad);
  s.heading_rad(o.heading_rad);
  s.north_std_m(o.north_std_m);
  s.east_std_m(o.east_std_m);
  s.depth_std_m(o.depth_std_m);
  s.roll_std_rad(o.roll_std_rad);
  s.pitch_std_rad(o.pitch_std_rad);
  s.heading_std_rad(o.heading_std_rad);
  s.cov_NE_m2({o.cov_NE_m2(0, 0), o.cov_NE_m2(0, 1), o.cov_NE_m2(1, 0), o.cov_NE_m2(1, 1)});
  s.v_N_mps(node::to_vector3(o.v_N_mps));
  s.fixes_accepted(o.fixes_accepted);
  s.fixes_rejected(o.fixes_rejected);
  return s;
}

InsNode::InsNode(InsConfig config, std::uint64_t seed)
    : config_(std::move(config)), model_(make_nav_model(config_, seed)),
      output_period_ns_(static_cast<std::int64_t>(std::llround(1e9 / config_.rate_hz))) {
  if (config_.model == InsModelKind::kExternal) external_ = read_external_nav_csv(config_.external_csv);
}

std::vector<msg::NavSolution> InsNode::step(const dds::StepContext& ctx, const std::vector<msg::VehicleTruth>& truth,
                                            const std::vector<msg::PositionFix>& fixes) {
  std::vector<msg::NavSolution> out;
  if (!model_) {
    while (external_next_ < external_.size() && external_[external_next_].t <= ctx.t) {
      out.push_back(to_nav_solution(external_[external_next_++]));
    }
    return out;
  }
  for (const auto& s : truth) model_->add_truth(node::to_truth_sample(s));
  for (const auto& f : fixes) {
    if (std::find(config_.aiding.begin(), config_.aiding.end(), f.estimator()) == config_.aiding.end()) continue;
    // An estimator that says it diverged or is off its map gives no position to fuse.
    if (f.status() == msg::FixStatus::DIVERGED || f.status() == msg::FixStatus::NO_COVERAGE) {
      ++ignored_status_;
      continue;
    }
    model_->add_fix(to_fix_sample(f));
  }
  if (ctx.step == 0) return out;
  // The output ticks in (t_{k-1}, t_k].
  for (std::int64_t tick = (ctx.t_prev.count() / output_period_ns_ + 1) * output_period_ns_; tick <= ctx.t.count();
       tick += output_period_ns_) {
    if (auto o = model_->predict(SimTime(tick))) {
      o->fixes_accepted = model_->fixes_accepted();
      o->fixes_rejected = model_->fixes_rejected();
      out.push_back(to_nav_solution(*o));
    }
  }
  return out;
}

nlohmann::ordered_json fix_metrics_json(const FixCounts& counts, std::uint32_t ignored_status) {
  nlohmann::ordered_json j;
  j["fixes_accepted"] = counts.accepted;
  j["fixes_rejected_gate"] = counts.rejected_gate;
  j["fixes_rejected_invalid"] = counts.rejected_invalid;
  j["fixes_rejected_late"] = counts.rejected_late;
  j["fixes_rejected_no_filter"] = counts.rejected_no_filter;
  j["fixes_ignored_status"] = ignored_status;
  j["fixes_skipped_multimodal"] = counts.skipped_multimodal;
  j["fixes_no_information"] = counts.no_information;
  j["nis_sum_accepted"] = counts.nis_sum_accepted;
  j["nis_dof_sum_accepted"] = counts.nis_dof_sum_accepted;
  nlohmann::ordered_json out;
  out["ins_bridge"] = j;
  return out;
}

}  // namespace terrlab::ins
