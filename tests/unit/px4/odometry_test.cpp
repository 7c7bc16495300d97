// PX4's vehicle_odometry as helix's estimate, against hand-computed rotations: a quaternion of a
// known Euler 3-2-1 attitude (built here from the three elementary half-angle quaternions, not
// from the code's matrix), its body-FRD velocity rotated to NED, refusals naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "kinematics/angle.hpp"
#include "px4/odometry.hpp"

namespace {

using helix::kinematics::kPi;
using helix::px4::estimate_of;
using helix::px4::Odometry;
using helix::px4::OdometryStatus;

// q = q_z(psi) q_y(theta) q_x(phi), (w, x, y, z): yaw, then pitch, then roll.
std::array<float, 4> quaternion_of(double psi, double theta, double phi) {
  const double cz = std::cos(psi / 2), sz = std::sin(psi / 2);
  const double cy = std::cos(theta / 2), sy = std::sin(theta / 2);
  const double cx = std::cos(phi / 2), sx = std::sin(phi / 2);
  return {static_cast<float>(cz * cy * cx + sz * sy * sx),
          static_cast<float>(cz * cy * sx - sz * sy * cx),
          static_cast<float>(cz * sy * cx + sz * cy * sx),
          static_cast<float>(sz * cy * cx - cz * sy * sx)};
}

Odometry level_north() {
  Odometry o;
  o.timestamp_sample_us = 1'766'620'800'123'456ULL;  // 2025-12-25T00:00:00.123456Z
  o.pose_frame = helix::px4::kPoseFrameNed;
  o.position = {100.0F, -20.0F, -50.0F};
  o.q = quaternion_of(0, 0, 0);
  o.velocity_frame = helix::px4::kVelocityFrameNed;
  o.velocity = {20.0F, 0.0F, 0.0F};
  o.angular_velocity = {0.01F, -0.02F, 0.03F};
  return o;
}

constexpr double kFloat = 2e-6;  // float32 rounding of the inputs, relative

TEST(Odometry, AKnownAttitudeGivesItsEulerAngles) {
  for (const auto& [psi, theta, phi] :
       {std::array{kPi / 2, 0.0, 0.0}, std::array{0.0, kPi / 6, 0.0},
        std::array{0.0, 0.0, -kPi / 4}, std::array{-2.5, 0.3, 0.7}}) {
    Odometry o = level_north();
    o.q = quaternion_of(psi, theta, phi);
    const auto e = estimate_of(o);
    ASSERT_TRUE(e.ok()) << e.reason.data();
    EXPECT_NEAR(e.attitude.psi, psi, kFloat);
    EXPECT_NEAR(e.attitude.theta, theta, kFloat);
    EXPECT_NEAR(e.attitude.phi, phi, kFloat);
  }
}

TEST(Odometry, ABodyVelocityIsRotatedToNedAndBack) {
  Odometry o = level_north();
  o.q = quaternion_of(kPi / 2, 0, 0);  // heading east
  o.velocity_frame = helix::px4::kVelocityFrameBodyFrd;
  o.velocity = {10.0F, 0.0F, 1.0F};  // forward, sinking
  const auto e = estimate_of(o);
  ASSERT_TRUE(e.ok()) << e.reason.data();
  EXPECT_NEAR(e.v_ned.x(), 0.0, 1e-5);
  EXPECT_NEAR(e.v_ned.y(), 10.0, 1e-5);
  EXPECT_NEAR(e.v_ned.z(), 1.0, 1e-5);
  // A NED velocity gives the body one: pitched up 90 degrees, NED up is body forward.
  Odometry up = level_north();
  up.q = quaternion_of(0, kPi / 2, 0);
  up.velocity = {0.0F, 0.0F, -5.0F};
  const auto u = estimate_of(up);
  ASSERT_TRUE(u.ok()) << u.reason.data();
  EXPECT_NEAR(u.v_body.x(), 5.0, 1e-5);
  EXPECT_NEAR(u.v_body.z(), 0.0, 1e-5);
}

TEST(Odometry, PositionRatesAndTimeAreCarriedInSeconds) {
  const auto e = estimate_of(level_north());
  ASSERT_TRUE(e.ok()) << e.reason.data();
  EXPECT_EQ(e.r_ned.x(), 100.0);
  EXPECT_EQ(e.r_ned.z(), -50.0);
  EXPECT_NEAR(e.omega_body.z(), 0.03, 1e-8);
  EXPECT_NEAR(e.t, 1'766'620'800.123456, 1e-6);
  EXPECT_EQ(helix::px4::microseconds_of(e.t), 1'766'620'800'123'456ULL);
  EXPECT_EQ(helix::px4::microseconds_of(-1.0), 0U);
  EXPECT_EQ(helix::px4::microseconds_of(std::numeric_limits<double>::quiet_NaN()), 0U);
}

TEST(Odometry, WhatHelixCannotFlyIsRefusedNamingTheField) {
  Odometry frd = level_north();
  frd.pose_frame = helix::px4::kPoseFrameFrd;
  auto e = estimate_of(frd);
  EXPECT_EQ(e.status, OdometryStatus::kUnsupportedPoseFrame);
  EXPECT_NE(std::string(e.reason.data()).find("pose_frame 2"), std::string::npos)
      << e.reason.data();

  Odometry world_frd_velocity = level_north();
  world_frd_velocity.velocity_frame = helix::px4::kVelocityFrameFrd;
  e = estimate_of(world_frd_velocity);
  EXPECT_EQ(e.status, OdometryStatus::kUnsupportedVelocityFrame);
  EXPECT_NE(std::string(e.reason.data()).find("velocity_frame 2"), std::string::npos);

  Odometry invalid = level_north();
  invalid.q[0] = std::numeric_limits<float>::quiet_NaN();  // PX4: attitude invalid
  e = estimate_of(invalid);
  EXPECT_EQ(e.status, OdometryStatus::kNotFinite);
  EXPECT_NE(std::string(e.reason.data()).find("NaN"), std::string::npos);

  Odometry scaled = level_north();
  scaled.q = {2.0F, 0.0F, 0.0F, 0.0F};
  e = estimate_of(scaled);
  EXPECT_EQ(e.status, OdometryStatus::kNotUnitQuaternion);
  EXPECT_NE(std::string(e.reason.data()).find("|q| = 2.000000"), std::string::npos)
      << e.reason.data();
}

}  // namespace
