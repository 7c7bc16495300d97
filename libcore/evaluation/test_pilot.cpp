#include "evaluation/test_pilot.hpp"

#include "primitives/trim_solver.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "vehicle/linearize.hpp"

namespace helix::evaluation {

namespace {

using Vector8 = Eigen::Matrix<double, 8, 1>;

Vector8 controls_vector(const vehicle::Controls<double>& u) {
  Vector8 v = Vector8::Zero();
  v.head<4>() << u.a1, u.b1, u.theta0_mr, u.theta0_tr;
  return v;
}

}  // namespace

LqrGain discrete_lqr(const Eigen::Matrix<double, 8, 8>& ad, const Eigen::Matrix<double, 8, 4>& bd,
                     const Eigen::Matrix<double, 8, 8>& q, const Eigen::Matrix<double, 4, 4>& r) {
  Eigen::Matrix<double, 8, 8> p = q;
  LqrGain k = LqrGain::Zero();
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Matrix<double, 4, 4> s = r + bd.transpose() * p * bd;
    k = s.lu().solve(bd.transpose() * p * ad);
    const Eigen::Matrix<double, 8, 8> next = q + ad.transpose() * p * (ad - bd * k);
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = 0.5 * (next + next.transpose());
    if (change <= 1e-12 * p.cwiseAbs().maxCoeff()) {
      break;
    }
  }
  return k;
}

TestPilot::TestPilot(const vehicle::VehicleParams& params, const Scenario& scenario, double step,
                     const vehicle::Environment& env)
    : scenario_(scenario) {
  if (scenario.legs.empty()) {
    throw std::runtime_error("test pilot: the scenario has no legs");
  }
  // Bryson weights: 1 / (acceptable deviation)^2.
  Eigen::Matrix<double, 8, 8> q = Eigen::Matrix<double, 8, 8>::Zero();
  const double state_scale[8] = {1.0, 1.0, 1.0, 0.1, 0.1, 0.1, 0.05, 0.05};
  for (int i = 0; i < 8; ++i) {
    q(i, i) = 1.0 / (state_scale[i] * state_scale[i]);
  }
  const Eigen::Matrix<double, 4, 4> r = Eigen::Matrix<double, 4, 4>::Identity() / (0.02 * 0.02);
  double t = 0.0;
  altitude_ = scenario.altitude;
  primitives::TrimSolverOptions options;
  options.environment = env;
  const library::Trim* warm = nullptr;
  trims_.reserve(scenario.legs.size());  // `warm` points into trims_
  for (std::size_t i = 0; i < scenario.legs.size(); ++i) {
    const Leg& leg = scenario.legs[i];
    const vehicle::FlightCondition fc{leg.speed, leg.climb_rate, leg.turn_rate, scenario.altitude,
                                      0.0};
    const primitives::TrimSolution trim =
        primitives::solve_trim(params, primitives::TrimRequest{"leg", fc}, options, warm);
    if (trim.status == primitives::TrimStatus::kNotConverged ||
        trim.status == primitives::TrimStatus::kInvalidRequest) {
      throw std::runtime_error("test pilot: the trim of leg " + std::to_string(i) +
                               " does not converge: " + trim.reason);
    }
    trims_.push_back(trim.trim);
    warm = &trims_.back();
    const vehicle::LinearModel lm =
        vehicle::linearize(params, trim.state(), trim.trim.controls, env);
    // Zero-order hold: exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]].
    Eigen::Matrix<double, 12, 12> m = Eigen::Matrix<double, 12, 12>::Zero();
    m.topLeftCorner<8, 8>() = lm.a * step;
    m.topRightCorner<8, 4>() = lm.b * step;
    const Eigen::Matrix<double, 12, 12> e = m.exp();
    gains_.push_back(discrete_lqr(e.topLeftCorner<8, 8>(), e.topRightCorner<8, 4>(), q, r));
    starts_.push_back(t);
    t += leg.duration;
  }
}

vehicle::Controls<double> TestPilot::command(double t, const sim::Truth& truth) const {
  std::size_t leg = 0;
  while (leg + 1 < starts_.size() && t >= starts_[leg + 1]) {
    ++leg;
  }
  // Cosine blend (70) from the previous trim over blend_time after the leg starts.
  double w = 1.0;
  if (leg > 0 && scenario_.blend_time > 0.0) {
    const double zeta = std::min(1.0, (t - starts_[leg]) / scenario_.blend_time);
    w = 0.5 * (1.0 - std::cos(M_PI * zeta));
  }
  const library::Trim& to = trims_[leg];
  const library::Trim& from = trims_[leg > 0 ? leg - 1 : 0];
  const Vector8 x_goal = (1.0 - w) * vehicle::linear_state_of(from.state(altitude_)) +
                         w * vehicle::linear_state_of(to.state(altitude_));
  const Vector8 u_goal =
      (1.0 - w) * controls_vector(from.controls) + w * controls_vector(to.controls);
  vehicle::State<double> s = truth.state;
  const Vector8 x = vehicle::linear_state_of(s);
  const Eigen::Matrix<double, 4, 1> u = u_goal.head<4>() - gains_[leg] * (x - x_goal);
  return vehicle::Controls<double>{u(0), u(1), u(2), u(3)};
}

}  // namespace helix::evaluation
