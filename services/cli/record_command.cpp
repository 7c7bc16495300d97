// `helix record` (every topic of a run into a recording, docs/recording.md), `helix record info
// FILE` (topics, counts, time span) and `helix record export FILE --out DIR` (CSV per topic and
// flight.csv, the columns of `helix controller fly --trace`).
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "helix_dds/cli_options.hpp"
#include "recorder.hpp"
#include "recording_export.hpp"

namespace helix::cli {
namespace {

struct RecordOptions {
  dds::DdsCliOptions dds;
  std::string out;
  bool force = false;  // --force: an existing --out is replaced
  bool no_foxglove = false;
  std::vector<std::string> topics;
  double duration = 0.0;
  std::string vehicle_id;
  std::string file;
  std::string out_dir;
};

void run_record(const RecordOptions& o) {
  if (o.out.empty()) {
    throw CliError("record: --out FILE is required");
  }
  if (o.duration < 0.0) {
    throw CliError("record: --duration must be >= 0");
  }
  record::RecorderOptions ro;
  ro.participant = dds::participant_options(o.dds, "helix-cli/record");
  ro.out = o.out;
  ro.replace = o.force;
  ro.topics = o.topics;
  ro.duration = o.duration;
  ro.foxglove = !o.no_foxglove;
  ro.vehicle_id = o.vehicle_id;
  const record::RecorderResult r = record::record_topics(ro, std::cout);
  if (!r.ok()) {
    throw CliError(r.reason);
  }
  std::cout << "recorded " << r.records << " samples (" << r.bytes << " bytes) in " << std::fixed
            << std::setprecision(2) << r.wall_time << " s to " << o.out << '\n';
  for (std::size_t i = 0; i < r.topics.size(); ++i) {
    if (r.counts[i] > 0) {
      std::cout << "  " << r.topics[i] << ": " << r.counts[i] << '\n';
    }
  }
  if (r.encode_failures > 0) {
    std::cout << "warning: " << r.encode_failures << " samples could not be re-encoded\n";
  }
}

void run_info(const RecordOptions& o) {
  const record::RecordingInfo info = record::recording_info(o.file);
  if (!info.ok()) {
    throw CliError(info.reason);
  }
  const double start = info.header.start_ns * 1e-9;
  std::cout << o.file << ": domain " << info.header.domain_id << ", " << info.records << " samples";
  if (info.records > 0) {
    std::cout << " from " << std::fixed << std::setprecision(3) << info.first_ns * 1e-9 - start
              << " s to " << info.last_ns * 1e-9 - start << " s after the start ("
              << (info.last_ns - info.first_ns) * 1e-9 << " s)";
  }
  std::cout << "\n| topic | type | schema | samples | bytes | first [s] | last [s] |\n"
               "|---|---|---|---|---|---|---|\n";
  for (const record::TopicSummary& t : info.topics) {
    std::cout << "| " << t.topic.name << " | " << t.topic.type << " | " << t.topic.schema_version
              << " | " << t.count << " | " << t.bytes << " | ";
    if (t.count > 0) {
      std::cout << std::setprecision(3) << t.first_ns * 1e-9 - start << " | "
                << t.last_ns * 1e-9 - start << " |\n";
    } else {
      std::cout << "- | - |\n";
    }
  }
  if (!info.warning.empty()) {
    std::cout << "warning: " << info.warning << '\n';
  }
}

void run_export(const RecordOptions& o) {
  const record::ExportResult r = record::export_recording(o.file, o.out_dir, o.vehicle_id);
  for (const std::string& w : r.warnings) {
    std::cerr << "warning: " << w << '\n';
  }
  if (!r.ok()) {
    throw CliError(r.reason);
  }
  std::cout << "exported vehicle " << r.vehicle_id << " to " << o.out_dir << ":\n";
  for (const record::ExportedFile& f : r.files) {
    std::cout << "  " << f.path << ": " << f.rows << " rows\n";
  }
}

}  // namespace

void add_record_command(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  auto* rec = app.add_subcommand(
      "record", "Record every topic of a run (docs/recording.md); info | export read a recording");
  dds::add_dds_options(*rec, o->dds);
  rec->add_option("--out", o->out,
                  "Recording file to write (required; never replaced unless --force)");
  rec->add_flag("--force", o->force, "Replace the --out file if it exists");
  rec->add_option("--topics", o->topics, "Topics to record, comma-separated (default: all)")
      ->delimiter(',');
  rec->add_option("--duration", o->duration, "Seconds to record (default: until SIGINT/SIGTERM)");
  rec->add_flag(
      "--no-foxglove", o->no_foxglove,
      "Leave out the channels Foxglove's 3-D panel draws (foxglove/tf, foxglove/planned_path, "
      "foxglove/flown_path)");
  rec->add_option("--vehicle-id", o->vehicle_id,
                  "Only this vehicle's samples of the per-vehicle topics (default: all)");
  rec->require_subcommand(0, 1);
  auto* info = rec->add_subcommand("info", "Topics, sample counts and time span of a recording");
  info->add_option("file", o->file, "Recording file")->required();
  info->callback([o] { run_info(*o); });
  auto* exp = rec->add_subcommand(
      "export", "Decode a recording's flight topics into CSV files (and flight.csv)");
  exp->add_option("file", o->file, "Recording file")->required();
  exp->add_option("--out", o->out_dir, "Directory for the CSV files")->required();
  exp->add_option("--vehicle-id", o->vehicle_id, "Vehicle to export (default: the only one)");
  exp->callback([o] { run_export(*o); });
  rec->callback([o, rec] {
    if (rec->get_subcommands().empty()) {
      run_record(*o);
    }
  });
}

}  // namespace helix::cli
