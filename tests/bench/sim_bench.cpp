// Google Benchmark of libcore/sim: simulated seconds per wall-clock second (counter
// "x_real_time") at 50 Hz control from the Lynx 20 m/s level trim, for the model alone (ideal
// environment) under each integrator and with the paper's sensors, noise, turbulence and delays.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "sim/simulator.hpp"
#include "trim_point.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::sim {
namespace {

const vehicle::VehicleParams& lynx() {
  static const vehicle::VehicleParams p =
      vehicle::load_vehicle_file(std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml");
  return p;
}

const helix::test::TrimPoint& level_trim() {
  static const helix::test::TrimPoint t =
      helix::test::trim_point(lynx(), vehicle::FlightCondition{20.0, 0.0, 0.0, 100.0, 0.0});
  return t;
}

// Arg 0: cvode_bdf, 1: cvode_adams, 2: rk4 (4 substeps). Arg 1: 0 = constant trim controls,
// 1 = a new command every step (a 0.5 Hz, 0.005 rad B1 sine, as a closed loop would send).
// Arg 2: 0 = model alone (ideal_config), 1 = defaults (sensors, noise, turbulence, delays).
void BM_SimulatedSecond(benchmark::State& state) {
  SimConfig config = state.range(2) != 0 ? SimConfig{} : ideal_config();
  config.integrator.method = static_cast<IntegratorMethod>(state.range(0));
  const bool varying = state.range(1) != 0;
  Simulator sim(lynx(), config);
  const helix::test::TrimPoint& trim = level_trim();
  const int steps = static_cast<int>(config.control_rate_hz);
  for (auto _ : state) {
    sim.reset(trim.state, trim.controls);
    for (int k = 0; k < steps; ++k) {
      vehicle::Controls<double> u = trim.controls;
      if (varying) u.b1 += 0.005 * std::sin(3.14159265358979 * sim.time());
      const StepOutput& out = sim.step(u);
      benchmark::DoNotOptimize(out.truth.state.r_ned);
    }
  }
  state.counters["x_real_time"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  const IntegratorStats s = sim.integrator_stats();
  state.counters["rhs_per_step"] =
      static_cast<double>(s.rhs_evaluations) / (static_cast<double>(state.iterations()) * steps);
}
BENCHMARK(BM_SimulatedSecond)
    ->ArgNames({"method", "varying", "full"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {0}})
    ->ArgsProduct({{0, 1, 2}, {1}, {1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// One model evaluation (the unit of integration cost).
void BM_ModelEvaluation(benchmark::State& state) {
  const helix::test::TrimPoint& trim = level_trim();
  Dynamics dynamics(lynx(), vehicle::Environment{});
  dynamics.set_inputs(StepInputs{trim.controls, Vec3::Zero(), Vec3::Zero()});
  StateVector x = pack(trim.state);
  StateVector x_dot{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    dynamics(x.data(), x_dot.data());
    benchmark::DoNotOptimize(x_dot);
  }
}
BENCHMARK(BM_ModelEvaluation);

}  // namespace
}  // namespace helix::sim
