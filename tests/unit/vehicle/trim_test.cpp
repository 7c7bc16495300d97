// Trim (24): the Lynx sweep 0-70 m/s is continuous and shows the known trends (Padfield's Lynx
// trim figures); coordinated-turn bank angle and climb power match closed forms.
#include "vehicle/trim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_support.hpp"

namespace helix::vehicle {
namespace {

constexpr double kDeg = M_PI / 180.0;

const std::vector<TrimResult>& lynx_sweep() {
  static const std::vector<TrimResult> s = trim_sweep(test::lynx(), FlightCondition{}, 0, 70, 5);
  return s;
}

TEST(Trim, LynxSweepConvergesAndIsContinuous) {
  const auto& s = lynx_sweep();
  ASSERT_EQ(s.size(), 15u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_TRUE(s[i].ok()) << s[i].reason;
    EXPECT_LT(s[i].residual_norm, 1e-8);
    EXPECT_LE(s[i].iterations, 20);
    EXPECT_TRUE(s[i].limit_notes.empty()) << s[i].condition.speed;
    if (i == 0) continue;
    const TrimResult& a = s[i - 1];
    const TrimResult& b = s[i];
    EXPECT_LT(std::abs(a.state.attitude.theta - b.state.attitude.theta), 1.5 * kDeg);
    EXPECT_LT(std::abs(a.state.attitude.phi - b.state.attitude.phi), 1.0 * kDeg);
    EXPECT_LT(std::abs(a.controls.theta0_mr - b.controls.theta0_mr), 1.0 * kDeg);
    EXPECT_LT(std::abs(a.controls.theta0_tr - b.controls.theta0_tr), 2.0 * kDeg);
    EXPECT_LT(std::abs(a.controls.b1 - b.controls.b1), 1.0 * kDeg);
    EXPECT_LT(std::abs(a.controls.a1 - b.controls.a1), 0.5 * kDeg);
    EXPECT_LT(std::abs(a.outputs.power_required - b.outputs.power_required), 120e3);
  }
}

TEST(Trim, LynxSweepShowsTheKnownTrends) {
  const auto& s = lynx_sweep();
  auto at = [&](double v) { return s[static_cast<std::size_t>(std::lround(v / 5.0))]; };
  // Power bucket at moderate speed (Padfield: minimum power near 70-80 kn, 35-40 m/s).
  std::size_t i_min = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].outputs.power_required < s[i_min].outputs.power_required) i_min = i;
  }
  const double v_bucket = s[i_min].condition.speed;
  EXPECT_GE(v_bucket, 30.0);
  EXPECT_LE(v_bucket, 45.0);
  EXPECT_GT(at(0).outputs.power_required, 1.5 * s[i_min].outputs.power_required);
  EXPECT_GT(at(70).outputs.power_required, 1.2 * s[i_min].outputs.power_required);
  // Nose-down pitch grows with speed beyond the low-speed range.
  for (double v = 20; v <= 70; v += 5)
    EXPECT_LT(at(v).state.attitude.theta, at(v - 5).state.attitude.theta) << v;
  EXPECT_LT(at(70).state.attitude.theta, at(0).state.attitude.theta - 4 * kDeg);
  // Collective minimum near the bucket.
  std::size_t c_min = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].controls.theta0_mr < s[c_min].controls.theta0_mr) c_min = i;
  }
  EXPECT_NEAR(s[c_min].condition.speed, v_bucket, 10.0);
  // Forward cyclic grows monotonically with speed; lateral cyclic stays small.
  for (double v = 10; v <= 70; v += 5) EXPECT_GT(at(v).controls.b1, at(v - 5).controls.b1);
  for (const auto& t : s) EXPECT_LT(std::abs(t.controls.a1), 2 * kDeg);
  // Tail-rotor collective falls from hover (torque reaction falls, fin unloads the tail rotor).
  EXPECT_LT(at(40).controls.theta0_tr, at(0).controls.theta0_tr - 3 * kDeg);
  // Hover: anticlockwise rotor, tail rotor pushing right: left roll to balance (phi < 0).
  EXPECT_LT(at(0).state.attitude.phi, 0.0);
}

TEST(Trim, ResidualIsZeroAtTheTrimPoint) {
  const TrimResult t = trim(test::lynx(), FlightCondition{40.0, 2.0, 0.1, 300.0, 0.0});
  ASSERT_TRUE(t.ok()) << t.reason;
  const Derivative<double> d = evaluate(test::lynx(), t.state, t.controls, Environment{},
                                        static_cast<Outputs<double>*>(nullptr));
  EXPECT_LT(d.v_body_dot.norm(), 1e-8);
  EXPECT_LT(d.omega_body_dot.norm(), 1e-8);
  EXPECT_NEAR(d.r_ned_dot.z(), -2.0, 1e-9);     // climb rate
  EXPECT_NEAR(d.r_ned_dot.norm(), 40.0, 1e-9);  // speed
  EXPECT_NEAR(t.state.v_body.y(), 0.0, 1e-9);   // no side-slip
  EXPECT_NEAR(d.attitude_dot.psi * std::cos(t.state.attitude.theta) *
                      std::cos(t.state.attitude.phi) +  // turn rate
                  0.0,
              0.1 * std::cos(t.state.attitude.theta) * std::cos(t.state.attitude.phi), 1e-9);
}

TEST(Trim, CoordinatedTurnBankAngle) {
  // Level turn without side-slip: tan(phi) ~ V Omega / g (rigid-body kinematics).
  for (double omega : {-0.2, 0.15}) {
    const TrimResult t = trim(test::lynx(), FlightCondition{35.0, 0.0, omega, 0.0, 0.0});
    ASSERT_TRUE(t.ok()) << t.reason;
    const double expected = std::atan(35.0 * omega / 9.80665);
    EXPECT_NEAR(t.state.attitude.phi, expected, 2.5 * kDeg) << omega;
    EXPECT_GT(t.outputs.load_factor, 1.0 / std::cos(expected) - 0.03);
  }
}

TEST(Trim, ClimbPowerMatchesTheRateOfPotentialEnergy) {
  // At the bucket the induced power barely changes with climb: dP ~ W Vz (within 25 %).
  const VehicleParams& p = test::lynx();
  const TrimResult level = trim(p, FlightCondition{40.0, 0.0, 0.0, 0.0, 0.0});
  const TrimResult climb = trim(p, FlightCondition{40.0, 4.0, 0.0, 0.0, 0.0});
  ASSERT_TRUE(level.ok() && climb.ok());
  const double dp = (climb.outputs.power_mr + climb.outputs.power_tr) -
                    (level.outputs.power_mr + level.outputs.power_tr);
  const double ref = p.mass * 9.80665 * 4.0;
  EXPECT_NEAR(dp, ref, 0.25 * ref);
}

TEST(Trim, DirectSolveAtHighSpeedAndFailureReport) {
  const TrimResult t = trim(test::lynx(), FlightCondition{70.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_TRUE(t.ok()) << t.reason;
  const TrimResult bad = trim(test::lynx(), FlightCondition{5.0, 8.0, 0.0, 0.0, 0.0});
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.reason.find("speed"), std::string::npos);
}

TEST(Trim, UH60ASweepConverges) {
  for (const auto& t : trim_sweep(test::uh60a(), FlightCondition{}, 0, 70, 10)) {
    EXPECT_TRUE(t.ok()) << t.reason;
  }
}

}  // namespace
}  // namespace helix::vehicle
