// Typed writer and reader over a helix topic. `PubSubType` is a fastddsgen
// TopicDataType (e.g. helix::PlannedTrajectoryPubSubType); its sample type is
// PubSubType::type. QoS comes from the topic's class (qos_profiles.hpp): for a topic of the
// contract, from the catalog (topic_catalog.hpp) given its name alone.
#pragma once

#include <chrono>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <optional>
#include <string>
#include <thread>

#include "helix_dds/errors.hpp"
#include "helix_dds/participant.hpp"
#include "helix_dds/topic_catalog.hpp"

namespace helix::dds {

namespace detail {
// Polls `matched()` until it reaches `count` or `timeout` passes.
template <class Matched>
bool wait_until(Matched matched, int count, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (matched() < count) {
    if (std::chrono::steady_clock::now() >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}
// Readers currently matched by `writer`.
inline int matched_readers(eprosima::fastdds::dds::DataWriter& writer) {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  writer.get_publication_matched_status(status);
  return status.current_count;
}
// True when every matched reliable reader acknowledged what `writer` wrote, within `timeout`.
inline bool acknowledged(eprosima::fastdds::dds::DataWriter& writer,
                         std::chrono::milliseconds timeout) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  return writer.wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
             static_cast<int32_t>(ns / 1000000000), static_cast<uint32_t>(ns % 1000000000))) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}
// Why an entity may be refused under DDS-Security: the identity's permissions.
inline std::string permission_hint(const Participant& participant, const std::string& action) {
  if (participant.security_identity().empty()) return "";
  return " (DDS-Security: the permissions of identity '" + participant.security_identity() +
         "' may not allow it to " + action + " this topic)";
}
}  // namespace detail

template <class PubSubType>
class Writer {
 public:
  using Sample = typename PubSubType::type;

  // A topic of the contract: its QoS class from the catalog (DdsError if not catalogued).
  Writer(Participant& participant, std::string_view topic_name)
      : Writer(participant, std::string(topic_name), topic_info(topic_name).topic_class) {}

  Writer(Participant& participant, const std::string& topic_name, TopicClass topic_class)
      : Writer(participant, topic_name, writer_profile(topic_class)) {}

  Writer(Participant& participant, const std::string& topic_name, const std::string& profile)
      : Writer(participant, topic_name, participant.writer_qos(profile),
               "profile '" + profile + "'") {}

  // Explicit QoS (e.g. a profile's with a deeper history); `what` names it in errors.
  Writer(Participant& participant, const std::string& topic_name,
         const eprosima::fastdds::dds::DataWriterQos& qos, const std::string& what = "its QoS")
      : participant_(participant) {
    auto& topic = participant.topic<PubSubType>(topic_name);
    writer_ = participant.publisher().create_datawriter(&topic, qos);
    if (writer_ == nullptr) {
      throw DdsError("could not create a writer on '" + topic_name + "' with " + what +
                     detail::permission_hint(participant, "publish"));
    }
  }
  ~Writer() { participant_.publisher().delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Publishes one sample; throws DdsError when the middleware refuses it.
  void write(const Sample& sample) {
    if (!writer_->write(const_cast<Sample*>(&sample))) {
      throw DdsError("write on '" + writer_->get_topic()->get_name() + "' failed");
    }
  }

  int matched() const { return detail::matched_readers(*writer_); }
  bool wait_for_matched(int count, std::chrono::milliseconds timeout) const {
    return detail::wait_until([this] { return matched(); }, count, timeout);
  }
  // True when every matched reliable reader acknowledged what was written.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return detail::acknowledged(*writer_, timeout);
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

// When a sample was written (the writer's source timestamp) and received by this reader's
// participant: ns since the UNIX epoch, UTC wall clock.
struct SampleTimes {
  std::int64_t source_ns = 0;
  std::int64_t reception_ns = 0;
};

template <class PubSubType>
class Reader {
 public:
  using Sample = typename PubSubType::type;

  // A topic of the contract: its QoS class from the catalog (DdsError if not catalogued).
  Reader(Participant& participant, std::string_view topic_name)
      : Reader(participant, std::string(topic_name), topic_info(topic_name).topic_class) {}

  Reader(Participant& participant, const std::string& topic_name, TopicClass topic_class)
      : Reader(participant, topic_name, reader_profile(topic_class)) {}

  Reader(Participant& participant, const std::string& topic_name, const std::string& profile)
      : Reader(participant, topic_name, participant.reader_qos(profile),
               "profile '" + profile + "'") {}

  // Explicit QoS (e.g. a profile's with a deeper history); `what` names it in errors.
  Reader(Participant& participant, const std::string& topic_name,
         const eprosima::fastdds::dds::DataReaderQos& qos, const std::string& what = "its QoS")
      : participant_(participant) {
    auto& topic = participant.topic<PubSubType>(topic_name);
    reader_ = participant.subscriber().create_datareader(&topic, qos);
    if (reader_ == nullptr) {
      throw DdsError("could not create a reader on '" + topic_name + "' with " + what +
                     detail::permission_hint(participant, "subscribe to"));
    }
  }
  ~Reader() { participant_.subscriber().delete_datareader(reader_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Takes the next valid sample, if any, without blocking; `times`, if given, receives when it
  // was written and received.
  bool take(Sample& sample, SampleTimes* times = nullptr) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        if (times != nullptr) {
          times->source_ns = info.source_timestamp.to_ns();
          times->reception_ns = info.reception_timestamp.to_ns();
        }
        return true;
      }
    }
    return false;
  }
  // Waits up to `timeout` for a valid sample.
  bool take(Sample& sample, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (take(sample)) {
        return true;
      }
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        return false;
      }
      const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now);
      reader_->wait_for_unread_message(
          eprosima::fastrtps::Duration_t(static_cast<int32_t>(left.count() / 1000000000),
                                         static_cast<uint32_t>(left.count() % 1000000000)));
    }
  }

  eprosima::fastdds::dds::DataReader& native() { return *reader_; }

  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }
  bool wait_for_matched(int count, std::chrono::milliseconds timeout) const {
    return detail::wait_until([this] { return matched(); }, count, timeout);
  }
  // Writers on this topic whose liveliness lease is currently alive; a peer that
  // died (crash, kill -9, cable) drops out after its lease duration.
  int alive_writers() const {
    eprosima::fastdds::dds::LivelinessChangedStatus status;
    reader_->get_liveliness_changed_status(status);
    return status.alive_count;
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace helix::dds
