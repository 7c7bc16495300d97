// Google Benchmark of the state estimator (issue 11): the cost of update() per IMU sample (the
// prediction), per GNSS fix (fused 0.1 s in the past: retrodiction over 5 IMU periods, and on
// arrival for comparison), per heading and per air-data sample, on the samples of a simulated
// manoeuvring flight with the default sensors. Each benchmark times only its own calls
// (manual time), the rest of the stream being fed untimed between them.
#include <benchmark/benchmark.h>

#include <chrono>

#include "estimator_flight.hpp"

namespace helix::estimator {
namespace {

using Clock = std::chrono::steady_clock;

const test::Recording& flight() {
  static const test::Recording r = test::record_flight(sim::SimConfig{}, EstimatorConfig{},
                                                       evaluation::manoeuvring_scenario(), 60.0);
  return r;
}

enum class Timed { kImu, kGnss, kHeading, kAirData };

void run(benchmark::State& state, Timed timed, bool delayed) {
  EstimatorConfig config;
  config.delayed_fusion = delayed;
  Estimator e(config);
  const auto& steps = flight().steps;
  std::size_t k = 0;
  for (auto _ : state) {
    double seconds = -1.0;
    while (seconds < 0.0) {
      if (k == steps.size()) {  // start the flight over (untimed)
        e.reset();
        k = 0;
      }
      const test::Step& s = steps[k++];
      const auto timed_update = [&](bool valid, Timed which, const auto& sample) {
        if (!valid) return;
        if (which != timed || !e.initialised()) {
          e.update(sample);
          return;
        }
        const auto start = Clock::now();
        benchmark::DoNotOptimize(e.update(sample));
        seconds = std::chrono::duration<double>(Clock::now() - start).count();
      };
      timed_update(s.imu, Timed::kImu, s.imu_sample);
      timed_update(s.heading, Timed::kHeading, s.heading_sample);
      timed_update(s.air_data, Timed::kAirData, s.air_data_sample);
      timed_update(s.gnss, Timed::kGnss, s.gnss_sample);
      e.check(s.truth.time);
    }
    state.SetIterationTime(seconds);
  }
}

void BM_UpdatePerImuSample(benchmark::State& state) { run(state, Timed::kImu, true); }
void BM_UpdatePerGnssFixDelayed(benchmark::State& state) { run(state, Timed::kGnss, true); }
void BM_UpdatePerGnssFixOnArrival(benchmark::State& state) { run(state, Timed::kGnss, false); }
void BM_UpdatePerHeading(benchmark::State& state) { run(state, Timed::kHeading, true); }
void BM_UpdatePerAirData(benchmark::State& state) { run(state, Timed::kAirData, true); }

BENCHMARK(BM_UpdatePerImuSample)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdatePerGnssFixDelayed)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdatePerGnssFixOnArrival)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdatePerHeading)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdatePerAirData)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace helix::estimator
