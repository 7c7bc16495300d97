// The QoS profiles' resource limits (deploy/qos/helix-qos.xml) against the contract: Fast DDS's
// default of 10 instances made the smoother's eleventh vehicle fatal, so every class states its
// limits, and they must hold MAX_VEHICLES vehicles and the request window.
#include <gtest/gtest.h>

#include <array>
#include <cstring>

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

// One participant on the shipped profiles, domain 129.
hd::ParticipantOptions participant_options() {
  hd::ParticipantOptions options;
  options.domain_id = 129;
  options.qos_file = hd::resolve_qos_file("");
  options.name = "qos_limits_test";
  return options;
}

TEST(QosLimits, EveryClassHoldsTheContractsVehicles) {
  hd::Participant participant(participant_options());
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

// A late joiner of MAX_VEHICLES durable plans got them as one 14 MB burst that overflowed its
// socket (thousands of datagrams dropped, SmootherService.MoreVehiclesThanItsLimit...): durable
// writers publish through the participant's paced flow controller, whose burst fits Linux's
// default receive buffer (net.core.rmem_default, 212992 bytes on Debian 12); the streams stay
// synchronous (no pacing delay on the control loop).
TEST(QosLimits, DurableWritersArePacedToFitADefaultSocketBuffer) {
  hd::Participant participant(participant_options());
  const auto durable = participant.writer_qos(hd::writer_profile(hd::TopicClass::kDurable));
  EXPECT_EQ(durable.publish_mode().kind, fdds::ASYNCHRONOUS_PUBLISH_MODE);
  EXPECT_STREQ(durable.publish_mode().flow_controller_name, hd::kPacedFlowController);
  for (const auto topic_class : {hd::TopicClass::kStream, hd::TopicClass::kCommand,
                                 hd::TopicClass::kReply, hd::TopicClass::kHealth}) {
    EXPECT_EQ(participant.writer_qos(hd::writer_profile(topic_class)).publish_mode().kind,
              fdds::SYNCHRONOUS_PUBLISH_MODE)
        << hd::writer_profile(topic_class);
  }
  int paced = 0;
  for (const auto& controller : participant.native().get_qos().flow_controllers()) {
    if (controller->name != nullptr &&
        std::strcmp(controller->name, hd::kPacedFlowController) == 0) {
      ++paced;
      EXPECT_GT(controller->max_bytes_per_period, 0);
      EXPECT_LE(controller->max_bytes_per_period, 212992);
      EXPECT_GT(controller->period_ms, 0U);
    }
  }
  EXPECT_EQ(paced, 1);
}

}  // namespace
