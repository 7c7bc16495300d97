// solve_lyapunov against the closed form of the scalar case and against the steady state of the
// differential Lyapunov equation dP/dt = A^T P + P A + Q integrated by RK4 (P(inf) solves it).
#include "control/lyapunov.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace helix::control {
namespace {

TEST(Lyapunov, ScalarClosedForm) {
  Eigen::MatrixXd a(1, 1), q(1, 1);
  a << -0.7;
  q << 3.0;
  const Eigen::MatrixXd x = solve_lyapunov(a, q);
  ASSERT_EQ(x.size(), 1);
  EXPECT_NEAR(x(0, 0), 3.0 / 1.4, 1e-14);  // 2 a x + q = 0
}

Eigen::MatrixXd integrate_to_steady_state(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  const double slowest = es.eigenvalues().real().cwiseAbs().minCoeff();
  const double fastest = es.eigenvalues().cwiseAbs().maxCoeff();
  const double h = 0.05 / fastest;
  const int steps = static_cast<int>(40.0 / slowest / h);
  auto f = [&](const Eigen::MatrixXd& p) -> Eigen::MatrixXd {
    return a.transpose() * p + p * a + q;
  };
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(a.rows(), a.cols());
  for (int i = 0; i < steps; ++i) {
    const Eigen::MatrixXd k1 = f(p), k2 = f(p + 0.5 * h * k1), k3 = f(p + 0.5 * h * k2),
                          k4 = f(p + h * k3);
    p += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return p;
}

TEST(Lyapunov, MatchesTheIntegralOfTheDifferentialEquation) {
  // A stable 5x5 with complex modes and a non-normal part; Q symmetric positive definite.
  Eigen::MatrixXd a(5, 5);
  a << -1.0, 2.0, 0.0, 0.3, 0.0,  //
      -2.0, -1.0, 0.5, 0.0, 0.1,  //
      0.0, 0.0, -0.4, 1.0, 0.0,   //
      0.2, 0.0, -1.0, -0.4, 0.7,  //
      0.0, 0.3, 0.0, 0.0, -2.5;
  Eigen::MatrixXd l = Eigen::MatrixXd::Random(5, 5);
  const Eigen::MatrixXd q = l * l.transpose() + Eigen::MatrixXd::Identity(5, 5);
  const Eigen::MatrixXd x = solve_lyapunov(a, q);
  const Eigen::MatrixXd reference = integrate_to_steady_state(a, q);
  EXPECT_LT((x - reference).cwiseAbs().maxCoeff(), 1e-7 * reference.cwiseAbs().maxCoeff());
  EXPECT_EQ((x - x.transpose()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Lyapunov, SingularOperatorGivesAnEmptyResult) {
  Eigen::MatrixXd a(2, 2), q = Eigen::MatrixXd::Identity(2, 2);
  a << 1.0, 0.0, 0.0, -1.0;  // lambda_1 + lambda_2 = 0
  EXPECT_EQ(solve_lyapunov(a, q).size(), 0);
}

TEST(Lyapunov, HurwitzTest) {
  Eigen::MatrixXd a(2, 2);
  a << -1.0, 5.0, 0.0, -0.01;
  EXPECT_TRUE(is_hurwitz(a));
  EXPECT_FALSE(is_hurwitz(a, 0.1));
  a(1, 1) = 0.01;
  EXPECT_FALSE(is_hurwitz(a));
}

}  // namespace
}  // namespace helix::control
