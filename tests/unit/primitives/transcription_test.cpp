// The Hermite-Simpson transcription against independent references: central finite differences
// of the defect, and the exact trim trajectory (a helix, (12), (20c)) which must have no defect.
#include "primitives/transcription.hpp"

#include "primitives/dynamics_jacobian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "kinematics/rotation.hpp"
#include "test_support.hpp"

namespace helix::primitives {
namespace {

using test::lynx;
using test::request;

StateVec state_of_trim(const library::Trim& t) { return pack(t.state(0.0), t.controls); }

// An element between the 30 m/s level trim and the 0.2 rad/s turn, with rates and Delta t off
// any solution, in scaled variables (scales 0.5 / 0.2 / 3 s).
struct ElementPoint {
  Scales s;
  StateVec x0, x1;
  RateVec w0{0.1, -0.2, 0.05, 0.3}, w1{-0.1, 0.1, 0.2, -0.05}, wc{0.3, 0.2, -0.1, 0.0};
  double tau = 1.1;
  bool trims_ok = false;
  ElementPoint() {
    s.x.setConstant(0.5);
    s.w.setConstant(0.2);
    s.duration = 3.0;
    const TrimSolution a = solve_trim(lynx(), request(30.0));
    const TrimSolution b = solve_trim(lynx(), request(30.0, 0.0, 0.2));
    trims_ok = a.ok() && b.ok();
    x0 = state_of_trim(a.trim).cwiseQuotient(s.x);
    x1 = state_of_trim(b.trim).cwiseQuotient(s.x);
    x1(ix::kR) = 40.0;
  }
};

// Max over the Jacobian's entries of |analytic - central difference| / (1 + |difference|).
double worst_jacobian_error(const ceres::CostFunction& f, double* const* blocks) {
  const std::vector<int32_t>& sizes = f.parameter_block_sizes();
  const std::size_t rows = static_cast<std::size_t>(f.num_residuals());
  std::vector<std::vector<double>> jac(sizes.size());
  std::vector<double*> jp(sizes.size());
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    jac[b].assign(rows * static_cast<std::size_t>(sizes[b]), 0.0);
    jp[b] = jac[b].data();
  }
  std::vector<double> r(rows), rp(rows), rm(rows);
  if (!f.Evaluate(blocks, r.data(), jp.data())) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    for (int j = 0; j < sizes[b]; ++j) {
      const double step = 1e-6;
      const double keep = blocks[b][j];
      blocks[b][j] = keep + step;
      f.Evaluate(blocks, rp.data(), nullptr);
      blocks[b][j] = keep - step;
      f.Evaluate(blocks, rm.data(), nullptr);
      blocks[b][j] = keep;
      for (std::size_t i = 0; i < rows; ++i) {
        const double fd = (rp[i] - rm[i]) / (2 * step);
        const double analytic =
            jac[b][i * static_cast<std::size_t>(sizes[b]) + static_cast<std::size_t>(j)];
        worst = std::max(worst, std::abs(analytic - fd) / (1.0 + std::abs(fd)));
      }
    }
  }
  return worst;
}

TEST(Transcription, DefectJacobianMatchesCentralDifferences) {
  ElementPoint e;
  ASSERT_TRUE(e.trims_ok);
  double* blocks[6] = {e.x0.data(), e.w0.data(), e.x1.data(), e.w1.data(), e.wc.data(), &e.tau};
  const HermiteSimpsonDefect defect(&lynx(), {}, e.s, 3);
  EXPECT_LT(worst_jacobian_error(defect, blocks), 1e-5);
}

// The midpoint path constraint: its value is the load factor / power at the Hermite-Simpson
// midpoint computed independently (element_midpoint + path_outputs), its Jacobian central
// differences.
TEST(Transcription, MidpointPathConstraintMatchesTheMidpointAndCentralDifferences) {
  ElementPoint e;
  ASSERT_TRUE(e.trims_ok);
  const int elements = 3;
  const double n_max = 1.5;
  double* blocks[5] = {e.x0.data(), e.w0.data(), e.x1.data(), e.w1.data(), &e.tau};
  const MidpointPathConstraint c(&lynx(), {}, e.s, elements, n_max, 0.0);
  double r[2];
  ASSERT_TRUE(c.Evaluate(blocks, r, nullptr));
  const double h = e.tau * e.s.duration / elements;
  const StateVec xc =
      element_midpoint(lynx(), {}, e.x0.cwiseProduct(e.s.x), e.w0.cwiseProduct(e.s.w),
                       e.x1.cwiseProduct(e.s.x), e.w1.cwiseProduct(e.s.w), h);
  const PathOutputs o = path_outputs(lynx(), {}, xc, false);
  EXPECT_NEAR(r[0], (o.load_factor - n_max) / 0.1, 1e-12);
  EXPECT_NEAR(r[1], (o.power_ratio - 1.0) / 0.1, 1e-12);
  EXPECT_LT(worst_jacobian_error(c, blocks), 1e-5);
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
