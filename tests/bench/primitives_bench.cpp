// Google Benchmark of the offline solvers: one Ceres trim (24) (dense, 13 unknowns), the
// minimum-power trim (25), and one level -> turn maneuver (26) at 30 m/s with grid refinement,
// augmented Lagrangian and CVODE verification, and the same maneuver with IPOPT (when built with
// it).
#include <benchmark/benchmark.h>

#include <string>

#include "primitives/maneuver_solver.hpp"
#ifdef HELIX_WITH_IPOPT
#include "crosscheck/ipopt_grid_solver.hpp"
#endif
#include "primitives/trim_solver.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::primitives {
namespace {

const vehicle::VehicleParams& lynx() {
  static const vehicle::VehicleParams p =
      vehicle::load_vehicle_file(std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml");
  return p;
}

TrimRequest request(double speed, double climb, double turn) {
  TrimRequest r;
  r.condition.speed = speed;
  r.condition.climb_rate = climb;
  r.condition.turn_rate = turn;
  return r;
}

// Arg: speed in m/s (level flight; 0 = hover), cold start.
void BM_Trim(benchmark::State& state) {
  const TrimRequest r = request(static_cast<double>(state.range(0)), 0.0, 0.0);
  bool ok = false;
  for (auto _ : state) {
    const TrimSolution s = solve_trim(lynx(), r);
    ok = s.ok() && s.trim.report.residual < 1e-8;
    benchmark::DoNotOptimize(ok);
  }
  state.counters["ok"] = ok;
}
BENCHMARK(BM_Trim)->ArgName("V")->Arg(0)->Arg(20)->Arg(30)->Unit(benchmark::kMicrosecond);

void BM_TrimTurn30(benchmark::State& state) {
  const TrimRequest r = request(30.0, 0.0, 0.2);
  for (auto _ : state) benchmark::DoNotOptimize(solve_trim(lynx(), r));
}
BENCHMARK(BM_TrimTurn30)->Unit(benchmark::kMicrosecond);

void BM_MinPowerTrim30(benchmark::State& state) {
  const TrimRequest r = request(30.0, 0.0, 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(solve_min_power_trim(lynx(), r));
}
BENCHMARK(BM_MinPowerTrim30)->Unit(benchmark::kMicrosecond);

// Arg: max grid elements of the refinement. `solver`: the grid NLP's solver (empty: the
// augmented Lagrangian).
void maneuver_level_to_turn_30(benchmark::State& state, const GridNlpSolver& solver) {
  const library::Trim from = solve_trim(lynx(), request(30.0, 0.0, 0.0)).trim;
  const library::Trim to = solve_trim(lynx(), request(30.0, 0.0, 0.2)).trim;
  ManeuverOptions o;
  o.max_elements = static_cast<int>(state.range(0));
  o.max_elements_verification = o.max_elements;
  o.grid_solver = solver;
  ManeuverSolution s;
  for (auto _ : state) {
    s = solve_maneuver(lynx(), from, to, o);
    benchmark::DoNotOptimize(s);
  }
  const library::Maneuver& m = s.maneuver;
  state.counters["ok"] = s.ok();
  state.counters["dt_s"] = m.duration;
  state.counters["N"] = m.report.grid_elements;
  state.counters["outer"] = m.report.outer_iterations;
  state.counters["inner"] = m.report.iterations;
  state.counters["violation"] = m.report.constraint_violation;
  state.counters["pos_err_m"] = m.verification.position_error;
  state.counters["speed_err"] = m.verification.speed_error;
  state.counters["att_err"] = m.verification.attitude_error;
  state.counters["rate_err"] = m.verification.body_rate_error;
  state.counters["track_err"] = m.verification.track_error;
  state.counters["J_s"] = s.cost;
}

void BM_ManeuverLevelToTurn30(benchmark::State& state) { maneuver_level_to_turn_30(state, {}); }
BENCHMARK(BM_ManeuverLevelToTurn30)
    ->ArgName("max_elements")
    ->Arg(16)
    ->Arg(128)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

#ifdef HELIX_WITH_IPOPT
// The same maneuver with IPOPT on every grid (libcore/crosscheck): the cross-check's speed.
void BM_ManeuverLevelToTurn30Ipopt(benchmark::State& state) {
  maneuver_level_to_turn_30(state, crosscheck::ipopt_grid_solver());
}
BENCHMARK(BM_ManeuverLevelToTurn30Ipopt)
    ->ArgName("max_elements")
    ->Arg(16)
    ->Arg(128)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
#endif

}  // namespace
}  // namespace helix::primitives
