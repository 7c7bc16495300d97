// IPOPT through the adapter: a problem with every feature the transcription uses (bounds, a
// constant block, a subset manifold, an equality and an active inequality) against its closed-form
// solution; then IPOPT and the augmented Lagrangian on the same small maneuver (the cross-check's
// claim: the same optimum).
#include "crosscheck/ipopt_grid_solver.hpp"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"

namespace helix::crosscheck {
namespace {

using primitives::AlOptions;
using primitives::AlResult;
using primitives::AugmentedLagrangian;

// r = x[index] - target: 1/2 r^2 pulls one entry of a block of Size to target.
template <int Size>
struct Pull {
  int index;
  double target;
  template <class T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[index] - T(target);
    return true;
  }
};

// r = x[0] - k[0]: pulls the first entry of x to a constant block's value.
struct PullTo {
  template <class T>
  bool operator()(const T* x, const T* k, T* r) const {
    r[0] = x[0] - k[0];
    return true;
  }
};

// c = x + y - 1.
struct SumMinusOne {
  template <class T>
  bool operator()(const T* x, const T* y, T* c) const {
    c[0] = x[0] + y[0] - T(1.0);
    return true;
  }
};

// g = x - 0.2 (<= 0).
struct AtMost {
  template <class T>
  bool operator()(const T* x, T* g) const {
    g[0] = x[0] - T(0.2);
    return true;
  }
};

template <int Size>
ceres::CostFunction* pull(int index, double target) {
  return new ceres::AutoDiffCostFunction<Pull<Size>, 1, Size>(new Pull<Size>{index, target});
}

// min 1/2 [(x-2)^2 + (y-1)^2 + (z-3)^2 + (w0-k)^2 + w1^2]
//   s.t. x + y = 1, x <= 0.2, z <= 2.5, w1 fixed at 5 (subset manifold), k = 4 constant.
// Closed form: x = 0.2, y = 0.8 (the equality's line cut by the inequality), z = 2.5 (bound),
// w0 = 4, w1 = 5; multipliers: lambda = -(y - 1) = 0.2 on the equality, mu = -(x - 2) - lambda
// = 1.6 on the inequality.
struct ClosedForm {
  double x = 0.0, y = 0.0, z = 0.0, k = 4.0;
  double w[2] = {0.0, 5.0};
  ceres::Problem problem;
  AugmentedLagrangian al{&problem};
  ClosedForm() {
    problem.AddResidualBlock(pull<1>(0, 2.0), nullptr, &x);
    problem.AddResidualBlock(pull<1>(0, 1.0), nullptr, &y);
    problem.AddResidualBlock(pull<1>(0, 3.0), nullptr, &z);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PullTo, 1, 2, 1>(new PullTo), nullptr,
                             w, &k);
    problem.AddResidualBlock(pull<2>(1, 0.0), nullptr, w);
    al.add_equality(new ceres::AutoDiffCostFunction<SumMinusOne, 1, 1, 1>(new SumMinusOne),
                    {&x, &y});
    al.add_inequality(new ceres::AutoDiffCostFunction<AtMost, 1, 1>(new AtMost), {&x});
    problem.SetParameterUpperBound(&z, 0, 2.5);
    problem.SetParameterBlockConstant(&k);
    problem.SetManifold(w, new ceres::SubsetManifold(2, {1}));
  }
};

TEST(Ipopt, SolvesAProblemWithBoundsFixedEntriesAndConstraintsToItsClosedForm) {
  ClosedForm p;
  AlOptions al;
  al.constraint_tolerance = 1e-9;
  IpoptOptions o;
  o.tolerance = 1e-10;
  const AlResult r = solve_with_ipopt(p.problem, p.al, al, o);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(p.x, 0.2, 1e-7);
  EXPECT_NEAR(p.y, 0.8, 1e-7);
  EXPECT_NEAR(p.z, 2.5, 1e-7);
  EXPECT_NEAR(p.w[0], 4.0, 1e-7);
  EXPECT_EQ(p.w[1], 5.0);  // fixed by the manifold: never a variable of IPOPT's
  EXPECT_EQ(p.k, 4.0);
  EXPECT_LE(r.violation, 1e-9);
  // The AL's own KKT measure at IPOPT's answer (least-squares multipliers 0.2 and 1.6).
  EXPECT_LE(r.optimality, 1e-6);
  EXPECT_EQ(r.outer_iterations, 1);
  EXPECT_GT(r.inner_iterations, 0);
}

TEST(Ipopt, ReportsAnInfeasibleProblemAsNotConverged) {
  ClosedForm p;
  // x >= 0.5 contradicts x <= 0.2: no feasible point.
  p.problem.SetParameterLowerBound(&p.x, 0, 0.5);
  p.problem.SetParameterUpperBound(&p.x, 0, 10.0);
  const AlResult r = solve_with_ipopt(p.problem, p.al, AlOptions{});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("IPOPT"), std::string::npos) << r.reason;
}

TEST(Ipopt, StopsWhenTheCallerAsks) {
  ClosedForm p;
  AlOptions al;
  al.stop = [] { return true; };
  const AlResult r = solve_with_ipopt(p.problem, p.al, al);
  EXPECT_EQ(r.status, AlResult::Status::kStopped) << r.reason;
}

// The level 30 m/s -> 0.2 rad/s turn on grids up to 16 elements, once with the augmented
// Lagrangian and once with IPOPT through the same refinement: the same optimum on every grid.
TEST(Ipopt, AgreesWithTheAugmentedLagrangianOnASmallManeuver) {
  using primitives::test::lynx;
  using primitives::test::request;
  const primitives::TrimSolution from = primitives::solve_trim(lynx(), request(30.0));
  const primitives::TrimSolution to = primitives::solve_trim(lynx(), request(30.0, 0.0, 0.2));
  ASSERT_TRUE(from.ok() && to.ok());
  primitives::ManeuverOptions o;
  o.max_elements = 16;
  o.max_elements_verification = 16;
  o.refinement_tolerance = 0.5;
  o.verify = false;  // the NLPs are compared, not the transcription's accuracy
  const primitives::ManeuverSolution ceres =
      primitives::solve_maneuver(lynx(), from.trim, to.trim, o);
  o.grid_solver = ipopt_grid_solver();
  const primitives::ManeuverSolution ipopt =
      primitives::solve_maneuver(lynx(), from.trim, to.trim, o);
  // The same ladder of grids (4, 8, 16 elements); each converges with both, to the same J and
  // Delta t.
  ASSERT_EQ(ceres.levels.size(), ipopt.levels.size());
  ASSERT_GE(ceres.levels.size(), 3U);
  for (std::size_t i = 0; i < ceres.levels.size(); ++i) {
    const primitives::GridLevel& a = ceres.levels[i];
    const primitives::GridLevel& b = ipopt.levels[i];
    std::printf(
        "N %3d: J %.6f s (AL) %.6f s (IPOPT), dt %.5f / %.5f s, iterations %d / %d, "
        "violation %.1e / %.1e, optimality %.1e / %.1e\n",
        a.elements, a.cost, b.cost, a.duration, b.duration, a.al.inner_iterations,
        b.al.inner_iterations, a.al.violation, b.al.violation, a.al.optimality, b.al.optimality);
    ASSERT_EQ(a.elements, b.elements);
    ASSERT_TRUE(a.al.ok()) << a.al.reason;
    ASSERT_TRUE(b.al.ok()) << b.al.reason;
    EXPECT_NEAR(a.cost, b.cost, 1e-4 * b.cost);
    EXPECT_NEAR(a.duration, b.duration, 1e-4 * b.duration);
    EXPECT_LE(b.al.violation, o.al.constraint_tolerance);
    EXPECT_LE(b.al.optimality, o.al.optimality_tolerance);
  }
  const double j_ipopt = ipopt.levels.back().cost;
  EXPECT_GT(j_ipopt, ipopt.maneuver.duration);
}

}  // namespace
}  // namespace helix::crosscheck
