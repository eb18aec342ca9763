#pragma once
/// RAII DomainParticipant with one publisher and one subscriber, QoS from the XML profiles file.
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "common/dds/discovery.h"
#include "common/dds/topics.h"

namespace terrlab::dds {

/// A DDS call failed: the message names the entity and the call.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Transport {
  Shm,  ///< Fast DDS defaults: shared memory on one host, UDPv4 between hosts
  Udp   ///< UDPv4 only
};
Transport parse_transport(const std::string& name);  ///< "shm" | "udp"; throws std::invalid_argument
std::string to_string(Transport t);

/// The QoS profile file: $TERRLAB_QOS_FILE, else terrlab_qos.xml beside the executable, else the source tree's.
std::filesystem::path default_qos_file();

struct ParticipantOptions {
  int domain_id = 0;
  std::string name;  ///< participant name; also the header.source of everything it writes
  Transport transport = Transport::Shm;
  std::filesystem::path qos_file = default_qos_file();
  /// Empty: no DDS Security. Else a `terrlab certs` folder holding this participant's files (common/dds/security.h).
  std::filesystem::path security_dir = {};
  DiscoveryOptions discovery{};  ///< (a default initializer, so brace-inits that omit it stay warning-free) multicast unless the scenario's network: section says otherwise
  /// Create the participant disabled: it neither announces itself nor receives until enable(), so every endpoint
  /// created before that is registered with the security plugins before any remote traffic can reach them.
  /// Fast DDS 2.9.1 adds a local reader's crypto handle to a vector that its receive threads walk without a lock
  /// (AESGCMGMAC_KeyFactory::register_local_datareader against AESGCMGMAC_Transform::lookup_reader): a secured
  /// participant that creates its readers while traffic arrives can crash (docs/SECURITY.md). The runner, the nodes
  /// and the test participants defer when secured only: one unsecured four-participant run of a clean-clone suite
  /// with every participant deferred saw no status from any participant (not reproduced in 141 runs since).
  bool deferred_enable = false;
};

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  const std::string& name() const { return name_; }
  int domain_id() const { return domain_id_; }
  eprosima::fastdds::dds::DomainParticipant& dds() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }

  /// Enables a participant created with deferred_enable, with every entity created so far; idempotent, and a no-op
  /// for one created enabled. LockstepParticipant::run and Coordinator::wait_ready call it.
  void enable();

  /// The topic of the contract, created (and its type registered) on first use. Thread-safe.
  eprosima::fastdds::dds::Topic& topic(const TopicInfo& info);

 private:
  std::string name_;
  int domain_id_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace terrlab::dds
