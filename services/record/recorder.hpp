// `helix record`: one participant, a tap per topic of the contract (helix_dds/topic_tap.hpp), every
// valid sample appended to a recording (recording_format.hpp) as it arrives, flushed regularly;
// stops after a duration or on SIGINT/SIGTERM and closes the file cleanly. Reports on helix/health
// as "helix-record/<vehicle id or all>" (OK once every reader exists), so a launcher can start it
// before the services whose first samples it must not miss.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "helix_dds/participant.hpp"

namespace helix::record {

struct RecorderOptions {
  dds::ParticipantOptions participant;
  std::string out;                  // recording file (new, unless replace)
  bool replace = false;             // an existing `out` is replaced
  std::vector<std::string> topics;  // names ("helix/imu" or "imu"); empty = every catalog topic
  double duration = 0.0;            // s of wall time; 0 = until SIGINT/SIGTERM
  std::string vehicle_id;           // non-empty: per-vehicle topics only for this vehicle
  double flush_period = 0.2;        // s between flushes of the file
  bool foxglove = true;  // also Foxglove's channels (foxglove_channels.hpp), when recording all
};

struct RecorderResult {
  std::vector<std::string> topics;
  std::vector<std::uint64_t> counts;  // records per topic
  std::uint64_t records = 0, bytes = 0, encode_failures = 0;
  double wall_time = 0.0;  // s recorded
  std::string reason;      // why recording failed (file, DDS); empty when it stopped cleanly
  bool ok() const { return reason.empty(); }
};

// Blocks SIGINT/SIGTERM in the calling thread first (call it before any DDS participant exists in
// the process), prints "recording N topics to FILE" on `log` once ready, then records.
RecorderResult record_topics(const RecorderOptions& options, std::ostream& log);

}  // namespace helix::record
