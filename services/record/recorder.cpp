#include "recorder.hpp"

#include <chrono>

#include "common.h"
#include "foxglove_channels.hpp"
#include "helix_dds/errors.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/topic_catalog.hpp"
#include "helix_dds/topic_tap.hpp"
#include "helix_dds/wall_clock.hpp"
#include "idl_schema.hpp"
#include "recording_format.hpp"

namespace helix::record {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<dds::TopicInfo> selected_topics(const std::vector<std::string>& names) {
  std::vector<dds::TopicInfo> topics;
  if (names.empty()) {
    for (const dds::TopicInfo& info : dds::topic_catalog()) {
      if (info.name != dds::kPingTopic) topics.push_back(info);
    }
    return topics;
  }
  const std::string prefix = helix::TOPIC_PREFIX;
  for (const std::string& name : names) {
    const std::string full = name.rfind(prefix, 0) == 0 ? name : prefix + name;
    topics.push_back(dds::topic_info(full));  // DdsError naming an unknown topic
  }
  return topics;
}

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

RecorderResult record_topics(const RecorderOptions& options, std::ostream& log) {
  dds::block_shutdown_signals();
  RecorderResult result;
  std::vector<dds::TopicInfo> topics;
  try {
    topics = selected_topics(options.topics);
  } catch (const dds::DdsError& e) {
    result.reason = e.what();
    return result;
  }
  RecordingHeader header;
  header.start_ns = wall_ns();
  header.domain_id = static_cast<std::uint32_t>(options.participant.domain_id);
  for (const dds::TopicInfo& t : topics) {
    header.topics.push_back(
        {std::string(t.name), std::string(t.type), helix::SCHEMA_VERSION, idl_schema(t.type)});
    result.topics.emplace_back(t.name);
  }
  const std::size_t derived = header.topics.size();  // Foxglove's channels follow helix's
  const bool foxglove_channels = options.foxglove && options.topics.empty();
  if (foxglove_channels) {
    for (RecordingTopic& t : FoxgloveChannels::topics()) {
      result.topics.push_back(t.name);
      header.topics.push_back(std::move(t));
    }
  }
  result.counts.assign(header.topics.size(), 0);
  RecordingWriter writer(options.out, header, options.replace);
  if (!writer.ok()) {
    result.reason = writer.reason;
    return result;
  }
  dds::Participant participant(options.participant);
  dds::TopicTaps taps(participant, topics, options.vehicle_id);
  dds::HealthReporter health(
      participant,
      "helix-record/" + (options.vehicle_id.empty() ? std::string("all") : options.vehicle_id),
      options.vehicle_id);
  health.set_state(helix::HEALTH_STATE_OK);
  log << "recording " << topics.size() << " topics to " << options.out << std::endl;

  std::vector<int> matched(topics.size(), 0);
  const auto started = Clock::now();
  auto last_flush = started;
  const auto flush_period = std::chrono::duration<double>(options.flush_period);
  FoxgloveChannels foxglove;
  const auto append = [&](std::size_t topic, std::int64_t receive_ns, std::int64_t source_ns,
                          std::span<const std::uint8_t> cdr) {
    if (writer.append(static_cast<std::uint32_t>(topic), receive_ns, source_ns, cdr)) {
      ++result.counts[topic];
      ++result.records;
    }
  };
  const auto sink = [&](const dds::TappedSample& s) {
    append(s.topic, s.reception_ns, s.source_ns, s.cdr);
    if (foxglove_channels) {
      foxglove.take(topics[s.topic].name, s.cdr, s.reception_ns,
                    [&](std::size_t channel, const std::vector<std::uint8_t>& cdr) {
                      append(derived + channel, s.reception_ns, s.reception_ns, cdr);
                    });
    }
  };
  while (writer.ok() && !dds::wait_for_shutdown(std::chrono::milliseconds(0))) {
    const auto now = Clock::now();
    if (options.duration > 0.0 &&
        std::chrono::duration<double>(now - started).count() >= options.duration) {
      break;
    }
    taps.drain(std::chrono::milliseconds(20), sink);
    if (Clock::now() - last_flush >= flush_period) {
      writer.flush();
      last_flush = Clock::now();
      // Say when a topic's writers come and go: a launcher (or a test) starts a run once the
      // recorder has matched the writers it must not miss the first samples of.
      const std::vector<int> now_matched = taps.matched_writers();
      for (std::size_t i = 0; i < now_matched.size(); ++i) {
        if (now_matched[i] != matched[i]) {
          log << "writers on " << result.topics[i] << ": " << now_matched[i] << std::endl;
        }
      }
      matched = now_matched;
    }
  }
  taps.drain(std::chrono::milliseconds(0), sink);  // what arrived meanwhile
  writer.close();
  result.wall_time = std::chrono::duration<double>(Clock::now() - started).count();
  result.bytes = writer.bytes_written();
  result.encode_failures = taps.encode_failures();
  if (!writer.ok()) {
    result.reason = writer.reason;
    health.set_state(helix::HEALTH_STATE_ERROR, writer.reason);
  } else {
    health.set_state(helix::HEALTH_STATE_STOPPING);
  }
  return result;
}

}  // namespace helix::record
