// Sensor-sample-to-estimate latency of helix-estimator over DDS on loopback: this process
// publishes the sensor samples of a simulated flight (helix-sim's conversions, real-time mode:
// no SimClock) and times each IMU sample's write to the arrival of the StateEstimate stamped
// with it, one sample in flight at a time. Prints p50, p99 and the maximum.
// Run: helix_bench_estimator_service [samples] (default 3000).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "common_convert.hpp"
#include "estimator_flight.hpp"
#include "helix_dds/endpoints.hpp"
#include "process.hpp"
#include "service_latency.hpp"
#include "vehiclePubSubTypes.h"
#include "vehicle_convert.hpp"

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
namespace hc = helix::convert;
namespace hd = helix::dds;

int main(int argc, char** argv) {
  const helix::bench::ServiceBench bench(argc, argv, 3000, 161);
  const helix::estimator::test::Recording flight = helix::estimator::test::record_flight(
      helix::sim::SimConfig{}, helix::estimator::EstimatorConfig{},
      helix::evaluation::manoeuvring_scenario(), bench.count * 0.02 + 1.0);
  helix::test::Process estimator({HELIX_ESTIMATOR_PATH}, bench.env);
  hd::Participant participant = helix::bench::participant_on(bench.domain, "estimator-bench");
  hd::Writer<helix::ImuSamplePubSubType> imu(participant, helix::TOPIC_IMU);
  hd::Writer<helix::GnssSamplePubSubType> gnss(participant, helix::TOPIC_GNSS);
  hd::Writer<helix::HeadingSamplePubSubType> heading(participant, helix::TOPIC_HEADING);
  hd::Writer<helix::AirDataSamplePubSubType> air_data(participant, helix::TOPIC_AIR_DATA);
  hd::Reader<helix::StateEstimatePubSubType> estimates(participant, helix::TOPIC_STATE_ESTIMATE);
  if (!imu.wait_for_matched(1, 30s) || !estimates.wait_for_matched(1, 30s) ||
      !gnss.wait_for_matched(1, 30s)) {
    std::printf("helix_bench_estimator_service: helix-estimator did not match\n%s",
                estimator.output().c_str());
    return 1;
  }
  std::this_thread::sleep_for(300ms);
  const std::string id = "lynx-1";
  const auto& sensors = helix::sim::SimConfig{}.sensors;
  std::uint64_t seq[4] = {0, 0, 0, 0};
  std::vector<double> latency;
  helix::StateEstimate e;
  for (const auto& step : flight.steps) {
    if (latency.size() >= bench.count) break;
    const auto& f = step.frame;
    if (f.heading.valid) heading.write(hc::to_idl(f.heading, id, seq[2]++, sensors.heading));
    if (f.air_data.valid) air_data.write(hc::to_idl(f.air_data, id, seq[3]++, 0.0));
    if (f.gnss.valid) gnss.write(hc::to_idl(f.gnss, id, seq[1]++, sensors.gnss, {}));
    if (!f.imu.valid) continue;
    const helix::Time stamp = hc::to_idl_time(f.imu.time);
    const auto start = Clock::now();
    imu.write(hc::to_idl(f.imu, id, seq[0]++));
    bool answered = false;
    while (!answered && Clock::now() - start < 2s) {
      if (estimates.take(e, 100ms) && e.stamp().sec() == stamp.sec() &&
          e.stamp().nanosec() == stamp.nanosec()) {
        answered = true;
      }
    }
    if (!answered) {
      std::printf("no estimate for the IMU sample at %.2f s\n", f.imu.time);
      return 1;
    }
    latency.push_back(std::chrono::duration<double>(Clock::now() - start).count() * 1e6);
  }
  const helix::bench::Percentiles p = helix::bench::percentiles(latency);
  std::printf(
      "IMU sample -> StateEstimate over DDS (loopback, %zu samples, last status %d): p50 "
      "%.0f us, p99 %.0f us, max %.0f us\n",
      p.count, static_cast<int>(e.status()), p.p50, p.p99, p.max);
  estimator.terminate();
  return estimator.wait(10s) == 0 ? 0 : 1;
}
