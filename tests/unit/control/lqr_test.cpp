// Full-state LQR against closed forms: the scalar Riccati equation and the double integrator.
#include "control/lqr.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helix::control {
namespace {

Eigen::MatrixXd m1(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

TEST(Lqr, ScalarClosedForm) {
  // 2 a p - b^2 p^2 / r + q = 0, p > 0: p = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
  const double a = 0.8, b = 2.0, q = 3.0, r = 0.5;
  const LqrResult res = lqr(m1(a), m1(b), m1(q), m1(r));
  ASSERT_TRUE(res.ok()) << res.reason;
  const double p = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
  EXPECT_NEAR(res.p(0, 0), p, 1e-13);
  EXPECT_NEAR(res.k(0, 0), b * p / r, 1e-12);
  EXPECT_LT(a - b * res.k(0, 0), 0.0);
}

TEST(Lqr, DoubleIntegratorClosedForm) {
  // x1' = x2, x2' = u, Q = I, R = 1: P = [[sqrt 3, 1], [1, sqrt 3]], K = [1, sqrt 3].
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const LqrResult res = lqr(a, b, Eigen::MatrixXd::Identity(2, 2), m1(1.0));
  ASSERT_TRUE(res.ok()) << res.reason;
  EXPECT_NEAR(res.p(0, 0), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(res.p(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(res.p(1, 1), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(res.k(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(res.k(0, 1), std::sqrt(3.0), 1e-12);
  EXPECT_LT(res.riccati_residual, 1e-12);
}

TEST(Lqr, UncontrollableUnstableModeIsRefused) {
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0.5, 0, 0, -1;  // the unstable mode x1 is not reachable from u
  b << 0, 1;
  const LqrResult res = lqr(a, b, Eigen::MatrixXd::Identity(2, 2), m1(1.0));
  EXPECT_FALSE(res.ok());
  EXPECT_EQ(res.status, LqrResult::Status::kNotStabilisable);
}

TEST(Lqr, BadInputNamesTheProblem) {
  const LqrResult res = lqr(m1(1.0), m1(1.0), m1(1.0), m1(-1.0));
  EXPECT_EQ(res.status, LqrResult::Status::kBadInput);
  EXPECT_NE(res.reason.find("R is not positive definite"), std::string::npos);
  EXPECT_EQ(lqr(m1(NAN), m1(1.0), m1(1.0), m1(1.0)).status, LqrResult::Status::kBadInput);
}

}  // namespace
}  // namespace helix::control
