#include "flight/closed_loop.hpp"

#include <cmath>
#include <memory>

#include "estimator/estimator.hpp"
#include "evaluation/sim_feed.hpp"

namespace helix::flight {
namespace {

control::VehicleEstimate estimate_of(const estimator::Estimate& x) {
  control::VehicleEstimate e;
  e.t = x.time;
  e.r_ned = x.state.r_ned;
  e.v_ned = x.state.v_ned;
  e.omega_body = x.omega_body;
  e.attitude = x.attitude_euler;
  e.valid = x.status == estimator::Status::kOk || x.status == estimator::Status::kDegraded;
  return e;
}

}  // namespace

control::VehicleEstimate truth_estimate(const sim::Truth& t) {
  control::VehicleEstimate e;
  e.t = t.time;
  e.r_ned = t.state.r_ned;
  e.v_ned = t.velocity_ned;
  e.omega_body = t.state.omega_body;
  e.attitude = t.state.attitude;
  e.valid = true;
  return e;
}

FlightResult fly_plan(const vehicle::VehicleParams& params, const library::MotionLibrary& library,
                      const control::GainSchedule& gains, const sim::SimConfig& sim_config,
                      const control::ControllerConfig& controller,
                      std::span<const smoother::GoalSample> samples,
                      std::span<const smoother::PlannedPrimitive> primitives,
                      const FlightOptions& options) {
  FlightResult result;
  // The lead-in (settle_time): the first sample's trim along its line, before the plan.
  std::vector<smoother::GoalSample> lead_in;
  const int n_lead = static_cast<int>(std::round(options.settle_time / 0.1));
  if (n_lead > 0 && !samples.empty()) {
    for (int i = 0; i < n_lead; ++i) {
      smoother::GoalSample g = samples.front();
      g.t = 0.1 * i;
      g.r_ned = samples.front().r_ned - samples.front().v_ned * (0.1 * (n_lead - i));
      lead_in.push_back(g);
    }
    const double shift = 0.1 * n_lead;
    for (smoother::GoalSample g : samples) {
      g.t += shift;
      lead_in.push_back(g);
    }
    samples = lead_in;
  }
  const double plan_start = n_lead > 0 ? 0.1 * n_lead : 0.0;
  // Divergence is judged by the objective limits below, not by the controller's own failsafe
  // bounds (the same for every plan flown).
  control::ControllerConfig config = controller;
  config.max_position_error =
      std::max(config.max_position_error, 2.0 * options.divergence.position_error);
  config.max_attitude_error = INFINITY;
  control::TrackingController c(params, library, gains, config, samples.size() + 1,
                                primitives.size() + 1);
  const control::ControlStatus planned = c.set_plan(samples, primitives);
  if (!planned.ok()) {
    result.reason = std::string("plan refused: ") + planned.reason.data();
    return result;
  }
  const smoother::GoalSample& first = samples.front();
  vehicle::State<double> x0;
  x0.r_ned = first.r_ned;
  x0.v_body = first.v_body;
  x0.omega_body = first.omega_body;
  x0.attitude = first.attitude;
  auto sim = std::make_unique<sim::Simulator>(params, sim_config);
  const sim::StepOutput* out = &sim->reset(x0, first.controls);
  std::unique_ptr<estimator::Estimator> ekf;
  std::unique_ptr<evaluation::SimFeed> feed;
  if (options.use_estimator) {
    ekf = std::make_unique<estimator::Estimator>(options.estimator);
    feed = std::make_unique<evaluation::SimFeed>(sim_config.sensors, options.estimator);
  }
  // The feedback of this step: the truth, or the estimate after this step's samples.
  auto feedback = [&]() {
    if (!ekf) return truth_estimate(out->truth);
    feed->feed(out->sensors, *ekf);
    ekf->check(out->time);
    return estimate_of(ekf->estimate());
  };
  // With the estimator: hold the first controls until the estimate is usable (<= 2 s).
  control::VehicleEstimate fb = feedback();
  for (int k = 0; k < 100 && !fb.valid; ++k) {
    out = &sim->step(first.controls);
    fb = feedback();
  }
  c.update(fb, out->time);
  const control::ControlStatus engaged = c.request_tracking();
  if (!engaged.ok()) {
    result.reason = std::string("tracking refused: ") + engaged.reason.data();
    return result;
  }
  const double end_time = samples.back().t + options.extra_time;
  const std::size_t max_samples =
      static_cast<std::size_t>((end_time - out->time) / sim->step_period()) + 2;
  result.samples.reserve(max_samples);
  bool first_step = true;
  std::string failsafe_reason;
  while (out->ok() && out->time <= end_time) {
    if (!first_step) fb = feedback();
    first_step = false;
    const control::ControlOutput& u = c.update(fb, out->time);
    const sim::Truth& t = out->truth;
    FlightSample s;
    s.t = t.time;
    s.r_ned = t.state.r_ned;
    s.r_goal = fb.r_ned - u.r_ned_error;  // r* of the closest point (64)
    s.y = truth_outputs(t.velocity_ned, t.state.omega_body, t.state.attitude);
    s.y_goal = u.y_goal;
    s.load_factor = t.load_factor;
    s.load_factor_goal = u.load_factor_goal;
    s.controls = u.controls;
    s.controls_goal = u.controls_goal;
    s.mode = u.mode;
    // Scored while tracking the plan itself (not its lead-in, not the hold after its end).
    s.scored = u.mode == control::ControlMode::kTracking && u.goal_t >= plan_start &&
               !u.trajectory_complete;
    s.trajectory_complete = u.trajectory_complete;
    s.estimate_error = ekf ? (fb.r_ned - t.state.r_ned).norm() : 0.0;
    result.samples.push_back(s);
    if (!divergence_of(s, options.divergence).empty()) {
      if (u.mode == control::ControlMode::kFailsafe) failsafe_reason = u.status.reason.data();
      break;
    }
    out = &sim->step(u.controls);
  }
  MetricsOptions mo;
  mo.divergence = options.divergence;
  mo.n_max = options.n_max;
  mo.w_y = gains.design.weights.w_y;
  mo.w_u = gains.design.weights.w_u;
  result.metrics = measure_flight(result.samples, mo);
  FlightMetrics& m = result.metrics;
  if (!failsafe_reason.empty()) m.divergence += ": " + failsafe_reason;
  if (!out->ok()) {
    m.diverged = true;
    m.divergence = "simulation stopped: " + out->reason;
  }
  return result;
}

}  // namespace helix::flight
