// The augmented-Lagrangian loop and its KKT measure on small problems with closed-form
// solutions and multipliers.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "primitives/augmented_lagrangian.hpp"

namespace helix::primitives {
namespace {

// r = x - target: 1/2 r^2 pulls x to target.
struct Pull {
  double target;
  template <class T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(target);
    return true;
  }
};

// c = x + y - 1 (an equality, or an inequality c <= 0).
struct SumMinusOne {
  template <class T>
  bool operator()(const T* x, const T* y, T* c) const {
    c[0] = x[0] + y[0] - T(1.0);
    return true;
  }
};

ceres::CostFunction* pull(double target) {
  return new ceres::AutoDiffCostFunction<Pull, 1, 1>(new Pull{target});
}
ceres::CostFunction* sum_minus_one() {
  return new ceres::AutoDiffCostFunction<SumMinusOne, 1, 1, 1>(new SumMinusOne);
}

ceres::Solver::Options dense() {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.function_tolerance = 1e-15;
  o.gradient_tolerance = 1e-14;
  o.parameter_tolerance = 1e-15;
  return o;
}

// min 1/2 (x-2)^2 + 1/2 (y-1)^2 s.t. x + y = 1: x = 1, y = 0, lambda = 1.
struct EqualityProblem {
  double x = 0.0;
  double y = 0.0;
  ceres::Problem problem;
  AugmentedLagrangian al{&problem};
  AlOptions o;
  EqualityProblem() {
    problem.AddResidualBlock(pull(2.0), nullptr, &x);
    problem.AddResidualBlock(pull(1.0), nullptr, &y);
    al.add_equality(sum_minus_one(), {&x, &y});
    o.constraint_tolerance = 1e-10;
    o.optimality_tolerance = 1e-8;
  }
};

TEST(AugmentedLagrangian, EqualityMeetsTheClosedForm) {
  EqualityProblem p;
  auto& [x, y, problem, al, o] = p;
  const AlResult r = al.solve(o, dense());
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(x, 1.0, 1e-8);
  EXPECT_NEAR(y, 0.0, 1e-8);
  EXPECT_LE(r.optimality, 1e-8);
}

// The caller's stop request ends the solve at once, with the variables where Ceres left them
// and the reason; a request that never comes changes nothing (the same closed form).
TEST(AugmentedLagrangian, AStopRequestEndsTheSolveAndNamesIt) {
  EqualityProblem p;
  auto& [x, y, problem, al, o] = p;
  int polls = 0;
  o.stop = [&polls] { return ++polls > 0; };
  const AlResult stopped = al.solve(o, dense());
  EXPECT_EQ(stopped.status, AlResult::Status::kStopped);
  EXPECT_EQ(stopped.outer_iterations, 1);
  EXPECT_NE(stopped.reason.find("stopped by the caller in outer iteration 1"), std::string::npos)
      << stopped.reason;
  EXPECT_GT(std::abs(x + y - 1.0), 1e-3);  // not the solution: the solve was cut short

  x = 0.0;
  y = 0.0;
  o.stop = [] { return false; };
  const AlResult r = al.solve(o, dense());
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(x, 1.0, 1e-8);
  EXPECT_NEAR(y, 0.0, 1e-8);
}

// The KKT residual with least-squares multipliers at a feasible, non-optimal point:
// grad f = (-1.5, -0.5), a = (1, 1), lambda_LS = 1, residual (-0.5, 0.5): omega = 0.5,
// independent of the penalty.
TEST(AugmentedLagrangian, KktResidualAtAFeasiblePointIsTheClosedForm) {
  for (const double mu : {1.0, 1e4, 1e8}) {
    double x = 0.5;
    double y = 0.5;
    ceres::Problem problem;
    problem.AddResidualBlock(pull(2.0), nullptr, &x);
    problem.AddResidualBlock(pull(1.0), nullptr, &y);
    AugmentedLagrangian al(&problem);
    al.add_equality(sum_minus_one(), {&x, &y});
    AlOptions o;
    o.initial_penalty = mu;
    o.max_outer_iterations = 0;  // no solve: the measure at the given point
    al.solve(o, dense());
    EXPECT_NEAR(al.optimality(), 0.5, 1e-12) << "mu " << mu;
    x = 1.0;
    y = 0.0;
    EXPECT_NEAR(al.optimality(), 0.0, 1e-12) << "mu " << mu;
  }
}

// Inequality x + y <= 1 at (1, 0), pulls to (2s, s): grad f = (1 - 2s, -s). s = 1: lambda_LS = 1
// >= 0, a KKT point (omega = 0) though its AL multiplier is still 0 (weakly active). s = -1:
// lambda_LS = -2 < 0, residual (1, -1), and the row's pull |lambda| |a| = 2: omega = 2.
TEST(AugmentedLagrangian, KktResidualChecksTheInequalityMultiplierSign) {
  for (const double sign : {1.0, -1.0}) {
    double x = 1.0;
    double y = 0.0;
    ceres::Problem problem;
    problem.AddResidualBlock(pull(2.0 * sign), nullptr, &x);
    problem.AddResidualBlock(pull(1.0 * sign), nullptr, &y);
    AugmentedLagrangian al(&problem);
    al.add_inequality(sum_minus_one(), {&x, &y});
    AlOptions o;
    o.max_outer_iterations = 0;
    al.solve(o, dense());
    EXPECT_NEAR(al.optimality(), sign > 0.0 ? 0.0 : 2.0, 1e-12) << "sign " << sign;
  }
}

// A variable held at its bound by a gradient pointing out of the box is a KKT point:
// min 1/2 (x-2)^2, x <= 1 (a Ceres bound) at x = 1: omega = 0; at x = 0.5 (free): 1.5.
TEST(AugmentedLagrangian, KktResidualProjectsOntoTheBounds) {
  double x = 1.0;
  double y = 0.0;
  ceres::Problem problem;
  problem.AddResidualBlock(pull(2.0), nullptr, &x);
  problem.AddResidualBlock(pull(0.0), nullptr, &y);
  problem.SetParameterUpperBound(&x, 0, 1.0);
  AugmentedLagrangian al(&problem);
  al.add_inequality(sum_minus_one(), {&x, &y});  // x + y <= 1, active but slack-free
  AlOptions o;
  o.max_outer_iterations = 0;
  al.solve(o, dense());
  EXPECT_NEAR(al.optimality(), 0.0, 1e-12);
  x = 0.5;
  EXPECT_NEAR(al.optimality(), 1.5, 1e-12);
}

}  // namespace
}  // namespace helix::primitives
