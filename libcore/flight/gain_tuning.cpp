#include "flight/gain_tuning.hpp"

#include <cmath>

#include "flight/nelder_mead.hpp"

namespace helix::flight {
namespace {

// The W_y entries of each tuning group.
constexpr std::array<std::array<int, 3>, kTuningGroups> kGroupOutputs = {
    {{0, 1, 2}, {3, 4, -1}, {5, -1, -1}, {6, 7, -1}}};
constexpr std::array<double, control::kOutputs> kOutputScale = {0.5,  0.5,  0.5,  0.05,
                                                                0.05, 0.02, 0.05, 0.05};

}  // namespace

double tracking_objective(const FlightMetrics& m, int trims_without_gain) {
  double j = m.rms_position_error * m.rms_position_error;
  for (std::size_t i = 0; i < kOutputScale.size(); ++i) {
    const double e = m.rms_output_error[i] / kOutputScale[i];
    j += e * e;
  }
  if (m.diverged) j += 1000.0;
  if (!m.completed) j += 1000.0;
  return j + 1000.0 * trims_without_gain;
}

control::TrackingWeights scaled_weights(const control::TrackingWeights& start,
                                        const std::array<double, kTuningGroups>& log_multiplier) {
  control::TrackingWeights w = start;
  for (std::size_t g = 0; g < kTuningGroups; ++g) {
    for (int i : kGroupOutputs[g]) {
      if (i >= 0) w.w_y[static_cast<std::size_t>(i)] *= std::pow(10.0, log_multiplier[g]);
    }
  }
  return w;
}

TuningResult tune_weights(
    const vehicle::VehicleParams& params, const library::MotionLibrary& library,
    const control::GainDesignOptions& start, const control::CompensatorGains& compensator,
    const sim::SimConfig& sim_config, const control::ControllerConfig& controller,
    std::span<const smoother::GoalSample> samples,
    std::span<const smoother::PlannedPrimitive> primitives, const TuningOptions& options) {
  TuningResult result;
  auto fly = [&](const std::array<double, kTuningGroups>& m, FlightMetrics* metrics) {
    control::GainDesignOptions design = start;
    design.weights = scaled_weights(start.weights, m);
    const control::GainSchedule gains =
        control::design_gain_schedule(params, library, design, compensator);
    const int without = static_cast<int>(gains.gains.size()) - gains.converged();
    const FlightResult r = fly_plan(params, library, gains, sim_config, controller, samples,
                                    primitives, options.flight);
    if (metrics != nullptr) *metrics = r.metrics;
    const double j = r.ok() ? tracking_objective(r.metrics, without) : 1e6;
    result.trials.push_back({m, j});
    return j;
  };
  auto objective = [&](const std::vector<double>& x) {
    std::array<double, kTuningGroups> m{};
    for (std::size_t g = 0; g < kTuningGroups; ++g) m[g] = x[g];
    return fly(m, nullptr);
  };
  result.objective_before = fly({}, &result.before);
  const NelderMeadResult nm =
      nelder_mead(objective, std::vector<double>(kTuningGroups, 0.0), options.step,
                  std::max(1, options.max_flights - 2), options.tolerance);
  std::array<double, kTuningGroups> best{};
  for (std::size_t g = 0; g < kTuningGroups; ++g) best[g] = nm.x[g];
  result.weights = scaled_weights(start.weights, best);
  result.objective_after = fly(best, &result.after);
  result.flights = static_cast<int>(result.trials.size());
  result.converged = nm.converged;
  return result;
}

}  // namespace helix::flight
