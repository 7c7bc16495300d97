// Model evaluations per second (issue 3: goal >= 1e6/s in double on one core) in double and in
// ceres::Jet, plus a trim solve and a linearisation, for the Lynx in 40 m/s level flight.
#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <filesystem>

#include "vehicle/linearize.hpp"
#include "vehicle/model.hpp"
#include "vehicle/trim.hpp"
#include "vehicle/vehicle_file.hpp"

namespace {

using helix::vehicle::Controls;
using helix::vehicle::Derivative;
using helix::vehicle::Environment;
using helix::vehicle::Outputs;
using helix::vehicle::State;
using helix::vehicle::VehicleParams;

const VehicleParams& lynx() {
  // The shipped data file, found relative to this source file (no build-system variable).
  static const VehicleParams p = helix::vehicle::load_vehicle_file(
      (std::filesystem::path(__FILE__).parent_path() / "../../libcore/vehicle/data/lynx.yaml")
          .string());
  return p;
}

const helix::vehicle::TrimResult& cruise() {
  static const helix::vehicle::TrimResult t =
      helix::vehicle::trim(lynx(), helix::vehicle::FlightCondition{40.0, 0.0, 0.0, 0.0, 0.0});
  return t;
}

void BM_EvaluateDouble(benchmark::State& st) {
  State<double> x = cruise().state;
  const Controls<double> u = cruise().controls;
  Outputs<double> out;
  double k = 0.0;
  for (auto _ : st) {
    x.v_body.y() = 1e-3 * k;
    k = k < 100.0 ? k + 1.0 : 0.0;
    const Derivative<double> d = helix::vehicle::evaluate(lynx(), x, u, Environment{}, &out);
    benchmark::DoNotOptimize(d);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_EvaluateDouble);

template <int N>
void BM_EvaluateJet(benchmark::State& st) {
  using Jet = ceres::Jet<double, N>;
  const State<double>& x0 = cruise().state;
  State<Jet> x;
  x.v_body = x0.v_body.cast<Jet>();
  x.omega_body = x0.omega_body.cast<Jet>();
  for (int i = 0; i < 3 && i < N; ++i) x.v_body(i).v(i) = 1.0;
  x.attitude.phi = Jet(x0.attitude.phi);
  x.attitude.theta = Jet(x0.attitude.theta);
  x.attitude.psi = Jet(x0.attitude.psi);
  x.r_ned = x0.r_ned.cast<Jet>();
  const Controls<double>& u0 = cruise().controls;
  Controls<Jet> u{Jet(u0.a1), Jet(u0.b1), Jet(u0.theta0_mr), Jet(u0.theta0_tr)};
  for (auto _ : st) {
    const Derivative<Jet> d =
        helix::vehicle::evaluate(lynx(), x, u, Environment{}, static_cast<Outputs<Jet>*>(nullptr));
    benchmark::DoNotOptimize(d);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_EvaluateJet<7>);
BENCHMARK(BM_EvaluateJet<12>);

void BM_Trim(benchmark::State& st) {
  for (auto _ : st) {
    benchmark::DoNotOptimize(
        helix::vehicle::trim(lynx(), helix::vehicle::FlightCondition{40.0, 0.0, 0.0, 0.0, 0.0}));
  }
}
BENCHMARK(BM_Trim);

void BM_Linearize(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(helix::vehicle::linearize(lynx(), cruise()));
}
BENCHMARK(BM_Linearize);

}  // namespace
