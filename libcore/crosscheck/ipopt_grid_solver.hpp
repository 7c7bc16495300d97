// IPOPT (Waechter & Biegler 2006, the interior-point method) on the very NLP the augmented
// Lagrangian solves on one grid of the transcription (31)-(33): the unknowns, bounds and objective
// of the ceres::Problem, the equalities and inequalities of the AugmentedLagrangian, the same
// scaling, exact first derivatives from the same cost functions (the same Jets), a
// limited-memory (BFGS) Hessian of the Lagrangian. A cross-check of the production solver's
// optimality and a benchmark against it (issue 16), not a second production path.
#pragma once

#include <ceres/problem.h>

#include "primitives/augmented_lagrangian.hpp"
#include "primitives/maneuver_solver.hpp"

namespace helix::crosscheck {

struct IpoptOptions {
  double tolerance = 1e-7;             // IPOPT `tol`: its scaled KKT error at convergence
  double acceptable_tolerance = 1e-5;  // `acceptable_tol`, after `acceptable_iter` iterations
  int max_iterations = 3000;
  int print_level = 0;  // 0 silent, 5 IPOPT's iteration log
};

// Solves the NLP from the problem's current parameter values and leaves the solution there.
// The result is measured as the AL measures its own: `violation` and `optimality` are
// constraints.violation() and constraints.optimality() at IPOPT's answer; `inner_iterations` are
// IPOPT's iterations (one `outer`). Converged when IPOPT reports success (or an acceptable level)
// and the violation is within al.constraint_tolerance; al.stop is polled every iteration.
// Supports bounds, constant blocks and subset manifolds (fixed components); throws
// std::invalid_argument on any other manifold.
primitives::AlResult solve_with_ipopt(ceres::Problem& problem,
                                      primitives::AugmentedLagrangian& constraints,
                                      const primitives::AlOptions& al,
                                      const IpoptOptions& options = {});

// The same, as ManeuverOptions::grid_solver.
primitives::GridNlpSolver ipopt_grid_solver(const IpoptOptions& options = {});

}  // namespace helix::crosscheck
