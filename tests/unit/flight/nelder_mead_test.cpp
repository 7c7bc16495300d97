// The simplex against functions with known minima: a shifted quadratic bowl (exact minimum), the
// Rosenbrock valley (minimum (1, 1)), and the evaluation budget respected.
#include "flight/nelder_mead.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helix::flight {
namespace {

TEST(NelderMead, FindsTheMinimumOfAShiftedBowl) {
  auto bowl = [](const std::vector<double>& x) {
    return std::pow(x[0] - 1.5, 2) + 4.0 * std::pow(x[1] + 0.5, 2) + std::pow(x[2], 2) + 3.0;
  };
  const NelderMeadResult r = nelder_mead(bowl, {0.0, 0.0, 0.0}, 0.5, 2000, 1e-14);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 1.5, 1e-5);
  EXPECT_NEAR(r.x[1], -0.5, 1e-5);
  EXPECT_NEAR(r.x[2], 0.0, 1e-5);
  EXPECT_NEAR(r.f, 3.0, 1e-10);
}

TEST(NelderMead, FollowsTheRosenbrockValley) {
  auto rosenbrock = [](const std::vector<double>& x) {
    return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
  };
  const NelderMeadResult r = nelder_mead(rosenbrock, {-1.2, 1.0}, 0.5, 5000, 1e-16);
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 1.0, 2e-4);
}

TEST(NelderMead, StopsAtTheBudgetAndTreatsNanAsWorst) {
  int calls = 0;
  auto f = [&](const std::vector<double>& x) {
    ++calls;
    return x[0] > 2.0 ? NAN : (x[0] - 3.0) * (x[0] - 3.0);  // the minimum is behind NaN
  };
  const NelderMeadResult r = nelder_mead(f, {0.0}, 0.5, 25, 0.0);
  EXPECT_EQ(calls, r.evaluations);
  EXPECT_LE(r.evaluations, 26);
  EXPECT_LE(r.x[0], 2.0);
  EXPECT_GT(r.x[0], 1.9);
}

}  // namespace
}  // namespace helix::flight
