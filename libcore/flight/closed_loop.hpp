// The closed loop of section IV-B flown in-process, lock-step and deterministic: the simulator,
// the tracking controller on the truth or on the EKF's estimate of the simulated sensors, a
// sampled plan. Used by `helix controller fly | tune` and the tests; the distributed run of the
// same loop is the five services over DDS. Records a trace and the figures of section IV-C.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "control/tracking_controller.hpp"
#include "estimator/estimator_config.hpp"
#include "sim/simulator.hpp"
#include "smoother/plan.hpp"

namespace helix::flight {

// Objective divergence (issue 13): the run stops the first time one holds.
struct DivergenceLimits {
  double position_error = 50.0;  // m, |r - r*|
  double bank = 1.0472;          // rad (60 deg), |phi|
  double load_factor = 3.5;
};

struct FlightOptions {
  DivergenceLimits divergence;
  double extra_time = 10.0;  // s flown after the plan's end (arrival trim held)
  int trace_decimation = 5;  // one trace sample every N control steps (0: no trace)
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

struct TraceSample {
  double t = 0.0;
  smoother::Vec3d r_ned = smoother::Vec3d::Zero();       // truth
  smoother::Vec3d r_goal = smoother::Vec3d::Zero();      // closest point r*
  smoother::Vec3d omega_body = smoother::Vec3d::Zero();  // truth p, q, r
  smoother::Vec3d omega_goal = smoother::Vec3d::Zero();  // goal p*, q*, r* (body)
  control::OutputVector y = control::OutputVector::Zero();
  control::OutputVector y_goal = control::OutputVector::Zero();
  double load_factor = 1.0, load_factor_goal = 1.0;
  vehicle::Controls<double> controls;
  control::ControlMode mode = control::ControlMode::kIdle;
};

struct FlightMetrics {
  bool completed = false;  // the closest point reached the plan's end
  bool diverged = false;
  std::string divergence;        // what crossed its limit, and when
  double flight_time = 0.0;      // s simulated
  double max_load_factor = 0.0;  // flown (truth)
  double max_load_factor_goal = 0.0;
  double time_above_n_max = 0.0;                              // s with n > n_max
  double rms_position_error = 0.0, max_position_error = 0.0;  // m, |r - r*|
  std::array<double, control::kOutputs> rms_output_error{};   // y - y*
  double cost = 0.0;  // (63) on the flight: mean of (y-y*)^T W_y (y-y*) + (u-u*)^T W_u (u-u*)
  std::uint64_t steps = 0;
  double rms_estimate_position_error = 0.0;  // m, |r_estimate - r_truth| (with the estimator)
};

struct FlightResult {
  FlightMetrics metrics;
  std::vector<TraceSample> trace;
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
