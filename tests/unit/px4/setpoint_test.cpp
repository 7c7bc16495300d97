// A goal sample as PX4's trajectory setpoint, against a steady coordinated level turn written
// here in closed form: radius R at speed V, heading rate omega = V / R, bank phi = atan(V omega /
// g), body rates alpha^T (0, 0, omega). The setpoint's acceleration is the central difference of
// the samples' velocities (the centripetal V^2 / R within O(dt^2)), its yawspeed omega exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kinematics/angle.hpp"
#include "px4/setpoint.hpp"

namespace {

using helix::kinematics::kPi;
using helix::smoother::GoalSample;
using helix::smoother::Vec3d;

constexpr double kV = 20.0, kR = 200.0, kOmega = kV / kR, kDt = 0.02, kG = 9.80665;

// The turn to the right from heading north at the origin, centre (0, R), 50 m up.
std::vector<GoalSample> right_turn(int n) {
  const double phi = std::atan(kV * kOmega / kG);
  std::vector<GoalSample> samples;
  for (int k = 0; k < n; ++k) {
    GoalSample g;
    g.t = k * kDt;
    const double psi = kOmega * g.t;
    g.r_ned = {kR * std::sin(psi), kR * (1 - std::cos(psi)), -50.0};
    g.v_ned = {kV * std::cos(psi), kV * std::sin(psi), 0.0};
    g.attitude = {psi, 0.0, phi};
    g.omega_body = {0.0, kOmega * std::sin(phi), kOmega * std::cos(phi)};
    samples.push_back(g);
  }
  return samples;
}

TEST(Setpoint, ASteadyTurnGivesItsCentripetalAccelerationAndHeadingRate) {
  const auto samples = right_turn(400);
  const std::size_t k = 100;
  const auto s = helix::px4::setpoint_of(samples, k, 42);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->timestamp_us, 42U);
  const double psi = kOmega * samples[k].t;
  EXPECT_NEAR(s->position[0], samples[k].r_ned.x(), 1e-4);
  EXPECT_NEAR(s->position[1], samples[k].r_ned.y(), 1e-4);
  EXPECT_NEAR(s->velocity[1], kV * std::sin(psi), 1e-5);
  // Towards the centre, V^2 / R = 2 m/s^2; central difference error V^2/R (omega dt)^2 / 6.
  const double a = kV * kV / kR;
  EXPECT_NEAR(s->acceleration[0], -a * std::sin(psi), 1e-5);
  EXPECT_NEAR(s->acceleration[1], a * std::cos(psi), 1e-5);
  EXPECT_NEAR(s->acceleration[2], 0.0, 1e-6);
  EXPECT_NEAR(s->yaw, psi, 1e-6);
  EXPECT_NEAR(s->yawspeed, kOmega, 1e-7);
  EXPECT_TRUE(std::isnan(s->jerk[0]));
}

TEST(Setpoint, YawIsWrappedAndTheEndsUseOneSidedDifferences) {
  auto samples = right_turn(3);
  for (auto& g : samples) g.attitude.psi += 2 * kPi;  // a plan's heading past a full turn
  const auto first = helix::px4::setpoint_of(samples, 0, 0);
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(first->yaw, 0.0, 1e-6);
  EXPECT_NEAR(first->acceleration[1], (samples[1].v_ned.y() - samples[0].v_ned.y()) / kDt, 1e-5);
  const auto last = helix::px4::setpoint_of(samples, 2, 0);
  ASSERT_TRUE(last.has_value());
  EXPECT_NEAR(last->acceleration[1], (samples[2].v_ned.y() - samples[1].v_ned.y()) / kDt, 1e-5);
  EXPECT_FALSE(helix::px4::setpoint_of(samples, 3, 0).has_value());
  const auto one = helix::px4::setpoint_of(std::span(samples).first(1), 0, 0);
  ASSERT_TRUE(one.has_value());
  EXPECT_TRUE(std::isnan(one->acceleration[0]));
}

}  // namespace
