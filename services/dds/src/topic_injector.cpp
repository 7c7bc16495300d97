#include "helix_dds/topic_injector.hpp"

#include <string_view>

#include "helix_dds/catalog_types.hpp"
#include "helix_dds/cdr.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/errors.hpp"
#include "helix_dds/topic_tap.hpp"

namespace helix::dds {

namespace fdds = eprosima::fastdds::dds;

struct TopicInjectors::Injector {
  virtual ~Injector() = default;
  virtual bool write(std::span<const std::uint8_t> cdr) = 0;
  virtual int matched() const = 0;
  virtual bool wait_for_acknowledgments(std::chrono::milliseconds timeout) = 0;
};

namespace {

// The topic's writer QoS with a history as deep as a tap's: a replay writes faster than a run
// (at a rate factor, or a burst after a pause) and a reliable writer keeps a sample until every
// reader acknowledged it only while it is in the history. The depth is the writer's own
// resource: readers match it as they match the profile.
fdds::DataWriterQos injector_qos(Participant& participant, const TopicInfo& info) {
  fdds::DataWriterQos qos = participant.writer_qos(writer_profile(info.topic_class));
  deepen_history(qos);
  return qos;
}

template <class PubSubType>
class TypedInjector final : public TopicInjectors::Injector {
 public:
  TypedInjector(Participant& participant, const TopicInfo& info)
      : writer_(participant, std::string(info.name), injector_qos(participant, info),
                std::string(profile_base(info.topic_class)) + " QoS with a deeper history") {}
  bool write(std::span<const std::uint8_t> cdr) override {
    if (!decode<PubSubType>(cdr, sample_)) return false;
    writer_.write(sample_);
    return true;
  }
  int matched() const override { return writer_.matched(); }
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) override {
    return writer_.wait_for_acknowledgments(timeout);
  }

 private:
  Writer<PubSubType> writer_;
  typename PubSubType::type sample_;
};

}  // namespace

TopicInjectors::TopicInjectors(Participant& participant, std::span<const TopicInfo> topics) {
  for (const TopicInfo& info : topics) {
    const bool known =
        visit_catalog_type(info.type, [&]<class PubSubType>(detail::TypeTag<PubSubType>) {
          injectors_.push_back(std::make_unique<TypedInjector<PubSubType>>(participant, info));
        });
    if (!known) {
      throw DdsError("no writer for type '" + std::string(info.type) + "' of topic '" +
                     std::string(info.name) + "'");
    }
  }
}

TopicInjectors::~TopicInjectors() = default;

bool TopicInjectors::write(std::size_t topic, std::span<const std::uint8_t> cdr) {
  return injectors_.at(topic)->write(cdr);
}

std::vector<int> TopicInjectors::matched_readers() const {
  std::vector<int> matched;
  for (const auto& i : injectors_) matched.push_back(i->matched());
  return matched;
}

bool TopicInjectors::wait_for_acknowledgments(std::chrono::milliseconds timeout) {
  bool all = true;
  for (auto& i : injectors_) all = i->wait_for_acknowledgments(timeout) && all;
  return all;
}

}  // namespace helix::dds
