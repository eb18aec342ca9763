#include "ins_bridge/node/ins_adapter.h"

#include <spdlog/spdlog.h>

namespace terrlab::ins {

InsAdapter::Config InsAdapter::read_config(node::NodeFile& file) {
  Config c;
  c.seed = file.scenario().seed;
  c.ins = read_ins_config(file.root().section("ins"));
  c.ins.external_csv = file.resolve(c.ins.external_csv);
  return c;
}

InsAdapter::InsAdapter(Config config, const std::string& name) : name_(name), ins_(std::move(config.ins), config.seed) {}

void InsAdapter::step(const dds::StepContext& step, const Inputs& in, Outputs& out) {
  for (auto& s : ins_.step(step, in.get<msg::VehicleTruth>(), in.get<msg::PositionFix>())) out.write(std::move(s));
}

nlohmann::ordered_json InsAdapter::finish() {
  const auto c = ins_.fix_counts();
  spdlog::info("{}: finished; fixes accepted {}, rejected by the gate {}, invalid {}, late {}, ignored (status) {}",
               name_, c.accepted, c.rejected_gate, c.rejected_invalid, c.rejected_late, ins_.fixes_ignored_status());
  return fix_metrics_json(c, ins_.fixes_ignored_status());
}

}  // namespace terrlab::ins
