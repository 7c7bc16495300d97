// Foxglove's channels (foxglove_channels.hpp) against closed forms: the world -> ned rotation
// takes north to the display's y and down to -z; the vehicle's transform is its r_ned and
// attitude quaternion; a plan's poses carry the Euler angles as the quaternion q_z q_y q_x (a
// 90 deg heading: a quarter turn about z); the flown path grows by one pose every 10 states and
// is published every 100.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "foxglovePubSubTypes.h"
#include "foxglove_channels.hpp"
#include "helix_dds/cdr.hpp"
#include "planningPubSubTypes.h"
#include "vehiclePubSubTypes.h"

namespace helix::record {
namespace {

struct Emitted {
  std::size_t channel;
  std::vector<std::uint8_t> cdr;
};

// v rotated by the unit quaternion (x, y, z, w): v + 2 w (u x v) + 2 u x (u x v).
std::array<double, 3> rotate(const foxglove::Quaternion& q, std::array<double, 3> v) {
  const std::array<double, 3> u{q.x(), q.y(), q.z()};
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                 a[0] * b[1] - a[1] * b[0]};
  };
  const auto uv = cross(u, v);
  const auto uuv = cross(u, uv);
  for (int i = 0; i < 3; ++i) v[i] += 2.0 * q.w() * uv[i] + 2.0 * uuv[i];
  return v;
}

TEST(FoxgloveChannels, TransformsAreTheVehiclePoseInADisplayWithZUp) {
  helix::VehicleState s;
  s.vehicle_id("lynx-1");
  s.r_ned().x(10.0);
  s.r_ned().y(-4.0);
  s.r_ned().z(-30.0);
  s.attitude_quaternion().w(std::cos(0.25));  // 0.5 rad about the body z (heading)
  s.attitude_quaternion().z(std::sin(0.25));
  std::vector<std::uint8_t> cdr;
  ASSERT_TRUE(dds::encode<helix::VehicleStatePubSubType>(s, cdr));
  FoxgloveChannels channels;
  std::vector<Emitted> out;
  const auto emit = [&](std::size_t c, const std::vector<std::uint8_t>& b) {
    out.push_back({c, b});
  };
  channels.take("helix/vehicle_state", cdr, 1'500'000'000'250'000'000, emit);
  ASSERT_EQ(out.size(), 2u);  // the transforms and the first flown path
  EXPECT_EQ(out[0].channel, 0u);
  foxglove::FrameTransforms tf;
  ASSERT_TRUE(dds::decode<foxglove::FrameTransformsPubSubType>(out[0].cdr, tf));
  ASSERT_EQ(tf.transforms().size(), 2u);
  const auto& world = tf.transforms()[0];
  EXPECT_EQ(world.parent_frame_id(), "world");
  EXPECT_EQ(world.child_frame_id(), "ned");
  const auto north = rotate(world.rotation(), {1, 0, 0});
  const auto east = rotate(world.rotation(), {0, 1, 0});
  const auto down = rotate(world.rotation(), {0, 0, 1});
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(north[i], (std::array<double, 3>{0, 1, 0})[i], 1e-15);
    EXPECT_NEAR(east[i], (std::array<double, 3>{1, 0, 0})[i], 1e-15);
    EXPECT_NEAR(down[i], (std::array<double, 3>{0, 0, -1})[i], 1e-15);
  }
  const auto& body = tf.transforms()[1];
  EXPECT_EQ(body.parent_frame_id(), "ned");
  EXPECT_EQ(body.child_frame_id(), "lynx-1");
  EXPECT_EQ(body.translation().z(), -30.0);
  EXPECT_EQ(body.rotation().z(), std::sin(0.25));
  EXPECT_EQ(body.timestamp().sec(), 1'500'000'000u);
  EXPECT_EQ(body.timestamp().nsec(), 250'000'000u);

  // 200 more states: the flown path at states 0, 100, 200, with 1, 11 and 21 poses.
  std::vector<std::size_t> path_sizes;
  for (int k = 0; k <= 200; ++k) {
    out.clear();
    channels.take("helix/vehicle_state", cdr, 1'500'000'000'250'000'000, emit);
    for (const Emitted& e : out) {
      if (e.channel != 2) continue;
      foxglove::PosesInFrame path;
      ASSERT_TRUE(dds::decode<foxglove::PosesInFramePubSubType>(e.cdr, path));
      path_sizes.push_back(path.poses().size());
    }
  }
  EXPECT_EQ(path_sizes, (std::vector<std::size_t>{11, 21}));
}

// A long flight: the path never holds more than kFlownPathMaxPoses poses; when full, every other
// pose goes and the stride doubles (the poses are then states 0, 20, 40, ...: r_ned.x = state).
TEST(FoxgloveChannels, TheFlownPathIsBoundedByHalving) {
  FoxgloveChannels channels;
  foxglove::PosesInFrame last;
  std::size_t publications = 0, largest = 0;
  const long long states = 10LL * static_cast<long long>(kFlownPathMaxPoses) + 20 + 1;
  for (long long k = 0; k < states; ++k) {
    helix::VehicleState s;
    s.vehicle_id("lynx-1");
    s.r_ned().x(static_cast<double>(k));
    s.attitude_quaternion().w(1.0);
    std::vector<std::uint8_t> cdr;
    ASSERT_TRUE(dds::encode<helix::VehicleStatePubSubType>(s, cdr));
    channels.take("helix/vehicle_state", cdr, 1'000'000'000, [&](std::size_t c, const auto& b) {
      if (c != 2) return;
      ++publications;
      ASSERT_TRUE(dds::decode<foxglove::PosesInFramePubSubType>(b, last));
      largest = std::max(largest, last.poses().size());
    });
  }
  EXPECT_LE(largest, kFlownPathMaxPoses);
  // States 0..20020: 2000 poses (0..19990) full at state 20000, halved to 0, 20, ..., 19980,
  // then 20000 (and 20020); published every 100 states, then every 200: the last at 20000.
  ASSERT_EQ(last.poses().size(), kFlownPathMaxPoses / 2 + 1);
  for (std::size_t i = 0; i < last.poses().size(); ++i) {
    EXPECT_EQ(last.poses()[i].position().x(), 20.0 * static_cast<double>(i)) << i;
  }
  EXPECT_EQ(publications, 201u);
}

TEST(FoxgloveChannels, APlanIsOnePosePerGoalSample) {
  helix::PlannedTrajectory plan;
  plan.vehicle_id("lynx-1");
  for (int i = 0; i < 3; ++i) {
    helix::GoalSample g;
    g.r_ned().x(5.0 * i);
    g.attitude().psi(0.5 * M_PI);
    g.attitude().theta(i == 2 ? 0.1 : 0.0);
    plan.samples().push_back(g);
  }
  std::vector<std::uint8_t> cdr;
  ASSERT_TRUE(dds::encode<helix::PlannedTrajectoryPubSubType>(plan, cdr));
  FoxgloveChannels channels;
  std::vector<Emitted> out;
  channels.take("helix/planned_trajectory", cdr, 0,
                [&](std::size_t c, const std::vector<std::uint8_t>& b) {
                  out.push_back({c, b});
                });
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].channel, 1u);
  foxglove::PosesInFrame poses;
  ASSERT_TRUE(dds::decode<foxglove::PosesInFramePubSubType>(out[0].cdr, poses));
  EXPECT_EQ(poses.frame_id(), "ned");
  ASSERT_EQ(poses.poses().size(), 3u);
  EXPECT_EQ(poses.poses()[1].position().x(), 5.0);
  const auto& q = poses.poses()[0].orientation();  // a quarter turn about z (down)
  EXPECT_NEAR(q.z(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-15);
  // Heading 90 deg then pitch 0.1: the body x axis points east, 0.1 rad nose up (-z).
  const auto x_axis = rotate(poses.poses()[2].orientation(), {1, 0, 0});
  EXPECT_NEAR(x_axis[0], 0.0, 1e-15);
  EXPECT_NEAR(x_axis[1], std::cos(0.1), 1e-15);
  EXPECT_NEAR(x_axis[2], -std::sin(0.1), 1e-15);
  out.clear();
  channels.take("helix/imu", cdr, 0, [&](std::size_t c, const std::vector<std::uint8_t>& b) {
    out.push_back({c, b});
  });
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace helix::record
