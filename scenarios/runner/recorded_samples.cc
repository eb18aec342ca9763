#include "scenarios/runner/recorded_samples.h"

#include <map>

#include "common/dds/endpoints.h"
#include "common/node/truth_message.h"

namespace terrlab::runner {

RecordedRun read_recorded_run(const std::filesystem::path& record) {
  RecordedRun r;
  dds::for_each_recorded_sample(record, [&](const dds::TopicInfo& topic, const mcap::Message& m) {
    ++r.messages[topic.name];
    auto sample = [&] { return dds::deserialize(topic, m.data.data(), m.data.size()); };
    if (topic.name == "VehicleTruth") {
      r.truth.push_back(*std::static_pointer_cast<msg::VehicleTruth>(sample()));
    } else if (topic.name == "NavSolution") {
      r.nav.push_back(*std::static_pointer_cast<msg::NavSolution>(sample()));
    } else if (topic.name == "PositionFix") {
      auto f = std::static_pointer_cast<msg::PositionFix>(sample());
      r.fixes[f->estimator()].push_back(*f);
    } else if (topic.name == "BathyPing") {
      r.pings.push_back(*std::static_pointer_cast<msg::BathyPing>(sample()));
    } else if (topic.name == "SensorInfo") {
      r.sensor_info.push_back(*std::static_pointer_cast<msg::SensorInfo>(sample()));
    }
  });
  return r;
}

std::vector<TruthSample> truth_series(const std::vector<msg::VehicleTruth>& truth) {
  std::vector<TruthSample> out;
  out.reserve(truth.size());
  for (const auto& s : truth) out.push_back(node::to_truth_sample(s));
  return out;
}

namespace {

/// Each estimate message's stamp and position, its N/E covariance read by `cov_NE_m2` (the message
/// types lay their covariance out differently).
template <class Message, class CovNE>
std::vector<eval::EstimateSample> estimates_of(const std::vector<Message>& messages, CovNE cov_NE_m2) {
  std::vector<eval::EstimateSample> out;
  out.reserve(messages.size());
  for (const auto& m : messages) {
    eval::EstimateSample e;
    e.t_ns = m.header().stamp_ns();
    e.lat_rad = m.lat_rad();
    e.lon_rad = m.lon_rad();
    e.depth_m = m.depth_m();
    e.cov_NE_m2 = cov_NE_m2(m);
    out.push_back(e);
  }
  return out;
}

}  // namespace

std::vector<eval::EstimateSample> estimate_samples(const std::vector<msg::PositionFix>& fixes) {
  return estimates_of(fixes, [](const msg::PositionFix& f) {
    const auto& c = f.cov_NED_m2();  // 3 x 3, row-major: the N/E block
    return (Eigen::Matrix2d() << c[0], c[1], c[3], c[4]).finished();
  });
}

std::vector<eval::EstimateSample> estimate_samples(const std::vector<msg::NavSolution>& nav) {
  return estimates_of(nav, [](const msg::NavSolution& s) {
    const auto& c = s.cov_NE_m2();  // 2 x 2, row-major
    return (Eigen::Matrix2d() << c[0], c[1], c[2], c[3]).finished();
  });
}

}  // namespace terrlab::runner
