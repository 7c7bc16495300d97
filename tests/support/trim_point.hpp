// A solved trim as the model and simulator tests use it: the condition, the vehicle state at its
// altitude, the controls and the model outputs, from the one trim solver (primitives::solve_trim).
// ok() also for a trim outside the envelope (the tests fly the model, not the library).
#pragma once

#include <string>

#include "primitives/trim_solver.hpp"

namespace helix::test {

struct TrimPoint {
  vehicle::FlightCondition condition;
  vehicle::State<double> state;
  vehicle::Controls<double> controls;
  vehicle::Outputs<double> outputs{};
  double residual = 0.0;
  int iterations = 0;
  primitives::TrimStatus status = primitives::TrimStatus::kNotConverged;
  std::string reason;
  bool ok() const {
    return status == primitives::TrimStatus::kFeasible ||
           status == primitives::TrimStatus::kInfeasible;
  }
};

inline TrimPoint to_trim_point(const primitives::TrimSolution& s) {
  return TrimPoint{
      s.trim.condition,         s.state(), s.trim.controls, s.outputs, s.trim.report.residual,
      s.trim.report.iterations, s.status,  s.reason};
}

inline TrimPoint trim_point(const vehicle::VehicleParams& params,
                            const vehicle::FlightCondition& condition,
                            const vehicle::Environment& env = {}) {
  primitives::TrimSolverOptions options;
  options.environment = env;
  return to_trim_point(
      primitives::solve_trim(params, primitives::TrimRequest{"", condition}, options));
}

}  // namespace helix::test
