// Augmented-Lagrangian outer loop around Ceres (which knows only bounds): equalities c(x) = 0
// and inequalities g(x) <= 0 (Rockafellar form) become least-squares residual blocks, used by
// the trim optimisation (25) and the maneuver transcription (31)-(33).
#pragma once

#include <ceres/ceres.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "primitives/kkt_residual.hpp"

namespace helix::primitives {

struct AlOptions {
  double initial_penalty = 10.0;  // mu_0
  double penalty_growth = 10.0;   // mu <- growth mu when the violation does not drop enough
  double max_penalty = 1e8;
  double required_reduction = 0.25;    // violation must drop below this fraction of the last one
  double constraint_tolerance = 1e-6;  // max |c|, max(g, 0) at convergence (scaled units)
  double optimality_tolerance = 1e-5;  // KKT residual (kkt_residual.hpp), scaled units
  int max_outer_iterations = 25;
  int max_inner_iterations = 200;  // Ceres iterations per subproblem
  // The caller's stop request (e.g. a time limit kept by a service: libcore reads no clock),
  // polled before every Ceres iteration; when it returns true the solve ends kStopped.
  std::function<bool()> stop;
};

struct AlResult {
  enum class Status { kConverged, kNotConverged, kNotFinite, kStopped };
  Status status = Status::kNotConverged;
  int outer_iterations = 0;
  int inner_iterations = 0;
  double violation = 0.0;   // scaled, max over all constraints
  double optimality = 0.0;  // KKT residual with least-squares multipliers (kkt_residual.hpp)
  double penalty = 0.0;     // final mu
  std::string reason;       // empty when converged
  bool ok() const { return status == Status::kConverged; }
};

// Builds the AL terms into a ceres::Problem that already holds the objective residuals
// (sqrt-weighted, so that 1/2 |r|^2 is the cost) and the variables with their bounds.
//
// Terms: an equality row c contributes r = sqrt(mu) (c + lambda/mu), an inequality row g the
// Rockafellar r = sqrt(mu) max(0, g + lambda/mu); 1/2 r^2 is then, up to a constant in x, the
// augmented Lagrangian lambda c + mu/2 c^2 (resp. its max form). Outer iteration k:
//   1. minimise f + AL terms with Ceres (trust region, the given linear solver);
//   2. measure the violation eta = max(|c|, max(g, 0)) and the optimality omega = the
//      projected KKT residual with least-squares multipliers (kkt_residual.hpp; the gradient
//      of the subproblem itself would carry mu times the round-off of c); stop when
//      eta <= tol_c and omega <= tol_opt;
//   3. update multipliers lambda <- lambda + mu c, lambda_g <- max(0, lambda_g + mu g);
//   4. if eta > tol_c and eta > required_reduction * eta_previous: mu <- growth * mu (capped);
//      a feasible iterate keeps its penalty, so mu stays as small as feasibility needs.
class AugmentedLagrangian {
 public:
  explicit AugmentedLagrangian(ceres::Problem* problem);
  AugmentedLagrangian(const AugmentedLagrangian&) = delete;
  AugmentedLagrangian& operator=(const AugmentedLagrangian&) = delete;

  // The cost function's residuals are the (already scaled) constraint values; ownership passes
  // to the problem (wrapped).
  void add_equality(ceres::CostFunction* constraint, const std::vector<double*>& blocks);
  void add_inequality(ceres::CostFunction* constraint, const std::vector<double*>& blocks);

  AlResult solve(const AlOptions& options, ceres::Solver::Options inner);

  // Violation at the current variable values, overall and of the equalities / inequalities.
  double violation() const;
  double equality_violation() const;
  double inequality_violation() const;
  // KKT residual at the current variables with least-squares multipliers (kkt_residual.hpp).
  double optimality() const;

  // The constrained problem as stated, for another solver of it (libcore/crosscheck): the
  // constraint functions c(x) = 0 / g(x) <= 0 unwrapped, and the problem's other residual blocks,
  // the objective 1/2 |r|^2.
  struct Constraint {
    const ceres::CostFunction* function;
    std::vector<double*> blocks;
    bool inequality;
  };
  std::vector<Constraint> constraints() const;
  std::vector<ceres::ResidualBlockId> objective_blocks() const;

 private:
  class Term;
  double max_violation(int kind) const;
  ceres::Problem* problem_;
  std::vector<Term*> terms_;  // owned by problem_
  std::vector<ConstraintBlock> constraint_blocks_;
  double mu_ = 10.0;
  double activity_ = 1e-6;  // inequality rows with g >= -activity_ count as active
};

}  // namespace helix::primitives
