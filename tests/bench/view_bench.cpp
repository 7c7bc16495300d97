// helix-view's model (services/view/view_model.hpp): what one period of a lock-step flight costs
// the service (at 26x real time a 50 ms period brings about 65 states and 65 tracking statuses,
// then the page's update is made), and the snapshot a page gets on connecting to an hour-long
// flight (the flown path and series at their bound, kMaxPoints each).
#include <benchmark/benchmark.h>

#include "view_model.hpp"

namespace {

using helix::view::ViewModel;

helix::VehicleState state_at(long long k) {
  helix::VehicleState s;
  s.vehicle_id("lynx-1");
  s.stamp().sec(static_cast<int>(k / 50));
  s.stamp().nanosec(static_cast<unsigned>((k % 50) * 20000000));
  s.r_ned().x(0.4 * static_cast<double>(k));
  s.attitude_quaternion().w(1.0);
  return s;
}

helix::TrackingStatus status_at(long long k) {
  helix::TrackingStatus t;
  t.vehicle_id("lynx-1");
  t.stamp() = state_at(k).stamp();
  t.control_mode(helix::CONTROL_MODE_TRACKING);
  t.load_factor(1.0);
  return t;
}

// One 50 ms period at 26x real time: 65 states and statuses taken, then the update made.
void BM_ViewPeriodOfALockStepFlight(benchmark::State& bench) {
  ViewModel model("lynx-1");
  long long k = 0;
  std::size_t bytes = 0;
  for (auto _ : bench) {
    for (int i = 0; i < 65; ++i, ++k) {
      model.take(state_at(k));
      model.take(status_at(k));
    }
    for (const auto& e : model.updates()) bytes += e.data.size();
  }
  bench.counters["bytes_per_period"] =
      benchmark::Counter(static_cast<double>(bytes) / static_cast<double>(bench.iterations()));
}
BENCHMARK(BM_ViewPeriodOfALockStepFlight)->Unit(benchmark::kMicrosecond);

// A page connecting to an hour-long flight: the snapshot with both series at their bound.
void BM_ViewSnapshotOfAnHour(benchmark::State& bench) {
  ViewModel model("lynx-1");
  for (long long k = 0; k < 3600LL * 50; ++k) {
    model.take(state_at(k));
    model.take(status_at(k));
  }
  std::size_t bytes = 0;
  for (auto _ : bench) {
    for (const auto& e : model.snapshot()) bytes += e.data.size();
  }
  bench.counters["points"] = static_cast<double>(model.flown_points());
  bench.counters["bytes"] =
      benchmark::Counter(static_cast<double>(bytes) / static_cast<double>(bench.iterations()));
}
BENCHMARK(BM_ViewSnapshotOfAnHour)->Unit(benchmark::kMillisecond);

}  // namespace
