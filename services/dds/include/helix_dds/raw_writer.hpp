// A writer of samples given as their CDR bytes (encapsulation header included), under the type
// name and key of a fastddsgen type so it matches that type's readers: for a replay of recorded
// bytes, and for the tests that send what a faulty or hostile peer would (bytes that are not a
// sample). The bytes are written as they are; nothing checks them.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstring>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <string>
#include <vector>

#include "helix_dds/endpoints.hpp"
#include "helix_dds/errors.hpp"
#include "helix_dds/participant.hpp"

namespace helix::dds {

namespace detail {
template <class PubSubType>
class RawBytesType final : public eprosima::fastdds::dds::TopicDataType {
 public:
  using Bytes = std::vector<std::uint8_t>;
  explicit RawBytesType(const typename PubSubType::type& key_of) : key_of_(key_of) {
    setName(real_.getName());
    m_typeSize = real_.m_typeSize;
    m_isGetKeyDefined = real_.m_isGetKeyDefined;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<const Bytes*>(data);
    if (bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<Bytes*>(data)->size()); };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool md5) override {
    return real_.getKey(&key_of_, handle, md5);
  }

 private:
  PubSubType real_;
  typename PubSubType::type key_of_;
};
}  // namespace detail

template <class PubSubType>
class RawWriter {
 public:
  // On `topic_name` with the writer QoS `profile`; every sample is written on the instance of
  // `key_of` (a sample of the type whose key fields are set).
  RawWriter(Participant& participant, const std::string& topic_name, const std::string& profile,
            const typename PubSubType::type& key_of)
      : participant_(participant) {
    eprosima::fastdds::dds::TypeSupport type(new detail::RawBytesType<PubSubType>(key_of));
    type->auto_fill_type_information(false);
    auto& topic = participant.topic_for(topic_name, type);
    writer_ = participant.publisher().create_datawriter(&topic, participant.writer_qos(profile));
    if (writer_ == nullptr) {
      throw DdsError("could not create a raw writer on '" + topic_name + "'");
    }
  }
  ~RawWriter() { participant_.publisher().delete_datawriter(writer_); }
  RawWriter(const RawWriter&) = delete;
  RawWriter& operator=(const RawWriter&) = delete;

  void write(const std::vector<std::uint8_t>& bytes) {
    if (!writer_->write(const_cast<std::vector<std::uint8_t>*>(&bytes))) {
      throw DdsError("raw write on '" + writer_->get_topic()->get_name() + "' failed");
    }
  }
  int matched() const { return detail::matched_readers(*writer_); }
  bool wait_for_matched(int count, std::chrono::milliseconds timeout) const {
    return detail::wait_until([this] { return matched(); }, count, timeout);
  }
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return detail::acknowledged(*writer_, timeout);
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace helix::dds
