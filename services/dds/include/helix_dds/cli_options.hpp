// The DDS options every helix executable accepts (--domain, --qos-file, profile
// names), registered on a CLI11 app in one place so services and tools agree.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "helix_dds/environment.hpp"
#include "helix_dds/participant.hpp"

namespace helix::dds {

struct DdsCliOptions {
  std::optional<int> domain;  // else $HELIX_DOMAIN_ID, else 0
  std::string qos_file;       // else $HELIX_QOS_FILE, else deploy/qos/helix-qos.xml
  std::string participant_profile = std::string(kParticipantProfile);
  std::string security_dir;  // else $HELIX_SECURITY_DIR, else plain (no DDS-Security)
  std::string identity;      // else the executable's own (its participant name before '/')
};

inline void add_dds_options(CLI::App& app, DdsCliOptions& options) {
  app.add_option("--domain", options.domain,
                 "DDS domain id 0..232 (default: $HELIX_DOMAIN_ID, else 0)");
  app.add_option("--qos-file", options.qos_file,
                 "Fast DDS XML QoS profiles (default: $HELIX_QOS_FILE, else the shipped file)");
  app.add_option("--participant-profile", options.participant_profile,
                 "Participant profile name in the QoS files (default: $HELIX_PARTICIPANT_PROFILE, "
                 "else helix.participant)");
  app.add_option("--security", options.security_dir,
                 "DDS-Security folder from deploy/security/make-security.sh (default: "
                 "$HELIX_SECURITY_DIR, else none)");
  app.add_option("--identity", options.identity,
                 "Identity in the security folder (default: this executable's, e.g. helix-cli)");
}

// The options of a service of one vehicle: the DDS options and the vehicle id its topics carry.
struct VehicleServiceOptions {
  DdsCliOptions dds;
  std::string vehicle_id = "lynx-1";
};

// Registers the DDS options and --vehicle-id (`meaning`: what the id selects in this service),
// refused unless 1 to 64 characters (the contract's bound on every key, idl/common.idl).
inline void add_vehicle_service_options(CLI::App& app, VehicleServiceOptions& options,
                                        const std::string& meaning) {
  add_dds_options(app, options.dds);
  const CLI::Validator bounded(
      [](const std::string& id) {
        return id.empty() || id.size() > 64 ? std::string("must be 1 to 64 characters")
                                            : std::string();
      },
      "1..64 characters");
  app.add_option("--vehicle-id", options.vehicle_id, meaning)
      ->check(bounded)
      ->capture_default_str();
}

// Resolves and validates the options (throws DdsError naming the bad value). The participant is
// named "IDENTITY/ROLE": IDENTITY is the DDS-Security identity it runs as unless --identity.
inline ParticipantOptions participant_options(const DdsCliOptions& options,
                                              const std::string& participant_name) {
  ParticipantOptions p;
  p.domain_id = resolve_domain_id(options.domain);
  p.qos_file = resolve_qos_file(options.qos_file);
  p.profile = resolve_participant_profile(options.participant_profile);
  p.name = participant_name;
  p.security.dir = resolve_security_dir(options.security_dir);
  p.security.identity = options.identity.empty() ? identity_of(participant_name) : options.identity;
  return p;
}

}  // namespace helix::dds
