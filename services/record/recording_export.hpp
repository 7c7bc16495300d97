// Reading a recording back (docs/recording.md): `helix record info` (topics, counts, time span)
// and `helix record export` (the samples of the topics a flight report needs, decoded with the
// generated types, as per-topic CSV files, plus flight.csv joined per sim step in the columns of
// `helix controller fly --trace`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "recording_format.hpp"

namespace helix::record {

struct TopicSummary {
  RecordingTopic topic;
  std::uint64_t count = 0, bytes = 0;      // records and payload bytes
  std::int64_t first_ns = 0, last_ns = 0;  // receive times of the first and last record
};

struct RecordingInfo {
  RecordingHeader header;
  std::vector<TopicSummary> topics;  // in the file's topic order
  std::uint64_t records = 0;
  std::int64_t first_ns = 0, last_ns = 0;  // receive times over all records (0 without records)
  std::string warning;                     // a truncated or corrupt tail (the reader's warning)
  std::string reason;                      // why the file cannot be read
  bool ok() const { return reason.empty(); }
};

RecordingInfo recording_info(const std::string& path);

struct ExportedFile {
  std::string path;
  std::uint64_t rows = 0;
};

struct ExportResult {
  std::string vehicle_id;  // the vehicle exported
  std::vector<ExportedFile> files;
  std::vector<std::string> warnings;  // samples skipped and why, a truncated tail, ...
  std::string reason;                 // why nothing could be exported
  bool ok() const { return reason.empty(); }
};

// Writes into `out_dir` (created): vehicle_state.csv, state_estimate.csv, tracking_status.csv,
// actuator_command.csv, planned_trajectory.csv (one row per goal sample of each plan) and
// flight.csv. `vehicle_id` empty: the one vehicle of the recording's vehicle_state samples (more
// than one is refused, naming them). Samples of another schema version or vehicle are skipped.
ExportResult export_recording(const std::string& path, const std::string& out_dir,
                              const std::string& vehicle_id);

}  // namespace helix::record
