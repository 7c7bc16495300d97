// `helix dds ping`: a loopback check of the DDS set-up (profiles, domain, transport):
// heartbeats written and read back through the middleware, with their latency.
// `helix dds monitor`: prints the heartbeats of every service on the domain, and LOST for a
// service silent for kLostAfter (its 1 Hz heartbeat missed twice and a half).
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "enum_names.hpp"
#include "health.h"
#include "healthPubSubTypes.h"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/environment.hpp"
#include "helix_dds/qos_profiles.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/topic_catalog.hpp"

namespace helix::cli {

namespace {

struct DdsOptions {
  helix::dds::DdsCliOptions dds;
  std::string writer_profile = helix::dds::writer_profile(helix::dds::TopicClass::kHealth);
  std::string reader_profile = helix::dds::reader_profile(helix::dds::TopicClass::kHealth);
  int count = 5;
  double duration = 5.0;
  bool json = false;
};

void run_ping(const DdsOptions& o) {
  if (o.count < 1 || o.count > 10000) {
    throw CliError("--count must be in 1..10000");
  }
  helix::dds::Participant participant(helix::dds::participant_options(o.dds, "helix-cli/dds-ping"));
  const std::string topic(helix::dds::kPingTopic);
  helix::dds::Writer<helix::HealthPubSubType> writer(participant, topic, o.writer_profile);
  helix::dds::Reader<helix::HealthPubSubType> reader(participant, topic, o.reader_profile);
  if (!writer.wait_for_matched(1, std::chrono::seconds(5))) {
    throw CliError("writer and reader did not match within 5 s on domain " +
                   std::to_string(participant.domain_id()));
  }
  std::vector<double> latency_us;
  helix::Health sample;
  sample.schema_version(helix::SCHEMA_VERSION);
  sample.service("helix-dds-ping");
  for (int i = 0; i < o.count; ++i) {
    sample.sequence_number(static_cast<uint64_t>(i));
    const auto start = std::chrono::steady_clock::now();
    writer.write(sample);
    helix::Health received;
    if (!reader.take(received, std::chrono::seconds(2))) {
      throw CliError("sample " + std::to_string(i) + " did not come back within 2 s");
    }
    if (received.sequence_number() != static_cast<uint64_t>(i)) {
      throw CliError("sample " + std::to_string(i) + " came back as " +
                     std::to_string(received.sequence_number()));
    }
    latency_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
  }
  std::sort(latency_us.begin(), latency_us.end());
  const double median = latency_us[latency_us.size() / 2];
  if (o.json) {
    std::cout << nlohmann::json{{"domain_id", participant.domain_id()},
                                {"samples", o.count},
                                {"median_us", median},
                                {"max_us", latency_us.back()}}
                     .dump(2)
              << '\n';
  } else {
    std::cout << "domain " << participant.domain_id() << ": " << o.count
              << " samples written and read back; latency median " << std::fixed
              << std::setprecision(0) << median << " us, max " << latency_us.back() << " us\n";
  }
}

// A service whose heartbeat (1 Hz) has not come for this long is reported LOST: detected 1.5 to
// 2.5 s after it died, whatever its DDS participant lease (5 s) says.
constexpr std::chrono::milliseconds kLostAfter{2500};

void print_health(const helix::Health& health, bool json) {
  if (json) {
    std::cout << nlohmann::json{{"service", health.service()},
                                {"host", health.host()},
                                {"pid", health.pid()},
                                {"state", helix::convert::health_state_name(health.state())},
                                {"last_error", health.last_error()},
                                {"sequence_number", health.sequence_number()}}
                     .dump()
              << std::endl;
  } else {
    std::cout << health.service() << " on " << health.host() << " pid " << health.pid() << ": "
              << helix::convert::health_state_name(health.state()) << " #"
              << health.sequence_number()
              << (health.last_error().empty() ? "" : " (" + health.last_error() + ")") << std::endl;
  }
}

void print_lost(const std::string& service, double silent_s, bool json) {
  if (json) {
    std::cout
        << nlohmann::json{{"service", service}, {"state", "LOST"}, {"silent_s", silent_s}}.dump()
        << std::endl;
  } else {
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << silent_s;
    std::cout << service << ": LOST (no heartbeat for " << s.str() << " s)" << std::endl;
  }
}

void run_monitor(const DdsOptions& o) {
  using Clock = std::chrono::steady_clock;
  helix::dds::block_shutdown_signals();
  helix::dds::Participant participant(
      helix::dds::participant_options(o.dds, "helix-cli/dds-monitor"));
  helix::dds::Reader<helix::HealthPubSubType> reader(participant, std::string(helix::TOPIC_HEALTH),
                                                     o.reader_profile);
  const auto deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<long>(o.duration * 1000.0));
  struct Seen {
    Clock::time_point last;
    bool stopping = false;
    bool lost = false;
  };
  std::map<std::string, Seen> seen;
  helix::Health health;
  while (Clock::now() < deadline && !helix::dds::wait_for_shutdown(std::chrono::milliseconds(0))) {
    if (reader.take(health, std::chrono::milliseconds(100))) {
      print_health(health, o.json);
      seen[health.service().to_string()] = {Clock::now(),
                                            health.state() == helix::HEALTH_STATE_STOPPING, false};
    }
    const auto now = Clock::now();
    for (auto& [service, s] : seen) {
      if (!s.lost && !s.stopping && now - s.last > kLostAfter) {
        s.lost = true;
        print_lost(service, std::chrono::duration<double>(now - s.last).count(), o.json);
      }
    }
  }
}

void add_common(CLI::App* cmd, DdsOptions& o) {
  helix::dds::add_dds_options(*cmd, o.dds);
  cmd->add_option("--reader-profile", o.reader_profile, "Data-reader profile name");
  cmd->add_flag("--json", o.json, "JSON output");
}

}  // namespace

void add_dds_command(CLI::App& app) {
  auto* dds = app.add_subcommand("dds", "Check and watch the DDS set-up");
  dds->require_subcommand(1);
  auto options = std::make_shared<DdsOptions>();
  auto* ping = dds->add_subcommand("ping", "Write heartbeats and read them back (loopback)");
  add_common(ping, *options);
  ping->add_option("--writer-profile", options->writer_profile, "Data-writer profile name");
  ping->add_option("--count", options->count, "Number of samples");
  ping->callback([options] { run_ping(*options); });
  auto* monitor = dds->add_subcommand("monitor", "Print every service's heartbeats");
  add_common(monitor, *options);
  monitor->add_option("--duration", options->duration, "Seconds to watch");
  monitor->callback([options] { run_monitor(*options); });
}

}  // namespace helix::cli
