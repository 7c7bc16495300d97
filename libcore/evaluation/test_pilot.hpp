// The test pilot of the estimator's evaluation (NOT the paper's controller, which is the
// controller issue's): full-state LQR regulation of the rigid-body states (u, v, w, p, q, r, phi,
// theta) about the trims of a Scenario, flown on the simulator's truth. Gains from the discrete
// Riccati equation of the model linearised at each trim (vehicle::linearize, ZOH at the control
// step, Bryson weights); references and controls cosine-blended between trims (70), the arrival
// trim's gain in force from the blend's start. Heading and position are not held.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "evaluation/scenario.hpp"
#include "library/motion_library.hpp"
#include "sim/truth.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::evaluation {

using LqrGain = Eigen::Matrix<double, 4, 8>;

// Discrete LQR gain K (u = -K x) of x+ = Ad x + Bd u for weights Q, R (Riccati iteration).
LqrGain discrete_lqr(const Eigen::Matrix<double, 8, 8>& ad, const Eigen::Matrix<double, 8, 4>& bd,
                     const Eigen::Matrix<double, 8, 8>& q, const Eigen::Matrix<double, 4, 4>& r);

class TestPilot {
 public:
  // Trims every leg (throws std::runtime_error naming the leg if one does not converge).
  TestPilot(const vehicle::VehicleParams& params, const Scenario& scenario, double step,
            const vehicle::Environment& env = {});

  // The first leg's trim (primitives::solve_trim) and its state at the scenario's altitude.
  const library::Trim& initial_trim() const { return trims_.front(); }
  vehicle::State<double> initial_state() const { return trims_.front().state(altitude_); }
  // The command for the state `truth` at time t.
  vehicle::Controls<double> command(double t, const sim::Truth& truth) const;

 private:
  Scenario scenario_;
  double altitude_ = 0.0;
  std::vector<library::Trim> trims_;
  std::vector<LqrGain> gains_;
  std::vector<double> starts_;
};

}  // namespace helix::evaluation
