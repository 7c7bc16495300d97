// A DDS domain participant configured from the helix XML QoS profiles; owns every
// entity it creates and deletes them in order (delete_contained_entities first).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <string>

#include "helix_dds/cdr.hpp"
#include "helix_dds/qos_profiles.hpp"
#include "helix_dds/security.hpp"

namespace helix::dds {

// Every participant registers one flow controller, kPacedFlowController, which the writers of
// ASYNCHRONOUS profiles (helix.durable: plans and libraries) send through: at most
// kPacedBytesPerPeriod bytes every kPacedPeriodMs ms. Unpaced, a late joiner of 64 durable plans
// (14 MB) got them as one burst that overflowed its socket's receive buffer (Debian's default
// 208 KB) and was repaired by heartbeats; paced, the burst fits the buffer.
inline constexpr const char* kPacedFlowController = "helix.paced";
inline constexpr int kPacedBytesPerPeriod = 131072;
inline constexpr int kPacedPeriodMs = 2;

struct ParticipantOptions {
  int domain_id = 0;                                       // 0..232, see environment.hpp
  std::string qos_file;                                    // XML profiles (must exist)
  std::string profile = std::string(kParticipantProfile);  // participant profile name; with
                                                           // security the default becomes
                                                           // kSecureParticipantProfile
  std::string name;                                        // participant name seen by peers
  SecurityOptions security;                                // DDS-Security, off when dir is empty
};

class Participant {
 public:
  // Loads the XML profiles (throws DdsError if the file is malformed or the
  // profile is unknown) and creates the participant on the domain; with security, checks the
  // identity's files first (check_security_files) and refuses to start without them.
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  int domain_id() const { return domain_id_; }
  // The DDS-Security identity it runs as, "" when plain.
  const std::string& security_identity() const { return security_identity_; }
  eprosima::fastdds::dds::DomainParticipant& native() { return *participant_; }

  // Registers `PubSubType` once (TYPE_INFORMATION off for other vendors, trap 3; malformed
  // samples dropped, CheckedType) and returns the topic `name`, created on first use.
  template <class PubSubType>
  eprosima::fastdds::dds::Topic& topic(const std::string& name) {
    eprosima::fastdds::dds::TypeSupport type(new CheckedType<PubSubType>());
    return topic_for(name, type);
  }

  // The topic `name` of a type the caller made (a test's raw bytes, say), registered once.
  eprosima::fastdds::dds::Topic& topic_for(const std::string& name,
                                           const eprosima::fastdds::dds::TypeSupport& type);

  eprosima::fastdds::dds::Publisher& publisher();
  eprosima::fastdds::dds::Subscriber& subscriber();

  // QoS of a named profile; throws DdsError naming the profile when unknown.
  eprosima::fastdds::dds::DataWriterQos writer_qos(const std::string& profile);
  eprosima::fastdds::dds::DataReaderQos reader_qos(const std::string& profile);

 private:
  int domain_id_;
  std::string qos_file_;
  std::string security_identity_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace helix::dds
