#include "flight/closed_loop.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "estimator/estimator.hpp"
#include "evaluation/sim_feed.hpp"

namespace helix::flight {
namespace {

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

std::string at_time(const char* what, double value, double t) {
  std::ostringstream s;
  s << what << " " << value << " at t = " << t << " s";
  return s.str();
}

}  // namespace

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
  const auto& w_y = gains.design.weights.w_y;
  const auto& w_u = gains.design.weights.w_u;
  FlightMetrics& m = result.metrics;
  double sum_r2 = 0.0, sum_cost = 0.0, sum_estimate2 = 0.0;
  std::array<double, control::kOutputs> sum_y2{};
  const double dt = sim->step_period();
  bool first_step = true;
  while (out->ok() && out->time <= end_time) {
    if (!first_step) fb = feedback();
    first_step = false;
    const control::ControlOutput& u = c.update(fb, out->time);
    const sim::Truth& t = out->truth;
    // Scored while tracking the plan itself (not its lead-in).
    const bool tracking = u.mode == control::ControlMode::kTracking && u.goal_t >= plan_start;
    m.completed = m.completed || u.trajectory_complete;
    // Figures over the plan only (TRACKING); the hold after the end is flown but not scored.
    if (tracking) {
      const double e_r = u.r_ned_error.norm();
      sum_r2 += e_r * e_r;
      m.max_position_error = std::max(m.max_position_error, e_r);
      double cost = 0.0;
      for (int i = 0; i < control::kOutputs; ++i) {
        const double e = u.y_error(i);
        sum_y2[static_cast<std::size_t>(i)] += e * e;
        cost += w_y[static_cast<std::size_t>(i)] * e * e;
      }
      const double du[4] = {u.controls.a1 - u.controls_goal.a1, u.controls.b1 - u.controls_goal.b1,
                            u.controls.theta0_mr - u.controls_goal.theta0_mr,
                            u.controls.theta0_tr - u.controls_goal.theta0_tr};
      for (int i = 0; i < 4; ++i) cost += w_u[static_cast<std::size_t>(i)] * du[i] * du[i];
      sum_cost += cost;
      sum_estimate2 += (fb.r_ned - t.state.r_ned).squaredNorm();
      ++m.steps;
      m.max_load_factor = std::max(m.max_load_factor, t.load_factor);
      m.max_load_factor_goal = std::max(m.max_load_factor_goal, u.load_factor_goal);
      if (t.load_factor > options.n_max) m.time_above_n_max += dt;
    }
    if (options.trace_decimation > 0 &&
        t.step % static_cast<std::uint64_t>(options.trace_decimation) == 0) {
      TraceSample s;
      s.t = t.time;
      s.r_ned = t.state.r_ned;
      s.r_goal = t.state.r_ned - u.r_ned_error;
      s.omega_body = t.state.omega_body;
      s.y = u.y;
      s.y_goal = u.y_goal;
      s.omega_goal = smoother::Vec3d(u.y_goal(3), u.y_goal(4), 0.0);
      s.load_factor = t.load_factor;
      s.load_factor_goal = u.load_factor_goal;
      s.controls = u.controls;
      s.mode = u.mode;
      result.trace.push_back(s);
    }
    const DivergenceLimits& d = options.divergence;
    if (tracking && u.r_ned_error.norm() > d.position_error) {
      m.diverged = true;
      m.divergence = at_time("position error [m]", u.r_ned_error.norm(), t.time);
    } else if (std::abs(t.state.attitude.phi) > d.bank) {
      m.diverged = true;
      m.divergence = at_time("bank angle [rad]", t.state.attitude.phi, t.time);
    } else if (t.load_factor > d.load_factor) {
      m.diverged = true;
      m.divergence = at_time("load factor", t.load_factor, t.time);
    } else if (u.mode == control::ControlMode::kFailsafe) {
      m.diverged = true;
      m.divergence = std::string("controller failsafe: ") + u.status.reason.data();
    }
    if (m.diverged) break;
    out = &sim->step(u.controls);
  }
  if (!out->ok()) {
    m.diverged = true;
    m.divergence = "simulation stopped: " + out->reason;
  }
  m.flight_time = out->time;
  const double n = std::max<double>(1.0, static_cast<double>(m.steps));
  m.rms_position_error = std::sqrt(sum_r2 / n);
  for (std::size_t i = 0; i < sum_y2.size(); ++i) m.rms_output_error[i] = std::sqrt(sum_y2[i] / n);
  m.cost = sum_cost / n;
  m.rms_estimate_position_error = std::sqrt(sum_estimate2 / n);
  return result;
}

}  // namespace helix::flight
