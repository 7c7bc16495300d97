// Readers on topics of the contract whose samples come out as the CDR bytes the middleware
// carried (cdr.hpp), with the writer's source time: what a recorder needs without knowing the
// types. One tap per catalog topic; QoS of the topic's class (topic_catalog.hpp) with a deeper
// reader history, so a recorder that is descheduled for a while loses nothing.
#pragma once

#include <fastdds/dds/core/policy/QosPolicies.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "helix_dds/participant.hpp"
#include "helix_dds/topic_catalog.hpp"

namespace helix::dds {

// Reader history depth of a tap (KEEP_LAST per instance; command topics stay KEEP_ALL).
inline constexpr int kTapHistoryDepth = 1000;

// A reader's or writer's KEEP_LAST history (and its resource limits) made kTapHistoryDepth deep;
// KEEP_ALL stays. The depth is the endpoint's own resource: peers match it as before.
template <class EndpointQos>
void deepen_history(EndpointQos& qos) {
  if (qos.history().kind == eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS &&
      qos.history().depth < kTapHistoryDepth) {
    qos.history().depth = kTapHistoryDepth;
    auto& limits = qos.resource_limits();
    limits.max_samples_per_instance = kTapHistoryDepth;
    if (limits.max_instances > 0) {
      limits.max_samples = limits.max_instances * kTapHistoryDepth;
    }
  }
}

struct TappedSample {
  std::size_t topic = 0;              // index into the taps' topics
  std::int64_t source_ns = 0;         // writer's source timestamp, ns UTC
  std::int64_t reception_ns = 0;      // when the middleware received it, ns UTC
  std::span<const std::uint8_t> cdr;  // valid until the next sample
};

class TopicTaps {
 public:
  // One reader per topic of `topics` (catalog entries). `vehicle_id` non-empty: samples of
  // topics keyed by vehicle_id are kept only for that vehicle. Throws DdsError.
  TopicTaps(Participant& participant, std::span<const TopicInfo> topics,
            const std::string& vehicle_id);
  ~TopicTaps();
  TopicTaps(const TopicTaps&) = delete;
  TopicTaps& operator=(const TopicTaps&) = delete;

  // Waits up to `timeout` for data on any tap, then hands every valid sample taken to `sink`
  // (topic by topic). Returns the number of samples handed over. Samples whose re-encoding
  // fails are counted in encode_failures().
  std::size_t drain(std::chrono::milliseconds timeout,
                    const std::function<void(const TappedSample&)>& sink);

  std::uint64_t encode_failures() const { return encode_failures_; }
  // Writers currently matched by each tap, in the order of the topics.
  std::vector<int> matched_writers() const;

  struct Tap;

 private:
  std::vector<std::unique_ptr<Tap>> taps_;
  struct Waiter;
  std::unique_ptr<Waiter> waiter_;
  std::uint64_t encode_failures_ = 0;
};

}  // namespace helix::dds
