// The Ceres trim (24)-(25) against independent references: the model's state derivative
// evaluated directly, the Newton trim of libcore/vehicle, the envelope.
#include "primitives/trim_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/euler.hpp"
#include "test_support.hpp"
#include "vehicle/trim.hpp"

namespace helix::primitives {
namespace {

using test::lynx;
using test::request;

// The model's derivative at the trim: body accelerations zero, Euler rates (0, 0, turn rate).
void expect_equilibrium(const library::Trim& t, double turn_rate) {
  const vehicle::State<double> x = t.state(t.condition.altitude);
  const vehicle::Derivative<double> d =
      vehicle::evaluate(lynx(), x, t.controls, vehicle::Environment{},
                        static_cast<vehicle::Outputs<double>*>(nullptr));
  EXPECT_LT(d.v_body_dot.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(d.omega_body_dot.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_NEAR(d.attitude_dot.phi, 0.0, 1e-8);
  EXPECT_NEAR(d.attitude_dot.theta, 0.0, 1e-8);
  EXPECT_NEAR(d.attitude_dot.psi, turn_rate, 1e-8);
  // Inertial velocity flying North at the asked speed and climb rate (24c).
  EXPECT_NEAR(d.r_ned_dot.norm(), t.condition.speed, 1e-8);
  EXPECT_NEAR(-d.r_ned_dot.z(), t.condition.climb_rate, 1e-8);
  EXPECT_NEAR(d.r_ned_dot.y(), 0.0, 1e-8);
}

struct Case {
  double speed, climb, turn;
};

class SquareTrim : public ::testing::TestWithParam<Case> {};

TEST_P(SquareTrim, IsAnEquilibriumAndMatchesNewton) {
  const Case c = GetParam();
  const TrimSolution s = solve_trim(lynx(), request(c.speed, c.climb, c.turn));
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_LT(s.trim.report.residual, 1e-8);
  expect_equilibrium(s.trim, c.turn);
  if (c.speed > 0.0) {
    EXPECT_NEAR(s.trim.v_body.y(), 0.0, 1e-9);  // null side-slip (24e)
  }

  const vehicle::TrimResult n =
      vehicle::trim(lynx(), vehicle::FlightCondition{c.speed, c.climb, c.turn, 0.0, 0.0});
  ASSERT_TRUE(n.ok()) << n.reason;
  EXPECT_NEAR(s.trim.attitude.theta, n.state.attitude.theta, 1e-6);
  EXPECT_NEAR(s.trim.attitude.phi, n.state.attitude.phi, 1e-6);
  EXPECT_NEAR(s.trim.controls.a1, n.controls.a1, 1e-6);
  EXPECT_NEAR(s.trim.controls.b1, n.controls.b1, 1e-6);
  EXPECT_NEAR(s.trim.controls.theta0_mr, n.controls.theta0_mr, 1e-6);
  EXPECT_NEAR(s.trim.controls.theta0_tr, n.controls.theta0_tr, 1e-6);
  EXPECT_NEAR(s.trim.power_required, n.outputs.power_required, 1e-3 * n.outputs.power_required);
}

INSTANTIATE_TEST_SUITE_P(Lynx, SquareTrim,
                         ::testing::Values(Case{0.0, 0.0, 0.0}, Case{20.0, 0.0, 0.0},
                                           Case{30.0, 0.0, 0.0}, Case{30.0, 3.0, 0.0},
                                           Case{30.0, -3.0, 0.0}, Case{30.0, 0.0, 0.2},
                                           Case{30.0, 0.0, -0.2}, Case{60.0, 0.0, 0.0}));

TEST(Trim, LevelTurnLoadFactorIsOneOverCosRoll) {
  // Independent reference: in a coordinated level turn the aerodynamic force balances gravity
  // and the centripetal force, n = sqrt(1 + (V omega / g)^2).
  const double v = 30.0, w = 0.25;
  const TrimSolution s = solve_trim(lynx(), request(v, 0.0, w));
  ASSERT_TRUE(s.ok()) << s.reason;
  const double g = vehicle::Environment{}.gravity;
  EXPECT_NEAR(s.trim.load_factor, std::sqrt(1.0 + std::pow(v * w / g, 2)), 1e-6);
}

TEST(Trim, OtherPilotingConditionHoldsTheRollAngle) {
  TrimRequest r = request(30.0);
  r.piloting = PilotingCondition::kRoll;
  r.roll = 0.02;
  const TrimSolution s = solve_trim(lynx(), r);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_NEAR(s.trim.attitude.phi, 0.02, 1e-9);
  expect_equilibrium(s.trim, 0.0);
}

TEST(Trim, BeyondPowerAvailableIsRejectedWithAReason) {
  for (const Case c : {Case{120.0, 0.0, 0.0}, Case{30.0, 25.0, 0.0}}) {
    const TrimSolution s = solve_trim(lynx(), request(c.speed, c.climb, c.turn));
    EXPECT_FALSE(s.ok());
    EXPECT_FALSE(s.reason.empty());
    if (s.status == TrimStatus::kInfeasible) {
      EXPECT_NE(s.reason.find("power"), std::string::npos) << s.reason;
    }
  }
}

TEST(Trim, TooTightATurnExceedsTheLoadFactor) {
  // n = sqrt(1 + (30 * 0.5 / g)^2) = 1.82 > 1.5.
  const TrimSolution s = solve_trim(lynx(), request(30.0, 0.0, 0.5));
  ASSERT_EQ(s.status, TrimStatus::kInfeasible) << s.reason;
  EXPECT_NE(s.reason.find("load factor"), std::string::npos) << s.reason;
}

TEST(Trim, InvalidRequestIsRefused) {
  const TrimSolution s = solve_trim(lynx(), request(10.0, 20.0));
  EXPECT_EQ(s.status, TrimStatus::kInvalidRequest);
  EXPECT_FALSE(s.reason.empty());
}

TEST(Trim, MinimumPowerNeedsNoMoreThanTheZeroSideslipTrim) {
  const TrimSolution square = solve_trim(lynx(), request(30.0));
  const TrimSolution opt = solve_min_power_trim(lynx(), request(30.0));
  ASSERT_TRUE(square.ok()) << square.reason;
  ASSERT_TRUE(opt.ok()) << opt.reason;
  EXPECT_LT(opt.trim.report.residual, 1e-8);
  EXPECT_LE(opt.outputs.power_required, square.outputs.power_required * (1.0 + 1e-9));
  expect_equilibrium(opt.trim, 0.0);
}

}  // namespace
}  // namespace helix::primitives
