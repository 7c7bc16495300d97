// helix-replay --recording: plays a recording (recording_format.hpp) back onto its topics with
// the contract's writer QoS, at the recorded pace divided by a rate factor: every sample decoded
// with its generated type and written again, so on the wire a replay is the run it recorded (the
// replay bridge of the vehicle contract, docs/vehicle-contract.md). Reports on helix/health as
// "helix-replay/recording".
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "helix_dds/participant.hpp"

namespace helix::record {

struct ReplayOptions {
  dds::ParticipantOptions participant;
  std::string recording;            // the MCAP file
  std::vector<std::string> topics;  // names ("helix/imu" or "imu"); empty = every recorded topic
  double rate_factor = 1.0;         // recorded seconds per wall second
  double wait_for_reader = 0.0;     // s to wait for a reader on every replayed topic; 0 = none
  bool partial = false;             // play the readable part of a cut or corrupt recording
};

struct ReplayResult {
  std::vector<std::string> topics;
  std::vector<std::uint64_t> counts;  // samples written per topic
  std::uint64_t undecodable = 0;      // samples that are not of their topic's type (skipped)
  std::string reason;                 // why nothing (or not everything) was replayed
  bool ok() const { return reason.empty(); }
};

// Reads the whole recording first: a file that is not a recording, a cut or corrupt one (unless
// `partial`), a topic of another type or schema version, or a topic asked for and not recorded
// is refused with the reason, before anything is written.
ReplayResult replay_recording(const ReplayOptions& options, std::ostream& log);

}  // namespace helix::record
