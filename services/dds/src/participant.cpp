#include "helix_dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/flowcontrol/FlowControllerDescriptor.hpp>
#include <memory>
#include <mutex>
#include <set>
#include <string_view>

#include "helix_dds/errors.hpp"

namespace helix::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Fast DDS keeps loaded profiles process-wide; load each file once (trap 1:
// load_profiles() first, so FASTRTPS_DEFAULT_PROFILES_FILE is honoured too).
void load_profiles_once(const std::string& qos_file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  if (loaded.count(qos_file) != 0) {
    return;
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (loaded.empty() && factory->load_profiles() != ReturnCode_t::RETCODE_OK) {
    throw DdsError("the Fast DDS default profiles (FASTRTPS_DEFAULT_PROFILES_FILE) are malformed");
  }
  if (factory->load_XML_profiles_file(qos_file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS profile file '" + qos_file + "' is malformed (not valid Fast DDS XML)");
  }
  loaded.insert(qos_file);
}

}  // namespace

Participant::Participant(const ParticipantOptions& options)
    : domain_id_(options.domain_id),
      qos_file_(options.qos_file),
      security_identity_(options.security.enabled() ? options.security.identity : "") {
  load_profiles_once(options.qos_file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  const std::string profile = options.security.enabled() && options.profile == kParticipantProfile
                                  ? std::string(kSecureParticipantProfile)
                                  : options.profile;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("unknown participant QoS profile '" + profile + "' in '" + options.qos_file +
                   "'");
  }
  if (!options.name.empty()) {
    qos.name(options.name);
  }
  auto paced = std::make_shared<eprosima::fastdds::rtps::FlowControllerDescriptor>();
  paced->name = kPacedFlowController;
  paced->max_bytes_per_period = kPacedBytesPerPeriod;
  paced->period_ms = kPacedPeriodMs;
  qos.flow_controllers().push_back(paced);
  if (options.security.enabled()) {
    check_security_files(options.security);
    for (auto& [name, value] : security_properties(options.security)) {
      qos.properties().properties().emplace_back(name, value);
    }
  }
  participant_ = factory->create_participant(options.domain_id, qos);
  if (participant_ == nullptr && options.security.enabled()) {
    throw DdsError("could not create a secure participant as '" + options.security.identity +
                   "' on domain " + std::to_string(options.domain_id) +
                   ": Fast DDS refused the files in '" + options.security.dir +
                   "' (its log above says why)");
  }
  if (participant_ == nullptr) {
    throw DdsError("could not create a participant on domain " + std::to_string(options.domain_id));
  }
}

Participant::~Participant() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

fdds::Publisher& Participant::publisher() {
  if (publisher_ == nullptr) {
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (publisher_ == nullptr) {
      throw DdsError("could not create a publisher");
    }
  }
  return *publisher_;
}

fdds::Subscriber& Participant::subscriber() {
  if (subscriber_ == nullptr) {
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (subscriber_ == nullptr) {
      throw DdsError("could not create a subscriber");
    }
  }
  return *subscriber_;
}

fdds::DataWriterQos Participant::writer_qos(const std::string& profile) {
  fdds::DataWriterQos qos;
  if (publisher().get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("unknown data-writer QoS profile '" + profile + "' in '" + qos_file_ + "'");
  }
  if (qos.publish_mode().kind == fdds::ASYNCHRONOUS_PUBLISH_MODE &&
      std::string_view(qos.publish_mode().flow_controller_name) ==
          eprosima::fastdds::rtps::FASTDDS_FLOW_CONTROLLER_DEFAULT) {
    qos.publish_mode().flow_controller_name = kPacedFlowController;
  }
  return qos;
}

fdds::DataReaderQos Participant::reader_qos(const std::string& profile) {
  fdds::DataReaderQos qos;
  if (subscriber().get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("unknown data-reader QoS profile '" + profile + "' in '" + qos_file_ + "'");
  }
  return qos;
}

fdds::Topic& Participant::topic_for(const std::string& name, const fdds::TypeSupport& type) {
  if (auto it = topics_.find(name); it != topics_.end()) {
    if (it->second->get_type_name() != type.get_type_name()) {
      throw DdsError("topic '" + name + "' already exists with type '" +
                     it->second->get_type_name() + "', not '" + type.get_type_name() + "'");
    }
    return *it->second;
  }
  if (participant_->find_type(type.get_type_name()).empty()) {
    type->auto_fill_type_information(false);
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("could not register type '" + type.get_type_name() + "'");
    }
  }
  fdds::Topic* topic =
      participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw DdsError("could not create topic '" + name + "'");
  }
  topics_.emplace(name, topic);
  return *topic;
}

}  // namespace helix::dds
