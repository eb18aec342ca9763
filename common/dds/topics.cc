#include "common/dds/topics.h"

#include <sstream>
#include <stdexcept>

#include "common/dds/guarded_type.h"
#include "common/dds/validate.h"
#include "idl/idl_text.h"

namespace terrlab::dds {
namespace {

template <class T>
TopicInfo make_info() {
  using Traits = TopicTraits<T>;
  TopicInfo info;
  info.name = Traits::name;
  info.type_name = typename Traits::PubSubType().getName();
  info.qos = Traits::qos;
  info.idl_file = Traits::idl_file;
  info.make_type = [] { return new GuardedPubSubType<typename Traits::PubSubType>(); };
  info.make_sample = [] { return std::static_pointer_cast<void>(std::make_shared<T>()); };
  info.header = [](const void* s) -> const msg::Header& { return static_cast<const T*>(s)->header(); };
  info.validate = [](const void* s) { return validate(*static_cast<const T*>(s)); };
  return info;
}

/// Drops #include lines and the include-guard directives of an IDL file.
std::string strip_preprocessor(const std::string& text) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    out << line << '\n';
  }
  return out.str();
}

}  // namespace

const std::vector<TopicInfo>& all_topics() {
  static const std::vector<TopicInfo> topics = {
      make_info<msg::ScenarioConfig>(), make_info<msg::ClockStep>(),   make_info<msg::ClockAck>(),
      make_info<msg::ParticipantStatus>(), make_info<msg::SensorInfo>(), make_info<msg::VehicleTruth>(),
      make_info<msg::NavSolution>(),    make_info<msg::BathyPing>(),   make_info<msg::PositionFix>(),
      make_info<msg::FilterSnapshot>(),
  };
  return topics;
}

const TopicInfo& topic_info(const std::string& name) {
  for (const auto& t : all_topics()) {
    if (t.name == name) return t;
  }
  throw std::out_of_range("unknown topic '" + name + "'");
}

std::string schema_text(const TopicInfo& topic) {
  const auto& files = msg::idl_files();
  return strip_preprocessor(files.at("common.idl")) + strip_preprocessor(files.at(topic.idl_file));
}

const char* writer_profile(QosClass qos) {
  return qos == QosClass::Stream ? "terrlab_stream_writer" : "terrlab_durable_writer";
}

const char* reader_profile(QosClass qos) {
  return qos == QosClass::Stream ? "terrlab_stream_reader" : "terrlab_durable_reader";
}

}  // namespace terrlab::dds
