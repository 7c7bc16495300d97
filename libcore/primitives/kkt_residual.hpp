// First-order optimality (KKT) residual of a bound- and constraint-carrying Ceres problem with
// least-squares multipliers: the measure the augmented-Lagrangian loop converges on.
//
// omega = || P( grad f + A^T lambda_LS ) ||_inf, with A the Jacobian of the active constraints
// (equalities and the inequalities at or above zero within a tolerance), lambda_LS the multipliers
// that minimise the residual over the variables off their bounds, and P the projection that keeps,
// for a variable at a bound, only the part pointing out of the box. An active inequality with
// lambda_LS < 0 adds its row's pull |lambda_LS| |a_r|_inf (moving inside would lower f). Unlike the
// gradient of the AL subproblem, omega does not carry the penalty times round-off of c, so it stays
// meaningful at large penalties (Nocedal & Wright, 2nd ed., §17.3 and §18.3 on least-squares
// multipliers).
#pragma once

#include <ceres/ceres.h>

#include <vector>

namespace helix::primitives {

struct ConstraintBlock {
  ceres::ResidualBlockId id;
  bool inequality;
};

// `objective` are the residual blocks of f (1/2 |r|^2), `constraints` the constraint blocks
// (any positive row scaling, e.g. the AL's sqrt(mu), leaves omega unchanged); `row_active` has
// one entry per constraint row (equalities: true; inequalities: whether the row is active).
double kkt_residual(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& objective,
                    const std::vector<ConstraintBlock>& constraints,
                    const std::vector<bool>& row_active);

}  // namespace helix::primitives
