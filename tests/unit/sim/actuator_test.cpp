// Actuators: the servo against the closed-form response of a first-order lag and of a pure rate
// limit, and against a fine explicit integration of x_dot = clamp((c - x)/tau, -r, r) when both
// act; the transport delay; NaN and out-of-range commands reported, held or clamped.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/actuators.hpp"
#include "sim/simulator.hpp"
#include "sim_test_support.hpp"

namespace helix::sim {
namespace {

using test::kStep;

vehicle::ControlLimits wide_limits() {
  vehicle::ControlLimits l;
  l.min = {-1.0, -1.0, -1.0, -1.0};
  l.max = {1.0, 1.0, 1.0, 1.0};
  return l;
}

ActuatorConfig single(const ServoConfig& servo, int delay) {
  ActuatorConfig c;
  c.servo = {servo, servo, servo, servo};
  c.delay_steps = delay;
  return c;
}

TEST(Actuators, FirstOrderLagMatchesTheExponential) {
  Actuators a(single({0.1, 0.0}, 0), wide_limits(), kStep);
  a.reset({});
  const vehicle::Controls<double> command{0.2, -0.1, 0.05, 0.3};
  for (int k = 1; k <= 50; ++k) {
    a.step(command, k);
    const double t = k * kStep;
    EXPECT_NEAR(a.positions().a1, 0.2 * (1.0 - std::exp(-t / 0.1)), 1e-14);
    EXPECT_NEAR(a.positions().b1, -0.1 * (1.0 - std::exp(-t / 0.1)), 1e-14);
  }
}

TEST(Actuators, StepMeanIsTheIntegralOfTheExponential) {
  Actuators a(single({0.1, 0.0}, 0), wide_limits(), kStep);
  a.reset({});
  const vehicle::Controls<double> mean = a.step({0.2, 0.0, 0.0, 0.0}, 0);
  // (1/h) int_0^h 0.2 (1 - e^{-t/tau}) dt
  EXPECT_NEAR(mean.a1, 0.2 * (1.0 - 0.1 / kStep * (1.0 - std::exp(-kStep / 0.1))), 1e-14);
}

TEST(Actuators, PureRateLimitIsARamp) {
  Actuators a(single({0.0, 0.5}, 0), wide_limits(), kStep);
  a.reset({});
  for (int k = 1; k <= 30; ++k) {
    a.step({0.2, 0.0, 0.0, 0.0}, k);
    EXPECT_NEAR(a.positions().a1, std::min(0.5 * k * kStep, 0.2), 1e-14) << k;
  }
  EXPECT_GT(a.status().rate_limited_steps, 0u);
}

TEST(Actuators, LagWithRateLimitMatchesAFineIntegration) {
  const ServoConfig servo{0.08, 0.6};
  Actuators a(single(servo, 0), wide_limits(), kStep);
  a.reset({});
  double x = 0.0;
  const int fine = 20000;  // explicit Euler substeps per control step
  for (int k = 0; k < 40; ++k) {
    const double command = k < 20 ? 0.3 : -0.1;
    a.step({command, 0.0, 0.0, 0.0}, k);
    for (int i = 0; i < fine; ++i) {
      const double rate =
          std::clamp((command - x) / servo.time_constant, -servo.rate_limit, servo.rate_limit);
      x += rate * kStep / fine;
    }
    EXPECT_NEAR(a.positions().a1, x, 2e-6) << k;
  }
}

TEST(Actuators, TransportDelayIsExactInSteps) {
  Actuators a(single({0.0, 0.0}, 3), wide_limits(), kStep);
  a.reset({0.01, 0.0, 0.0, 0.0});
  for (int k = 0; k < 10; ++k) {
    a.step({k >= 2 ? 0.5 : 0.01, 0.0, 0.0, 0.0}, k);
    EXPECT_DOUBLE_EQ(a.positions().a1, k >= 5 ? 0.5 : 0.01) << k;
  }
}

TEST(Actuators, NanIsHeldAndReported) {
  Actuators a(single({0.0, 0.0}, 0), wide_limits(), kStep);
  a.reset({});
  a.step({0.1, 0.2, 0.3, 0.4}, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  a.step({0.1, nan, 0.3, std::numeric_limits<double>::infinity()}, 1);
  EXPECT_DOUBLE_EQ(a.positions().b1, 0.2);
  EXPECT_DOUBLE_EQ(a.positions().theta0_tr, 0.4);
  EXPECT_EQ(a.status().non_finite, 2u);
  EXPECT_EQ(a.status().last_issue, CommandIssue::kNonFinite);
  EXPECT_EQ(a.status().last_channel, 3);
  EXPECT_EQ(a.status().last_step, 1u);
  EXPECT_NE(describe(a.status()).find("theta0_tr"), std::string::npos) << describe(a.status());
}

TEST(Actuators, OutOfRangeIsClampedAndReported) {
  vehicle::ControlLimits l = wide_limits();
  l.max[1] = 0.25;
  Actuators a(single({0.0, 0.0}, 0), l, kStep);
  a.reset({});
  a.step({0.0, 0.4, 0.0, -3.0}, 7);
  EXPECT_DOUBLE_EQ(a.positions().b1, 0.25);
  EXPECT_DOUBLE_EQ(a.positions().theta0_tr, -1.0);
  EXPECT_EQ(a.status().clamped, 2u);
  EXPECT_EQ(a.status().last_issue, CommandIssue::kBelowMin);
  EXPECT_DOUBLE_EQ(a.status().last_applied, -1.0);
  EXPECT_TRUE(a.status().any_issue());
}

TEST(Actuators, SimulatorSurvivesGarbageCommands) {
  SimConfig config;  // defaults: noise, turbulence, lags, delays
  Simulator sim(test::lynx(), config);
  const helix::test::TrimPoint& trim = test::level_trim();
  sim.reset(trim.state, trim.controls);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 50; ++k) {
    vehicle::Controls<double> u = trim.controls;
    if (k % 3 == 0) u.b1 = nan;
    if (k % 5 == 0) u.theta0_mr = 10.0;
    const StepOutput& out = sim.step(u);
    EXPECT_TRUE(out.ok()) << out.reason;
  }
  EXPECT_EQ(sim.output().commands.non_finite, 17u);
  EXPECT_EQ(sim.output().commands.clamped, 10u);
  EXPECT_FALSE(describe(sim.output().commands).empty());
}

}  // namespace
}  // namespace helix::sim
