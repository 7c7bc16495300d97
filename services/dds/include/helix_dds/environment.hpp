// Where a service's DDS settings come from: command line first, then the
// environment (HELIX_DOMAIN_ID, HELIX_QOS_FILE), then the shipped defaults.
#pragma once

#include <optional>
#include <string>

namespace helix::dds {

inline constexpr int kMinDomainId = 0;
inline constexpr int kMaxDomainId = 232;  // RTPS port mapping limit with default ports

// Validates a domain id given as text ("--domain 7", HELIX_DOMAIN_ID=7).
// Throws DdsError naming the value and its origin when it is not an integer in 0..232.
int parse_domain_id(const std::string& text, const std::string& origin);

// The domain id to use: `cli` when given, else $HELIX_DOMAIN_ID, else 0.
int resolve_domain_id(std::optional<int> cli);

// The XML QoS file: `cli` when non-empty, else $HELIX_QOS_FILE, else the file
// shipped in deploy/qos (installed or source tree).
std::string resolve_qos_file(const std::string& cli);

// The participant profile: `cli` when it is not the default (helix.participant), else
// $HELIX_PARTICIPANT_PROFILE when set (a host's environment file, docs/deploy.md), else `cli`.
std::string resolve_participant_profile(const std::string& cli);

// Fast DDS 2.9 delivers samples between participants of one process directly (intraprocess), and
// its liveliness protocol can then deadlock two of them: each WLP holds its own lock while it
// delivers to the other's (seen 1 run in 3 of a test holding three participants, stacks in
// WLP::send_liveliness_message and PDP::assert_remote_participant_liveliness). A process that holds
// several participants calls this before creating them; the services hold one.
void disable_intraprocess_delivery();

}  // namespace helix::dds
