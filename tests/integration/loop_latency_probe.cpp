// helix_loop_latency_probe VEHICLE SECONDS: the control loop's latency as the vehicle sees it.
// For every ActuatorCommand it receives, the StateEstimate the command was computed from (the
// command's estimate_stamp is the estimate's stamp) gives two figures, from DDS's own times:
// estimate written -> command written (the estimator-to-controller hop and the control law) and
// estimate written -> command received here (plus the controller-to-vehicle hop). Writers' and
// this reader's clocks must be one clock: processes of one host, network namespaces included.
// Prints "latency p50 A ms p99 B ms, received p50 C ms p99 D ms over N commands" after SECONDS
// (or SIGTERM); exit 3 when no command could be matched.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "controlPubSubTypes.h"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/shutdown.hpp"
#include "vehiclePubSubTypes.h"

namespace {

namespace hd = helix::dds;
using Clock = std::chrono::steady_clock;

std::uint64_t key(const helix::Time& t) {
  return static_cast<std::uint64_t>(t.sec()) * 1000000000ULL + t.nanosec();
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

int run(const std::string& vehicle_id, double seconds) {
  // Domain, QoS file and participant profile from the environment, as every service.
  hd::Participant participant(hd::participant_options(hd::DdsCliOptions{}, "loop-latency-probe"));
  hd::Reader<helix::StateEstimatePubSubType> estimates(participant, helix::TOPIC_STATE_ESTIMATE);
  hd::Reader<helix::ActuatorCommandPubSubType> commands(participant, helix::TOPIC_ACTUATOR_COMMAND);
  std::printf("latency probe ready\n");
  std::fflush(stdout);
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1e3));
  std::deque<std::pair<std::uint64_t, std::int64_t>> written;  // estimate stamp, source time
  std::vector<double> to_written, to_received;
  helix::StateEstimate estimate;
  helix::ActuatorCommand command;
  hd::SampleTimes times;
  while (Clock::now() < deadline) {
    bool any = false;
    while (estimates.take(estimate, &times)) {
      any = true;
      if (estimate.vehicle_id().to_string() != vehicle_id) continue;
      written.emplace_back(key(estimate.stamp()), times.source_ns);
      if (written.size() > 256) written.pop_front();
    }
    while (commands.take(command, &times)) {
      any = true;
      if (command.vehicle_id().to_string() != vehicle_id) continue;
      const auto it = std::find_if(written.rbegin(), written.rend(), [&](const auto& e) {
        return e.first == key(command.estimate_stamp());
      });
      if (it == written.rend()) continue;
      to_written.push_back(1e-6 * static_cast<double>(times.source_ns - it->second));
      to_received.push_back(1e-6 * static_cast<double>(times.reception_ns - it->second));
    }
    // The figures are DDS's write and reception times: polling every 2 ms does not change them.
    if (!any && hd::wait_for_shutdown(std::chrono::milliseconds(2))) break;
  }
  if (to_written.empty()) {
    std::printf("no command matched an estimate\n");
    return 3;
  }
  std::printf(
      "latency p50 %.3f ms p99 %.3f ms, received p50 %.3f ms p99 %.3f ms over %zu commands\n",
      percentile(to_written, 0.5), percentile(to_written, 0.99), percentile(to_received, 0.5),
      percentile(to_received, 0.99), to_written.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  hd::block_shutdown_signals();
  try {
    return run(argc > 1 ? argv[1] : "lynx-1", argc > 2 ? std::stod(argv[2]) : 30.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loop-latency-probe: %s\n", e.what());
    return 1;
  }
}
