#include "helix_dds/topic_tap.hpp"

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string_view>
#include <thread>

#include "helix_dds/catalog_types.hpp"
#include "helix_dds/cdr.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/errors.hpp"

namespace helix::dds {

namespace fdds = eprosima::fastdds::dds;

struct TopicTaps::Tap {
  virtual ~Tap() = default;
  // The next valid sample of the tap's topic as CDR; false when none is waiting.
  virtual bool take(std::vector<std::uint8_t>& cdr, SampleTimes& times, bool& encode_failed) = 0;
  virtual fdds::DataReader& native() = 0;
  virtual int matched() const = 0;
};

namespace {

fdds::DataReaderQos tap_qos(Participant& participant, const TopicInfo& info) {
  fdds::DataReaderQos qos = participant.reader_qos(reader_profile(info.topic_class));
  deepen_history(qos);
  return qos;
}

template <class PubSubType>
class TypedTap final : public TopicTaps::Tap {
 public:
  TypedTap(Participant& participant, const TopicInfo& info, const std::string& vehicle_id)
      : reader_(participant, std::string(info.name), tap_qos(participant, info),
                std::string(profile_base(info.topic_class)) + " QoS with a deeper history"),
        vehicle_id_(info.key == "vehicle_id" ? vehicle_id : std::string()) {}

  bool take(std::vector<std::uint8_t>& cdr, SampleTimes& times, bool& encode_failed) override {
    while (reader_.take(sample_, &times)) {
      if constexpr (requires { sample_.vehicle_id(); }) {
        if (!vehicle_id_.empty() && sample_.vehicle_id().to_string() != vehicle_id_) {
          continue;
        }
      }
      encode_failed = !encode<PubSubType>(sample_, cdr);
      return true;
    }
    return false;
  }
  fdds::DataReader& native() override { return reader_.native(); }
  int matched() const override { return reader_.matched(); }

 private:
  Reader<PubSubType> reader_;
  typename PubSubType::type sample_;
  std::string vehicle_id_;
};

}  // namespace

struct TopicTaps::Waiter {
  fdds::WaitSet wait_set;
};

TopicTaps::TopicTaps(Participant& participant, std::span<const TopicInfo> topics,
                     const std::string& vehicle_id)
    : waiter_(std::make_unique<Waiter>()) {
  for (const TopicInfo& info : topics) {
    const bool known =
        visit_catalog_type(info.type, [&]<class PubSubType>(detail::TypeTag<PubSubType>) {
          taps_.push_back(std::make_unique<TypedTap<PubSubType>>(participant, info, vehicle_id));
        });
    if (!known) {
      throw DdsError("no tap for type '" + std::string(info.type) + "' of topic '" +
                     std::string(info.name) + "'");
    }
    fdds::StatusCondition& condition = taps_.back()->native().get_statuscondition();
    condition.set_enabled_statuses(fdds::StatusMask::data_available());
    waiter_->wait_set.attach_condition(condition);
  }
}

TopicTaps::~TopicTaps() {
  for (auto& tap : taps_) {
    waiter_->wait_set.detach_condition(tap->native().get_statuscondition());
  }
}

std::vector<int> TopicTaps::matched_writers() const {
  std::vector<int> matched;
  for (const auto& tap : taps_) {
    matched.push_back(tap->matched());
  }
  return matched;
}

std::size_t TopicTaps::drain(std::chrono::milliseconds timeout,
                             const std::function<void(const TappedSample&)>& sink) {
  fdds::ConditionSeq active;
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  waiter_->wait_set.wait(active,
                         eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1000000000),
                                                        static_cast<uint32_t>(ns % 1000000000)));
  std::size_t count = 0;
  std::vector<std::uint8_t> cdr;
  for (std::size_t i = 0; i < taps_.size(); ++i) {
    SampleTimes times;
    bool encode_failed = false;
    while (taps_[i]->take(cdr, times, encode_failed)) {
      if (encode_failed) {
        ++encode_failures_;
        continue;
      }
      sink(TappedSample{i, times.source_ns, times.reception_ns, cdr});
      ++count;
    }
  }
  if (count == 0 && !active.empty()) {
    // Woken without a sample (e.g. only samples of other vehicles): do not spin.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return count;
}

}  // namespace helix::dds
