// QoS classes of the topic contract and the Fast DDS XML profile that carries each.
// Profiles live in deploy/qos/helix-qos.xml; a service selects them by name.
#pragma once

#include <string>
#include <string_view>

namespace helix::dds {

// One QoS class per kind of topic (architecture.md, "Data flow").
enum class TopicClass {
  kDurable,  // motion library, planned trajectories: RELIABLE + TRANSIENT_LOCAL, keep last
  kStream,   // high-rate streams (state, sensors, commands at 50 Hz+): their own deadline
  kCommand,  // requests: RELIABLE, volatile, keep all
  kReply,    // replies: RELIABLE, TRANSIENT_LOCAL keep last 64 (a late-matching requester
             // still gets its answer)
  kHealth,   // heartbeats: RELIABLE, TRANSIENT_LOCAL keep last 1, deadline, liveliness
};

// Profile base name of a class: "helix.durable", "helix.stream", ...
// The XML defines "<base>.writer" and "<base>.reader" for each class.
std::string_view profile_base(TopicClass topic_class);
std::string writer_profile(TopicClass topic_class);
std::string reader_profile(TopicClass topic_class);

// The participant profile every service uses unless told otherwise.
inline constexpr std::string_view kParticipantProfile = "helix.participant";
// The participant profile used instead of kParticipantProfile when DDS-Security is on
// (deploy/qos/helix-qos.xml says why: unicast discovery on the loopback).
inline constexpr std::string_view kSecureParticipantProfile = "helix.participant.secure";

}  // namespace helix::dds
