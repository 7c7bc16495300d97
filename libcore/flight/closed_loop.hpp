// The closed loop of section IV-B flown in-process, lock-step and deterministic: the simulator,
// the tracking controller on the truth or on the EKF's estimate of the simulated sensors, a
// sampled plan. Used by `helix controller fly` and the tests; the distributed run of the same
// loop is the five services over DDS. Records every control period as a FlightSample.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "control/tracking_controller.hpp"
#include "estimator/estimator_config.hpp"
#include "flight/flight_metrics.hpp"
#include "sim/simulator.hpp"
#include "smoother/plan.hpp"

namespace helix::flight {

// The controller's view of the vehicle when the truth is fed back: valid, without error.
control::VehicleEstimate truth_estimate(const sim::Truth& truth);

struct FlightOptions {
  DivergenceLimits divergence;
  double extra_time = 10.0;  // s flown after the plan's end (arrival trim held)
  double n_max = 1.5;        // the maneuvers' load-factor limit (time above it is counted)
  // Feedback: the truth, or the estimator fed with the simulator's sensors (the controller
  // engages once the estimate is usable; until then the plan's first controls are held).
  bool use_estimator = false;
  estimator::EstimatorConfig estimator;
  // A lead-in: the plan is preceded by this long of its first sample's trim along its line, and
  // the vehicle starts there, tracking; the figures count from the plan's first sample. With the
  // estimator this lets it converge first (GNSS alone starts it metres off), as an operator
  // engages tracking on a healthy estimate.
  double settle_time = 0.0;  // s
};

struct FlightResult {
  FlightMetrics metrics;              // measure_flight of `samples`
  std::vector<FlightSample> samples;  // every control period flown
  std::string reason;  // why the flight could not start (plan refused, ...); empty when flown
  bool ok() const { return reason.empty(); }
};

// Starts the simulator on the plan's first sample (its state and controls), engages TRACKING
// and flies until the plan's end + extra_time, divergence, or a simulator failure.
FlightResult fly_plan(const vehicle::VehicleParams& params, const library::MotionLibrary& library,
                      const control::GainSchedule& gains, const sim::SimConfig& sim_config,
                      const control::ControllerConfig& controller,
                      std::span<const smoother::GoalSample> samples,
                      std::span<const smoother::PlannedPrimitive> primitives,
                      const FlightOptions& options = {});

}  // namespace helix::flight
