// TrackingController::update() (closest point, LQR, compensator, limits) while tracking a
// straight level_20 plan from a perturbed state, with the allocations it makes (must be 0), and
// the gain design of a whole library: the control-test trims, and the paper library when its
// file is given (HELIX_PAPER_LIBRARY, default /work/lib/lynx-paper.helixlib; skipped if absent).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "control/tracking_controller.hpp"
#include "control_fixtures.hpp"
#include "library/library_file.hpp"

namespace {

namespace ctl = helix::control;
using helix::control::test::gains;
using helix::control::test::lynx;
using helix::control::test::trims;

const helix::library::Trim& level_20() {
  for (const auto& t : trims().trims) {
    if (t.name == "level_20") return t;
  }
  std::abort();
}

void BM_TrackingControllerUpdate(benchmark::State& state) {
  const double duration = 600.0;
  const auto plan = helix::control::test::straight_plan(level_20(), duration);
  const auto& samples = plan.samples;
  const auto& primitives = plan.primitives;
  std::optional<ctl::TrackingController> c;
  ctl::VehicleEstimate e;
  e.valid = true;
  e.v_ned = level_20().v_ned();
  e.attitude = level_20().attitude;
  double t = 0.0;
  // A fresh controller engaged on the plan (outside the timing): at the start and before the
  // vehicle reaches the plan's end.
  const auto engage = [&] {
    c.emplace(lynx(), trims(), gains(), ctl::ControllerConfig{}, samples.size(), 1);
    if (!c->set_plan(samples, primitives).ok()) state.SkipWithError("plan refused");
    t = 0.0;
    e.t = t;
    e.r_ned = helix::smoother::Vec3d(0.0, 1.5, -101.0);  // 1.5 m right, 1 m low
    c->update(e, t);
    if (!c->request_tracking().ok()) state.SkipWithError("tracking refused");
  };
  engage();
  long allocations = 0, failsafes = 0;
  for (auto _ : state) {
    t += 0.02;
    if (t > duration - 10.0) {
      state.PauseTiming();
      engage();
      state.ResumeTiming();
    }
    e.t = t;
    e.r_ned = e.v_ned * t + helix::smoother::Vec3d(0.0, 1.5 * std::cos(0.3 * t), -101.0);
    e.attitude.phi = 0.02 * std::sin(t);
    const long before = helix::test::allocation_count();
    const ctl::ControlOutput& out = c->update(e, t);
    allocations += helix::test::allocation_count() - before;
    failsafes += out.mode != ctl::ControlMode::kTracking;
    benchmark::DoNotOptimize(out.controls);
  }
  if (failsafes > 0) {
    state.SkipWithError(
        ("left TRACKING: " + std::string(c->output().status.reason.data())).c_str());
  }
  state.counters["allocations"] = static_cast<double>(allocations);
}
BENCHMARK(BM_TrackingControllerUpdate)->Unit(benchmark::kMicrosecond);

void BM_GainDesignControlTestTrims(benchmark::State& state) {
  for (auto _ : state) {
    const ctl::GainSchedule g = ctl::design_gain_schedule(lynx(), trims());
    benchmark::DoNotOptimize(g.gains.data());
  }
  state.counters["trims"] = static_cast<double>(trims().trims.size());
}
BENCHMARK(BM_GainDesignControlTestTrims)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_GainDesignPaperLibrary(benchmark::State& state) {
  const char* env = std::getenv("HELIX_PAPER_LIBRARY");
  const std::string path = env != nullptr ? env : "/work/lib/lynx-paper.helixlib";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("no paper library (set HELIX_PAPER_LIBRARY)");
    for (auto _ : state) {
    }
    return;
  }
  const helix::library::MotionLibrary lib = helix::library::load_library(path);
  std::size_t converged = 0;
  for (auto _ : state) {
    const ctl::GainSchedule g = ctl::design_gain_schedule(lynx(), lib);
    converged = 0;
    for (const auto& k : g.gains) converged += k.ok();
    benchmark::DoNotOptimize(g.gains.data());
  }
  state.counters["trims"] = static_cast<double>(lib.trims.size());
  state.counters["converged"] = static_cast<double>(converged);
}
BENCHMARK(BM_GainDesignPaperLibrary)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
