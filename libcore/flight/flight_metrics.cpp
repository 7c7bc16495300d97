#include "flight/flight_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace helix::flight {
namespace {

std::string at_time(const char* what, double value, double t) {
  std::ostringstream s;
  s << what << " " << value << " at t = " << t << " s";
  return s.str();
}

double control_cost(const FlightSample& s, const MetricsOptions& o) {
  double cost = 0.0;
  for (int i = 0; i < control::kOutputs; ++i) {
    const double e = s.y(i) - s.y_goal(i);
    cost += o.w_y[static_cast<std::size_t>(i)] * e * e;
  }
  const double du[4] = {s.controls.a1 - s.controls_goal.a1, s.controls.b1 - s.controls_goal.b1,
                        s.controls.theta0_mr - s.controls_goal.theta0_mr,
                        s.controls.theta0_tr - s.controls_goal.theta0_tr};
  for (std::size_t i = 0; i < 4; ++i) cost += o.w_u[i] * du[i] * du[i];
  return cost;
}

}  // namespace

control::OutputVector truth_outputs(const smoother::Vec3d& v_ned, const smoother::Vec3d& omega_body,
                                    const kinematics::Euler321<double>& attitude) {
  const kinematics::Mat3<double> alpha = kinematics::dcm_from_euler321(attitude);
  const kinematics::Vec3<double> v_body = alpha.transpose() * v_ned;
  return control::tracking_outputs<double>(v_body, omega_body, attitude,
                                           control::speed_direction(v_body));
}

std::string divergence_of(const FlightSample& s, const DivergenceLimits& d) {
  const double e_r = (s.r_ned - s.r_goal).norm();
  if (s.scored && e_r > d.position_error) return at_time("position error [m]", e_r, s.t);
  if (std::abs(s.y(6)) > d.bank) return at_time("bank angle [rad]", s.y(6), s.t);
  if (s.load_factor > d.load_factor) return at_time("load factor", s.load_factor, s.t);
  if (s.mode == control::ControlMode::kFailsafe) {
    std::ostringstream m;
    m << "controller failsafe at t = " << s.t << " s";
    return m.str();
  }
  return {};
}

FlightMetrics measure_flight(std::span<const FlightSample> samples, const MetricsOptions& o) {
  FlightMetrics m;
  if (samples.empty()) return m;
  const double mean_dt = samples.size() > 1 ? (samples.back().t - samples.front().t) /
                                                  static_cast<double>(samples.size() - 1)
                                            : 0.0;
  double sum_r2 = 0.0, sum_cost = 0.0, sum_estimate2 = 0.0;
  std::array<double, control::kOutputs> sum_y2{};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const FlightSample& s = samples[k];
    if (!m.completed) m.flight_time = s.t;
    m.completed = m.completed || s.trajectory_complete;
    if (s.scored) {
      const double dt = k + 1 < samples.size() ? samples[k + 1].t - s.t : mean_dt;
      const double e_r = (s.r_ned - s.r_goal).norm();
      sum_r2 += e_r * e_r;
      m.max_position_error = std::max(m.max_position_error, e_r);
      for (int i = 0; i < control::kOutputs; ++i) {
        const double e = s.y(i) - s.y_goal(i);
        sum_y2[static_cast<std::size_t>(i)] += e * e;
      }
      sum_cost += control_cost(s, o);
      sum_estimate2 += s.estimate_error * s.estimate_error;
      ++m.steps;
      m.max_load_factor = std::max(m.max_load_factor, s.load_factor);
      m.max_load_factor_goal = std::max(m.max_load_factor_goal, s.load_factor_goal);
      if (s.load_factor > o.n_max) m.time_above_n_max += dt;
    }
    m.divergence = divergence_of(s, o.divergence);
    if (!m.divergence.empty()) {
      m.diverged = true;
      break;
    }
  }
  const double n = std::max<double>(1.0, static_cast<double>(m.steps));
  m.rms_position_error = std::sqrt(sum_r2 / n);
  for (std::size_t i = 0; i < sum_y2.size(); ++i) m.rms_output_error[i] = std::sqrt(sum_y2[i] / n);
  m.cost = sum_cost / n;
  m.rms_estimate_position_error = std::sqrt(sum_estimate2 / n);
  return m;
}

}  // namespace helix::flight
