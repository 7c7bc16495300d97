// The bridge's offboard logic against hand-computed cases: nothing sent before start(), the
// setpoint and proof-of-life rates counted over simulated time, the setpoint at the closest point
// midway along a segment of a straight plan and of a turn (yaw across +-pi), the deliberate stops
// (plan end, odometry lost, refused, on another clock) latched until a new start, the mode switch
// only when configured and only after the stream ran, and update() allocating nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "kinematics/angle.hpp"
#include "px4/offboard_bridge.hpp"

namespace offboard_bridge_test {

using helix::kinematics::kPi;
using helix::px4::BridgeConfig;
using helix::px4::BridgeState;
using helix::px4::Odometry;
using helix::px4::OffboardBridge;
using helix::smoother::GoalSample;

constexpr double kT0 = 1.7e9;  // s, UTC of the plan's start (PX4 stamps UTC with SYNCT=1)
constexpr double kDt = 0.02, kV = 10.0;

// North at kV, 20 m up, heading `psi` (a plan need not fly nose first).
std::vector<GoalSample> straight(int n, double psi = 0.0) {
  std::vector<GoalSample> samples(n);
  for (int k = 0; k < n; ++k) {
    samples[k].t = k * kDt;
    samples[k].r_ned = {kV * k * kDt, 0.0, -20.0};
    samples[k].v_ned = {kV, 0.0, 0.0};
    samples[k].attitude = {psi, 0.0, 0.0};
  }
  return samples;
}

// PX4's odometry of a vehicle at r_ned, level, heading north, stamped at t (UTC s).
Odometry odometry_at(double n, double e, double d, double t) {
  Odometry o;
  o.timestamp_sample_us = helix::px4::microseconds_of(t);
  o.pose_frame = helix::px4::kPoseFrameNed;
  o.position = {static_cast<float>(n), static_cast<float>(e), static_cast<float>(d)};
  o.q = {1.0F, 0.0F, 0.0F, 0.0F};
  o.velocity_frame = helix::px4::kVelocityFrameNed;
  o.velocity = {static_cast<float>(kV), 0.0F, 0.0F};
  return o;
}

std::string reason(const OffboardBridge& b) { return b.output().reason.data(); }

struct Counts {
  int setpoints = 0, proofs = 0, commands = 0;
};

// Updates every 1 ms over [t0, t1) with fresh odometry at `north` every 10 ms (100 Hz).
Counts run(OffboardBridge& b, double t0, double t1, double north = 5.0) {
  Counts c;
  const auto steps = static_cast<int>(std::lround((t1 - t0) / 0.001));
  for (int i = 0; i < steps; ++i) {
    const double t = t0 + i * 0.001;
    if (i % 10 == 0) b.on_odometry(odometry_at(north, 0.0, -20.0, t));
    const auto& out = b.update(t);
    c.setpoints += out.send_setpoint;
    c.proofs += out.send_proof_of_life;
    c.commands += static_cast<int>(out.command_count);
  }
  return c;
}

TEST(OffboardBridge, SendsNothingBeforeItIsAskedToFly) {
  OffboardBridge b;
  ASSERT_TRUE(b.set_plan(straight(500)).ok());
  const Counts c = run(b, kT0, kT0 + 2.0);
  EXPECT_EQ(c.setpoints + c.proofs + c.commands, 0);
  EXPECT_EQ(b.state(), BridgeState::kIdle);
}

TEST(OffboardBridge, StartIsRefusedWithoutAPlanOrFreshOdometry) {
  OffboardBridge b;
  b.on_odometry(odometry_at(0, 0, -20, kT0));
  EXPECT_EQ(std::string(b.start(kT0).reason.data()), "no plan held");
  ASSERT_TRUE(b.set_plan(straight(500)).ok());
  EXPECT_NE(std::string(b.start(kT0 + 0.5).reason.data()).find("no odometry for 0.500 s"),
            std::string::npos);
  EXPECT_TRUE(b.start(kT0 + 0.1).ok());
  EXPECT_EQ(b.state(), BridgeState::kStreaming);
}

TEST(OffboardBridge, RefusesPlansItCannotFly) {
  OffboardBridge b(BridgeConfig{.max_samples = 100});
  EXPECT_FALSE(b.set_plan(straight(1)).ok());
  EXPECT_NE(std::string(b.set_plan(straight(101)).reason.data()).find("capacity of 100"),
            std::string::npos);
  auto backwards = straight(10);
  backwards[4].t = backwards[3].t;
  EXPECT_NE(std::string(b.set_plan(backwards).reason.data()).find("goal sample 4 is not after"),
            std::string::npos);
  auto nan = straight(10);
  nan[7].r_ned.y() = std::nan("");
  EXPECT_NE(std::string(b.set_plan(nan).reason.data()).find("goal sample 7 is not finite"),
            std::string::npos);
  EXPECT_FALSE(b.has_plan());
}

TEST(OffboardBridge, StreamsSetpointsAt50HzAndProofOfLifeAt10Hz) {
  OffboardBridge b;
  ASSERT_TRUE(b.set_plan(straight(500)).ok());
  b.on_odometry(odometry_at(5, 0, -20, kT0));
  ASSERT_TRUE(b.start(kT0).ok());
  const Counts c = run(b, kT0, kT0 + 3.0);
  EXPECT_NEAR(c.setpoints, 150, 1);
  EXPECT_NEAR(c.proofs, 30, 1);
  EXPECT_EQ(c.commands, 0);  // no mode switch unless configured
}

TEST(OffboardBridge, TheSetpointIsThePlanAtTheClosestPoint) {
  OffboardBridge b;
  ASSERT_TRUE(b.set_plan(straight(500)).ok());
  // 3 m right of the plan, a quarter of the way from sample 40 (8 m) to sample 41 (8.2 m).
  b.on_odometry(odometry_at(8.05, 3.0, -20, kT0));
  ASSERT_TRUE(b.start(kT0).ok());
  const auto& out = b.update(kT0);
  ASSERT_TRUE(out.send_setpoint);
  EXPECT_EQ(out.closest.index, 40U);
  EXPECT_NEAR(out.closest.nu, 0.25, 1e-4);
  EXPECT_NEAR(out.closest.distance, 3.0, 1e-5);
  EXPECT_NEAR(out.setpoint.position[0], 8.05, 1e-5);
  EXPECT_NEAR(out.setpoint.position[1], 0.0, 1e-6);
  EXPECT_NEAR(out.setpoint.position[2], -20.0, 1e-6);
  EXPECT_NEAR(out.setpoint.velocity[0], kV, 1e-6);
  EXPECT_NEAR(out.setpoint.acceleration[0], 0.0, 1e-4);
  EXPECT_EQ(out.setpoint.timestamp_us, helix::px4::microseconds_of(kT0));
}

TEST(OffboardBridge, YawIsInterpolatedTheShortWayAcrossPi) {
  auto samples = straight(100);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    samples[k].attitude.psi = helix::kinematics::wrap_angle(kPi - 0.1 + 0.01 * k);
  }
  OffboardBridge b;
  ASSERT_TRUE(b.set_plan(samples).ok());
  // Midway from sample 10 (psi = pi) to 11 (psi = pi + 0.01, wrapped to -pi + 0.01).
  b.on_odometry(odometry_at(2.1, 0, -20, kT0));
  ASSERT_TRUE(b.start(kT0).ok());
  const auto& out = b.update(kT0);
  ASSERT_TRUE(out.send_setpoint);
  EXPECT_NEAR(helix::kinematics::wrap_angle(out.setpoint.yaw - (kPi + 0.005)), 0.0, 1e-5);
}

TEST(OffboardBridge, ThePlansEndStopsTheStreamUntilANewStart) {
  OffboardBridge b;
  ASSERT_TRUE(b.set_plan(straight(500)).ok());  // ends at 99.8 m north
  b.on_odometry(odometry_at(90, 0, -20, kT0));
  ASSERT_TRUE(b.start(kT0).ok());
  EXPECT_GT(run(b, kT0, kT0 + 0.5, 90.0).setpoints, 0);
  run(b, kT0 + 0.5, kT0 + 0.6, 100.5);
  EXPECT_EQ(b.state(), BridgeState::kPlanEnded);
  EXPECT_NE(reason(b).find("COM_OF_LOSS_T"), std::string::npos);
  // Back on the plan, it stays stopped: PX4's failsafe is in charge.
  const Counts after = run(b, kT0 + 0.6, kT0 + 1.6, 50.0);
  EXPECT_EQ(after.setpoints + after.proofs, 0);
  ASSERT_TRUE(b.start(kT0 + 1.6).ok());
  EXPECT_GT(run(b, kT0 + 1.6, kT0 + 2.0, 50.0).setpoints, 0);
}

TEST(OffboardBridge, LostOdometryStopsTheStreamWithinItsTimeout) {
  OffboardBridge b;
  ASSERT_TRUE(b.set_plan(straight(500)).ok());
  b.on_odometry(odometry_at(5, 0, -20, kT0));
  ASSERT_TRUE(b.start(kT0).ok());
  run(b, kT0, kT0 + 1.0);
  // The last odometry at kT0 + 0.99; none after.
  double stopped = 0.0;
  for (int i = 0; i < 1000 && stopped == 0.0; ++i) {
    const double t = kT0 + 1.0 + i * 0.001;
    if (b.update(t).state != BridgeState::kStreaming) stopped = t;
  }
  EXPECT_EQ(b.state(), BridgeState::kOdometryLost);
  EXPECT_NEAR(stopped - (kT0 + 0.99), 0.3, 0.002);
  EXPECT_NE(reason(b).find("no odometry for 0.30"), std::string::npos);
}

TEST(OffboardBridge, RefusedOrBootTimeOdometryStopsTheStream) {
  OffboardBridge b;
  ASSERT_TRUE(b.set_plan(straight(500)).ok());
  b.on_odometry(odometry_at(5, 0, -20, kT0));
  ASSERT_TRUE(b.start(kT0).ok());
  Odometry frd = odometry_at(5, 0, -20, kT0 + 0.01);
  frd.pose_frame = helix::px4::kPoseFrameFrd;
  b.on_odometry(frd);
  b.update(kT0 + 0.01);
  EXPECT_EQ(b.state(), BridgeState::kOdometryRefused);
  EXPECT_NE(reason(b).find("odometry refused"), std::string::npos);

  // PX4 with UXRCE_DDS_SYNCT=0 stamps microseconds since its boot: 120 s.
  b.on_odometry(odometry_at(5, 0, -20, 120.0));
  const auto r = b.start(kT0 + 0.02);
  EXPECT_NE(std::string(r.reason.data()).find("UXRCE_DDS_SYNCT=1"), std::string::npos);
}

TEST(OffboardBridge, AsksForOffboardAndArmingOnlyWhenConfiguredAfterTheStreamRan) {
  BridgeConfig config;
  config.switch_to_offboard = true;
  OffboardBridge b(config);
  ASSERT_TRUE(b.set_plan(straight(500)).ok());
  b.on_odometry(odometry_at(5, 0, -20, kT0));
  ASSERT_TRUE(b.start(kT0).ok());
  EXPECT_EQ(run(b, kT0, kT0 + 0.99).commands, 0);
  bool sent = false;
  for (int i = 0; i < 30 && !sent; ++i) {
    const double t = kT0 + 0.99 + i * 0.001;
    b.on_odometry(odometry_at(5, 0, -20, t));
    sent = b.update(t).command_count > 0;
  }
  ASSERT_TRUE(sent);
  const auto& out = b.output();
  ASSERT_EQ(out.command_count, 2U);
  EXPECT_EQ(out.commands[0].command, 176U);
  EXPECT_EQ(out.commands[0].param1, 1.0F);
  EXPECT_EQ(out.commands[0].param2, 6.0F);
  EXPECT_EQ(out.commands[1].command, 400U);
  EXPECT_EQ(out.commands[1].param1, 1.0F);
  EXPECT_EQ(run(b, kT0 + 1.02, kT0 + 3.0).commands, 0);  // once per start
}

TEST(OffboardBridge, UpdateAllocatesNothing) {
  OffboardBridge b;
  const auto plan = straight(2000);
  b.on_odometry(odometry_at(5, 0, -20, kT0));
  const long before = helix::test::allocation_count();
  ASSERT_TRUE(b.set_plan(plan).ok());
  ASSERT_TRUE(b.start(kT0).ok());
  const Counts c = run(b, kT0, kT0 + 2.0);
  const long after = helix::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(c.setpoints, 90);
}

}  // namespace offboard_bridge_test
