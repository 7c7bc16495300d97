// The gain tuning of section IV-B, (63): the diagonal weights W_y are chosen by minimising the
// tracking error of closed-loop flights of a complex path (the paper: "gradient optimisation on a
// response surface"; here the Nelder–Mead simplex, derivative-free, because the flown error is not
// smooth in the weights). Each trial designs the gains of every trim (design_gain_schedule) and
// flies the plan in-process, lock-step and deterministic, so a tuning run is reproducible.
#pragma once

#include <array>
#include <functional>
#include <span>
#include <string>

#include "flight/closed_loop.hpp"

namespace helix::flight {

// The tuned quantities: log10 multipliers of W_y's groups over the starting weights.
inline constexpr int kTuningGroups = 4;
inline constexpr std::array<const char*, kTuningGroups> kTuningGroupNames = {
    "velocities (|v|, v_y, V_z)", "rates (p, q)", "turn rate", "angles (phi, theta)"};

struct TuningOptions {
  int max_flights = 40;  // closed-loop flights (evaluations of the objective)
  double step = 0.5;     // initial simplex edge, log10 units (x3.2)
  double tolerance = 1e-3;
  FlightOptions flight;  // how each trial is flown
};

// The objective of a flight: (position RMS / 1 m)^2 + sum_i (output RMS_i / s_i)^2, s = (0.5,
// 0.5, 0.5 m/s, 0.05, 0.05, 0.02 rad/s, 0.05, 0.05 rad); a divergence, an incomplete flight or a
// trim without a stabilising gain adds 1000 each.
double tracking_objective(const FlightMetrics& m, int trims_without_gain);

struct TuningTrial {
  std::array<double, kTuningGroups> log_multiplier{};
  double objective = 0.0;
};

struct TuningResult {
  control::TrackingWeights weights;  // the best found
  double objective_before = 0.0, objective_after = 0.0;
  FlightMetrics before, after;
  int flights = 0;
  bool converged = false;
  std::vector<TuningTrial> trials;  // every flight, in order
};

// Tunes from `start` (its weights, actuator model and compensator) on the plan `samples`.
TuningResult tune_weights(
    const vehicle::VehicleParams& params, const library::MotionLibrary& library,
    const control::GainDesignOptions& start, const control::CompensatorGains& compensator,
    const sim::SimConfig& sim_config, const control::ControllerConfig& controller,
    std::span<const smoother::GoalSample> samples,
    std::span<const smoother::PlannedPrimitive> primitives, const TuningOptions& options);

// The weights of `start` with group multipliers 10^log_multiplier.
control::TrackingWeights scaled_weights(const control::TrackingWeights& start,
                                        const std::array<double, kTuningGroups>& log_multiplier);

}  // namespace helix::flight
