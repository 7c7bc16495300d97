#include "flight/closed_loop.hpp"

#include <cmath>
#include <memory>
#include <sstream>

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
  c.update(truth_estimate(out->truth), out->time);
  const control::ControlStatus engaged = c.request_tracking();
  if (!engaged.ok()) {
    result.reason = std::string("tracking refused: ") + engaged.reason.data();
    return result;
  }
  const double end_time = samples.back().t + options.extra_time;
  const auto& w_y = gains.design.weights.w_y;
  const auto& w_u = gains.design.weights.w_u;
  FlightMetrics& m = result.metrics;
  double sum_r2 = 0.0, sum_cost = 0.0;
  std::array<double, control::kOutputs> sum_y2{};
  const double dt = sim->step_period();
  while (out->ok() && out->time <= end_time) {
    const control::ControlOutput& u = c.update(truth_estimate(out->truth), out->time);
    const sim::Truth& t = out->truth;
    const bool tracking = u.mode == control::ControlMode::kTracking;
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
  return result;
}

}  // namespace helix::flight
