// Every topic of the contract (idl/) with its type, QoS class and who writes and
// reads it: the one table the services and `helix topics` agree on.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "helix_dds/qos_profiles.hpp"

namespace helix::dds {

struct TopicInfo {
  std::string_view name;     // e.g. "helix/planned_trajectory" (the idl TOPIC_* constant)
  std::string_view type;     // registered type name, e.g. "helix::PlannedTrajectory"
  TopicClass topic_class;    // selects the QoS profiles
  std::string_view key;      // key field, or "" for a keyless topic
  std::string_view writers;  // identities that publish, separated by spaces
  std::string_view readers;  // identities that subscribe, separated by spaces
};

// `helix dds ping`'s round-trip topic (helix::Health samples): diagnostics, not the contract.
inline constexpr std::string_view kPingTopic = "helix/ping";

std::span<const TopicInfo> topic_catalog();

// The identities of a writers/readers list: "a b c" -> {"a", "b", "c"}.
std::vector<std::string> identities_of(std::string_view list);

// The catalog entry of `name`; throws DdsError naming the topic when unknown.
const TopicInfo& topic_info(std::string_view name);

}  // namespace helix::dds
