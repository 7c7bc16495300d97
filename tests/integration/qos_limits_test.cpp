// The QoS profiles' resource limits (deploy/qos/helix-qos.xml) against the contract: Fast DDS's
// default of 10 instances made the smoother's eleventh vehicle fatal, so every class states its
// limits, and they must hold MAX_VEHICLES vehicles and the request window.
#include <gtest/gtest.h>

#include <array>

#include "common.h"
#include "helix_dds/environment.hpp"
#include "helix_dds/participant.hpp"
#include "helix_dds/qos_profiles.hpp"
#include "planning.h"

namespace {

namespace hd = helix::dds;
namespace fdds = eprosima::fastdds::dds;

template <class Qos>
void expect_limits(const Qos& qos, int instances, const std::string& what) {
  const auto& limits = qos.resource_limits();
  EXPECT_EQ(limits.max_instances, instances) << what;
  if (qos.history().kind == fdds::KEEP_LAST_HISTORY_QOS) {
    EXPECT_EQ(limits.max_samples_per_instance, qos.history().depth) << what;
  }
  EXPECT_EQ(limits.max_samples, limits.max_instances * limits.max_samples_per_instance) << what;
}

TEST(QosLimits, EveryClassHoldsTheContractsVehicles) {
  hd::ParticipantOptions options;
  options.domain_id = 129;
  options.qos_file = hd::resolve_qos_file("");
  options.name = "qos_limits_test";
  hd::Participant participant(options);
  const int vehicles = static_cast<int>(helix::MAX_VEHICLES);
  const std::array<std::pair<hd::TopicClass, int>, 5> classes{{
      {hd::TopicClass::kDurable, vehicles},
      {hd::TopicClass::kStream, vehicles},
      {hd::TopicClass::kCommand, 4 * vehicles},
      {hd::TopicClass::kReply, vehicles},
      {hd::TopicClass::kHealth, 8 * vehicles},
  }};
  for (const auto& [topic_class, instances] : classes) {
    expect_limits(participant.writer_qos(hd::writer_profile(topic_class)), instances,
                  hd::writer_profile(topic_class));
    expect_limits(participant.reader_qos(hd::reader_profile(topic_class)), instances,
                  hd::reader_profile(topic_class));
  }
  // The plan replies (no key: one history for every requester) hold four requesters' windows.
  const auto reply = participant.writer_qos(hd::writer_profile(hd::TopicClass::kReply));
  EXPECT_GE(reply.history().depth, 4 * static_cast<int>(helix::MAX_OUTSTANDING_REQUESTS));
  EXPECT_EQ(participant.reader_qos(hd::reader_profile(hd::TopicClass::kReply)).history().depth,
            reply.history().depth);
}

}  // namespace
