// idl/px4/px4_msgs.idl against PX4's own serializer (PX4 v1.15 Tools/msg/templates/ucdr/msg.h.em:
// the fields in .msg order, each aligned to its size from the payload's start, no trailing
// padding; the agent adds a 4-byte CDR_LE header): every field a distinct value, read back at the
// byte offset that algorithm gives, and the payload's size. The offsets and sizes are computed
// here from the .msg field list, not from the generated code.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "helix_dds/cdr.hpp"
#include "px4_msgsPubSubTypes.h"

namespace {

namespace px4 = px4_msgs::msg::dds_;

// A field of the .msg: its size in bytes and element count.
struct Field {
  std::size_t size;
  std::size_t count = 1;
};

// PX4's offsets: padding = (size - offset % size) & (size - 1) before each field.
std::vector<std::size_t> offsets(const std::vector<Field>& fields, std::size_t* total) {
  std::vector<std::size_t> out;
  std::size_t offset = 0;
  for (const Field& f : fields) {
    offset += (f.size - offset % f.size) & (f.size - 1);
    out.push_back(offset);
    offset += f.size * f.count;
  }
  *total = offset;
  return out;
}

template <class T>
T at(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + 4 + offset, sizeof(T));  // after the CDR_LE header
  return value;
}

TEST(Px4Msgs, VehicleOdometryIsLaidOutAsPx4WritesIt) {
  px4::VehicleOdometry_ o;
  o.timestamp(1111111111111111ULL);
  o.timestamp_sample(2222222222222222ULL);
  o.pose_frame(1);
  o.position({1.5F, 2.5F, 3.5F});
  o.q({0.5F, -0.5F, 0.25F, -0.25F});
  o.velocity_frame(3);
  o.velocity({4.5F, 5.5F, 6.5F});
  o.angular_velocity({7.5F, 8.5F, 9.5F});
  o.position_variance({10.5F, 11.5F, 12.5F});
  o.orientation_variance({13.5F, 14.5F, 15.5F});
  o.velocity_variance({16.5F, 17.5F, 18.5F});
  o.reset_counter(7);
  o.quality(-3);
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(helix::dds::encode<px4::VehicleOdometry_PubSubType>(o, bytes));
  std::size_t total = 0;
  const auto off = offsets(
      {{8}, {8}, {1}, {4, 3}, {4, 4}, {1}, {4, 3}, {4, 3}, {4, 3}, {4, 3}, {4, 3}, {1}, {1}},
      &total);
  EXPECT_EQ(total, 114U);  // PX4's ucdr_topic_size_vehicle_odometry()
  ASSERT_GE(bytes.size(), 4 + total);
  EXPECT_EQ(bytes[0], 0x00);  // CDR_LE
  EXPECT_EQ(bytes[1], 0x01);
  EXPECT_EQ(at<std::uint64_t>(bytes, off[0]), 1111111111111111ULL);
  EXPECT_EQ(at<std::uint64_t>(bytes, off[1]), 2222222222222222ULL);
  EXPECT_EQ(at<std::uint8_t>(bytes, off[2]), 1);
  EXPECT_EQ(at<float>(bytes, off[3] + 8), 3.5F);
  EXPECT_EQ(at<float>(bytes, off[4]), 0.5F);
  EXPECT_EQ(at<float>(bytes, off[4] + 12), -0.25F);
  EXPECT_EQ(at<std::uint8_t>(bytes, off[5]), 3);
  EXPECT_EQ(at<float>(bytes, off[6]), 4.5F);
  EXPECT_EQ(at<float>(bytes, off[7] + 4), 8.5F);
  EXPECT_EQ(at<float>(bytes, off[10] + 8), 18.5F);
  EXPECT_EQ(at<std::uint8_t>(bytes, off[11]), 7);
  EXPECT_EQ(at<std::int8_t>(bytes, off[12]), -3);
}

TEST(Px4Msgs, TheSetpointAndProofOfLifeAreLaidOutAsPx4ReadsThem) {
  px4::TrajectorySetpoint_ s;
  s.timestamp(3333333333333333ULL);
  s.position({1.0F, 2.0F, 3.0F});
  s.velocity({4.0F, 5.0F, 6.0F});
  s.acceleration({7.0F, 8.0F, 9.0F});
  s.jerk({10.0F, 11.0F, 12.0F});
  s.yaw(-1.25F);
  s.yawspeed(0.125F);
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(helix::dds::encode<px4::TrajectorySetpoint_PubSubType>(s, bytes));
  std::size_t total = 0;
  const auto off = offsets({{8}, {4, 3}, {4, 3}, {4, 3}, {4, 3}, {4}, {4}}, &total);
  EXPECT_EQ(total, 64U);
  EXPECT_EQ(at<std::uint64_t>(bytes, off[0]), 3333333333333333ULL);
  EXPECT_EQ(at<float>(bytes, off[2] + 4), 5.0F);
  EXPECT_EQ(at<float>(bytes, off[3] + 8), 9.0F);
  EXPECT_EQ(at<float>(bytes, off[5]), -1.25F);
  EXPECT_EQ(at<float>(bytes, off[6]), 0.125F);

  px4::OffboardControlMode_ m;
  m.timestamp(44ULL);
  m.position(true);
  m.acceleration(true);
  m.direct_actuator(true);
  ASSERT_TRUE(helix::dds::encode<px4::OffboardControlMode_PubSubType>(m, bytes));
  ASSERT_GE(bytes.size(), 4U + 15U);
  EXPECT_EQ(at<std::uint64_t>(bytes, 0), 44ULL);
  const std::vector<std::uint8_t> flags(bytes.begin() + 12, bytes.begin() + 19);
  EXPECT_EQ(flags, (std::vector<std::uint8_t>{1, 0, 1, 0, 0, 0, 1}));
}

TEST(Px4Msgs, VehicleCommandAndStatusAreLaidOutAsPx4HasThem) {
  px4::VehicleCommand_ c;
  c.timestamp(5ULL);
  c.param1(1.0F);
  c.param2(6.0F);
  c.param5(123456.789);
  c.param6(-0.5);
  c.param7(7.0F);
  c.command(176);
  c.target_system(1);
  c.target_component(1);
  c.source_system(255);
  c.source_component(190);
  c.confirmation(2);
  c.from_external(true);
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(helix::dds::encode<px4::VehicleCommand_PubSubType>(c, bytes));
  std::size_t total = 0;
  const auto off =
      offsets({{8}, {4}, {4}, {4}, {4}, {8}, {8}, {4}, {4}, {1}, {1}, {1}, {2}, {1}, {1}}, &total);
  EXPECT_EQ(total, 56U);
  EXPECT_EQ(at<float>(bytes, off[2]), 6.0F);
  EXPECT_EQ(at<double>(bytes, off[5]), 123456.789);
  EXPECT_EQ(at<double>(bytes, off[6]), -0.5);
  EXPECT_EQ(at<std::uint32_t>(bytes, off[8]), 176U);
  EXPECT_EQ(at<std::uint8_t>(bytes, off[11]), 255);
  EXPECT_EQ(at<std::uint16_t>(bytes, off[12]), 190);
  EXPECT_EQ(at<std::uint8_t>(bytes, off[14]), 1);

  px4::VehicleStatus_ v;
  v.timestamp(6ULL);
  v.arming_state(2);
  v.nav_state_timestamp(77ULL);
  v.nav_state(14);
  v.valid_nav_states_mask(0xdeadbeef);
  v.failure_detector_status(0x0102);
  v.failsafe(true);
  v.system_id(42);
  v.pre_flight_checks_pass(true);
  ASSERT_TRUE(helix::dds::encode<px4::VehicleStatus_PubSubType>(v, bytes));
  std::vector<Field> fields{{8}, {8}, {8}, {1}, {1}, {1}, {8}, {1}, {1}, {1}, {4}, {4}, {2}};
  for (int i = 0; i < 2; ++i) fields.push_back({1});   // hil_state, vehicle_type
  for (int i = 0; i < 26; ++i) fields.push_back({1});  // failsafe ... pre_flight_checks_pass
  const auto st = offsets(fields, &total);
  EXPECT_EQ(total, 82U);
  EXPECT_EQ(at<std::uint8_t>(bytes, st[3]), 2);
  EXPECT_EQ(at<std::uint64_t>(bytes, st[6]), 77ULL);
  EXPECT_EQ(at<std::uint8_t>(bytes, st[8]), 14);
  EXPECT_EQ(at<std::uint32_t>(bytes, st[10]), 0xdeadbeefU);
  EXPECT_EQ(at<std::uint16_t>(bytes, st[12]), 0x0102);
  EXPECT_EQ(at<std::uint8_t>(bytes, st[15]), 1);   // failsafe
  EXPECT_EQ(at<std::uint8_t>(bytes, st[26]), 42);  // system_id, PX4 offset 67
  EXPECT_EQ(st[26], 67U);
  EXPECT_EQ(at<std::uint8_t>(bytes, st.back()), 1);  // pre_flight_checks_pass
}

TEST(Px4Msgs, TheTypeNamesAreRos2s) {
  EXPECT_EQ(std::string(px4::VehicleOdometry_PubSubType().getName()),
            "px4_msgs::msg::dds_::VehicleOdometry_");
  EXPECT_EQ(std::string(px4::TrajectorySetpoint_PubSubType().getName()),
            "px4_msgs::msg::dds_::TrajectorySetpoint_");
  EXPECT_EQ(std::string(px4::VehicleCommand_PubSubType().getName()),
            "px4_msgs::msg::dds_::VehicleCommand_");
}

}  // namespace
