// The Hermite-Simpson transcription against independent references: central finite differences
// of the defect, and the exact trim trajectory (a helix, (12), (20c)) which must have no defect.
#include "primitives/transcription.hpp"

#include "primitives/dynamics_jacobian.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/rotation.hpp"
#include "test_support.hpp"

namespace helix::primitives {
namespace {

using test::lynx;
using test::request;

StateVec state_of_trim(const library::Trim& t) {
  vehicle::State<double> x;
  x.v_body = t.v_body;
  x.omega_body = t.omega_body;
  x.phi = t.attitude.phi;
  x.theta = t.attitude.theta;
  x.psi = t.attitude.psi;
  return pack(x, t.controls);
}

TEST(Transcription, DefectJacobianMatchesCentralDifferences) {
  const TrimSolution a = solve_trim(lynx(), request(30.0));
  const TrimSolution b = solve_trim(lynx(), request(30.0, 0.0, 0.2));
  ASSERT_TRUE(a.ok() && b.ok());
  Scales s;
  s.x.setConstant(0.5);
  s.w.setConstant(0.2);
  s.duration = 3.0;
  StateVec x0 = state_of_trim(a.trim).cwiseQuotient(s.x);
  StateVec x1 = state_of_trim(b.trim).cwiseQuotient(s.x);
  x1(ix::kR) = 40.0;
  RateVec w0(0.1, -0.2, 0.05, 0.3), w1(-0.1, 0.1, 0.2, -0.05), wc(0.3, 0.2, -0.1, 0.0);
  double tau = 1.1;
  double* blocks[6] = {x0.data(), w0.data(), x1.data(), w1.data(), wc.data(), &tau};
  const int sizes[6] = {kNz, kNu, kNz, kNu, kNu, 1};
  HermiteSimpsonDefect defect(&lynx(), {}, s, 3);
  std::vector<std::vector<double>> jac(6);
  double* jp[6];
  for (int b = 0; b < 6; ++b) {
    jac[b].assign(static_cast<std::size_t>(kNz * sizes[b]), 0.0);
    jp[b] = jac[b].data();
  }
  StateVec r;
  ASSERT_TRUE(defect.Evaluate(blocks, r.data(), jp));
  double worst = 0.0;
  for (int b = 0; b < 6; ++b) {
    for (int j = 0; j < sizes[b]; ++j) {
      const double step = 1e-6;
      const double keep = blocks[b][j];
      StateVec rp, rm;
      blocks[b][j] = keep + step;
      defect.Evaluate(blocks, rp.data(), nullptr);
      blocks[b][j] = keep - step;
      defect.Evaluate(blocks, rm.data(), nullptr);
      blocks[b][j] = keep;
      const StateVec fd = (rp - rm) / (2 * step);
      for (int i = 0; i < kNz; ++i) {
        const double analytic = jac[b][static_cast<std::size_t>(i * sizes[b] + j)];
        worst = std::max(worst, std::abs(analytic - fd(i)) / (1.0 + std::abs(fd(i))));
      }
    }
  }
  EXPECT_LT(worst, 1e-5);
}

// The midpoint path constraint: its value is the load factor / power at the Hermite-Simpson
// midpoint computed independently (element_midpoint + path_outputs), its Jacobian central
// differences.
TEST(Transcription, MidpointPathConstraintMatchesTheMidpointAndCentralDifferences) {
  const TrimSolution a = solve_trim(lynx(), request(30.0));
  const TrimSolution b = solve_trim(lynx(), request(30.0, 0.0, 0.2));
  ASSERT_TRUE(a.ok() && b.ok());
  Scales s;
  s.x.setConstant(0.5);
  s.w.setConstant(0.2);
  s.duration = 3.0;
  StateVec x0 = state_of_trim(a.trim).cwiseQuotient(s.x);
  StateVec x1 = state_of_trim(b.trim).cwiseQuotient(s.x);
  x1(ix::kR) = 40.0;
  RateVec w0(0.1, -0.2, 0.05, 0.3), w1(-0.1, 0.1, 0.2, -0.05);
  double tau = 1.1;
  const int elements = 3;
  double* blocks[5] = {x0.data(), w0.data(), x1.data(), w1.data(), &tau};
  const int sizes[5] = {kNz, kNu, kNz, kNu, 1};
  const double n_max = 1.5;
  MidpointPathConstraint c(&lynx(), {}, s, elements, n_max, 0.0);
  std::vector<std::vector<double>> jac(5);
  double* jp[5];
  for (int k = 0; k < 5; ++k) {
    jac[k].assign(static_cast<std::size_t>(2 * sizes[k]), 0.0);
    jp[k] = jac[k].data();
  }
  double r[2];
  ASSERT_TRUE(c.Evaluate(blocks, r, jp));
  const double h = tau * s.duration / elements;
  const StateVec xc = element_midpoint(lynx(), {}, x0.cwiseProduct(s.x), w0.cwiseProduct(s.w),
                                       x1.cwiseProduct(s.x), w1.cwiseProduct(s.w), h);
  const PathOutputs o = path_outputs(lynx(), {}, xc, false);
  EXPECT_NEAR(r[0], (o.load_factor - n_max) / 0.1, 1e-12);
  EXPECT_NEAR(r[1], (o.power_ratio - 1.0) / 0.1, 1e-12);
  double worst = 0.0;
  for (int k = 0; k < 5; ++k) {
    for (int j = 0; j < sizes[k]; ++j) {
      const double step = 1e-6;
      const double keep = blocks[k][j];
      double rp[2], rm[2];
      blocks[k][j] = keep + step;
      c.Evaluate(blocks, rp, nullptr);
      blocks[k][j] = keep - step;
      c.Evaluate(blocks, rm, nullptr);
      blocks[k][j] = keep;
      for (int i = 0; i < 2; ++i) {
        const double fd = (rp[i] - rm[i]) / (2 * step);
        const double analytic = jac[k][static_cast<std::size_t>(i * sizes[k] + j)];
        worst = std::max(worst, std::abs(analytic - fd) / (1.0 + std::abs(fd)));
      }
    }
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(Transcription, ExactTrimHelixHasNoDefect) {
  // A level turn held for 2 s: psi grows at the turn rate (12), r follows the helix (20c).
  const TrimSolution t = solve_trim(lynx(), request(30.0, 0.0, 0.2));
  ASSERT_TRUE(t.ok()) << t.reason;
  const double dt = 2.0, w = 0.2;
  StateVec x0 = state_of_trim(t.trim);
  StateVec x1 = x0;
  x1(ix::kPsi) += w * dt;
  const kinematics::Vec3<double> e3(0, 0, 1);
  x1.segment<3>(ix::kR) =
      kinematics::rotation_integral<double>(kinematics::Vec3<double>(e3 * (w * dt))) *
      t.trim.v_ned() * dt;
  const StateVec d =
      element_defect(lynx(), {}, x0, RateVec::Zero(), x1, RateVec::Zero(), RateVec::Zero(), dt);
  // Simpson's rule on the helix: error O(h^5) ~ (w dt)^4 / 2880 of the displacement.
  EXPECT_LT(d.head<9>().cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(d.segment<3>(ix::kR).norm(), 60.0 * std::pow(w * dt, 4) / 2000.0);
}

TEST(Transcription, ControlInterpolantIsContinuousWithRatesAtTheNodes) {
  Grid g;
  g.duration = 2.0;
  for (int k = 0; k < 3; ++k) {
    StateVec x = StateVec::Zero();
    x.tail<kNu>().setConstant(0.1 * k * k);
    g.x.push_back(x);
  }
  g.w = {RateVec::Zero(), RateVec::Constant(0.2), RateVec::Constant(0.2)};
  g.wc = {RateVec::Constant(0.1), RateVec::Constant(0.2)};
  // Element 0: rate 0.2 t (linear through 0, 0.1, 0.2), u = 0.1 t^2 -> 0.1 at t = 1; element 1:
  // constant rate 0.2 from 0.1.
  EXPECT_NEAR(control_at(g, 0.5).a1, 0.1 * 0.25, 1e-12);
  EXPECT_NEAR(control_at(g, 1.0 - 1e-9).b1, control_at(g, 1.0 + 1e-9).b1, 1e-8);
  EXPECT_NEAR(control_at(g, 1.5).theta0_mr, 0.1 + 0.2 * 0.5, 1e-12);
}

}  // namespace
}  // namespace helix::primitives
