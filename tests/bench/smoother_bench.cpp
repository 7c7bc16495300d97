// Google Benchmark of the path smoother (section III): planning time per way-point over random
// missions, median and worst case, with the allocation count of plan(), against a plain
// kinematic fillet smoother (constant-radius arcs) as the baseline ratio.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "kinematics/angle.hpp"
#include "smoother/fillet.hpp"
#include "smoother/kinematic_library.hpp"
#include "smoother/mission_file.hpp"
#include "smoother/smoother.hpp"

namespace helix::smoother {
namespace {

using Clock = std::chrono::steady_clock;

// Missions like the property test's: 3-8 way-points, turns of 5-175 degrees both ways, climbs
// and descents, close and far way-points, speed changes.
std::vector<MissionFile> random_missions(int count) {
  std::mt19937_64 rng(20070611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double speeds[] = {20.0, 30.0, 40.0};
  std::vector<MissionFile> missions;
  for (int i = 0; i < count; ++i) {
    MissionFile m;
    const int n = 3 + static_cast<int>(unit(rng) * 6);
    double chi = unit(rng) * kinematics::kTwoPi;
    Vec3d w = Vec3d::Zero();
    m.waypoints_ned.push_back(w);
    for (int r = 0; r + 1 < n; ++r) {
      if (r > 0) {
        const bool left = unit(rng) < 0.5;
        const double turn = (5.0 + 170.0 * unit(rng)) * kinematics::kPi / 180;
        chi += left ? turn : -turn;
      }
      const double length = unit(rng) < 0.3 ? 150 + 250 * unit(rng) : 400 + 2600 * unit(rng);
      const double dz = unit(rng) < 0.4 ? (unit(rng) < 0.5 ? -1 : 1) * (10 + 70 * unit(rng)) : 0.0;
      w += Vec3d(length * std::cos(chi), length * std::sin(chi), dz);
      m.waypoints_ned.push_back(w);
      m.speeds.push_back(unit(rng) < 0.3 ? speeds[int(unit(rng) * 3) % 3]
                                         : (r == 0 ? 30.0 : m.speeds.back()));
    }
    m.initial_speed = unit(rng) < 0.3 ? speeds[int(unit(rng) * 3) % 3] : m.speeds[0];
    m.final_speed = unit(rng) < 0.3 ? speeds[int(unit(rng) * 3) % 3] : m.speeds.back();
    missions.push_back(std::move(m));
  }
  return missions;
}

const library::MotionLibrary& bench_library() {
  static const library::MotionLibrary lib = build_kinematic_library({});
  return lib;
}

const std::vector<MissionFile>& bench_missions() {
  static const std::vector<MissionFile> missions = random_missions(2000);
  return missions;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The fastest of `repeats` timings of f(), in ns (the minimum filters preemption by the other
// processes sharing the machine; the worst case is then the worst mission, not the worst tick).
template <class F>
double time_ns(F&& f, int repeats) {
  double best = 1e300;
  for (int k = 0; k < repeats; ++k) {
    const auto start = Clock::now();
    f();
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    best = std::min(best, ns);
  }
  return best;
}

// Per way-point times of the smoother and the fillet over every mission both can plan.
void BM_PlanPerWaypoint(benchmark::State& state) {
  const auto& missions = bench_missions();
  Smoother smoother(bench_library());
  std::vector<FilletArc> arcs(16);
  PlanOptions options;
  options.sample = false;
  options.strategy = state.range(0) ? Strategy::kMinimumDeviation : Strategy::kMinimumTime;
  std::vector<double> plan_ns;
  std::vector<double> fillet_ns;
  long allocations = 0;
  long planned = 0;
  for (auto _ : state) {
    plan_ns.clear();
    fillet_ns.clear();
    planned = 0;
    for (const MissionFile& m : missions) {
      const Mission mission = m.mission();
      const long before = helix::test::allocation_count();
      bool ok = false;
      const double t_plan = time_ns([&] { ok = smoother.plan(mission, options).ok(); }, 5);
      allocations += helix::test::allocation_count() - before;
      FilletResult fillet;
      const double t_fillet = time_ns(
          [&] {
            fillet = plan_fillet(m.waypoints_ned, m.speeds, 30.0 * kinematics::kPi / 180, arcs);
            benchmark::DoNotOptimize(fillet);
          },
          5);
      if (!ok) continue;
      ++planned;
      const double n = static_cast<double>(m.waypoints_ned.size());
      plan_ns.push_back(t_plan / n);
      fillet_ns.push_back(t_fillet / n);
    }
  }
  const double plan_median = median(plan_ns);
  const double fillet_median = median(fillet_ns);
  state.counters["median_ns_per_waypoint"] = plan_median;
  state.counters["worst_ns_per_waypoint"] = *std::max_element(plan_ns.begin(), plan_ns.end());
  state.counters["fillet_median_ns_per_waypoint"] = fillet_median;
  state.counters["fillet_ratio"] = plan_median / fillet_median;
  state.counters["allocations"] = static_cast<double>(allocations);
  state.counters["missions_planned"] = static_cast<double>(planned);
  state.counters["missions"] = static_cast<double>(missions.size());
}
BENCHMARK(BM_PlanPerWaypoint)
    ->ArgName("deviation")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The section IV-C reference mission, planned and sampled at 10 Hz.
void BM_PlanReferenceMissionSampled(benchmark::State& state) {
  const std::vector<Vec3d> w = {Vec3d(0, 0, 0), Vec3d(1500, 0, -30), Vec3d(1500, 1000, -30),
                                Vec3d(0, 1000, 0)};
  const std::vector<double> speeds = {30, 30, 30};
  Mission mission;
  mission.waypoints_ned = w;
  mission.speeds = speeds;
  mission.initial_speed = 20;
  mission.final_speed = 20;
  Smoother smoother(bench_library());
  PlanOptions options;
  options.mode = static_cast<PlanningMode>(state.range(0));
  const long before = helix::test::allocation_count();
  for (auto _ : state) {
    const PlanStatus& status = smoother.plan(mission, options);
    benchmark::DoNotOptimize(status.ok());
  }
  state.counters["allocations"] = static_cast<double>(helix::test::allocation_count() - before);
  state.counters["samples"] = static_cast<double>(smoother.samples().size());
}
BENCHMARK(BM_PlanReferenceMissionSampled)
    ->ArgName("mode")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace helix::smoother
