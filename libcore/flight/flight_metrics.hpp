// The figures of section IV-C from a flight's samples alone (in-process or recorded): load factor
// flown and planned, time above the maneuvers' limit, position and output errors, the cost (63)
// on the flight, and the objective divergence test that ends a run.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "flight/flight_sample.hpp"

namespace helix::flight {

// Objective divergence (issue 13): the run stops the first time one holds.
struct DivergenceLimits {
  double position_error = 50.0;  // m, |r - r*| while scored
  double bank = 1.0472;          // rad (60 deg), |phi|
  double load_factor = 3.5;
};

struct MetricsOptions {
  DivergenceLimits divergence;
  double n_max = 1.5;  // the maneuvers' load-factor limit (time above it is counted)
  std::array<double, control::kOutputs> w_y{};  // cost (63) weights; zero: cost 0
  std::array<double, 4> w_u{};
};

struct FlightMetrics {
  bool completed = false;  // the closest point reached the plan's end
  bool diverged = false;
  std::string divergence;        // what crossed its limit, and when
  double flight_time = 0.0;      // s simulated to the plan's completion (or the divergence)
  double max_load_factor = 0.0;  // flown (truth), while scored
  double max_load_factor_goal = 0.0;
  double time_above_n_max = 0.0;                              // s with n > n_max, while scored
  double rms_position_error = 0.0, max_position_error = 0.0;  // m, |r - r*| (truth)
  std::array<double, control::kOutputs> rms_output_error{};   // y - y* (truth)
  double cost = 0.0;        // (63) on the flight: mean of (y-y*)^T W_y (y-y*) + (u-u*)^T W_u (u-u*)
  std::uint64_t steps = 0;  // samples scored
  double rms_estimate_position_error = 0.0;  // m, |r_estimate - r_truth| while scored
};

// What in `s` crosses a divergence limit ("position error [m] 51.2 at t = 80.3 s"; a failsafe
// is one too), or "" when nothing does.
std::string divergence_of(const FlightSample& s, const DivergenceLimits& limits);

// The figures of `samples` (in time order), up to and including the first that diverges.
// Each scored sample stands for the time to the next one (the last: the mean period).
FlightMetrics measure_flight(std::span<const FlightSample> samples, const MetricsOptions& options);

}  // namespace helix::flight
