// The model's right-hand side of (26b-26e) at the transcription state X = (x, u) and its exact
// Jacobian (ceres::Jet), plus the path-constraint outputs (26f) with their gradients.
#pragma once

#include <Eigen/Core>

#include "primitives/state_vector.hpp"
#include "vehicle/model.hpp"

namespace helix::primitives {

using RhsVec = Eigen::Matrix<double, kNx, 1>;
using RhsJacobian = Eigen::Matrix<double, kNx, kNz>;

// x_dot = f(X) (12 vehicle states); `jacobian` (if not null) = df/dX.
RhsVec rhs(const vehicle::VehicleParams& p, const vehicle::Environment& env, const StateVec& z,
           RhsJacobian* jacobian);

// Path outputs at X: load factor n and the power ratio P_req / P_avail, with gradients (if not
// null).
struct PathOutputs {
  double load_factor = 0.0;
  double power_ratio = 0.0;
  Eigen::Matrix<double, 1, kNz> d_load_factor = Eigen::Matrix<double, 1, kNz>::Zero();
  Eigen::Matrix<double, 1, kNz> d_power_ratio = Eigen::Matrix<double, 1, kNz>::Zero();
};
PathOutputs path_outputs(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                         const StateVec& z, bool gradients);

// f(X) and the path outputs of one model evaluation, with df/dX and the gradients if asked:
// bit for bit what rhs() and path_outputs() return (one evaluation instead of two).
struct ModelEvaluation {
  RhsVec f = RhsVec::Zero();
  RhsJacobian jacobian = RhsJacobian::Zero();  // when derivatives
  PathOutputs path;
};
ModelEvaluation evaluate_model(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                               const StateVec& z, bool derivatives);

}  // namespace helix::primitives
