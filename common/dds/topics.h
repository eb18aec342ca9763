#pragma once
/// The topics of the DDS contract (DESIGN.md section 5): each message type's topic name, its QoS class,
/// and a type-erased description used by the recorder and the replayer.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

#include "terrlab_msgs/bathy_pingPubSubTypes.h"
#include "terrlab_msgs/clockPubSubTypes.h"
#include "terrlab_msgs/filter_snapshotPubSubTypes.h"
#include "terrlab_msgs/nav_solutionPubSubTypes.h"
#include "terrlab_msgs/participant_statusPubSubTypes.h"
#include "terrlab_msgs/position_fixPubSubTypes.h"
#include "terrlab_msgs/scenario_configPubSubTypes.h"
#include "terrlab_msgs/sensor_infoPubSubTypes.h"
#include "terrlab_msgs/vehicle_truthPubSubTypes.h"

namespace terrlab::dds {

/// Stream topics are RELIABLE + KEEP_ALL + VOLATILE; durable ones keep the last sample per writer
/// for late joiners (TRANSIENT_LOCAL).
enum class QosClass { Stream, Durable };

template <class T>
struct TopicTraits;

#define TERRLAB_TOPIC(Type, Qos, IdlFile)                      \
  template <>                                                  \
  struct TopicTraits<msg::Type> {                              \
    using PubSubType = msg::Type##PubSubType;                  \
    static constexpr const char* name = #Type;                 \
    static constexpr QosClass qos = QosClass::Qos;             \
    static constexpr const char* idl_file = IdlFile;           \
  };

TERRLAB_TOPIC(VehicleTruth, Stream, "vehicle_truth.idl")
TERRLAB_TOPIC(NavSolution, Stream, "nav_solution.idl")
TERRLAB_TOPIC(BathyPing, Stream, "bathy_ping.idl")
TERRLAB_TOPIC(SensorInfo, Durable, "sensor_info.idl")
TERRLAB_TOPIC(PositionFix, Stream, "position_fix.idl")
TERRLAB_TOPIC(FilterSnapshot, Stream, "filter_snapshot.idl")
TERRLAB_TOPIC(ClockStep, Stream, "clock.idl")
TERRLAB_TOPIC(ClockAck, Stream, "clock.idl")
TERRLAB_TOPIC(ParticipantStatus, Durable, "participant_status.idl")
TERRLAB_TOPIC(ScenarioConfig, Durable, "scenario_config.idl")
#undef TERRLAB_TOPIC

/// Type-erased view of one topic: enough to create endpoints, (de)serialise, order and validate samples
/// without knowing the C++ type (recorder, replay).
struct TopicInfo {
  std::string name;            ///< DDS topic name, also the MCAP channel topic
  std::string type_name;       ///< fully qualified IDL type, also the MCAP schema name
  QosClass qos = QosClass::Stream;
  std::string idl_file;
  std::function<eprosima::fastdds::dds::TopicDataType*()> make_type;
  std::function<std::shared_ptr<void>()> make_sample;
  std::function<const msg::Header&(const void*)> header;
  std::function<std::optional<std::string>(const void*)> validate;
};

/// Every topic of the contract, in a fixed order (recorder channel ids follow it).
const std::vector<TopicInfo>& all_topics();
const TopicInfo& topic_info(const std::string& name);  ///< throws std::out_of_range naming the topic

/// Self-contained omgidl schema text of a topic: common.idl followed by the topic's file, without #include
/// lines and preprocessor guards, so MCAP readers need no include path.
std::string schema_text(const TopicInfo& topic);

/// DDS profile names (common/dds/terrlab_qos.xml) for a QoS class.
const char* writer_profile(QosClass qos);
const char* reader_profile(QosClass qos);

}  // namespace terrlab::dds
