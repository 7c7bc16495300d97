// Moerder-Calise output feedback against a closed form (a plant stabilised by position
// feedback alone) and against full-state LQR when C = I, where the two must coincide.
#include "control/output_feedback.hpp"

#include <gtest/gtest.h>

#include "control/lqr.hpp"

namespace helix::control {
namespace {

// x1' = x2, x2' = -x2 + u, y = x1, u = -k y, Q = diag(q, 0), R = r, X = I. Hand solution of
// Ac^T P + P Ac + diag(q + r k^2, 0) = 0: J(k) = tr P = (q + r k^2)(2 + k) / (2 k), minimal
// where k^2 (k + 1) = q / r: q = 2, r = 1 give k* = 1, J* = 4.5.
TEST(OutputFeedback, PositionFeedbackClosedForm) {
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), q = Eigen::MatrixXd::Zero(2, 2);
  a << 0, 1, 0, -1;
  b << 0, 1;
  c << 1, 0;
  q(0, 0) = 2.0;
  const Eigen::MatrixXd r = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::MatrixXd x0 = Eigen::MatrixXd::Identity(2, 2);
  for (double k0 : {0.05, 0.4, 3.0, 20.0}) {
    const OutputFeedbackResult res =
        solve_output_feedback(a, b, c, q, r, x0, Eigen::MatrixXd::Constant(1, 1, k0));
    ASSERT_TRUE(res.ok()) << res.reason << " from k0 = " << k0;
    EXPECT_NEAR(res.k(0, 0), 1.0, 1e-5) << k0;
    EXPECT_NEAR(res.cost, 4.5, 1e-9) << k0;
    for (const auto& l : res.closed_loop_eigenvalues) EXPECT_LT(l.real(), 0.0);
    // The full-state LQR cost is a lower bound.
    const LqrResult full = lqr(a, b, q, r);
    ASSERT_TRUE(full.ok());
    EXPECT_LE(full.p.trace(), res.cost);
  }
}

TEST(OutputFeedback, EqualsFullStateLqrWhenCIsTheIdentity) {
  // A 4-state, 2-input unstable plant; any stabilising start converges to the LQR gain.
  Eigen::MatrixXd a(4, 4), b(4, 2);
  a << 0.1, 1.0, 0.0, 0.0,  //
      0.5, -0.2, 0.3, 0.0,  //
      0.0, 0.0, 0.05, 1.0,  //
      0.0, 0.4, -0.6, -0.3;
  b << 0, 0, 1, 0.2, 0, 0, 0.1, 1;
  const Eigen::MatrixXd q = Eigen::Vector4d(1.0, 0.5, 2.0, 0.1).asDiagonal();
  const Eigen::MatrixXd r = Eigen::Vector2d(0.3, 1.5).asDiagonal();
  const LqrResult full = lqr(a, b, q, r);
  ASSERT_TRUE(full.ok()) << full.reason;
  const Eigen::MatrixXd c = Eigen::MatrixXd::Identity(4, 4);
  Eigen::MatrixXd x0 = Eigen::MatrixXd::Identity(4, 4);
  x0(0, 1) = x0(1, 0) = 0.3;
  const OutputFeedbackResult res = solve_output_feedback(a, b, c, q, r, x0, 1.6 * full.k);
  ASSERT_TRUE(res.ok()) << res.reason;
  EXPECT_LT((res.k - full.k).cwiseAbs().maxCoeff(), 1e-6 * full.k.cwiseAbs().maxCoeff());
  EXPECT_NEAR(res.cost, (full.p * x0).trace(), 1e-9 * res.cost);
}

TEST(OutputFeedback, UnstableStartIsRefused) {
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2);
  a << 0, 1, 0, -1;
  b << 0, 1;
  c << 1, 0;
  const OutputFeedbackResult res = solve_output_feedback(
      a, b, c, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1),
      Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Constant(1, 1, -1.0));
  EXPECT_EQ(res.status, OutputFeedbackResult::Status::kUnstableStart);
  EXPECT_FALSE(res.ok());
}

}  // namespace
}  // namespace helix::control
