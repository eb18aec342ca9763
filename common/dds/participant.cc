#include "common/dds/participant.h"

#include <unistd.h>

#include <cstdlib>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantFactoryQos.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

#include "common/dds/security.h"

namespace terrlab::dds {

namespace fdds = eprosima::fastdds::dds;

Transport parse_transport(const std::string& name) {
  if (name == "shm") return Transport::Shm;
  if (name == "udp") return Transport::Udp;
  throw std::invalid_argument("unknown transport '" + name + "' (expected shm or udp)");
}

std::string to_string(Transport t) { return t == Transport::Shm ? "shm" : "udp"; }

std::filesystem::path default_qos_file() {
  if (const char* env = std::getenv("TERRLAB_QOS_FILE"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto beside = exe.parent_path() / "terrlab_qos.xml";
    if (std::filesystem::exists(beside)) return beside;
  }
  return std::filesystem::path(TERRLAB_QOS_SOURCE_FILE);
}

namespace {

/// The profiles file is loaded once per process; loading it again would redefine the profiles.
void load_profiles(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::filesystem::path loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded == file) return;
  if (!loaded.empty()) {
    throw DdsError("QoS profiles already loaded from " + loaded.string() + "; cannot switch to " + file.string());
  }
  if (!std::filesystem::exists(file)) throw DdsError("QoS profile file not found: " + file.string());
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file.string()) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot load QoS profiles from " + file.string());
  }
  loaded = file;
}

/// The factory's autoenable setting is process-wide: it is switched for this one creation, under a lock.
fdds::DomainParticipant* create_participant(fdds::DomainParticipantFactory& factory, int domain_id,
                                            const fdds::DomainParticipantQos& qos, bool enabled) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  fdds::DomainParticipantFactoryQos factory_qos;
  factory.get_qos(factory_qos);
  const bool autoenable = factory_qos.entity_factory().autoenable_created_entities;
  factory_qos.entity_factory().autoenable_created_entities = enabled;
  factory.set_qos(factory_qos);
  auto* participant = factory.create_participant(domain_id, qos);
  factory_qos.entity_factory().autoenable_created_entities = autoenable;
  factory.set_qos(factory_qos);
  return participant;
}

}  // namespace

Participant::Participant(const ParticipantOptions& options) : name_(options.name), domain_id_(options.domain_id) {
  if (name_.empty()) throw DdsError("participant name is empty");
  if (options.domain_id < 0 || options.domain_id > 232) {
    throw DdsError("DDS domain " + std::to_string(options.domain_id) + " outside 0..232");
  }
  load_profiles(options.qos_file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  const std::string profile = "terrlab_" + to_string(options.transport);
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("participant profile '" + profile + "' missing in " + options.qos_file.string());
  }
  qos.name(name_);
  if (!options.security_dir.empty()) add_security_properties(qos.properties(), SecurityFiles::in(options.security_dir, name_));
  apply_discovery(options.discovery, qos);
  participant_ = create_participant(*factory, options.domain_id, qos, !options.deferred_enable);
  if (!participant_) {
    throw DdsError("cannot create DDS participant '" + name_ + "' on domain " + std::to_string(domain_id_) +
                   (options.security_dir.empty() ? std::string()
                                                 : " with DDS Security from " + options.security_dir.string() +
                                                       " (its certificate, key, governance or permissions were refused; the log above says which)"));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    factory->delete_participant(participant_);
    throw DdsError("cannot create publisher/subscriber of participant '" + name_ + "'");
  }
}

Participant::~Participant() {
  if (participant_) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

void Participant::enable() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (participant_->is_enabled()) return;
  if (participant_->enable() != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot enable DDS participant '" + name_ + "' on domain " + std::to_string(domain_id_));
  }
  // Fast DDS enables the contained endpoints without reporting the ones it refused (e.g. access control).
  std::vector<fdds::DataWriter*> writers;
  publisher_->get_datawriters(writers);
  for (const auto* w : writers) {
    if (!w->is_enabled()) throw DdsError("cannot create writer of " + w->get_topic()->get_name() + " in participant '" + name_ + "'");
  }
  std::vector<fdds::DataReader*> readers;
  subscriber_->get_datareaders(readers);
  for (const auto* r : readers) {
    if (!r->is_enabled()) {
      throw DdsError("cannot create reader of " + r->get_topicdescription()->get_name() + " in participant '" + name_ + "'");
    }
  }
}

fdds::Topic& Participant::topic(const TopicInfo& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = topics_.find(info.name); it != topics_.end()) return *it->second;
  fdds::TypeSupport type(info.make_type());
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register type " + info.type_name + " in participant '" + name_ + "'");
  }
  fdds::Topic* topic = participant_->create_topic(info.name, info.type_name, fdds::TOPIC_QOS_DEFAULT);
  if (!topic) throw DdsError("cannot create topic " + info.name + " in participant '" + name_ + "'");
  topics_[info.name] = topic;
  return *topic;
}

}  // namespace terrlab::dds
