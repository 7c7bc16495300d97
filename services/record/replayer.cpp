#include "replayer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "common.h"
#include "helix_dds/errors.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/topic_catalog.hpp"
#include "helix_dds/topic_injector.hpp"
#include "recording_format.hpp"

namespace helix::record {

namespace {

using Clock = std::chrono::steady_clock;

// The recorded topics to play (indexes into the header's topics), checked against the catalog.
std::vector<std::size_t> selected(const RecordingHeader& header,
                                  const std::vector<std::string>& names, std::string& reason) {
  std::vector<std::size_t> picked;
  const std::string prefix = helix::TOPIC_PREFIX;
  for (const std::string& name : names) {
    const std::string full = name.rfind(prefix, 0) == 0 ? name : prefix + name;
    const auto at = std::find_if(header.topics.begin(), header.topics.end(),
                                 [&](const RecordingTopic& t) { return t.name == full; });
    if (at == header.topics.end()) {
      reason = "topic '" + full + "' is not in the recording";
      return {};
    }
    picked.push_back(static_cast<std::size_t>(at - header.topics.begin()));
  }
  if (names.empty()) {  // every topic of the contract (not the recorder's Foxglove channels)
    for (std::size_t i = 0; i < header.topics.size(); ++i) {
      const auto catalog = dds::topic_catalog();
      const bool helix = std::any_of(catalog.begin(), catalog.end(), [&](const dds::TopicInfo& c) {
        return c.name == header.topics[i].name;
      });
      if (helix) picked.push_back(i);
    }
  }
  for (const std::size_t i : picked) {
    const RecordingTopic& t = header.topics[i];
    try {
      const dds::TopicInfo& info = dds::topic_info(t.name);
      if (info.type != t.type || t.schema_version != helix::SCHEMA_VERSION) {
        reason = "topic '" + t.name + "' was recorded as " + t.type + " schema version " +
                 std::to_string(t.schema_version) + "; this helix writes " +
                 std::string(info.type) + " schema version " +
                 std::to_string(helix::SCHEMA_VERSION);
        return {};
      }
    } catch (const dds::DdsError& e) {
      reason = std::string("recorded topic: ") + e.what();
      return {};
    }
  }
  return picked;
}

}  // namespace

ReplayResult replay_recording(const ReplayOptions& options, std::ostream& log) {
  ReplayResult result;
  RecordingReader reader(options.recording);
  if (!reader.ok()) {
    result.reason = reader.reason;
    return result;
  }
  const std::vector<std::size_t> picked = selected(reader.header(), options.topics, result.reason);
  if (!result.ok()) {
    result.reason = options.recording + ": " + result.reason;
    return result;
  }
  std::vector<int> slot(reader.header().topics.size(), -1);  // header topic -> writer index
  std::vector<dds::TopicInfo> infos;
  for (const std::size_t i : picked) {
    slot[i] = static_cast<int>(infos.size());
    infos.push_back(dds::topic_info(reader.header().topics[i].name));
    result.topics.push_back(reader.header().topics[i].name);
  }
  result.counts.assign(infos.size(), 0);
  std::vector<Record> records;
  for (Record r; reader.next(r);) {
    if (slot[r.topic] >= 0) records.push_back(std::move(r));
  }
  if (!reader.warning.empty()) {
    if (!options.partial) {
      result.reason = reader.warning + " (--partial plays the samples before it)";
      return result;
    }
    log << "helix-replay: " << reader.warning << "; playing the " << records.size()
        << " samples before it" << std::endl;
  }
  std::stable_sort(records.begin(), records.end(),
                   [](const Record& a, const Record& b) { return a.receive_ns < b.receive_ns; });

  dds::Participant participant(options.participant);
  dds::TopicInjectors writers(participant, infos);
  dds::HealthReporter health(participant, "helix-replay/recording", "");
  if (options.wait_for_reader > 0.0) {
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(options.wait_for_reader));
    for (;;) {
      const std::vector<int> matched = writers.matched_readers();
      std::string missing;
      for (std::size_t i = 0; i < matched.size(); ++i) {
        if (matched[i] == 0) missing += (missing.empty() ? "" : ", ") + result.topics[i];
      }
      if (missing.empty()) break;
      if (Clock::now() >= deadline || dds::wait_for_shutdown(std::chrono::milliseconds(50))) {
        result.reason = "no reader matched within " + std::to_string(options.wait_for_reader) +
                        " s on " + missing;
        health.set_state(helix::HEALTH_STATE_ERROR, result.reason);
        return result;
      }
    }
    // A reader matches the writer a moment after the writer matched it; a volatile reader drops
    // what arrived before.
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  health.set_state(helix::HEALTH_STATE_OK);
  log << "replaying " << records.size() << " samples of " << infos.size() << " topics from '"
      << options.recording << "' on domain " << participant.domain_id() << std::endl;
  const auto start = Clock::now();
  const std::int64_t t0 = records.empty() ? 0 : records.front().receive_ns;
  for (const Record& r : records) {
    if (dds::wait_for_shutdown(std::chrono::milliseconds(0))) break;
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                    1e-9 * static_cast<double>(r.receive_ns - t0) / options.rate_factor)));
    const auto topic = static_cast<std::size_t>(slot[r.topic]);
    if (writers.write(topic, r.payload)) {
      ++result.counts[topic];
    } else {
      ++result.undecodable;
    }
  }
  writers.wait_for_acknowledgments(std::chrono::seconds(2));
  health.set_state(helix::HEALTH_STATE_STOPPING);
  return result;
}

}  // namespace helix::record
